// Once warm, a cycle of the player loop (receive, decode, world update, decide, legalize,
// encode, send) allocates nothing. Counted per thread by the counting operator new of
// fullback_test_counting_new; the decision maker reads the count of the player's own thread at
// every cycle.
#include <fullback/agent/player_session.h>
#include <fullback/test/counting_new.h>
#include <fullback/test/excerpt_session.h>

#include "ball_chaser.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

using namespace fullback;
using namespace fullback::agent;

/// A ball chaser, recording the player thread's allocation count at each decision.
class CountingBehaviour final : public DecisionMaker {
 public:
  void decide(const DecisionInput& in, CommandSet& out) override {
    counts.push_back(fullback::test::thread_new_calls());  // reserved up front: no allocation here
    inner_.decide(in, out);
  }
  std::vector<long> counts;

 private:
  fullback::test::BallChaser inner_;
};

}  // namespace

TEST(Allocation, WarmCyclesAllocateNothing) {
  const auto lines = fullback::test::read_excerpt(std::string(FULLBACK_AGENT_TEST_DATA) + "/synch_l10_excerpt.txt");
  ASSERT_GT(lines.size(), 40u);
  PlayerOptions o;
  o.team = "HeliosL";
  o.log_level = LogLevel::Error;
  CountingBehaviour dm;
  dm.counts.reserve(1000);
  testing::internal::CaptureStdout();
  // Play the excerpt three times (the same cycles again: the loop cannot tell), so the second
  // and third rounds run warm; after the first round skip init and parameters (line 24 on).
  const fullback::test::ExcerptRun run = fullback::test::play_excerpt(lines, 24, 3, o, dm);
  testing::internal::GetCapturedStdout();
  ASSERT_TRUE(run.connected);
  EXPECT_TRUE(run.every_think_answered);
  EXPECT_EQ(run.exit_code, kExitOk);

  const std::size_t n = dm.counts.size();
  ASSERT_GT(n, 40u);
  // Compare the counts at the start of the last round's cycles: no allocation in between.
  const std::size_t from = n - n / 3 + 1;
  EXPECT_EQ(dm.counts[n - 1] - dm.counts[from], 0) << "allocations in " << (n - 1 - from) << " warm cycles";
}

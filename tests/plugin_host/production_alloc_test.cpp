// The production path allocates nothing once warm: a player session running the default team's
// plugins (formation move, chain kick, tactical view) through the plugin decision maker, fed the
// recorded synch-mode excerpt three times over. Counted per thread by the counting operator new
// of fullback_test_counting_new, read at every decision of the player's own thread.
#include <fullback/plugin_host/team_decision_maker.h>
#include <fullback/test/counting_new.h>
#include <fullback/test/excerpt_session.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "temp_dir.h"

namespace {

using namespace fullback;

/// Records the player thread's allocation count at each decision, then lets the team decide.
class CountingDecisionMaker final : public agent::DecisionMaker {
 public:
  explicit CountingDecisionMaker(agent::DecisionMaker& inner) : inner_(inner) { counts.reserve(1000); }
  void decide(const agent::DecisionInput& in, CommandSet& out) override {
    counts.push_back(fullback::test::thread_new_calls());
    inner_.decide(in, out);
  }
  std::vector<long> counts;

 private:
  agent::DecisionMaker& inner_;
};

/// A copy of the shipped configuration whose default team loads the plugins of this build.
std::filesystem::path default_team_copy(const test::TempDir& dir) {
  std::filesystem::copy(FULLBACK_SOURCE_DIR "/config", dir.path() / "config", std::filesystem::copy_options::recursive);
  const auto team = dir.path() / "config/teams/default.toml";
  std::stringstream s;
  s << std::ifstream(team).rdbuf();
  std::string text = s.str();
  const std::string paths_line = "paths = [\"../../build/plugins\"]";
  const auto at = text.find(paths_line);
  if (at != std::string::npos) text.replace(at, paths_line.size(), "paths = [\"" FULLBACK_PLUGIN_DIR "\"]");
  std::ofstream(team) << text;
  return team;
}

}  // namespace

TEST(ProductionAllocation, DefaultTeamWarmCyclesAllocateNothing) {
  const auto lines = test::read_excerpt(std::string(FULLBACK_AGENT_TEST_DATA) + "/synch_l10_excerpt.txt");
  ASSERT_GT(lines.size(), 40u);
  test::TempDir dir;
  host::TeamDecisionMaker team(default_team_copy(dir), nullptr);
  CountingDecisionMaker dm(team);
  agent::PlayerOptions o;
  o.team = "HeliosL";
  o.log_level = agent::LogLevel::Error;
  testing::internal::CaptureStdout();
  const test::ExcerptRun run = test::play_excerpt(lines, 24, 3, o, dm);  // line 24: the first cycle
  testing::internal::GetCapturedStdout();
  ASSERT_TRUE(run.connected);
  EXPECT_TRUE(run.every_think_answered);
  EXPECT_EQ(run.exit_code, agent::kExitOk);

  ASSERT_NE(team.active(), nullptr) << "the role of number 10 never ran";
  const std::size_t n = dm.counts.size();
  ASSERT_GT(n, 40u);
  // The counts at the start of the last round's cycles: no allocation in between.
  const std::size_t from = n - n / 3 + 1;
  EXPECT_EQ(dm.counts[n - 1] - dm.counts[from], 0) << "allocations in " << (n - 1 - from) << " warm cycles";
}

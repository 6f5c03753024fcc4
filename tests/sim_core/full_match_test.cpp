// A whole noisy 2 x 3000-cycle match of scripted players: the referee moves it through the
// usual restarts, nothing leaves the field or becomes NaN, and it ends with time_over.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include <fullback/sim/field.h>

#include "scripted_match.h"

namespace fullback::sim::test {
namespace {

TEST(FullMatch, RunsToTimeOverWithSaneStates) {
  Simulator sim = make_scripted_match(21);
  std::set<std::string> heard;
  int steps = 0;
  while (sim.state().play_mode != PlayMode::TimeOver && steps < 20000) {
    keep_playing(sim);
    command_scripted_players(sim);
    sim.step();
    ++steps;
    for (const auto& m : sim.messages()) heard.insert(std::string(m.text.view()));
    sim.clear_messages();
    const MatchState& s = sim.state();
    ASSERT_TRUE(std::isfinite(s.ball.pos.x) && std::isfinite(s.ball.pos.y)) << "step " << steps;
    ASSERT_LE(s.ball.vel.length(), 3.0 + 1e-9) << "step " << steps;
    for (const Player& p : s.players) {
      ASSERT_TRUE(std::isfinite(p.pos.x) && std::isfinite(p.pos.y) && std::isfinite(p.body));
      ASSERT_LE(std::fabs(p.pos.x), field::kHalfLength + field::kPitchMargin + 1.5) << "step " << steps;
      ASSERT_LE(std::fabs(p.pos.y), field::kParkingY * -1.0 + 3.0) << "step " << steps;
      ASSERT_GE(p.stamina, 0.0);
      ASSERT_LE(std::fabs(p.neck), 90.0 + 1e-9);
    }
  }
  EXPECT_EQ(sim.state().play_mode, PlayMode::TimeOver);
  // 2 x 3000 normal cycles; a draw goes to the 2 x 1000 extra halves (nr_extra_halfs = 2).
  if (sim.state().time == 8000) {
    EXPECT_TRUE(heard.count("time_extended"));
  } else {
    EXPECT_EQ(sim.state().time, 6000);
    EXPECT_NE(sim.state().score[0], sim.state().score[1]);
  }
  EXPECT_TRUE(heard.count("half_time"));
  EXPECT_TRUE(heard.count("time_up"));
  EXPECT_TRUE(heard.count("play_on"));
  EXPECT_GT(sim.state().score[0] + sim.state().score[1], 0);
}

}  // namespace
}  // namespace fullback::sim::test

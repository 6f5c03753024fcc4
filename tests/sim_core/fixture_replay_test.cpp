// Replays the 20 recorded rcssserver 19 scenarios and requires every recorded state to match.
#include <gtest/gtest.h>

#include <iostream>

#include "fixture_replay.h"

namespace fullback::sim::test {
namespace {

class FixtureReplay : public ::testing::TestWithParam<const char*> {};

TEST_P(FixtureReplay, MatchesRecordedStates) {
  const std::string path = std::string(FULLBACK_SIM_TEST_DATA) + "/physics/" + GetParam() + ".jsonl";
  const ReplayErrors e = replay_fixture(path);
  std::cout << "[fixture] " << GetParam() << ": records " << e.records << ", max pos " << e.pos << " m, vel " << e.vel
            << ", angle " << e.angle << " deg, stamina " << e.stamina << ", sense_body checked "
            << e.sense_body_checked << "\n";
  for (const auto& f : e.failures) ADD_FAILURE() << f;
  EXPECT_GT(e.records, 10);
  EXPECT_EQ(e.mode_mismatches, 0);
  EXPECT_EQ(e.score_mismatches, 0);
  EXPECT_EQ(e.time_mismatches, 0);
  EXPECT_EQ(e.message_mismatches, 0);
  EXPECT_EQ(e.count_mismatches, 0);
  EXPECT_EQ(e.flag_mismatches, 0);
  EXPECT_EQ(e.sense_body_mismatches, 0);
  EXPECT_GE(e.sense_body_checked, e.records);
  EXPECT_LE(e.pos, 1e-3);
  EXPECT_LE(e.vel, 1e-3);
  EXPECT_LE(e.angle, 0.1);
}

INSTANTIATE_TEST_SUITE_P(
    Physics, FixtureReplay,
    ::testing::Values("ball_out", "ball_roll", "collision_ball", "collision_players", "dash_dir0", "dash_dir180",
                      "dash_dir45", "dash_dir90", "dash_power-100", "dash_power-100_min_dash_power-100",
                      "dash_power100", "dash_power50", "dash_stamina_exhaust", "goal", "goalie_catch", "kick",
                      "tackle", "turn_neck", "turn_rest", "turn_speed"),
    [](const ::testing::TestParamInfo<const char*>& info) {
      std::string n = info.param;
      for (char& c : n) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      }
      return n;
    });

// The comparison itself must be able to fail: slightly wrong physics is detected.
TEST(FixtureReplayCheck, WrongBallDecayIsDetected) {
  const std::string path = std::string(FULLBACK_SIM_TEST_DATA) + "/physics/ball_roll.jsonl";
  const ReplayErrors e = replay_fixture(path, {}, [](GameParams& gp) { gp.server.ball_decay = 0.941; });
  EXPECT_GT(e.pos, 1e-2);
}

TEST(FixtureReplayCheck, ProportionalStaminaSplitWouldBeDetected) {
  // With more extra stamina the capped split never happens, so the body does not drift.
  const std::string path = std::string(FULLBACK_SIM_TEST_DATA) + "/physics/dash_stamina_exhaust.jsonl";
  const ReplayErrors e = replay_fixture(path, {}, [](GameParams& gp) { gp.types[0].extra_stamina = 200; });
  EXPECT_GT(e.angle, 0.1);
}

TEST(FixtureReplayCheck, MissingFileIsAClearError) {
  EXPECT_THROW(replay_fixture("/nonexistent/physics.jsonl"), std::runtime_error);
}

}  // namespace
}  // namespace fullback::sim::test

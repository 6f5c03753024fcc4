// The in-process "what if" helper: ball after N cycles and who reaches it first.
#include <gtest/gtest.h>

#include <cmath>

#include <fullback/sim/kick_prediction.h>

#include "sim_test_util.h"

namespace fullback::sim::test {
namespace {

class KickPredictionTest : public ::testing::Test {
 protected:
  KickPredictionTest() : sim(noise_free_params(), SimulatorOptions{5, true}) {
    sim.add_player(Side::Left, 10);
    sim.add_player(Side::Left, 11);
    sim.add_player(Side::Right, 4);
    sim.move_ball({0.5, 0.0});
    sim.move_player(Side::Left, 10, {0.0, 0.0}, 0.0);
    sim.move_player(Side::Left, 11, {15.0, -12.0}, 90.0);  // near the forward pass line... far from it
    sim.move_player(Side::Right, 4, {14.0, 6.0}, 180.0);
    sim.change_mode(PlayMode::PlayOn);
  }
  Simulator sim;
};

TEST_F(KickPredictionTest, BallFollowsTheDecayAndTheOriginalIsUntouched) {
  const MatchState before = sim.state();
  const KickPrediction p = predict_kick(sim, Side::Left, 10, Kick{100.0, 0.0}, 10);
  EXPECT_EQ(p.kick, CommandResult::Done);
  // (kick 100 0) with the ball 0.5 m ahead: first move 2.58911, then ×0.94 per step (docs/physics.md §7).
  double x = 0.5, v = 2.7 * (1.0 - 0.25 * (0.5 - 0.385) / 0.7);
  for (int t = 1; t <= 10; ++t) {
    x += v;
    v *= 0.94;
    EXPECT_NEAR(p.ball[t].x, x, 1e-9) << "t=" << t;
  }
  EXPECT_NEAR(p.final_ball.y, 0.0, 1e-12);
  EXPECT_EQ(sim.state().ball.pos, before.ball.pos);
  EXPECT_EQ(sim.state().time, before.time);
  EXPECT_EQ(sim.state().ball.accel, (Vec2{0, 0}));
}

TEST_F(KickPredictionTest, OpponentOnThePassLineGetsThereFirst) {
  // A kick towards (14, 6): the right player stands right there.
  const double dir = (Vec2{14.0, 6.0} - Vec2{0.5, 0.0}).dir_deg();
  const KickPrediction p = predict_kick(sim, Side::Left, 10, Kick{100.0, dir}, 12);
  ASSERT_GE(p.first_player, 0);
  EXPECT_EQ(p.first_player, player_index(Side::Right, 4));
  EXPECT_GT(p.first_cycle, 0);
}

TEST_F(KickPredictionTest, TeammateAheadOfTheBallGetsThereFirst) {
  const double dir = (Vec2{15.0, -12.0} - Vec2{0.5, 0.0}).dir_deg();
  const KickPrediction p = predict_kick(sim, Side::Left, 10, Kick{100.0, dir}, 12);
  EXPECT_EQ(p.first_player, player_index(Side::Left, 11));
  // The kicker is excluded from the race by default.
  EXPECT_EQ(p.reach_cycle[player_index(Side::Left, 10)], -1);
}

TEST_F(KickPredictionTest, BallOutOfReachOfEveryoneHasNoFirstPlayer) {
  sim.move_player(Side::Left, 11, {-40.0, 30.0}, 0.0);
  sim.move_player(Side::Right, 4, {-40.0, -30.0}, 0.0);
  const KickPrediction p = predict_kick(sim, Side::Left, 10, Kick{100.0, 0.0}, 10);
  EXPECT_EQ(p.first_player, kNoPlayer);
  EXPECT_EQ(p.first_cycle, -1);
}

TEST_F(KickPredictionTest, UnkickableBallDoesNotMove) {
  sim.move_ball({5.0, 0.0});
  const KickPrediction p = predict_kick(sim, Side::Left, 10, Kick{100.0, 0.0}, 5);
  EXPECT_EQ(p.kick, CommandResult::Failed);
  EXPECT_EQ(p.final_ball, (Vec2{5.0, 0.0}));
}

}  // namespace
}  // namespace fullback::sim::test

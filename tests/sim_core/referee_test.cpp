// Referee decisions (docs/physics.md §12): ball out, goal, offside, back pass, catch fault, half
// time, time over, drop ball, free-kick fault.
#include <gtest/gtest.h>

#include <fullback/sim/field.h>

#include "sim_test_util.h"

namespace fullback::sim::test {
namespace {

class RefereeTest : public ::testing::Test {
 protected:
  RefereeTest() : sim(noise_free_params(), SimulatorOptions{1, true}) {
    sim.add_player(Side::Left, 1, true);
    sim.add_player(Side::Left, 2);
    sim.add_player(Side::Right, 1, true);
    sim.add_player(Side::Right, 2);
    // Everybody far from the action unless a test moves them.
    sim.move_player(Side::Left, 1, {-50, 0}, 0.0);
    sim.move_player(Side::Left, 2, {-30, 25}, 0.0);
    sim.move_player(Side::Right, 1, {50, 0}, 180.0);
    sim.move_player(Side::Right, 2, {30, 25}, 180.0);
    sim.change_mode(PlayMode::PlayOn);
    sim.clear_messages();
  }

  // Places a player 0.5 m behind the ball facing `dir_deg` and kicks the ball that way.
  void kick_from(Side side, int unum, Vec2 ball, double dir_deg, double power) {
    sim.move_ball(ball);
    sim.move_player(side, unum, ball - Vec2::polar(0.5, dir_deg), dir_deg);
    ASSERT_EQ(sim.apply_body(side, unum, Kick{power, 0.0}), CommandResult::Done);
  }

  Simulator sim;
};

TEST_F(RefereeTest, BallOverTouchLineGivesKickInToTheOtherSideOnTheLine) {
  kick_from(Side::Left, 2, {10.0, -32.0}, -90.0, 60.0);
  ASSERT_GT(step_until_mode_changes(sim), 0);
  const MatchState& s = sim.state();
  EXPECT_EQ(s.play_mode, PlayMode::KickIn_r);
  EXPECT_NEAR(s.ball.pos.y, -field::kHalfWidth, 1e-9);
  EXPECT_NEAR(s.ball.pos.x, 10.0, 1e-6);
  EXPECT_EQ(s.ball.vel, (Vec2{0, 0}));
  EXPECT_TRUE(contains(message_texts(sim), "kick_in_r"));
  // The kicking side's opponents are cleared 9.15 m from the ball, the others are not.
  sim.move_player(Side::Left, 2, {12.0, -30.0}, 0.0);
  sim.step();
  EXPECT_GE(sim.state().player(Side::Left, 2).pos.dist(s.ball.pos), 9.15 + 0.3);
}

TEST_F(RefereeTest, RightPlayerOverTouchLineGivesKickInLeft) {
  kick_from(Side::Right, 2, {-20.0, 32.0}, 90.0, 60.0);
  ASSERT_GT(step_until_mode_changes(sim), 0);
  EXPECT_EQ(sim.state().play_mode, PlayMode::KickIn_l);
  EXPECT_NEAR(sim.state().ball.pos.y, field::kHalfWidth, 1e-9);
}

TEST_F(RefereeTest, AttackerOverGoalLineGivesGoalKickAtGoalAreaCorner) {
  kick_from(Side::Left, 2, {49.0, 20.0}, 0.0, 80.0);
  ASSERT_GT(step_until_mode_changes(sim), 0);
  const MatchState& s = sim.state();
  EXPECT_EQ(s.play_mode, PlayMode::GoalKick_r);
  EXPECT_NEAR(s.ball.pos.x, 52.5 - 5.5, 1e-9);
  EXPECT_NEAR(s.ball.pos.y, 9.16, 1e-9);
}

TEST_F(RefereeTest, DefenderOverOwnGoalLineGivesCorner) {
  kick_from(Side::Right, 2, {49.0, -20.0}, 0.0, 80.0);
  ASSERT_GT(step_until_mode_changes(sim), 0);
  const MatchState& s = sim.state();
  EXPECT_EQ(s.play_mode, PlayMode::CornerKick_l);
  EXPECT_NEAR(s.ball.pos.x, 51.5, 1e-9);
  EXPECT_NEAR(s.ball.pos.y, -33.0, 1e-9);
  EXPECT_TRUE(contains(message_texts(sim), "corner_kick_l"));
}

TEST_F(RefereeTest, UntouchedBallOverTouchLineIsDroppedOnThePitch) {
  sim.move_ball({0.0, 33.9}, {0.0, 1.0});
  sim.step();  // out: drop_ball and play_on in the same step
  const auto msgs = message_texts(sim);
  EXPECT_EQ(msgs, (std::vector<std::string>{"drop_ball", "play_on"}));
  EXPECT_EQ(sim.state().play_mode, PlayMode::PlayOn);
  EXPECT_LE(sim.state().ball.pos.y, field::kHalfWidth);
}

TEST_F(RefereeTest, GoalScoresFreezesTimeThenKickOffForTheConcedingSide) {
  sim.move_player(Side::Right, 1, {50, 20}, 180.0);  // keeper out of the way
  kick_from(Side::Left, 2, {48.0, 1.0}, 0.0, 100.0);
  ASSERT_GT(step_until_mode_changes(sim), 0);
  const MatchState& s = sim.state();
  EXPECT_EQ(s.play_mode, PlayMode::Goal_l);
  EXPECT_EQ(s.score[0], 1);
  EXPECT_EQ(s.score[1], 0);
  EXPECT_TRUE(contains(message_texts(sim), "goal_l_1"));
  const int goal_time = s.time;
  sim.clear_messages();
  const int steps = step_until_mode_changes(sim, 200);
  EXPECT_EQ(steps, 51);
  EXPECT_EQ(sim.state().play_mode, PlayMode::KickOff_r);
  EXPECT_EQ(sim.state().time, goal_time + 1);
  EXPECT_EQ(sim.state().ball.pos, (Vec2{0, 0}));
  EXPECT_TRUE(contains(message_texts(sim), "kick_off_r"));
  // The left scorer was put back into its own half.
  EXPECT_LT(sim.state().player(Side::Left, 2).pos.x, 0.0);
}

TEST_F(RefereeTest, ShotWideOfThePostIsNoGoal) {
  kick_from(Side::Left, 2, {48.0, 8.5}, 0.0, 100.0);
  ASSERT_GT(step_until_mode_changes(sim), 0);
  EXPECT_EQ(sim.state().play_mode, PlayMode::GoalKick_r);
  EXPECT_EQ(sim.state().score[0], 0);
}

TEST_F(RefereeTest, OffsideCandidateTouchingTheBallIsCalled) {
  sim.move_player(Side::Right, 2, {10.0, 25.0}, 180.0);
  sim.add_player(Side::Right, 3);
  sim.move_player(Side::Right, 3, {20.0, 5.0}, 180.0);   // second-last defender: line at x = 20
  sim.move_player(Side::Left, 2, {30.0, -3.0}, 0.0);     // beyond the line
  sim.add_player(Side::Left, 3);
  kick_from(Side::Left, 3, {0.0, 0.0}, 0.0, 30.0);      // a pass: marks l2 as candidate
  sim.step();
  sim.move_ball({30.5, -3.0});                           // the ball reaches l2, who plays it
  ASSERT_EQ(sim.apply_body(Side::Left, 2, Kick{20.0, 0.0}), CommandResult::Done);
  const MatchState& s = sim.state();
  EXPECT_EQ(s.play_mode, PlayMode::Offside_l);
  EXPECT_NEAR(s.ball.pos.x, 20.0, 1e-9);
  EXPECT_NEAR(s.ball.pos.y, -3.0, 1e-9);
  EXPECT_TRUE(contains(message_texts(sim), "offside_l"));
  const int t = s.time;
  EXPECT_EQ(step_until_mode_changes(sim, 100), 31);
  EXPECT_EQ(sim.state().play_mode, PlayMode::FreeKick_r);
  EXPECT_EQ(sim.state().time, t + 1);
}

TEST_F(RefereeTest, OnsideReceiverIsNotOffside) {
  sim.move_player(Side::Right, 2, {10.0, 25.0}, 180.0);
  sim.add_player(Side::Right, 3);
  sim.move_player(Side::Right, 3, {20.0, 5.0}, 180.0);
  sim.move_player(Side::Left, 2, {15.0, -3.0}, 0.0);     // behind the line
  sim.add_player(Side::Left, 3);
  kick_from(Side::Left, 3, {0.0, 0.0}, 0.0, 30.0);
  sim.step();
  sim.move_ball({15.5, -3.0});
  ASSERT_EQ(sim.apply_body(Side::Left, 2, Kick{20.0, 0.0}), CommandResult::Done);
  EXPECT_EQ(sim.state().play_mode, PlayMode::PlayOn);
}

TEST_F(RefereeTest, GoalieCatchAfterTeammateKickIsBackPass) {
  kick_from(Side::Left, 2, {-40.0, 10.0}, 180.0, 10.0);
  sim.step();
  sim.move_ball({-49.0, 0.0});                          // in front of the keeper at (-50, 0)
  sim.step();
  sim.clear_messages();
  ASSERT_EQ(sim.apply_body(Side::Left, 1, Catch{0.0}), CommandResult::Done);
  EXPECT_EQ(sim.state().play_mode, PlayMode::BackPass_l);
  const auto msgs = message_texts(sim);
  EXPECT_TRUE(contains(msgs, "goalie_catch_ball_l"));
  EXPECT_TRUE(contains(msgs, "back_pass_l"));
  // Ball moved out of the goal area.
  EXPECT_GE(sim.state().ball.pos.x, -52.5 + 5.5);
  EXPECT_EQ(step_until_mode_changes(sim, 100), 31);
  EXPECT_EQ(sim.state().play_mode, PlayMode::IndFreeKick_r);
}

TEST_F(RefereeTest, GoalieCatchAfterOpponentKickIsFreeKickWithHeldBall) {
  kick_from(Side::Right, 2, {-40.0, 10.0}, 180.0, 10.0);
  sim.step();
  sim.move_ball({-49.0, 0.0});
  sim.step();
  sim.clear_messages();
  ASSERT_EQ(sim.apply_body(Side::Left, 1, Catch{0.0}), CommandResult::Done);
  const MatchState& s = sim.state();
  EXPECT_EQ(s.play_mode, PlayMode::FreeKick_l);
  EXPECT_EQ(s.ball_holder, player_index(Side::Left, 1));
  EXPECT_EQ(message_texts(sim), (std::vector<std::string>{"goalie_catch_ball_l", "free_kick_l"}));
  // The held ball follows the goalie, who may move twice (from the next cycle on).
  sim.step();
  EXPECT_EQ(sim.apply_body(Side::Left, 1, Move{-45.0, 5.0}), CommandResult::Done);
  sim.step();
  EXPECT_NEAR(sim.state().ball.pos.dist(sim.state().player(Side::Left, 1).pos), 0.385, 1e-9);
  EXPECT_EQ(sim.apply_body(Side::Left, 1, Move{-45.0, 4.0}), CommandResult::Done);
  sim.step();
  EXPECT_EQ(sim.apply_body(Side::Left, 1, Move{-45.0, 3.0}), CommandResult::TooManyMoves);
}

TEST_F(RefereeTest, CatchOutsidePenaltyAreaIsCatchFault) {
  sim.move_player(Side::Left, 1, {-30.0, 0.0}, 0.0);
  sim.move_ball({-29.0, 0.0});
  sim.step();
  sim.clear_messages();
  ASSERT_EQ(sim.apply_body(Side::Left, 1, Catch{0.0}), CommandResult::Done);
  EXPECT_EQ(sim.state().play_mode, PlayMode::CatchFault_l);
  EXPECT_EQ(step_until_mode_changes(sim, 100), 31);
  EXPECT_EQ(sim.state().play_mode, PlayMode::FreeKick_r);
  // The offending goalie was cleared from the ball before the free kick.
  EXPECT_GT(sim.state().player(Side::Left, 1).pos.dist(sim.state().ball.pos), 9.15);
}

TEST_F(RefereeTest, SetPlayKickerTouchingAgainAfterDashIsFreeKickFault) {
  sim.move_ball({0.0, 34.0});
  sim.change_mode(PlayMode::KickIn_l);
  sim.move_player(Side::Left, 2, {0.0, 33.5}, -90.0);
  ASSERT_EQ(sim.apply_body(Side::Left, 2, Kick{5.0, 0.0}), CommandResult::Done);
  EXPECT_EQ(sim.state().play_mode, PlayMode::PlayOn);
  sim.step();
  ASSERT_EQ(sim.apply_body(Side::Left, 2, Dash{30.0, 0.0}), CommandResult::Done);
  sim.step();
  sim.clear_messages();
  ASSERT_EQ(sim.apply_body(Side::Left, 2, Kick{5.0, 0.0}), CommandResult::Done);
  EXPECT_EQ(sim.state().play_mode, PlayMode::FreeKickFault_l);
  EXPECT_TRUE(contains(message_texts(sim), "free_kick_fault_l"));
}

TEST(RefereeTime, HalfTimeThenTimeOver) {
  GameParams gp = noise_free_params();
  gp.server.half_time = 1;  // 10 cycles per half
  gp.server.nr_extra_halfs = 0;
  Simulator sim(gp, SimulatorOptions{3, true});
  sim.add_player(Side::Left, 1);
  sim.add_player(Side::Right, 1);
  sim.kick_off();
  EXPECT_EQ(sim.state().play_mode, PlayMode::KickOff_l);
  sim.move_ball({0.0, 0.0}, {0.0, 0.0});
  sim.change_mode(PlayMode::PlayOn);
  sim.clear_messages();
  int steps = step_until_mode_changes(sim, 50);
  EXPECT_EQ(steps, 10);
  EXPECT_EQ(sim.state().play_mode, PlayMode::BeforeKickOff);
  EXPECT_EQ(sim.state().time, 10);
  EXPECT_TRUE(contains(message_texts(sim), "half_time"));
  sim.kick_off();
  EXPECT_EQ(sim.state().play_mode, PlayMode::KickOff_r);
  sim.change_mode(PlayMode::PlayOn);
  sim.clear_messages();
  steps = step_until_mode_changes(sim, 50);
  EXPECT_EQ(steps, 10);
  EXPECT_EQ(sim.state().play_mode, PlayMode::TimeOver);
  EXPECT_TRUE(contains(message_texts(sim), "time_up"));
  // Nothing moves any more.
  sim.move_ball({0.0, 0.0}, {1.0, 0.0});
  sim.step();
  EXPECT_EQ(sim.state().ball.pos, (Vec2{0.0, 0.0}));
  EXPECT_EQ(sim.state().time, 20);
}

TEST(RefereeKickOff, KickInKickOffModeStartsPlay) {
  Simulator sim(noise_free_params(), SimulatorOptions{3, true});
  sim.add_player(Side::Left, 9);
  sim.move_player(Side::Left, 9, {-0.5, 0.0}, 0.0);
  sim.kick_off();
  sim.clear_messages();
  ASSERT_EQ(sim.apply_body(Side::Left, 9, Kick{50.0, 0.0}), CommandResult::Done);
  EXPECT_EQ(sim.state().play_mode, PlayMode::PlayOn);
  EXPECT_EQ(message_texts(sim), (std::vector<std::string>{"play_on"}));
}

TEST(RefereeDisabled, CoachModeHasNoAutomaticDecisions) {
  Simulator sim(noise_free_params(), SimulatorOptions{3, false});
  sim.add_player(Side::Left, 2);
  sim.change_mode(PlayMode::PlayOn);
  sim.move_ball({0.0, 33.5}, {0.0, 2.0});
  for (int i = 0; i < 5; ++i) sim.step();
  EXPECT_EQ(sim.state().play_mode, PlayMode::PlayOn);
  EXPECT_GT(sim.state().ball.pos.y, 34.5);
}

}  // namespace
}  // namespace fullback::sim::test


namespace fullback::sim::test {
namespace {

TEST(RefereeIllegalDefense, PackedDefenceIsPenalisedWhenEnabled) {
  GameParams gp = noise_free_params();
  gp.server.illegal_defense_number = 3;
  gp.server.illegal_defense_duration = 5;
  Simulator sim(gp, SimulatorOptions{3, true});
  sim.add_player(Side::Left, 9);
  for (int u = 2; u <= 4; ++u) {
    sim.add_player(Side::Right, u);
    sim.move_player(Side::Right, u, {45.0, -6.0 + 3.0 * u}, 180.0);
  }
  sim.move_player(Side::Left, 9, {20.0, 20.0}, 0.0);
  sim.move_ball({20.5, 20.0});
  sim.change_mode(PlayMode::PlayOn);
  ASSERT_EQ(sim.apply_body(Side::Left, 9, Kick{5.0, 0.0}), CommandResult::Done);
  sim.clear_messages();
  const int steps = step_until_mode_changes(sim, 50);
  EXPECT_EQ(steps, 5);
  EXPECT_EQ(sim.state().play_mode, PlayMode::IllegalDefense_r);
  EXPECT_EQ(sim.state().ball.pos, (Vec2{41.5, 0.0}));
  EXPECT_TRUE(contains(message_texts(sim), "illegal_defense_r"));
  EXPECT_EQ(step_until_mode_changes(sim, 50), 31);
  EXPECT_EQ(sim.state().play_mode, PlayMode::FreeKick_l);
}

TEST(RefereeIllegalDefense, OffByDefault) {
  Simulator sim(noise_free_params(), SimulatorOptions{3, true});
  sim.add_player(Side::Left, 9);
  for (int u = 2; u <= 6; ++u) {
    sim.add_player(Side::Right, u);
    sim.move_player(Side::Right, u, {45.0, -9.0 + 3.0 * u}, 180.0);
  }
  sim.move_player(Side::Left, 9, {20.0, 20.0}, 0.0);
  sim.move_ball({20.5, 20.0});
  sim.change_mode(PlayMode::PlayOn);
  sim.apply_body(Side::Left, 9, Kick{5.0, 0.0});
  for (int i = 0; i < 40; ++i) sim.step();
  EXPECT_EQ(sim.state().play_mode, PlayMode::PlayOn);
}

}  // namespace
}  // namespace fullback::sim::test

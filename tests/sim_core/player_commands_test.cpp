// Command semantics that the fixtures do not show (docs/protocol.md §7.1 quirks; docs/physics.md
// §5.4 locking, §8.3 fouls, §15 arm) plus a few that they do, checked on the in-process API.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_util.h"

namespace fullback::sim::test {
namespace {

class CommandsTest : public ::testing::Test {
 protected:
  CommandsTest() : sim(noise_free_params(), SimulatorOptions{9, false}) {
    sim.add_player(Side::Left, 1);
    sim.move_ball({20.0, 20.0});
    sim.move_player(Side::Left, 1, {0.0, 0.0}, 0.0);
    sim.change_mode(PlayMode::PlayOn);
  }
  const Player& l1() const { return sim.state().player(Side::Left, 1); }
  Simulator sim;
};

TEST_F(CommandsTest, LeftLegDashTurnsTheBodyOneRadian) {
  ASSERT_EQ(sim.apply_body(Side::Left, 1, BipedalDash{LegCommand{100, 0}, std::nullopt}), CommandResult::Done);
  sim.step();
  EXPECT_NEAR(l1().body, 57.2958, 1e-3);
  EXPECT_NEAR(l1().stamina, 8000 - 50 + 45, 1e-9);
}

TEST_F(CommandsTest, RightLegOnlyDashMovesButDoesNotTurn) {
  ASSERT_EQ(sim.apply_body(Side::Left, 1, BipedalDash{std::nullopt, LegCommand{100, 0}}), CommandResult::Done);
  sim.step();
  EXPECT_NEAR(l1().body, 0.0, 1e-12);
  EXPECT_NEAR(l1().pos.x, 0.3, 1e-12);
}

TEST_F(CommandsTest, UnequalLegsTurnBy28Degrees) {
  ASSERT_EQ(sim.apply_body(Side::Left, 1, BipedalDash{LegCommand{100, 0}, LegCommand{50, 0}}), CommandResult::Done);
  sim.step();
  EXPECT_NEAR(l1().body, 28.6479, 1e-3);
  EXPECT_NEAR(l1().pos.x, 0.45, 1e-9);
}

TEST_F(CommandsTest, LegDashAfterKickStillRunsButPlainDashDoesNot) {
  sim.move_ball({0.6, 0.0});
  EXPECT_EQ(sim.apply_body(Side::Left, 1, Kick{10, 0}), CommandResult::Done);
  EXPECT_EQ(sim.apply_body(Side::Left, 1, Dash{100, 0}), CommandResult::Ignored);
  EXPECT_EQ(sim.apply_body(Side::Left, 1, BipedalDash{LegCommand{100, 0}, LegCommand{50, 0}}), CommandResult::Done);
  sim.step();
  EXPECT_EQ(l1().counts.kick, 1);
  EXPECT_EQ(l1().counts.dash, 1);
  EXPECT_TRUE(l1().kicked());
}

TEST_F(CommandsTest, OnlyFirstBodyCommandOfACycleCounts) {
  EXPECT_EQ(sim.apply_body(Side::Left, 1, Turn{90}), CommandResult::Done);
  EXPECT_EQ(sim.apply_body(Side::Left, 1, Dash{100, 0}), CommandResult::Ignored);
  EXPECT_EQ(sim.apply_body(Side::Left, 1, BipedalDash{LegCommand{100, 0}, std::nullopt}), CommandResult::Ignored);
  sim.step();
  EXPECT_NEAR(l1().body, 90.0, 1e-12);
  EXPECT_EQ(l1().pos, (Vec2{0, 0}));
  // Next cycle the flag is free again.
  EXPECT_EQ(sim.apply_body(Side::Left, 1, Dash{100, 0}), CommandResult::Done);
}

TEST_F(CommandsTest, TurnIsDividedByInertiaTimesSpeed) {
  sim.move_player(Side::Left, 1, {0.0, 0.0}, 0.0, Vec2{0.24, 0.0});
  sim.apply_body(Side::Left, 1, Turn{90});
  sim.step();
  EXPECT_NEAR(l1().body, 90.0 / (1.0 + 5.0 * 0.24), 1e-9);
}

TEST_F(CommandsTest, TackleFreezesBodyCommandsForTackleCycles) {
  sim.move_ball({0.6, 0.0});
  EXPECT_EQ(sim.apply_body(Side::Left, 1, Tackle{0, std::nullopt}), CommandResult::Done);
  int frozen = 0;
  for (int i = 0; i < 12; ++i) {
    sim.step();
    if (l1().tackling()) ++frozen;
    if (sim.apply_body(Side::Left, 1, Turn{10}) == CommandResult::Ignored) continue;
    break;
  }
  EXPECT_EQ(frozen, 9);
  EXPECT_NEAR(sim.state().ball.vel.length(), 2.7 * 0.94 * std::pow(0.94, 9), 1e-6);
}

TEST_F(CommandsTest, NeckIsClippedAndCommittedAtTheStep) {
  sim.turn_neck(Side::Left, 1, TurnNeck{120});
  EXPECT_EQ(l1().neck, 0.0);  // committed only at the step
  EXPECT_EQ(sim.turn_neck(Side::Left, 1, TurnNeck{-10}), CommandResult::Ignored);
  sim.step();
  EXPECT_EQ(l1().neck, 90.0);
}

TEST_F(CommandsTest, PointToHasABanAfterEachChange) {
  sim.step();
  EXPECT_EQ(sim.point_to(Side::Left, 1, ArmCommand{PointTo{10, 0}}), CommandResult::Done);
  EXPECT_NEAR(l1().arm_target.x, 10.0, 1e-12);
  EXPECT_TRUE(l1().arm_pointing(20));
  EXPECT_EQ(sim.point_to(Side::Left, 1, ArmCommand{PointToOff{}}), CommandResult::Ignored);
  for (int i = 0; i < 5; ++i) sim.step();
  EXPECT_EQ(sim.point_to(Side::Left, 1, ArmCommand{PointToOff{}}), CommandResult::Done);
  EXPECT_FALSE(l1().arm_pointing(20));
}

TEST_F(CommandsTest, ChangeFocusIsClippedToTheViewCone) {
  sim.change_view(Side::Left, 1, ChangeView{ViewWidth::Narrow, std::nullopt});
  sim.change_focus(Side::Left, 1, ChangeFocus{50, 80});
  EXPECT_EQ(l1().focus_dist, 40.0);
  EXPECT_EQ(l1().focus_dir, 30.0);
  EXPECT_EQ(l1().counts.change_focus, 1);
}

TEST_F(CommandsTest, LowQualityIsRefusedWithSynchSee) {
  EXPECT_EQ(sim.change_view(Side::Left, 1, ChangeView{ViewWidth::Wide, ViewQuality::Low}), CommandResult::Ignored);
  EXPECT_EQ(l1().view_width, ViewWidth::Normal);
  EXPECT_EQ(l1().counts.change_view, 0);
  sim.mutable_state().player(Side::Left, 1).synch_see = false;  // an old client
  EXPECT_EQ(sim.change_view(Side::Left, 1, ChangeView{ViewWidth::Wide, ViewQuality::Low}), CommandResult::Done);
  EXPECT_EQ(l1().view_quality, ViewQuality::Low);
  EXPECT_EQ(l1().visible_angle(), 180.0);
}

TEST_F(CommandsTest, KickIsRefusedBeforeKickOff) {
  sim.change_mode(PlayMode::BeforeKickOff);
  sim.move_ball({0.6, 0.0});
  EXPECT_EQ(sim.apply_body(Side::Left, 1, Kick{100, 0}), CommandResult::Ignored);
  sim.step();
  EXPECT_EQ(sim.state().ball.pos, (Vec2{0.6, 0.0}));
  EXPECT_EQ(l1().counts.kick, 0);
  EXPECT_TRUE(l1().kicked());  // the k flag is shown for refused kicks too
}

TEST(Fouls, FoulTackleOnDribblerGivesFoulChargeAndYellowCard) {
  GameParams gp = noise_free_params();
  gp.types[0].foul_detect_probability = 1.0;
  Simulator sim(gp, SimulatorOptions{4, true});
  sim.add_player(Side::Left, 5);
  sim.add_player(Side::Right, 7);
  // The opponent dribbles towards +x with the ball ahead; the tackler comes from behind.
  sim.move_ball({10.0, 0.0});
  sim.move_player(Side::Right, 7, {9.5, 0.1}, 0.0);
  sim.move_player(Side::Left, 5, {8.9, 0.0}, 0.0);
  sim.change_mode(PlayMode::PlayOn);
  sim.apply_body(Side::Right, 7, Dash{20, 0});          // the opponent dashed: the foul rule applies
  sim.step();
  sim.move_ball({10.0, 0.0});
  sim.move_player(Side::Right, 7, {9.5, 0.1}, 0.0, Vec2{});
  sim.move_player(Side::Left, 5, {8.9, 0.0}, 0.0, Vec2{});
  sim.clear_messages();
  ASSERT_EQ(sim.apply_body(Side::Left, 5, Tackle{0, true}), CommandResult::Done);
  const MatchState& s = sim.state();
  EXPECT_EQ(s.play_mode, PlayMode::FoulCharge_l);
  EXPECT_EQ(s.player(Side::Right, 7).foul_cycles, gp.server.foul_cycles);
  EXPECT_EQ(s.player(Side::Left, 5).card, Card::Yellow);
  const auto msgs = message_texts(sim);
  EXPECT_TRUE(contains(msgs, "foul_charge_l"));
  EXPECT_TRUE(contains(msgs, "yellow_card_l_5"));
  EXPECT_EQ(step_until_mode_changes(sim, 100), 31);
  EXPECT_EQ(sim.state().play_mode, PlayMode::FreeKick_r);
}

}  // namespace
}  // namespace fullback::sim::test

namespace fullback::sim::test {
namespace {

TEST(BadInput, NonFiniteArgumentsAreIgnored) {
  Simulator sim(noise_free_params(), SimulatorOptions{9, false});
  sim.add_player(Side::Left, 1);
  sim.move_ball({0.5, 0.0});  // the ball first: a player put on top of it would be pushed away
  sim.move_player(Side::Left, 1, {0.0, 0.0}, 0.0);
  sim.change_mode(PlayMode::PlayOn);
  const double nan = std::nan("");
  EXPECT_EQ(sim.apply_body(Side::Left, 1, Kick{nan, 0.0}), CommandResult::Ignored);
  EXPECT_EQ(sim.apply_body(Side::Left, 1, Dash{100.0, INFINITY}), CommandResult::Ignored);
  EXPECT_EQ(sim.turn_neck(Side::Left, 1, TurnNeck{nan}), CommandResult::Ignored);
  sim.move_ball({nan, 0.0});
  sim.move_player(Side::Left, 1, {0.0, nan});
  EXPECT_EQ(sim.apply_body(Side::Left, 7, Turn{10}), CommandResult::NoSuchPlayer);
  EXPECT_EQ(sim.apply_body(Side::Left, 99, Turn{10}), CommandResult::NoSuchPlayer);
  sim.step();
  EXPECT_EQ(sim.state().ball.pos, (Vec2{0.5, 0.0}));
  EXPECT_EQ(sim.state().player(Side::Left, 1).pos, (Vec2{0.0, 0.0}));
}

TEST(GoalPost, BallBouncesOffThePost) {
  Simulator sim(noise_free_params(), SimulatorOptions{9, false});
  sim.change_mode(PlayMode::PlayOn);
  sim.move_ball({50.0, 7.07}, {1.5, 0.0});  // straight at the centre of the upper right post
  for (int i = 0; i < 3; ++i) sim.step();
  EXPECT_LT(sim.state().ball.vel.x, 0.0);
  EXPECT_LT(sim.state().ball.pos.x, 52.44 - 0.145);
}

}  // namespace
}  // namespace fullback::sim::test

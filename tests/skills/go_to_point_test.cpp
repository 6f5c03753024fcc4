#include <fullback/sdk/skills/go_to_point.h>
#include <fullback/sdk/skills/turn_to.h>

#include <gtest/gtest.h>

#include "scene.h"

namespace fullback::skills {
namespace {

using test::Scene;

TEST(TurnTo, MomentAccountsForInertia) {
  Scene s;
  s.self({0, 0}, 0.0, {0.2, 0.0});
  CommandSet cmd;
  // 30 degrees at speed 0.2 need a moment of 30 (1 + 5 * 0.2) = 60.
  EXPECT_NEAR(turn_to_angle(s.ws, 30.0, cmd), 30.0, 1e-9);
  ASSERT_TRUE(std::holds_alternative<Turn>(cmd.body));
  EXPECT_NEAR(std::get<Turn>(cmd.body).moment, 60.0, 1e-9);
  // Behind at speed 0.5: the moment is clipped to 180 and turns 180 / 3.5.
  s.self({0, 0}, 0.0, {0.5, 0.0});
  EXPECT_NEAR(turn_to_point(s.ws, Vec2{-10.0, -0.1}, cmd), -180.0 / 3.5, 1e-9);
  EXPECT_NEAR(std::get<Turn>(cmd.body).moment, -180.0, 1e-9);
}

TEST(TurnTo, WritesNothingWithoutParameters) {
  WorldState ws;
  CommandSet cmd;
  EXPECT_EQ(turn_to_angle(ws, 90.0, cmd), 0.0);
  EXPECT_FALSE(cmd.has_body());
}

TEST(GoToPoint, TurnsFirstWhenFacingAway) {
  Scene s;
  s.self({0, 0}, 180.0);
  CommandSet cmd;
  EXPECT_EQ(go_to_point(s.ws, Vec2{10, 0}, cmd), GoToResult::Turn);
  ASSERT_TRUE(std::holds_alternative<Turn>(cmd.body));
  EXPECT_NEAR(std::fabs(std::get<Turn>(cmd.body).moment), 180.0, 1e-9);
}

TEST(GoToPoint, DashesFullWhenAligned) {
  Scene s;
  s.self({0, 0}, 5.0);  // 5 degrees off: inside the tolerance for a 10 m run
  CommandSet cmd;
  EXPECT_EQ(go_to_point(s.ws, Vec2{10, 0}, cmd), GoToResult::Dash);
  ASSERT_TRUE(std::holds_alternative<Dash>(cmd.body));
  EXPECT_DOUBLE_EQ(std::get<Dash>(cmd.body).power, 100.0);
  EXPECT_DOUBLE_EQ(std::get<Dash>(cmd.body).dir, 0.0);
}

TEST(GoToPoint, ArrivedWritesNothing) {
  Scene s;
  s.self({0, 0}, 0.0, {0.12, 0.0});  // stops at 0.2
  CommandSet cmd;
  EXPECT_EQ(go_to_point(s.ws, Vec2{0.5, 0.0}, cmd), GoToResult::Arrived);
  EXPECT_FALSE(cmd.has_body());
}

TEST(GoToPoint, ShortDashDoesNotOvershoot) {
  Scene s;
  s.self({0, 0}, 0.0);
  GoToPointOptions opt;
  opt.dist_tolerance = 0.2;
  CommandSet cmd;
  ASSERT_EQ(go_to_point(s.ws, Vec2{0.45, 0.0}, opt, cmd), GoToResult::Dash);
  EXPECT_NEAR(std::get<Dash>(cmd.body).power, 75.0, 1e-9);  // 0.45 / 0.006
  test::RefPlayer p = test::ref_self(s);
  test::RefBall b{{30, 30}, {}};
  test::ref_step(s.ws.params->server, s.gp.types[0], p, b, cmd.body);
  EXPECT_NEAR(p.pos.x, 0.45, 1e-9);
}

TEST(GoToPoint, SideAndBackDashesForShortCorrections) {
  Scene s;
  s.self({0, 0}, 0.0);
  CommandSet cmd;
  EXPECT_EQ(go_to_point(s.ws, Vec2{0.0, 1.2}, cmd), GoToResult::Dash);  // 1.2 m to the right
  EXPECT_DOUBLE_EQ(std::get<Dash>(cmd.body).dir, 90.0);
  cmd.clear();
  EXPECT_EQ(go_to_point(s.ws, Vec2{-2.5, 0.0}, cmd), GoToResult::Dash);  // 2.5 m behind
  EXPECT_DOUBLE_EQ(std::fabs(std::get<Dash>(cmd.body).dir), 180.0);
  EXPECT_DOUBLE_EQ(std::get<Dash>(cmd.body).power, 100.0);
  cmd.clear();
  EXPECT_EQ(go_to_point(s.ws, Vec2{-8.0, 0.0}, cmd), GoToResult::Turn);  // far behind: turn
}

TEST(GoToPoint, SavesStaminaWhenTired) {
  Scene s;
  s.self({0, 0}, 0.0);
  s.ws.self.stamina = 2300.0;
  CommandSet cmd;
  ASSERT_EQ(go_to_point(s.ws, Vec2{20, 0}, cmd), GoToResult::Dash);
  EXPECT_NEAR(std::get<Dash>(cmd.body).power, 45.0, 1e-9);
  GoToPointOptions all_out;
  all_out.save_stamina = false;
  go_to_point(s.ws, Vec2{20, 0}, all_out, cmd);
  EXPECT_DOUBLE_EQ(std::get<Dash>(cmd.body).power, 100.0);
}

TEST(GoToPoint, ReachesTargetInSimulation) {
  Scene s;
  s.self({-5, 3}, 90.0);
  const Vec2 target{8, -4};
  test::RefPlayer p = test::ref_self(s);
  test::RefBall b{{40, 30}, {}};
  int cycles = 0;
  for (; cycles < 40; ++cycles) {
    CommandSet cmd;
    if (go_to_point(s.ws, target, cmd) == GoToResult::Arrived) break;
    test::ref_step(s.ws.params->server, s.gp.types[0], p, b, cmd.body);
    test::sync(s, p, b);
  }
  EXPECT_LT(cycles, 20);  // 14.8 m at ~1 m/cycle plus a turn
  EXPECT_LE(p.pos.dist(target), 0.5 + 0.8);
}

}  // namespace
}  // namespace fullback::skills

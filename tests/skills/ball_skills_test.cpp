// Dribble, hold ball, tackle and goalie catch.
#include <fullback/sdk/skills/dribble.h>
#include <fullback/sdk/skills/goalie_catch.h>
#include <fullback/sdk/skills/hold_ball.h>
#include <fullback/sdk/skills/physics.h>
#include <fullback/sdk/skills/tackle.h>

#include <gtest/gtest.h>

#include "scene.h"

namespace fullback::skills {
namespace {

using test::Scene;

TEST(Dribble, KickAheadThenDashKeepsTheBallInFront) {
  Scene s;
  s.self({0, 0}, 0.0).ball({0.6, 0.2});
  CommandSet cmd;
  const DribbleResult r = dribble(s.ws, Vec2{30, 0}, cmd);
  ASSERT_EQ(r.action, DribbleAction::Kick);
  EXPECT_EQ(r.dash_steps, 2);
  ASSERT_TRUE(std::holds_alternative<Kick>(cmd.body));
  const ServerParams& sp = s.ws.params->server;
  const PlayerType& t = s.gp.types[0];
  test::RefPlayer p = test::ref_self(s);
  test::RefBall b = test::ref_ball(s);
  EXPECT_FALSE(test::ref_step(sp, t, p, b, cmd.body).collided);
  for (int i = 0; i < r.dash_steps; ++i) EXPECT_FALSE(test::ref_step(sp, t, p, b, Dash{100.0, 0.0}).collided);
  EXPECT_NEAR(b.pos.x, r.ball_meet.x, 1e-9);
  EXPECT_NEAR(b.pos.y - p.pos.y, 0.0, 1e-9);
  EXPECT_NEAR(b.pos.x - p.pos.x, 0.55, 1e-9);  // ahead of the body, kickable again
  EXPECT_NEAR(p.pos.x, 0.6 + 0.84, 1e-9);       // and the player has run two dashes
}

TEST(Dribble, TurnsWhileTheBallStaysInReach) {
  Scene s;
  s.self({0, 0}, 90.0).ball({0.7, 0.0});
  CommandSet cmd;
  EXPECT_EQ(dribble(s.ws, Vec2{30, 0}, cmd).action, DribbleAction::Turn);
  EXPECT_TRUE(std::holds_alternative<Turn>(cmd.body));
}

TEST(Dribble, ChasesALooseBall) {
  Scene s;
  s.self({0, 0}, 0.0).ball({4, 0}, {0.5, 0.0});
  CommandSet cmd;
  EXPECT_EQ(dribble(s.ws, Vec2{30, 0}, cmd).action, DribbleAction::Intercept);
  EXPECT_TRUE(std::holds_alternative<Dash>(cmd.body));
}

TEST(HoldBall, MovesTheBallAwayFromTheOpponent) {
  Scene s;
  s.self({0, 0}, 0.0).ball({0.7, 0.0});
  s.opponent({2.0, 0.3}, 180.0);
  CommandSet cmd;
  const HoldPlan plan = hold_ball(s.ws, cmd);
  ASSERT_TRUE(plan.ok);
  ASSERT_TRUE(std::holds_alternative<Kick>(cmd.body));
  EXPECT_LT(plan.ball_next.x, 0.0);  // behind the body, shielded
  EXPECT_GT(plan.clearance, 0.0);
  // The reference simulation puts the ball where the plan says, clear of the body.
  test::RefPlayer p = test::ref_self(s);
  test::RefBall b = test::ref_ball(s);
  const test::RefResult r = test::ref_step(s.ws.params->server, s.gp.types[0], p, b, cmd.body);
  EXPECT_FALSE(r.collided);
  EXPECT_NEAR(b.pos.x, plan.ball_next.x, 1e-9);
  EXPECT_NEAR(b.pos.y, plan.ball_next.y, 1e-9);
  EXPECT_LE(b.pos.dist(p.pos), s.gp.types[0].kickable_area());
}

TEST(HoldBall, NoOpponentKeepsTheBallStill) {
  Scene s;
  s.self({0, 0}, 0.0).ball({0.7, 0.3}, {0.3, 0.1});
  const HoldPlan plan = plan_hold_ball(s.ws);
  ASSERT_TRUE(plan.ok);
  EXPECT_TRUE(plan.stays_kickable);
  EXPECT_LT(plan.ball_vel_next.length(), 0.3);
}

TEST(Tackle, ProbabilityAtKnownPositionsEqualsFormula) {
  Scene s;
  s.self({10, 5}, 90.0).ball({9.5, 6.0});  // body frame: 1.0 ahead, 0.5 to the left
  EXPECT_NEAR(tackle_probability(s.ws), 1.0 - (std::pow(0.5, 6) + std::pow(0.4, 6)), 1e-12);
  s.ball({10.0, 3.0});  // 2 m behind
  EXPECT_DOUBLE_EQ(tackle_probability(s.ws), 0.0);
}

TEST(Tackle, ChoosesDirectionTowardsTarget) {
  Scene s;
  s.self({0, 0}, 0.0).ball({1.0, 0.0});
  CommandSet cmd;
  TacklePlan plan = tackle(s.ws, Vec2{30, 0}, TackleOptions{}, cmd);
  ASSERT_TRUE(plan.ok);
  EXPECT_DOUBLE_EQ(plan.dir, 0.0);
  ASSERT_TRUE(std::holds_alternative<Tackle>(cmd.body));
  EXPECT_NEAR(plan.ball_vel.x, 2.7, 1e-9);
  plan = plan_tackle(s.ws, Vec2{1.0, 30.0});
  EXPECT_NEAR(plan.dir, 90.0, 1.0);
  EXPECT_NEAR(plan.ball_vel.dir_deg(), 90.0, 1.0);
  // Not likely enough: nothing written.
  s.ball({1.9, 0.9});
  cmd.clear();
  plan = tackle(s.ws, Vec2{30, 0}, TackleOptions{}, cmd);
  EXPECT_FALSE(plan.ok);
  EXPECT_FALSE(cmd.has_body());
}

TEST(GoalieCatch, CatchesOnlyWhenAllowedAndInReach) {
  Scene s;
  s.ws.self.goalie = true;
  s.self({-48, 0}, 0.0).ball({-47, 0.0});
  CommandSet cmd;
  CatchPlan plan = goalie_catch(s.ws, cmd);
  ASSERT_TRUE(plan.ok);
  EXPECT_DOUBLE_EQ(plan.dir, 0.0);
  EXPECT_DOUBLE_EQ(plan.probability, 1.0);
  ASSERT_TRUE(std::holds_alternative<Catch>(cmd.body));
  // 1.25 m at 30 degrees: turning the catch area gets it.
  s.ball(s.ws.self.pos + Vec2::polar(1.25, 30.0));
  plan = plan_goalie_catch(s.ws);
  EXPECT_TRUE(plan.ok);
  EXPECT_GT(std::fabs(plan.dir - 30.0), 10.0);
  // Too far, not a goalie, wrong play mode, outside the penalty area.
  s.ball(s.ws.self.pos + Vec2{1.5, 0.0});
  EXPECT_FALSE(plan_goalie_catch(s.ws).ok);
  s.ball(s.ws.self.pos + Vec2{1.0, 0.0});
  s.ws.play_mode = PlayMode::FreeKick_l;
  EXPECT_FALSE(plan_goalie_catch(s.ws).ok);
  s.ws.play_mode = PlayMode::PlayOn;
  s.ws.self.goalie = false;
  EXPECT_FALSE(plan_goalie_catch(s.ws).ok);
  s.ws.self.goalie = true;
  s.self({-30, 0}, 0.0).ball({-29, 0});
  EXPECT_FALSE(plan_goalie_catch(s.ws).ok);
}

}  // namespace
}  // namespace fullback::skills

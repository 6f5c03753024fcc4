// Dribble, hold ball, tackle and goalie catch.
#include <fullback/sdk/skills/dribble.h>
#include <fullback/sdk/skills/goalie_catch.h>
#include <fullback/sdk/skills/hold_ball.h>
#include <fullback/sdk/skills/physics.h>
#include <fullback/sdk/skills/tackle.h>

#include <gtest/gtest.h>

#include <utility>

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

/// Dribbles for `cycles` in the reference simulator (dashes for Intercept/None results come
/// from the skill itself); returns the player's final x and whether the ball was ever lost
/// (not kickable for more than the planned dashes + 1 cycles).
std::pair<double, bool> run_dribble(Scene& s, Vec2 target, const DribbleOptions& opt, int cycles) {
  const ServerParams& sp = s.ws.params->server;
  const PlayerType& t = s.gp.types[0];
  test::RefPlayer p = test::ref_self(s);
  test::RefBall b = test::ref_ball(s);
  int away = 0;
  bool lost = false;
  for (int c = 0; c < cycles; ++c) {
    CommandSet cmd;
    const DribbleResult r = dribble(s.ws, target, opt, cmd);
    if (cmd.leg_dash_after_kick) {
      // Kick then a symmetric two-leg dash in the same step: same as (dash P) for the body.
      test::RefBall kb = b;
      test::RefPlayer kp = p;
      test::ref_step(sp, t, kp, kb, cmd.body);  // ball motion from the kick
      test::RefBall far{{80, 80}, {}};
      test::ref_step(sp, t, p, far, Dash{cmd.leg_dash_after_kick->left->power, 0.0});
      b = kb;
    } else {
      EXPECT_FALSE(test::ref_step(sp, t, p, b, cmd.body).collided) << c;
    }
    test::sync(s, p, b);
    away = p.pos.dist(b.pos) <= t.kickable_area() ? 0 : away + 1;
    lost |= away > opt.dash_steps + 2;
    (void)r;
  }
  return {p.pos.x, lost};
}

TEST(Dribble, KeepsTheBallOverManyCycles) {
  Scene s;
  s.self({0, 0}, 0.0).ball({0.6, 0.0});
  const auto [x, lost] = run_dribble(s, Vec2{40, 0}, DribbleOptions{}, 30);
  EXPECT_FALSE(lost);
  EXPECT_GT(x, 13.0);  // kick, dash, dash: about 0.5 m/cycle with the ball
  Scene fast;
  fast.self({0, 0}, 0.0).ball({0.6, 0.0});
  DribbleOptions opt;
  opt.dash_with_kick = true;
  const auto [x_fast, lost_fast] = run_dribble(fast, Vec2{40, 0}, opt, 30);
  EXPECT_FALSE(lost_fast);
  EXPECT_GT(x_fast, 25.0);  // dashing in the kick cycle too: close to top speed
}

TEST(Dribble, LegDashInTheKickCycleGainsGround) {
  Scene s;
  s.self({0, 0}, 0.0).ball({0.6, 0.0});
  DribbleOptions opt;
  opt.dash_with_kick = true;
  CommandSet cmd;
  const DribbleResult with = dribble(s.ws, Vec2{30, 0}, opt, cmd);
  ASSERT_EQ(with.action, DribbleAction::Kick);
  ASSERT_TRUE(cmd.leg_dash_after_kick.has_value());
  EXPECT_DOUBLE_EQ(cmd.leg_dash_after_kick->left->power, 100.0);
  EXPECT_DOUBLE_EQ(cmd.leg_dash_after_kick->right->power, 100.0);
  CommandSet plain;
  const DribbleResult without = dribble(s.ws, Vec2{30, 0}, plain);
  EXPECT_FALSE(plain.leg_dash_after_kick.has_value());
  // Same number of dashes after the kick, one more in the kick cycle: met farther ahead.
  EXPECT_EQ(with.dash_steps, without.dash_steps);
  EXPECT_GT(with.ball_meet.x, without.ball_meet.x + 0.5);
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

TEST(Tackle, AFoulIsPossibleOnlyThroughAnOpponentBetweenUsAndTheBall) {
  // Self at the origin facing +x, ball 1.6 m ahead; their dribbler at (1.0, 0.1) has it at his feet.
  Scene s;
  s.self({0, 0}, 0.0).ball({1.6, 0.0});
  const int opp = s.opponent({1.0, 0.1});
  EXPECT_TRUE(tackle_may_be_foul(s.ws));
  EXPECT_TRUE(plan_tackle(s.ws, Vec2{30, 0}, {.min_probability = 0.0}).ok);
  EXPECT_FALSE(plan_tackle(s.ws, Vec2{30, 0}, {.min_probability = 0.0, .avoid_foul = true}).ok);
  // Beside the line to the ball (1 m off it), behind the ball, or behind us: no foul.
  s.ws.players[opp].pos = {1.2, 1.0};
  EXPECT_FALSE(tackle_may_be_foul(s.ws));
  s.ws.players[opp].pos = {2.2, 0.0};
  EXPECT_FALSE(tackle_may_be_foul(s.ws));
  s.ws.players[opp].pos = {-0.5, 0.0};
  s.ball({0.2, 0.0});
  EXPECT_FALSE(tackle_may_be_foul(s.ws));
  EXPECT_TRUE(plan_tackle(s.ws, Vec2{30, 0}, {.min_probability = 0.0, .avoid_foul = true}).ok);
  // A teammate in between is no foul.
  Scene m;
  m.self({0, 0}, 0.0).ball({1.6, 0.0});
  m.teammate({1.0, 0.1});
  EXPECT_FALSE(tackle_may_be_foul(m.ws));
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

#include <fullback/sdk/skills/physics.h>
#include <fullback/sdk/skills/smart_kick.h>

#include <gtest/gtest.h>

#include <random>

#include "scene.h"

namespace fullback::skills {
namespace {

using test::Scene;

struct KickRun {
  bool done = false;      ///< the plan's final kick was executed
  int kicks = 0;
  Vec2 first_vel;         ///< ball velocity in the step after the final kick
  bool collided = false;
  bool lost = false;      ///< ball not kickable before the final kick
};

/// Calls smart_kick each cycle and steps the reference simulator until the final kick.
KickRun run_smart_kick(Scene& s, Vec2 target, double speed, const SmartKickOptions& opt = {}) {
  KickRun run;
  const ServerParams& sp = s.ws.params->server;
  const PlayerType& type = s.gp.types[0];
  for (int cycle = 0; cycle < 4; ++cycle) {
    CommandSet cmd;
    const KickPlan plan = smart_kick(s.ws, target, speed, opt, cmd);
    if (!plan.ok) {
      run.lost = true;
      return run;
    }
    test::RefPlayer p = test::ref_self(s);
    test::RefBall b = test::ref_ball(s);
    const test::RefResult r = test::ref_step(sp, type, p, b, cmd.body);
    run.collided |= r.collided;
    ++run.kicks;
    if (plan.kicks == 1) {
      run.done = true;
      run.first_vel = b.vel / sp.ball_decay;
      return run;
    }
    test::sync(s, p, b);
  }
  return run;
}

void expect_velocity(const KickRun& run, Vec2 from, Vec2 target, double speed, double tol) {
  ASSERT_TRUE(run.done);
  EXPECT_FALSE(run.collided);
  EXPECT_NEAR(run.first_vel.length(), speed, tol);
  const Vec2 want = (target - from).normalized();
  EXPECT_NEAR(run.first_vel.normalized().dot(want), 1.0, 1e-4);
}

TEST(SmartKick, SingleKickWhenInReach) {
  Scene s;
  s.self({0, 0}, 0.0).ball({0.5, 0.0});
  CommandSet cmd;
  const KickPlan plan = smart_kick(s.ws, Vec2{20, 5}, 2.0, cmd);
  ASSERT_TRUE(plan.ok);
  EXPECT_EQ(plan.kicks, 1);
  EXPECT_TRUE(plan.reaches_speed);
  ASSERT_TRUE(std::holds_alternative<Kick>(cmd.body));
  // power = 2.0 / rate at 0.5 m in front (2.58911 per 100).
  EXPECT_NEAR(std::get<Kick>(cmd.body).power, 2.0 / 0.0258911, 1e-2);
  Scene copy;
  copy.self({0, 0}, 0.0).ball({0.5, 0.0});
  const KickRun run = run_smart_kick(copy, Vec2{20, 5}, 2.0);
  expect_velocity(run, Vec2{0.5, 0.0}, Vec2{20, 5}, 2.0, 1e-6);
}

TEST(SmartKick, StoppedBallNeedsTwoKicksForFullSpeed) {
  // At 0.6 m the best single kick gives 2.49 m/step; 2.8 needs the ball accelerated twice.
  Scene s;
  s.self({0, 0}, 0.0).ball({0.6, 0.0});
  const KickPlan plan = plan_smart_kick(s.ws, Vec2{30, 0}, 2.8);
  ASSERT_TRUE(plan.ok);
  EXPECT_GE(plan.kicks, 2);
  EXPECT_TRUE(plan.reaches_speed);
  const KickRun run = run_smart_kick(s, Vec2{30, 0}, 2.8);
  EXPECT_GE(run.kicks, 2);
  expect_velocity(run, s.ws.ball.pos, Vec2{30, 0}, 2.8, 0.03);
}

TEST(SmartKick, MovingBallIsAccountedFor) {
  Scene s;
  s.self({0, 0}, 30.0).ball({0.4, 0.5}, {0.4, -0.3});
  const Vec2 target{-5, 25};
  const KickRun run = run_smart_kick(s, target, 2.5);
  expect_velocity(run, s.ws.ball.pos, target, 2.5, 0.03);
}

TEST(SmartKick, FastKickThroughTheBodyIsOneKick) {
  // The server checks overlaps at the end of a step only: a fast ball may pass the body.
  Scene s;
  s.self({0, 0}, 0.0).ball({0.6, 0.0});
  const Vec2 target{-30, 0};
  EXPECT_EQ(plan_smart_kick(s.ws, target, 2.4).kicks, 1);
  const KickRun run = run_smart_kick(s, target, 2.4);
  expect_velocity(run, s.ws.ball.pos, target, 2.4, 1e-6);
}

TEST(SmartKick, SlowKickBehindGoesAroundTheBody) {
  // Straight back at 0.8 the ball would end inside the body (at -0.2): move it aside first.
  Scene s;
  s.self({0, 0}, 0.0).ball({0.6, 0.0});
  const Vec2 target{-30, 0};
  const KickRun run = run_smart_kick(s, target, 0.8);
  EXPECT_GE(run.kicks, 2);
  expect_velocity(run, s.ws.ball.pos, target, 0.8, 0.02);
}

TEST(SmartKick, ReducedSpeedWhenOutOfReach) {
  Scene s;
  s.self({0, 0}, 0.0).ball({1.0, 0.0}, {-1.5, 0.0});  // hard ball coming back
  SmartKickOptions one;
  one.max_kicks = 1;
  const KickPlan plan = plan_smart_kick(s.ws, Vec2{30, 0}, 3.0, one);
  ASSERT_TRUE(plan.ok);
  EXPECT_FALSE(plan.reaches_speed);
  // 2.10696 of acceleration against -1.5: 0.60696 forward.
  EXPECT_NEAR(plan.final_ball_vel.x, 2.10696 - 1.5, 1e-4);
  one.allow_reduced_speed = false;
  EXPECT_FALSE(plan_smart_kick(s.ws, Vec2{30, 0}, 3.0, one).ok);
}

TEST(SmartKick, KeepsIntermediateBallAwayFromOpponent) {
  Scene s;
  s.self({0, 0}, 0.0).ball({0.6, 0.0});
  s.opponent({0.3, 1.8});
  const KickPlan plan = plan_smart_kick(s.ws, Vec2{-30, 0}, 0.8);
  ASSERT_TRUE(plan.ok);
  ASSERT_GE(plan.kicks, 2);
  const Vec2 next = s.ws.ball.pos + plan.next_ball_vel;
  EXPECT_GE(next.dist(Vec2{0.3, 1.8}), s.gp.types[0].kickable_area() + 0.6);
}

TEST(SmartKick, SpeedZeroStopsTheBall) {
  Scene s;
  s.self({0, 0}, 0.0).ball({0.5, 0.4}, {0.6, -0.2});
  const KickRun run = run_smart_kick(s, Vec2{10, 0}, 0.0);
  ASSERT_TRUE(run.done);
  EXPECT_EQ(run.kicks, 1);
  EXPECT_NEAR(run.first_vel.length(), 0.0, 1e-9);
  EXPECT_FALSE(run.collided);
}

TEST(SmartKick, PassSpeedForArrivalSpeed) {
  // First speed for a 15 m pass arriving at 1.0 m/step, kicked and rolled step by step.
  const double decay = ServerParams{}.ball_decay;
  const double v1 = first_speed_for_end_speed(15.0, 1.0, decay);
  EXPECT_NEAR(v1, 1.9, 1e-12);
  double x = 0, v = v1;
  while (x + v < 15.0) { x += v; v *= decay; }
  // Between two steps: the speed when passing 15 m lies in [v * decay, v].
  EXPECT_LE(v * decay, 1.0 + 1e-9);
  EXPECT_GE(v, 1.0 - 1e-9);
}

TEST(SmartKick, NothingWhenBallNotKickable) {
  Scene s;
  s.self({0, 0}, 0.0).ball({2.0, 0.0});
  CommandSet cmd;
  EXPECT_FALSE(smart_kick(s.ws, Vec2{20, 0}, 2.0, cmd).ok);
  EXPECT_FALSE(cmd.has_body());
}

}  // namespace
}  // namespace fullback::skills

namespace fullback::skills {
namespace {

TEST(SmartKick, RandomSituationsExecuteWithoutCollisionAndReachTheTarget) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int planned_reach = 0, reached = 0, total = 0;
  for (int i = 0; i < 300; ++i) {
    Scene s;
    const double body = -180.0 + 360.0 * u(rng);
    const Vec2 rel = Vec2::polar(0.45 + 0.55 * u(rng), 360.0 * u(rng));
    const Vec2 bvel = Vec2::polar(0.8 * u(rng), 360.0 * u(rng));
    s.self({0, 0}, body, Vec2::polar(0.3 * u(rng), 360.0 * u(rng))).ball(rel, bvel);
    if (s.ws.ball.pos.dist(s.ws.self.pos) > s.gp.types[0].kickable_area()) continue;
    const Vec2 target = Vec2::polar(20.0, 360.0 * u(rng));
    const double speed = 0.5 + 2.5 * u(rng);
    const KickPlan first = plan_smart_kick(s.ws, target, speed);
    ASSERT_TRUE(first.ok) << i;
    ++total;
    const KickRun run = run_smart_kick(s, target, speed);
    ASSERT_TRUE(run.done) << i;
    EXPECT_FALSE(run.collided) << i;
    EXPECT_LE(run.kicks, 3) << i;
    const Vec2 dir = (target - s.ws.ball.pos).normalized();
    EXPECT_NEAR(run.first_vel.normalized().dot(dir), 1.0, 1e-6) << i;
    if (first.reaches_speed) {
      ++planned_reach;
      EXPECT_NEAR(run.first_vel.length(), speed, 0.05) << i;
    }
    if (run.first_vel.length() >= speed - 0.05) ++reached;
  }
  ASSERT_GT(total, 250);
  // Most targets are reachable within three kicks; a plan that promises the speed delivers it.
  EXPECT_GE(planned_reach, total * 97 / 100);
  EXPECT_GE(reached, planned_reach);
}

}  // namespace
}  // namespace fullback::skills

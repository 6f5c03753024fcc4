#include <fullback/sdk/skills/self_intercept.h>

#include <gtest/gtest.h>

#include "scene.h"

namespace fullback::skills {
namespace {

using test::Scene;

/// Earliest step at which some simple plan gets the ball within control: wait; dash at any
/// angle (5-degree grid) without turning; or one turn to any angle (2-degree grid) followed by
/// forward or backward (negative power here) dashes; each dash plan tried at several powers.
/// Player starts at rest.
int brute_force_steps(const Scene& s, int max_steps, double control) {
  const ServerParams& sp = s.ws.params->server;
  const PlayerType& t = s.gp.types[0];
  auto ball_at = [&](int n) {
    Vec2 p = s.ws.ball.pos, v = s.ws.ball.vel;
    for (int i = 0; i < n; ++i) { p += v; v *= sp.ball_decay; }
    return p;
  };
  auto reaches = [&](int n, bool turn, double angle, double power) {
    test::RefPlayer p = test::ref_self(s);
    test::RefBall far{{60, 60}, {}};
    for (int i = 0; i < n; ++i) {
      BodyCommand c;
      if (turn && i == 0) c = Turn{test::ref_norm_deg(angle - p.body)};
      else if (power != 0) c = Dash{std::fabs(power), turn ? (power > 0 ? 0.0 : 180.0) : angle};
      test::ref_step(sp, t, p, far, c);
    }
    return p.pos.dist(ball_at(n)) <= control;
  };
  for (int n = 1; n <= max_steps; ++n) {
    if (reaches(n, false, 0, 0)) return n;
    for (double power : {100.0, 75.0, 50.0, 25.0}) {
      for (int a = -180; a < 180; a += 5)
        if (reaches(n, false, a, power)) return n;
      for (int a = -180; a < 180; a += 2)
        if (n >= 2 && (reaches(n, true, a, power) || reaches(n, true, a, -power))) return n;
    }
  }
  return -1;
}

/// Runs intercept() each cycle in the reference simulator; the step at which the ball is kickable.
int executed_steps(Scene& s, int max_steps) {
  const ServerParams& sp = s.ws.params->server;
  const PlayerType& t = s.gp.types[0];
  test::RefPlayer p = test::ref_self(s);
  test::RefBall b = test::ref_ball(s);
  for (int n = 0; n <= max_steps; ++n) {
    if (p.pos.dist(b.pos) <= t.kickable_area()) return n;
    CommandSet cmd;
    intercept(s.ws, cmd);
    test::ref_step(sp, t, p, b, cmd.body);
    test::sync(s, p, b);
  }
  return -1;
}

TEST(SelfIntercept, KickableNowNeedsNothing) {
  Scene s;
  s.self({0, 0}, 0.0).ball({0.8, 0.3});
  CommandSet cmd;
  const SelfIntercept r = intercept(s.ws, cmd);
  EXPECT_EQ(r.kind, InterceptKind::Kickable);
  EXPECT_EQ(r.steps, 0);
  EXPECT_FALSE(cmd.has_body());
}

TEST(SelfIntercept, BallRollingIntoReachIsAWait) {
  Scene s;
  s.self({0, 0}, 0.0).ball({1.9, 0.3}, {-1.0, 0.0});
  const SelfIntercept r = predict_self_intercept(s.ws);
  EXPECT_EQ(r.kind, InterceptKind::Wait);
  EXPECT_EQ(r.steps, 1);  // next step at (0.9, 0.3): 0.949 <= 1.085 - 0.1
  CommandSet cmd;
  intercept(s.ws, cmd);
  EXPECT_TRUE(std::holds_alternative<Turn>(cmd.body));  // waiting: face the ball

  // A ball coming straight at the player is met earlier by dashing towards it.
  s.ball({5, 0.0}, {-1.0, 0.0});
  const SelfIntercept d = predict_self_intercept(s.ws);
  EXPECT_EQ(d.kind, InterceptKind::Dash);
  EXPECT_EQ(d.steps, 3);  // ball at 2.1764, three dashes cover up to 2.376
}

TEST(SelfIntercept, StationaryBallAheadIsDashTime) {
  Scene s;
  s.self({0, 0}, 0.0).ball({10, 0});
  const SelfIntercept r = predict_self_intercept(s.ws);
  EXPECT_EQ(r.kind, InterceptKind::Dash);
  // From rest: 0.6, 0.84, 0.936, 0.9744, 0.99, 0.996, 0.998, 1.0 ... cumulative >= 10 - 0.985.
  double pos = 0, v = 0;
  int n = 0;
  while (pos < 10.0 - 0.985) { v = std::min(v + 0.6, 1.05); pos += v; v *= 0.4; ++n; }
  EXPECT_EQ(r.steps, n);
}

TEST(SelfIntercept, ReportsStaminaOfThePlan) {
  Scene s;
  s.self({0, 0}, 0.0).ball({10, 0});
  SelfIntercept r = predict_self_intercept(s.ws);
  ASSERT_EQ(r.kind, InterceptKind::Dash);
  // Dashes at full power from 8000: -100 +45 per dash (capped at stamina_max).
  EXPECT_NEAR(r.stamina_left, 8000.0 - 55.0 * r.dash_steps, 1e-9);
  EXPECT_FALSE(r.exhausts);
  s.ws.self.stamina = 2600.0;
  r = predict_self_intercept(s.ws);
  EXPECT_TRUE(r.exhausts);
}

TEST(SelfIntercept, TackleFreezeDelaysThePlan) {
  Scene s;
  s.self({0, 0}, 0.0).ball({5, 0});
  EXPECT_EQ(predict_self_intercept(s.ws).steps, 5);  // 0.6 + 0.84 + 0.936 + 0.974 + 0.99 >= 4.015
  s.ws.self.tackle_expires = 5;
  const SelfIntercept r = predict_self_intercept(s.ws);
  EXPECT_EQ(r.steps, 10);
  CommandSet cmd;
  intercept(s.ws, cmd);
  EXPECT_FALSE(cmd.has_body());  // the server ignores commands while frozen
  // Drifting towards the ball while frozen shortens the plan.
  s.self({0, 0}, 0.0, {0.5, 0.0});
  EXPECT_LT(predict_self_intercept(s.ws).steps, 10);
}

TEST(SelfIntercept, UnreachableBallReportsNone) {
  Scene s;
  s.self({0, 0}, 0.0).ball({5, 0}, {3.0, 0.0});
  SelfInterceptOptions opt;
  opt.max_steps = 10;
  EXPECT_EQ(predict_self_intercept(s.ws, opt).kind, InterceptKind::None);
}

struct RollCase {
  Vec2 self_pos;
  double body;
  Vec2 ball_pos, ball_vel;
};

class SelfInterceptRolling : public ::testing::TestWithParam<RollCase> {};

TEST_P(SelfInterceptRolling, MatchesBruteForceAndExecutes) {
  const RollCase c = GetParam();
  Scene s;
  s.self(c.self_pos, c.body).ball(c.ball_pos, c.ball_vel);
  const SelfIntercept r = predict_self_intercept(s.ws);
  ASSERT_TRUE(r.reachable());
  const int brute = brute_force_steps(s, 40, s.gp.types[0].kickable_area() - 0.1);
  ASSERT_GT(brute, 0);
  // The prediction equals the exhaustive search over plan shapes.
  EXPECT_EQ(r.steps, brute);
  // Executing the plan cycle by cycle gets the ball: in the full kickable area (the prediction
  // keeps a 0.1 m buffer) at the predicted step or one earlier.
  const int done = executed_steps(s, 45);
  ASSERT_GE(done, 0);
  EXPECT_LE(done, r.steps);
  EXPECT_GE(done, r.steps - 1);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SelfInterceptRolling,
    ::testing::Values(RollCase{{0, 0}, 0.0, {10, -8}, {0.0, 1.2}},     // crossing in front
                      RollCase{{0, 0}, 90.0, {-5, 6}, {1.5, 0.0}},     // crossing behind-left
                      RollCase{{0, 0}, 0.0, {-3, 0.5}, {1.8, 0.0}},    // overtaking from behind
                      RollCase{{0, 0}, 45.0, {12, 0}, {-0.8, 0.2}},    // coming towards
                      RollCase{{0, 0}, -120.0, {8, 8}, {0.6, 0.6}},    // running away
                      RollCase{{0, 0}, 0.0, {1.5, 1.5}, {0.3, 0.0}},   // close, to the side
                      RollCase{{0, 0}, 0.0, {-1.6, 0.4}, {0.0, 0.0}},  // close, behind
                      RollCase{{0, 0}, 0.0, {-1.5, 0.0}, {-0.3, 0.0}}, // slowly away behind
                      RollCase{{0, 0}, 150.0, {20, -15}, {-1.2, 1.5}}, // long diagonal cross
                      RollCase{{0, 0}, -30.0, {2.5, -0.5}, {0.9, 0.9}}));// fast, near

TEST(SelfIntercept, GoalieUsesCatchDistanceInPenaltyArea) {
  Scene s;
  s.ws.self.goalie = true;
  // Next step the ball is at (-49.8, 1.05): 1.069 from the goalie, inside its catch distance
  // (1.28 - 0.1) but not inside the kickable distance (1.085 - 0.1).
  s.self({-50, 0}, 0.0).ball({-48.3, 1.05}, {-1.5, 0.0});
  const SelfIntercept goalie = predict_self_intercept(s.ws);
  s.ws.self.goalie = false;
  const SelfIntercept field = predict_self_intercept(s.ws);
  EXPECT_EQ(goalie.kind, InterceptKind::Wait);
  EXPECT_EQ(goalie.steps, 1);
  EXPECT_EQ(field.kind, InterceptKind::Dash);  // has to step towards it
  EXPECT_EQ(field.steps, 1);
}

}  // namespace
}  // namespace fullback::skills

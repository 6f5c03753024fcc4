#include <gtest/gtest.h>

#include <fullback/world/self_motion.h>

namespace fullback::world {
namespace {

TEST(SelfMotion, DashAccelerationFollowsPhysicsSpec) {
  const ServerParams sp;
  const PlayerType t;
  EXPECT_NEAR(dash_acceleration(Dash{100, 0}, 0, 1, t, sp).x, 0.6, 1e-12);
  const Vec2 side = dash_acceleration(Dash{100, 90}, 0, 1, t, sp);
  EXPECT_NEAR(side.y, 0.24, 1e-12);
  EXPECT_NEAR(side.x, 0.0, 1e-12);
  EXPECT_NEAR(dash_acceleration(Dash{100, 180}, 0, 1, t, sp).x, -0.42, 1e-12);
  const Vec2 back45 = dash_acceleration(Dash{100, -135}, 0, 1, t, sp);
  EXPECT_NEAR(back45.x, -0.2333, 1e-4);
  EXPECT_NEAR(back45.y, -0.2333, 1e-4);
  // min_dash_power = 0 clamps negative power.
  EXPECT_NEAR(dash_acceleration(Dash{-100, 0}, 0, 1, t, sp).length(), 0.0, 1e-12);
  EXPECT_NEAR(dash_acceleration(Dash{100, 0}, 0, 0.8, t, sp).x, 0.48, 1e-12);
}

TEST(SelfMotion, TurnIsDividedByInertia) {
  const ServerParams sp;
  const PlayerType t;
  EXPECT_NEAR(turn_amount(90, 0.24, t, sp), 40.909, 1e-3);
  EXPECT_NEAR(turn_amount(270, 0.0, t, sp), 180.0, 1e-12);
  EXPECT_NEAR(neck_after_turn(80, 30, sp), 90.0, 1e-12);
}

TEST(SelfMotion, VelocityAfterADashFromRest) {
  const ServerParams sp;
  const PlayerType t;
  const Vec2 v = predict_self_velocity({}, Dash{100, 0}, 0, 1, t, sp);
  EXPECT_NEAR(v.x, 0.24, 1e-12);  // 0.6 * decay 0.4
}

}  // namespace
}  // namespace fullback::world

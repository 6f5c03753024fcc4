#include <fullback/sdk/skills/physics.h>

#include <gtest/gtest.h>

#include "scene.h"

namespace fullback::skills {
namespace {

const ServerParams kSp{};
const PlayerType kType{};

TEST(Physics, DashFromRestMatchesObservedServer) {
  // docs/physics.md §3 observed: (dash 100) from rest -> +0.6 m, velocity 0.24, then 0.096, 0.0384.
  const Vec2 a = dash_accel(kSp, kType, 0.0, 100.0, 0.0, 1.0);
  EXPECT_NEAR(a.x, 0.6, 1e-12);
  EXPECT_NEAR(a.y, 0.0, 1e-12);
  Vec2 vel = player_velocity_after_accel(kSp, kType, Vec2{}, a);
  Vec2 pos = vel;
  vel *= kType.player_decay;
  EXPECT_NEAR(pos.x, 0.6, 1e-12);
  EXPECT_NEAR(vel.x, 0.24, 1e-12);
  EXPECT_NEAR(inertia_velocity(vel, 1, kType.player_decay).x, 0.096, 1e-12);
  EXPECT_NEAR(inertia_velocity(vel, 2, kType.player_decay).x, 0.0384, 1e-12);
  EXPECT_NEAR(inertia_final_point(pos, vel, kType.player_decay).x, 0.6 + 0.24 / 0.6, 1e-12);
}

TEST(Physics, DashDirectionRatesMatchSpec) {
  EXPECT_DOUBLE_EQ(dash_dir_rate(kSp, 0.0), 1.0);
  EXPECT_NEAR(dash_dir_rate(kSp, 45.0), 0.7, 1e-12);
  EXPECT_NEAR(dash_dir_rate(kSp, -90.0), 0.4, 1e-12);
  EXPECT_NEAR(dash_dir_rate(kSp, 135.0), 0.55, 1e-12);
  EXPECT_NEAR(dash_dir_rate(kSp, 180.0), 0.7, 1e-12);
  EXPECT_NEAR(dash_dir_rate(kSp, -180.0), 0.7, 1e-12);
  // Observed: (dash 100 90) -> +0.24 in y; (dash 100 180) -> -0.42 in x; (dash 100 -135).
  EXPECT_NEAR(dash_accel(kSp, kType, 0.0, 100.0, 90.0, 1.0).y, 0.24, 1e-12);
  EXPECT_NEAR(dash_accel(kSp, kType, 0.0, 100.0, 180.0, 1.0).x, -0.42, 1e-12);
  const Vec2 back_left = dash_accel(kSp, kType, 0.0, 100.0, -135.0, 1.0);
  EXPECT_NEAR(back_left.x, -0.2333, 1e-4);
  EXPECT_NEAR(back_left.y, -0.2333, 1e-4);
  // Effort scales, power is clipped to max_dash_power, the direction is rounded to 1 degree.
  EXPECT_NEAR(dash_accel(kSp, kType, 0.0, 150.0, 0.0, 0.8).x, 0.48, 1e-12);
  EXPECT_DOUBLE_EQ(round_dash_dir(kSp, 44.6), 45.0);
}

TEST(Physics, SpeedIsClippedToTypeMaximum) {
  const Vec2 v = player_velocity_after_accel(kSp, kType, Vec2{1.0, 0.0}, Vec2{0.6, 0.0});
  EXPECT_NEAR(v.x, kType.player_speed_max, 1e-12);
  const Vec2 b = ball_velocity_after_kick(kSp, Vec2{2.0, 0.0}, Vec2{2.7, 0.0});
  EXPECT_NEAR(b.x, kSp.ball_speed_max, 1e-12);
}

TEST(Physics, KickPowerRateMatchesObservedServer) {
  // Observed (§7): ball 0.5 m in front, (kick 100 0) -> 2.58911; ball 1 m in front -> 2.10696.
  EXPECT_NEAR(100.0 * kick_power_rate(kSp, kType, Vec2{0.5, 0.0}), 2.58911, 1e-5);
  EXPECT_NEAR(100.0 * kick_power_rate(kSp, kType, Vec2{1.0, 0.0}), 2.10696, 1e-5);
  // Ball beside the body: 0.027 (1 - 0.25 * 90/180 - 0.25 * 0.115/0.7).
  EXPECT_NEAR(kick_power_rate(kSp, kType, Vec2{0.0, 0.5}), 0.027 * (1.0 - 0.125 - 0.25 * 0.115 / 0.7), 1e-12);
  EXPECT_NEAR(kick_power_rate(kSp, kType, 0.5, -90.0), kick_power_rate(kSp, kType, Vec2{0.0, -0.5}), 1e-12);
  EXPECT_DOUBLE_EQ(kick_power_rate(kSp, kType, Vec2{1.1, 0.0}), 0.0);  // beyond 1.085
  // One kick is capped by ball_accel_max.
  EXPECT_NEAR(max_kick_accel(kSp, 0.027), 2.7, 1e-12);
  EXPECT_NEAR(max_kick_accel(kSp, 0.02), 2.0, 1e-12);
}

TEST(Physics, MaxSpeedAlongADirection) {
  // From rest the reach is the acceleration; a ball moving along adds its speed.
  EXPECT_NEAR(max_speed_along(Vec2{}, Vec2{1, 0}, 2.0, 3.0), 2.0, 1e-12);
  EXPECT_NEAR(max_speed_along(Vec2{0.5, 0}, Vec2{1, 0}, 2.0, 3.0), 2.5, 1e-12);
  // Sideways component must be cancelled first: sqrt(2^2 - 1^2).
  EXPECT_NEAR(max_speed_along(Vec2{0, 1.0}, Vec2{1, 0}, 2.0, 3.0), std::sqrt(3.0), 1e-12);
  EXPECT_DOUBLE_EQ(max_speed_along(Vec2{0, 2.5}, Vec2{1, 0}, 2.0, 3.0), 0.0);
  EXPECT_NEAR(max_speed_along(Vec2{2.0, 0}, Vec2{1, 0}, 2.0, 3.0), 3.0, 1e-12);
}

TEST(Physics, BallTravelAgreesWithStepByStepRoll) {
  const double decay = kSp.ball_decay;
  for (double speed : {0.5, 1.2, 2.0, 3.0}) {
    double dist = 0.0, v = speed;
    for (int n = 1; n <= 40; ++n) {
      dist += v;
      v *= decay;
      ASSERT_NEAR(ball_travel_distance(speed, n, decay), dist, 1e-9);
      ASSERT_NEAR(first_speed_for_distance(dist, n, decay), speed, 1e-9);
      // The step at which a distance just below the n-step distance is covered is n.
      ASSERT_EQ(ball_steps_to_travel(speed, dist - 1e-6, decay), n) << speed << " " << n;
    }
  }
  EXPECT_EQ(ball_steps_to_travel(1.0, 0.0, decay), 0);
  EXPECT_EQ(ball_steps_to_travel(1.0, 1.0 / (1.0 - decay) + 0.1, decay), -1);  // stops before
  EXPECT_EQ(ball_steps_to_travel(0.0, 1.0, decay), -1);
  EXPECT_EQ(ball_steps_to_travel(std::nan(""), 1.0, decay), -1);  // bad input: "never", no UB
  EXPECT_EQ(ball_steps_to_travel(1.0, std::nan(""), decay), -1);
  EXPECT_EQ(ball_steps_to_travel(1.0, 0.5, 0.0), 1);
  const Vec2 p = inertia_point(Vec2{1, 1}, Vec2{1, 0}, 2, decay);
  EXPECT_NEAR(p.x, 1 + 1 + decay, 1e-12);
}

TEST(Physics, TurnWithInertiaMatchesObservedServer) {
  // Observed (§5.1): (turn 90) at speed 0.24 -> 40.909 degrees.
  EXPECT_NEAR(turn_angle_for_moment(kSp, kType, 90.0, 0.24), 40.909, 1e-3);
  EXPECT_NEAR(turn_moment_for_angle(kSp, kType, 40.909090909, 0.24), 90.0, 1e-6);
  EXPECT_DOUBLE_EQ(turn_moment_for_angle(kSp, kType, 100.0, 0.5), 180.0);  // clipped
  EXPECT_DOUBLE_EQ(turn_moment_for_angle(kSp, kType, -100.0, 0.5), -180.0);
  EXPECT_DOUBLE_EQ(max_turn_angle(kSp, kType, 0.0), 180.0);
  EXPECT_EQ(turn_steps_needed(kSp, kType, 170.0, 0.0), 1);
  // At speed 1.0 one turn gives 30 degrees, the next (speed 0.4) 60: 90 degrees take two.
  EXPECT_EQ(turn_steps_needed(kSp, kType, 90.0, 1.0), 2);
  EXPECT_EQ(turn_steps_needed(kSp, kType, 0.0, 1.0), 0);
}

TEST(Physics, TackleProbabilityMatchesFormula) {
  // fail = (|x|/2)^6 + (|y|/1.25)^6
  EXPECT_NEAR(tackle_success_probability(kSp, Vec2{1.0, 0.5}), 1.0 - (std::pow(0.5, 6) + std::pow(0.4, 6)), 1e-12);
  EXPECT_NEAR(tackle_success_probability(kSp, Vec2{1.6, -0.9}),
              1.0 - (std::pow(0.8, 6) + std::pow(0.72, 6)), 1e-12);
  EXPECT_NEAR(tackle_success_probability(kSp, Vec2{1.0, 0.5}, true), 1.0 - (std::pow(0.5, 10) + std::pow(0.4, 10)),
              1e-12);
  EXPECT_DOUBLE_EQ(tackle_success_probability(kSp, Vec2{-0.5, 0.0}), 0.0);  // tackle_back_dist 0
  EXPECT_DOUBLE_EQ(tackle_success_probability(kSp, Vec2{2.1, 0.0}), 0.0);
  // Observed (§8.2): ball 0.6 m in front, (tackle 0) -> ball speed 2.7.
  EXPECT_NEAR(tackle_accel(kSp, 0.0, Vec2{0.6, 0.0}, 0.0).length(), 2.7, 1e-12);
  // Direction 90: 100 (1 - 0.5) 0.027.
  EXPECT_NEAR(tackle_accel(kSp, 0.0, Vec2{0.6, 0.0}, 90.0).y, 1.35, 1e-12);
}

TEST(Physics, CatchProbabilityAndArea) {
  EXPECT_DOUBLE_EQ(catch_probability(kSp, kType, Vec2{1.0, 0.0}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(catch_probability(kSp, kType, Vec2{1.3, 0.0}, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(catch_probability(kSp, kType, Vec2{-0.5, 0.0}, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(catch_probability(kSp, kType, Vec2{0.5, 0.6}, 0.0), 0.0);  // outside the width
  // 1.25 m away: straight on it is beyond 1.2, turning the area puts it inside.
  const Vec2 b{1.25, 0.0};
  EXPECT_TRUE(catchable(kSp, kType, b));
  EXPECT_GT(std::fabs(best_catch_dir(kSp, kType, b)), 10.0);
  EXPECT_FALSE(catchable(kSp, kType, Vec2{1.35, 0.0}));
  // A stretched type: l_max = 1.56, l_min = 0.84; 1.2 straight ahead -> 1 - 0.36 / 0.72.
  PlayerType stretched;
  stretched.catchable_area_l_stretch = 1.3;
  EXPECT_NEAR(catch_probability(kSp, stretched, Vec2{1.2, 0.0}, 0.0), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(catch_probability(kSp, stretched, Vec2{0.8, 0.0}, 0.0), 1.0);
  // Catch directions beyond ±90 are clipped like the server does.
  EXPECT_DOUBLE_EQ(catch_probability(kSp, kType, Vec2{-1.0, 0.0}, 180.0), 0.0);
}

TEST(Physics, StaminaSafeDashPower) {
  EXPECT_DOUBLE_EQ(stamina_safe_dash_power(kSp, kType, 100.0, 8000.0, 1.0), 100.0);
  // Threshold 0.3 * 8000 + 1: 2450 - P + 45 must stay above 2401 -> P = 94.
  EXPECT_NEAR(stamina_safe_dash_power(kSp, kType, 100.0, 2450.0, 1.0), 94.0, 1e-9);
  // Already tired: the power one cycle recovers.
  EXPECT_NEAR(stamina_safe_dash_power(kSp, kType, 100.0, 1000.0, 0.8), 36.0, 1e-9);
}

}  // namespace
}  // namespace fullback::skills

// Type profiles against closed forms: v_n = a (1 - d^n) / (1 - d) for full-power dashes from rest.
#include <gtest/gtest.h>

#include <cmath>

#include <fullback/coach/type_profile.h>

#include "coach_test_util.h"

namespace fullback::coach {
namespace {

int closed_form_cycles(double accel, double decay, double top) {
  for (int n = 1; n < 100; ++n)
    if (accel * (1 - std::pow(decay, n)) / (1 - decay) >= top - 0.01) return n;
  return 100;
}

TEST(TypeProfile, DefaultTypeReachesOneMetrePerCycleInSixDashes) {
  const TypeProfile p = profile_type(PlayerType{}, ServerParams{});
  EXPECT_NEAR(p.real_speed_max, 1.0, 1e-12);  // 100 * 0.006 * 1 / (1 - 0.4)
  EXPECT_EQ(p.cycles_to_top_speed, 6);
  EXPECT_NEAR(p.keep_speed_power, 100.0, 1e-9);
  EXPECT_NEAR(p.stamina_per_cycle, 55.0, 1e-9);   // 100 - stamina_inc_max 45
  EXPECT_NEAR(p.stamina_per_metre, 55.0, 1e-9);
  EXPECT_NEAR(p.kickable_area, 1.085, 1e-12);
}

TEST(TypeProfile, RecordedTypesMatchTheClosedForms) {
  for (const char* file : {"v19_olcoach.txt", "helios_coach_start.txt"}) {
    const auto rec = test::recorded_types(file);
    ASSERT_EQ(rec.types.size(), 18u) << file;
    for (const auto& t : rec.types) {
      const TypeProfile p = profile_type(t, rec.server);
      const double accel = 100 * t.dash_power_rate * t.effort_max;
      const double top = std::min(accel / (1 - t.player_decay), t.player_speed_max);
      EXPECT_NEAR(p.real_speed_max, top, 1e-12) << file << " type " << t.id;
      // The server only generates types whose top speed lies in [player_speed_max_min, player_speed_max].
      EXPECT_GE(p.real_speed_max, rec.server.player_speed_max_min - 1e-6);
      EXPECT_LE(p.real_speed_max, t.player_speed_max + 1e-12);
      if (top < t.player_speed_max) {
        EXPECT_EQ(p.cycles_to_top_speed, closed_form_cycles(accel, t.player_decay, top)) << t.id;
      }
      EXPECT_NEAR(p.stamina_per_metre, (p.keep_speed_power - t.stamina_inc_max) / top, 1e-9);
      EXPECT_NEAR(p.kickable_area, t.player_size + rec.server.ball_size + t.kickable_margin, 1e-12);
    }
  }
}

TEST(TypeProfile, SpeedCapClipsTheTopSpeedAndTheHoldingPower) {
  PlayerType t;
  t.player_decay = 0.5;
  t.dash_power_rate = 0.0065;  // 0.65 / 0.5 = 1.3 m/cycle without the cap
  const TypeProfile p = profile_type(t, ServerParams{});
  EXPECT_NEAR(p.real_speed_max, 1.05, 1e-12);
  EXPECT_NEAR(p.keep_speed_power, 1.05 * 0.5 / 0.0065, 1e-9);  // less than full power holds 1.05
  EXPECT_LT(p.keep_speed_power, 100.0);
  EXPECT_EQ(p.cycles_to_top_speed, 3);  // 0.65, 0.325 + 0.65 = 0.975, then 0.4875 + 0.65 capped at 1.05
}

TEST(TypeProfile, NonsenseTypesGetNoSpeedInsteadOfNaN) {
  PlayerType t;
  t.player_decay = 1.0;
  EXPECT_EQ(profile_type(t, ServerParams{}).real_speed_max, 0.0);
  t = PlayerType{};
  t.dash_power_rate = 0;
  const TypeProfile p = profile_type(t, ServerParams{});
  EXPECT_EQ(p.real_speed_max, 0.0);
  EXPECT_FALSE(std::isnan(p.stamina_per_metre));
}

}  // namespace
}  // namespace fullback::coach

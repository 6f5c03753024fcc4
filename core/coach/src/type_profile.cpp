#include <fullback/coach/type_profile.h>

#include <algorithm>
#include <cmath>

namespace fullback::coach {

TypeProfile profile_type(const PlayerType& t, const ServerParams& sp) {
  TypeProfile p;
  p.id = t.id;
  p.kickable_area = t.player_size + sp.ball_size + t.kickable_margin;
  p.kick_rand = t.kick_rand;
  const double accel = std::min(sp.max_dash_power * t.dash_power_rate * t.effort_max, sp.player_accel_max);
  if (!(accel > 0) || !(t.player_decay > 0 && t.player_decay < 1) || !(t.player_speed_max > 0)) return p;
  p.real_speed_max = std::min(accel / (1.0 - t.player_decay), t.player_speed_max);

  // Dash at full power from rest (the speed cap clips the last steps) until the speed is within
  // 0.01 of the top. Stamina stays far above the effort thresholds over these few cycles.
  double speed = 0;
  p.cycles_to_top_speed = 100;
  for (int n = 1; n <= 100; ++n) {
    speed = std::min(speed + accel, t.player_speed_max);
    if (speed >= p.real_speed_max - 0.01) {
      p.cycles_to_top_speed = n;
      break;
    }
    speed *= t.player_decay;
  }

  // Holding speed v needs an acceleration of v * (1 - decay) every cycle.
  p.keep_speed_power = std::min(p.real_speed_max * (1.0 - t.player_decay) / (t.dash_power_rate * t.effort_max),
                                sp.max_dash_power);
  p.stamina_per_cycle = p.keep_speed_power - t.stamina_inc_max;
  p.stamina_per_metre = p.stamina_per_cycle / p.real_speed_max;
  return p;
}

}  // namespace fullback::coach

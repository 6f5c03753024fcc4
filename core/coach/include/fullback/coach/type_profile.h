#pragma once
// What a heterogeneous player type is worth on the pitch, derived from its (player_type ...)
// message: the speed it can actually reach, how fast it gets there, and what running costs.
#include <fullback/sdk/params.h>

namespace fullback::coach {

struct TypeProfile {
  int id = 0;
  double real_speed_max = 0;      ///< terminal speed of full-power dashes with effort_max (m/cycle)
  int cycles_to_top_speed = 0;    ///< full-power dashes from rest until within 0.01 of that speed
  double keep_speed_power = 0;    ///< dash power that holds the real top speed
  double stamina_per_cycle = 0;   ///< net stamina drain at top speed: keep power - stamina_inc_max
  double stamina_per_metre = 0;   ///< stamina_per_cycle / real_speed_max
  double kickable_area = 0;       ///< player_size + ball_size + kickable_margin
  double kick_rand = 0;
};

/// The profile of one type under the given server parameters (max_dash_power, player_accel_max,
/// ball_size). Types with nonsensical values (decay >= 1, no dash power) get speed 0.
TypeProfile profile_type(const PlayerType& type, const ServerParams& server);

}  // namespace fullback::coach

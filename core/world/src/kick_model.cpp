#include <fullback/world/kick_model.h>

#include <algorithm>
#include <cmath>

#include <fullback/sdk/geom/angle.h>

namespace fullback::world {

std::optional<Vec2> kicked_ball_velocity(Vec2 ball_pos, Vec2 ball_vel, Vec2 self_pos, double body, const Kick& kick,
                                         const PlayerType& type, const ServerParams& sp, double margin) {
  const Vec2 rel = ball_pos - self_pos;
  const double dist_ball = rel.length() - type.player_size - sp.ball_size;
  if (dist_ball > type.kickable_margin + margin) return std::nullopt;
  const double power = std::clamp(kick.power, sp.minpower, sp.maxpower);
  const double dir = std::clamp(kick.dir, sp.minmoment, sp.maxmoment);
  const double dir_diff = angle_diff_deg(rel.dir_deg(), body) / 180.0;
  const double eff = power * type.kick_power_rate *
                     (1.0 - 0.25 * dir_diff - 0.25 * std::max(0.0, dist_ball) / type.kickable_margin);
  Vec2 a = Vec2::polar(eff, body + dir);
  if (a.length() > sp.ball_accel_max) a = a.with_length(sp.ball_accel_max);
  Vec2 v = ball_vel + a;
  if (v.length() > sp.ball_speed_max) v = v.with_length(sp.ball_speed_max);
  return v;
}

}  // namespace fullback::world

#include <fullback/world/self_motion.h>

#include <algorithm>
#include <cmath>
#include <variant>

namespace fullback::world {

double dash_direction_rate(double dir, const ServerParams& sp) {
  const double a = std::fabs(dir);
  double r = a > 90.0 ? sp.back_dash_rate - (sp.back_dash_rate - sp.side_dash_rate) * (1.0 - (a - 90.0) / 90.0)
                      : sp.side_dash_rate + (1.0 - sp.side_dash_rate) * (1.0 - a / 90.0);
  return std::clamp(r, 0.0, 1.0);
}

Vec2 dash_acceleration(const Dash& dash, double body, double effort, const PlayerType& type, const ServerParams& sp) {
  const double power = std::clamp(dash.power, sp.min_dash_power, sp.max_dash_power);
  double dir = std::clamp(dash.dir, sp.min_dash_angle, sp.max_dash_angle);
  if (sp.dash_angle_step > 1e-10) dir = sp.dash_angle_step * std::rint(dir / sp.dash_angle_step);
  const double m = std::fabs(effort * power * dash_direction_rate(dir, sp) * type.dash_power_rate);
  Vec2 a = Vec2::polar(m, body + dir);
  if (power < 0) a = -a;
  return a;
}

double turn_amount(double moment, double speed, const PlayerType& type, const ServerParams& sp) {
  const double m = std::clamp(moment, sp.minmoment, sp.maxmoment);
  return m / (1.0 + type.inertia_moment * speed);
}

double neck_after_turn(double neck, double moment, const ServerParams& sp) {
  return std::clamp(neck + std::clamp(moment, sp.minneckmoment, sp.maxneckmoment), sp.minneckang, sp.maxneckang);
}

Vec2 predict_self_velocity(Vec2 vel, const BodyCommand& cmd, double body, double effort, const PlayerType& type,
                           const ServerParams& sp) {
  Vec2 v = vel;
  if (const Dash* d = std::get_if<Dash>(&cmd)) {
    Vec2 a = dash_acceleration(*d, body, effort, type, sp);
    if (a.length() > sp.player_accel_max) a = a.with_length(sp.player_accel_max);
    v += a;
    if (v.length() > type.player_speed_max) v = v.with_length(type.player_speed_max);
  }
  return v * type.player_decay;
}

}  // namespace fullback::world

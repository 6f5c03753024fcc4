#include <fullback/sdk/skills/physics.h>

#include <algorithm>
#include <cmath>

#include <fullback/sdk/geom/angle.h>

namespace fullback::skills {

int ball_steps_to_travel(double first_speed, double dist, double decay) {
  if (!(std::isfinite(first_speed) && std::isfinite(dist) && std::isfinite(decay))) return -1;
  if (dist <= 0.0) return 0;
  if (first_speed <= 0.0 || decay <= 0.0) return first_speed >= dist ? 1 : -1;
  constexpr double kMaxSteps = 1e6;  // beyond this the answer is "never" for any use
  double steps;
  if (decay >= 1.0) {
    steps = std::ceil(dist / first_speed);
  } else {
    const double ratio = 1.0 - dist * (1.0 - decay) / first_speed;
    if (ratio <= 0.0) return -1;
    steps = std::ceil(std::log(ratio) / std::log(decay));
  }
  if (!(steps < kMaxSteps)) return -1;
  int n = std::max(static_cast<int>(steps), 1);
  // Correct the logarithm's rounding at exact boundaries (a step either way at most).
  if (n > 1 && ball_travel_distance(first_speed, n - 1, decay) >= dist) --n;
  if (ball_travel_distance(first_speed, n, decay) < dist) ++n;
  return ball_travel_distance(first_speed, n, decay) >= dist ? n : -1;
}

double kick_power_rate(const ServerParams& sp, const PlayerType& type, double ball_dist, double dir_diff_deg) {
  if (ball_dist > type.kickable_area(sp.ball_size)) return 0.0;
  const double dist_ball = ball_dist - type.player_size - sp.ball_size;
  const double rate = type.kick_power_rate *
                      (1.0 - 0.25 * std::fabs(dir_diff_deg) / 180.0 - 0.25 * dist_ball / type.kickable_margin);
  return std::max(rate, 0.0);
}

double kick_power_rate(const ServerParams& sp, const PlayerType& type, Vec2 ball_rel_body) {
  return kick_power_rate(sp, type, ball_rel_body.length(), ball_rel_body.dir_deg());
}

double max_kick_accel(const ServerParams& sp, double rate) { return std::min(sp.maxpower * rate, sp.ball_accel_max); }

Vec2 ball_velocity_after_kick(const ServerParams& sp, Vec2 vel, Vec2 accel) {
  return clip_length(vel + clip_length(accel, sp.ball_accel_max), sp.ball_speed_max);
}

double max_speed_along(Vec2 vel, Vec2 dir_unit, double max_accel, double speed_max) {
  const double along = vel.dot(dir_unit);
  const double perp2 = std::max(0.0, vel.length2() - along * along);
  if (perp2 > max_accel * max_accel) return 0.0;
  const double s = along + std::sqrt(max_accel * max_accel - perp2);
  return std::clamp(s, 0.0, speed_max);
}

double dash_dir_rate(const ServerParams& sp, double dir_deg) {
  const double a_abs = std::fabs(normalize_deg(dir_deg));  // 180 for both ±180
  double r;
  if (a_abs > 90.0)
    r = sp.back_dash_rate - (sp.back_dash_rate - sp.side_dash_rate) * (1.0 - (a_abs - 90.0) / 90.0);
  else
    r = sp.side_dash_rate + (1.0 - sp.side_dash_rate) * (1.0 - a_abs / 90.0);
  return std::clamp(r, 0.0, 1.0);
}

double round_dash_dir(const ServerParams& sp, double dir_deg) {
  double d = std::clamp(normalize_deg(dir_deg), sp.min_dash_angle, sp.max_dash_angle);
  if (sp.dash_angle_step > 1e-10) d = sp.dash_angle_step * std::rint(d / sp.dash_angle_step);
  return d;
}

Vec2 dash_accel(const ServerParams& sp, const PlayerType& type, double body_deg, double power, double dir_deg,
                double effort) {
  const double p = std::clamp(power, sp.min_dash_power, sp.max_dash_power);
  const double d = round_dash_dir(sp, dir_deg);
  const double m = std::fabs(effort * p * dash_dir_rate(sp, d) * type.dash_power_rate);
  const Vec2 a = Vec2::polar(m, body_deg + d);
  return p < 0.0 ? -a : a;
}

Vec2 player_velocity_after_accel(const ServerParams& sp, const PlayerType& type, Vec2 vel, Vec2 accel) {
  return clip_length(vel + clip_length(accel, sp.player_accel_max), type.player_speed_max);
}

double stamina_safe_dash_power(const ServerParams& sp, const PlayerType& type, double wanted_power, double stamina,
                               double recovery) {
  const double threshold = std::max(sp.recover_dec_thr, sp.effort_dec_thr) * sp.stamina_max + 1.0;
  const double sustainable = recovery * type.stamina_inc_max;
  const double cost = dash_stamina_cost(wanted_power);
  if (stamina - cost + sustainable > threshold) return wanted_power;
  const double allowed = std::max(stamina + sustainable - threshold, sustainable);
  const double mag = wanted_power < 0.0 ? allowed / 2.0 : allowed;
  return wanted_power < 0.0 ? -std::min(-wanted_power, mag) : std::min(wanted_power, mag);
}

double turn_angle_for_moment(const ServerParams& sp, const PlayerType& type, double moment, double speed) {
  const double m = std::clamp(moment, sp.minmoment, sp.maxmoment);
  return m / (1.0 + type.inertia_moment * speed);
}

double turn_moment_for_angle(const ServerParams& sp, const PlayerType& type, double angle_deg, double speed) {
  return std::clamp(normalize_deg(angle_deg) * (1.0 + type.inertia_moment * speed), sp.minmoment, sp.maxmoment);
}

double max_turn_angle(const ServerParams& sp, const PlayerType& type, double speed) {
  return std::max(std::fabs(sp.minmoment), std::fabs(sp.maxmoment)) / (1.0 + type.inertia_moment * speed);
}

int turn_steps_needed(const ServerParams& sp, const PlayerType& type, double angle_deg, double speed) {
  double remaining = std::fabs(angle_deg);
  int steps = 0;
  while (remaining > 1e-6 && steps < 20) {
    remaining -= max_turn_angle(sp, type, speed);
    speed *= type.player_decay;
    ++steps;
  }
  return steps;
}

double tackle_fail_probability(const ServerParams& sp, Vec2 b, bool foul) {
  const double td = b.x > 0.0 ? sp.tackle_dist : sp.tackle_back_dist;
  if (std::fabs(td) <= 1e-5) return 1.0;
  const double e = foul ? sp.foul_exponent : sp.tackle_exponent;
  return std::pow(std::fabs(b.x) / td, e) + std::pow(std::fabs(b.y) / sp.tackle_width, e);
}

double tackle_success_probability(const ServerParams& sp, Vec2 b, bool foul) {
  return std::clamp(1.0 - tackle_fail_probability(sp, b, foul), 0.0, 1.0);
}

Vec2 tackle_accel(const ServerParams& sp, double body_deg, Vec2 b, double dir_deg) {
  const double angle = std::clamp(normalize_deg(dir_deg), sp.minmoment, sp.maxmoment);
  double eff = (sp.max_back_tackle_power + (sp.max_tackle_power - sp.max_back_tackle_power) *
                                               (1.0 - std::fabs(angle) / 180.0)) *
               sp.tackle_power_rate;
  eff *= 1.0 - 0.5 * std::fabs(std::atan2(b.y, b.x)) / M_PI;
  return Vec2::polar(eff, body_deg + angle);
}

double catch_probability(const ServerParams& sp, const PlayerType& type, Vec2 b, double dir_deg) {
  const double dir = std::clamp(normalize_deg(dir_deg), sp.min_catch_angle, sp.max_catch_angle);
  const double s = type.catchable_area_l_stretch;
  const double l_max = sp.catchable_area_l * s;
  const double l_min = sp.catchable_area_l * (2.0 - s);
  const Vec2 r = b.rotated_deg(-dir);
  if (r.x < 0.0 || r.x > l_max || std::fabs(r.y) > sp.catchable_area_w * 0.5) return 0.0;
  if (r.x <= l_min) return sp.catch_probability;
  return std::clamp(sp.catch_probability * (1.0 - (r.x - l_min) / (l_max - l_min)), 0.0, 1.0);
}

double best_catch_dir(const ServerParams& sp, const PlayerType& type, Vec2 b) {
  const double dist = b.length();
  const double ball_dir = b.dir_deg();
  // Turning the catch area so the ball sits near its side edge shortens r.x, which raises the
  // probability beyond l_min; stay 10% inside the edge against rounding and noise.
  const double half_w = 0.45 * sp.catchable_area_w;
  const double off = dist > half_w ? std::asin(half_w / dist) * kRad2Deg : 0.0;
  double best = std::clamp(ball_dir, sp.min_catch_angle, sp.max_catch_angle);
  double best_p = -1.0;
  for (double cand : {ball_dir, ball_dir - off, ball_dir + off}) {
    const double c = std::clamp(normalize_deg(cand), sp.min_catch_angle, sp.max_catch_angle);
    const double p = catch_probability(sp, type, b, c);
    if (p > best_p + 1e-12) {
      best_p = p;
      best = c;
    }
  }
  return best;
}

bool catchable(const ServerParams& sp, const PlayerType& type, Vec2 b, double min_probability) {
  const double p = catch_probability(sp, type, b, best_catch_dir(sp, type, b));
  return p > 0.0 && p >= min_probability - 1e-12;
}

double reliable_catch_dist(const ServerParams& sp, const PlayerType& type) {
  const double l_min = sp.catchable_area_l * (2.0 - type.catchable_area_l_stretch);
  const double half_w = 0.45 * sp.catchable_area_w;
  return std::sqrt(l_min * l_min + half_w * half_w);
}

}  // namespace fullback::skills

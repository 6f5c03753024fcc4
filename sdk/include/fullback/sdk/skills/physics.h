#pragma once
// Closed-form rcssserver 19 physics used by the skills (docs/physics.md §3-§9). Everything is a pure
// function of its arguments; velocities are the post-decay values a world model reports, so an
// object at p with velocity v is at p + v after the next step if nothing accelerates it.
#include <fullback/sdk/export.h>
#include <fullback/sdk/geom/vector2.h>
#include <fullback/sdk/params.h>

namespace fullback::skills {

// ---- inertia (§3) ------------------------------------------------------------------------

/// decay^n for n >= 0, by squaring (n is small; avoids std::pow in loops).
inline double decay_pow(double decay, int n) {
  double r = 1.0, b = decay;
  for (; n > 0; n >>= 1, b *= b)
    if (n & 1) r *= b;
  return r;
}

/// Sum of decay^0 .. decay^(n-1): distance factor of n inertia steps.
inline double decay_sum(double decay, int n) {
  if (n <= 0) return 0.0;
  if (decay >= 1.0) return n;
  return (1.0 - decay_pow(decay, n)) / (1.0 - decay);
}

/// Displacement after n steps without acceleration.
inline Vec2 inertia_travel(Vec2 vel, int n, double decay) { return vel * decay_sum(decay, n); }
/// Position after n steps without acceleration.
inline Vec2 inertia_point(Vec2 pos, Vec2 vel, int n, double decay) { return pos + inertia_travel(vel, n, decay); }
/// Where an object stops if nothing accelerates it again.
inline Vec2 inertia_final_point(Vec2 pos, Vec2 vel, double decay) {
  return decay < 1.0 ? pos + vel / (1.0 - decay) : pos;
}
/// Velocity after n steps without acceleration.
inline Vec2 inertia_velocity(Vec2 vel, int n, double decay) { return vel * decay_pow(decay, n); }

/// Distance covered in n steps by a ball whose first speed (the speed it moves with in the first
/// step after the kick) is first_speed.
inline double ball_travel_distance(double first_speed, int n, double decay) {
  return first_speed * decay_sum(decay, n);
}

/// Smallest number of steps after which a ball kicked with first_speed has covered dist;
/// -1 if it stops before (or first_speed <= 0 and dist > 0).
FULLBACK_SDK_API int ball_steps_to_travel(double first_speed, double dist, double decay);

/// First speed needed to cover dist in exactly n steps (n >= 1).
inline double first_speed_for_distance(double dist, int n, double decay) {
  const double s = decay_sum(decay, n);
  return s > 0.0 ? dist / s : 0.0;
}

/// First speed such that the ball still moves at end_speed when it has covered dist: a ball
/// loses (1 − decay) of each metre it rolls, v_end = v_first − dist·(1 − decay) (exact when the
/// distance is a whole number of steps; the speed when passing dist otherwise).
inline double first_speed_for_end_speed(double dist, double end_speed, double decay) {
  return end_speed + dist * (1.0 - decay);
}

/// Clips v to max_len (keeps direction).
inline Vec2 clip_length(Vec2 v, double max_len) {
  const double l2 = v.length2();
  return l2 > max_len * max_len ? v * (max_len / std::sqrt(l2)) : v;
}

// ---- kick (§7) ---------------------------------------------------------------------------

/// Effective kick power rate: kick_power_rate · (1 − 0.25·dir_diff/π − 0.25·dist_ball/kickable_margin),
/// with ball_rel the ball's position relative to the kicker rotated into the body frame
/// (x forward). 0 when the ball is not kickable.
FULLBACK_SDK_API double kick_power_rate(const ServerParams& sp, const PlayerType& type, Vec2 ball_rel_body);
/// Same from centre distance and the ball's direction relative to the body (degrees).
FULLBACK_SDK_API double kick_power_rate(const ServerParams& sp, const PlayerType& type, double ball_dist, double dir_diff_deg);
/// Largest acceleration one kick can give: min(maxpower · rate, ball_accel_max).
FULLBACK_SDK_API double max_kick_accel(const ServerParams& sp, double rate);
/// Ball velocity after one step when a kick adds accel to a ball moving with vel (accel clipped to
/// ball_accel_max, speed to ball_speed_max, as the server's step does).
FULLBACK_SDK_API Vec2 ball_velocity_after_kick(const ServerParams& sp, Vec2 vel, Vec2 accel);
/// Largest speed reachable along unit direction dir from velocity vel with an extra acceleration
/// of at most max_accel (capped at speed_max); 0 if the direction is out of reach.
FULLBACK_SDK_API double max_speed_along(Vec2 vel, Vec2 dir_unit, double max_accel, double speed_max);

// ---- dash (§4) and speed ----------------------------------------------------------------

/// Direction rate of a dash at dir_deg relative to the body (1 ahead, side_dash_rate at ±90,
/// back_dash_rate behind; interpolated linearly in between).
FULLBACK_SDK_API double dash_dir_rate(const ServerParams& sp, double dir_deg);
/// Dash direction as the server rounds it (dash_angle_step, clipped to [min,max]_dash_angle).
FULLBACK_SDK_API double round_dash_dir(const ServerParams& sp, double dir_deg);
/// Acceleration of a symmetric (dash power dir) with the given effort; power clipped to
/// [min_dash_power, max_dash_power], dir rounded like the server. Stamina cap not applied.
FULLBACK_SDK_API Vec2 dash_accel(const ServerParams& sp, const PlayerType& type, double body_deg,
                                 double power, double dir_deg, double effort);
/// Stamina a symmetric dash of this power charges (power for P >= 0, 2·|P| for P < 0).
inline double dash_stamina_cost(double power) { return power < 0.0 ? -2.0 * power : power; }
/// Velocity after the step of a dash that adds accel (accel clipped to player_accel_max, speed to
/// type.player_speed_max). vel is the current (post-decay) velocity.
FULLBACK_SDK_API Vec2 player_velocity_after_accel(const ServerParams& sp, const PlayerType& type, Vec2 vel, Vec2 accel);
/// Dash power that keeps stamina above the effort/recovery decay threshold next cycle
/// (never below what one cycle recovers, so a tired player still walks).
FULLBACK_SDK_API double stamina_safe_dash_power(const ServerParams& sp, const PlayerType& type, double wanted_power,
                                                double stamina, double recovery);

// ---- turn (§5.1) --------------------------------------------------------------------------

/// Actual body rotation (degrees) of (turn moment) at speed: moment / (1 + inertia_moment·speed).
FULLBACK_SDK_API double turn_angle_for_moment(const ServerParams& sp, const PlayerType& type, double moment, double speed);
/// Moment to send for a rotation of angle_deg at speed, clipped to [minmoment, maxmoment].
FULLBACK_SDK_API double turn_moment_for_angle(const ServerParams& sp, const PlayerType& type, double angle_deg, double speed);
/// Largest rotation one turn gives at speed.
FULLBACK_SDK_API double max_turn_angle(const ServerParams& sp, const PlayerType& type, double speed);
/// Number of turn commands needed to rotate by |angle_deg| starting at speed (speed decays by
/// player_decay after each turn step).
FULLBACK_SDK_API int turn_steps_needed(const ServerParams& sp, const PlayerType& type, double angle_deg, double speed);

// ---- tackle (§8.1) and catch (§9) ----------------------------------------------------------

/// Tackle failure probability (may exceed 1) for the ball at ball_rel_body (x forward).
/// foul: the tackle is a foul tackle on a player that can kick the ball (foul_exponent).
FULLBACK_SDK_API double tackle_fail_probability(const ServerParams& sp, Vec2 ball_rel_body, bool foul = false);
/// 1 − fail probability, clipped to [0, 1].
FULLBACK_SDK_API double tackle_success_probability(const ServerParams& sp, Vec2 ball_rel_body, bool foul = false);
/// Ball acceleration of a successful tackle at dir_deg relative to the body (§8.2, noise-free).
FULLBACK_SDK_API Vec2 tackle_accel(const ServerParams& sp, double body_deg, Vec2 ball_rel_body, double dir_deg);

/// Catch success probability with (catch dir_deg) for the ball at ball_rel_body.
FULLBACK_SDK_API double catch_probability(const ServerParams& sp, const PlayerType& type, Vec2 ball_rel_body, double dir_deg);
/// Catch direction (relative to the body) that gives the best probability for ball_rel_body
/// (straight at the ball when that is as good).
FULLBACK_SDK_API double best_catch_dir(const ServerParams& sp, const PlayerType& type, Vec2 ball_rel_body);
/// True if some catch direction gives a probability >= min_probability.
FULLBACK_SDK_API bool catchable(const ServerParams& sp, const PlayerType& type, Vec2 ball_rel_body,
                                double min_probability = 1.0);
/// Distance within which a catch straight at the ball succeeds with catch_probability.
FULLBACK_SDK_API double reliable_catch_dist(const ServerParams& sp, const PlayerType& type);

/// Position relative to a player at pos with body direction body_deg, rotated into the body frame.
inline Vec2 to_body_frame(Vec2 point, Vec2 pos, double body_deg) { return (point - pos).rotated_deg(-body_deg); }

}  // namespace fullback::skills

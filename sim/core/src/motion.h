#pragma once
// Per-step motion of one movable object (docs/physics.md §3): acceleration, noise, wind, goal posts,
// decay. Private to the library.
#include <algorithm>
#include <cmath>

#include <fullback/sdk/geom/angle.h>
#include <fullback/sdk/geom/vector2.h>
#include <fullback/sim/sim_context.h>

namespace fullback::sim::detail {

struct MotionModel {
  double accel_max;
  double speed_max;
  double rand;
  double decay;
  double weight;
  double size;
};

/// Moves one object by one step. Returns true if it hit a goal post.
bool move_object(SimContext& ctx, Vec2& pos, Vec2& vel, Vec2& accel, const MotionModel& m);

MotionModel ball_model(const SimContext& ctx);
MotionModel player_model(const SimContext& ctx, const Player& p);

/// Movement noise factor of a player: player_rand (× prand_factor with team_actuator_noise).
double player_rand(const SimContext& ctx, const Player& p);
/// Kick noise of a player: type kick_rand (× kick_rand_factor with team_actuator_noise).
double kick_rand(const SimContext& ctx, const Player& p);

// Vector helpers with rcssserver's arithmetic (sqrt of the squares, normalise by max(r, EPS)),
// cheaper than std::hypot and closer to the server's rounding.
inline double len(Vec2 v) { return std::sqrt(v.x * v.x + v.y * v.y); }
inline double dist(Vec2 a, Vec2 b) { return len(a - b); }
inline Vec2 with_len(Vec2 v, double l) { return v * (l / std::max(len(v), 1.0e-10)); }

inline Vec2 polar_rad(double r, double a) { return {r * std::cos(a), r * std::sin(a)}; }
inline double dir_rad(Vec2 v) { return (v.x == 0.0 && v.y == 0.0) ? 0.0 : std::atan2(v.y, v.x); }
/// Rotates v by -a (into a frame whose x axis points at angle a).
inline Vec2 rotate_rad(Vec2 v, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {v.x * c - v.y * s, v.x * s + v.y * c};
}

}  // namespace fullback::sim::detail

#pragma once
// Infinite line through two points (own-team frame, metres).
#include <cmath>
#include <optional>

#include <fullback/sdk/geom/vector2.h>

namespace fullback {

struct Line2 {
  Vec2 origin;
  Vec2 dir{1.0, 0.0};  ///< unit direction

  Line2() = default;
  Line2(Vec2 o, Vec2 d) : origin(o), dir(d.normalized()) {}
  static Line2 through(Vec2 a, Vec2 b) { return {a, b - a}; }
  static Line2 from_angle(Vec2 o, double deg) { return {o, Vec2::polar(1.0, deg)}; }

  /// Signed distance: positive on the left of `dir` (counter-clockwise side).
  double signed_dist(Vec2 p) const { return dir.cross(p - origin); }
  double dist(Vec2 p) const { return std::fabs(signed_dist(p)); }
  /// Closest point on the line to p.
  Vec2 projection(Vec2 p) const { return origin + dir * dir.dot(p - origin); }
  /// Intersection with another line; nullopt when (nearly) parallel.
  std::optional<Vec2> intersection(const Line2& o) const {
    const double den = dir.cross(o.dir);
    if (std::fabs(den) < 1e-12) return std::nullopt;
    const double t = (o.origin - origin).cross(o.dir) / den;
    return origin + dir * t;
  }
};

}  // namespace fullback

#pragma once
// Line segment between two points.
#include <algorithm>
#include <optional>

#include <fullback/sdk/geom/line.h>

namespace fullback {

struct Segment2 {
  Vec2 a;
  Vec2 b;

  double length() const { return a.dist(b); }
  Line2 line() const { return Line2::through(a, b); }
  /// Closest point of the segment to p.
  Vec2 closest_point(Vec2 p) const {
    const Vec2 d = b - a;
    const double l2 = d.length2();
    if (l2 <= 0.0) return a;
    const double t = std::clamp((p - a).dot(d) / l2, 0.0, 1.0);
    return a + d * t;
  }
  double dist(Vec2 p) const { return p.dist(closest_point(p)); }
  /// Intersection point with another segment; nullopt when they do not cross.
  std::optional<Vec2> intersection(const Segment2& o) const {
    const Vec2 r = b - a, s = o.b - o.a;
    const double den = r.cross(s);
    if (std::fabs(den) < 1e-12) return std::nullopt;
    const double t = (o.a - a).cross(s) / den;
    const double u = (o.a - a).cross(r) / den;
    if (t < 0.0 || t > 1.0 || u < 0.0 || u > 1.0) return std::nullopt;
    return a + r * t;
  }
};

}  // namespace fullback

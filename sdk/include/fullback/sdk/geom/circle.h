#pragma once
// Circle, with the line intersection a kick or intercept check needs.
#include <cmath>
#include <optional>
#include <utility>

#include <fullback/sdk/geom/line.h>

namespace fullback {

struct Circle2 {
  Vec2 center;
  double radius = 0.0;

  bool contains(Vec2 p) const { return center.dist2(p) <= radius * radius; }
  /// Points where a line crosses the circle (first along the line direction first);
  /// nullopt when it misses. A tangent gives the same point twice.
  std::optional<std::pair<Vec2, Vec2>> intersection(const Line2& l) const {
    const Vec2 f = l.origin - center;
    const double b = f.dot(l.dir);
    const double c = f.length2() - radius * radius;
    const double disc = b * b - c;
    if (disc < 0.0) return std::nullopt;
    const double s = std::sqrt(disc);
    return std::pair{l.origin + l.dir * (-b - s), l.origin + l.dir * (-b + s)};
  }
};

}  // namespace fullback

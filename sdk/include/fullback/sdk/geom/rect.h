#pragma once
// Axis-aligned rectangle (the pitch, a penalty area, a zone of a formation).
#include <algorithm>

#include <fullback/sdk/geom/vector2.h>

namespace fullback {

struct Rect2 {
  Vec2 min;  ///< smallest x and y
  Vec2 max;  ///< largest x and y

  static Rect2 from_center(Vec2 c, double length, double width) {
    return {{c.x - length / 2.0, c.y - width / 2.0}, {c.x + length / 2.0, c.y + width / 2.0}};
  }
  double length() const { return max.x - min.x; }
  double width() const { return max.y - min.y; }
  Vec2 center() const { return (min + max) * 0.5; }
  bool contains(Vec2 p) const { return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y; }
  /// The nearest point inside the rectangle.
  Vec2 clamp(Vec2 p) const { return {std::clamp(p.x, min.x, max.x), std::clamp(p.y, min.y, max.y)}; }
};

/// Pitch dimensions of rcssserver (own-team frame, centre at the origin).
inline constexpr double kPitchHalfLength = 52.5;
inline constexpr double kPitchHalfWidth = 34.0;
inline constexpr double kPenaltyAreaLength = 16.5;
inline constexpr double kPenaltyAreaHalfWidth = 20.16;
inline Rect2 pitch_rect() { return {{-kPitchHalfLength, -kPitchHalfWidth}, {kPitchHalfLength, kPitchHalfWidth}}; }

}  // namespace fullback

#pragma once
// Annular sector: the area between two radii and two directions around a centre
// (a view cone, a pass lane seen from the kicker).
#include <fullback/sdk/geom/angle.h>
#include <fullback/sdk/geom/vector2.h>

namespace fullback {

struct Sector2 {
  Vec2 center;
  double min_radius = 0.0;
  double max_radius = 0.0;
  double start_deg = 0.0;  ///< first direction; the sector runs counter-clockwise from it...
  double width_deg = 0.0;  ///< ...over this many degrees, in [0, 360]

  /// Sector centred on `dir_deg`, `width` degrees wide.
  static Sector2 around(Vec2 c, double r_min, double r_max, double dir_deg, double width) {
    return {c, r_min, r_max, dir_deg - width / 2.0, width};
  }
  bool contains(Vec2 p) const {
    const double d2 = center.dist2(p);
    if (d2 < min_radius * min_radius || d2 > max_radius * max_radius) return false;
    double rel = normalize_deg((p - center).dir_deg() - start_deg);
    if (rel < 0.0) rel += 360.0;
    return rel <= width_deg;
  }
};

}  // namespace fullback

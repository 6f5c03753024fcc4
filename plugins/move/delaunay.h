#pragma once
// Delaunay triangulation of a small point set (formation samples), built once at load time by
// Bowyer-Watson insertion, and barycentric point location over its triangles.
#include <array>
#include <span>
#include <vector>

#include <fullback/sdk/geom/vector2.h>

namespace fullback::formation {

struct Triangle {
  std::array<int, 3> v{};  ///< indices into the point set, counter-clockwise
};

/// Barycentric weights of p in (a, b, c); they sum to 1 and are all >= 0 inside.
std::array<double, 3> barycentric(Vec2 p, Vec2 a, Vec2 b, Vec2 c);

class Triangulation {
 public:
  Triangulation() = default;
  /// Triangulates `points` (duplicates must be removed by the caller). Fewer than three points,
  /// or all collinear, give no triangles.
  explicit Triangulation(std::span<const Vec2> points);

  const std::vector<Triangle>& triangles() const { return tris_; }
  /// Index of the triangle containing p (edges included), or -1. Linear scan: sample counts are small.
  int locate(Vec2 p, std::array<double, 3>* weights = nullptr) const;
  /// Index of the point nearest to p (-1 when empty).
  int nearest(Vec2 p) const;

 private:
  std::vector<Vec2> pts_;
  std::vector<Triangle> tris_;
};

}  // namespace fullback::formation

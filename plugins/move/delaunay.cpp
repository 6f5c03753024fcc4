#include "delaunay.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fullback::formation {

std::array<double, 3> barycentric(Vec2 p, Vec2 a, Vec2 b, Vec2 c) {
  const double area = (b - a).cross(c - a);
  if (std::fabs(area) < 1e-12) return {-1, -1, -1};
  const double wa = (b - p).cross(c - p) / area;
  const double wb = (c - p).cross(a - p) / area;
  return {wa, wb, 1.0 - wa - wb};
}

namespace {

struct Work {
  std::array<int, 3> v;
  Vec2 centre;
  double r2;
};

Work make(const std::vector<Vec2>& p, int a, int b, int c) {
  if ((p[b] - p[a]).cross(p[c] - p[a]) < 0) std::swap(b, c);  // keep counter-clockwise
  const Vec2 A = p[a], B = p[b], C = p[c];
  const double d = 2.0 * (A.x * (B.y - C.y) + B.x * (C.y - A.y) + C.x * (A.y - B.y));
  Work w{{a, b, c}, {}, std::numeric_limits<double>::infinity()};
  if (std::fabs(d) < 1e-12) return w;  // degenerate: never "contains" anything useful
  const double a2 = A.length2(), b2 = B.length2(), c2 = C.length2();
  w.centre = {(a2 * (B.y - C.y) + b2 * (C.y - A.y) + c2 * (A.y - B.y)) / d,
              (a2 * (C.x - B.x) + b2 * (A.x - C.x) + c2 * (B.x - A.x)) / d};
  w.r2 = w.centre.dist2(A);
  return w;
}

}  // namespace

Triangulation::Triangulation(std::span<const Vec2> points) : pts_(points.begin(), points.end()) {
  const int n = static_cast<int>(pts_.size());
  if (n < 3) return;
  // Super triangle far around the points; its vertices are n, n+1, n+2.
  double lo_x = pts_[0].x, hi_x = lo_x, lo_y = pts_[0].y, hi_y = lo_y;
  for (const Vec2& q : pts_) {
    lo_x = std::min(lo_x, q.x); hi_x = std::max(hi_x, q.x);
    lo_y = std::min(lo_y, q.y); hi_y = std::max(hi_y, q.y);
  }
  const double span = std::max({hi_x - lo_x, hi_y - lo_y, 1.0}) * 100.0;
  const Vec2 mid{(lo_x + hi_x) / 2, (lo_y + hi_y) / 2};
  std::vector<Vec2> p = pts_;
  p.push_back(mid + Vec2{-span, -span});
  p.push_back(mid + Vec2{span, -span});
  p.push_back(mid + Vec2{0, span});
  std::vector<Work> tris{make(p, n, n + 1, n + 2)};
  std::vector<std::array<int, 2>> edges;
  for (int i = 0; i < n; ++i) {
    edges.clear();
    std::vector<Work> keep;
    keep.reserve(tris.size() + 4);
    for (const Work& t : tris) {
      if (p[i].dist2(t.centre) <= t.r2 * (1.0 + 1e-12)) {
        for (int e = 0; e < 3; ++e) edges.push_back({t.v[e], t.v[(e + 1) % 3]});
      } else {
        keep.push_back(t);
      }
    }
    // The hole's boundary: edges that belong to exactly one removed triangle.
    for (std::size_t a = 0; a < edges.size(); ++a) {
      bool shared = false;
      for (std::size_t b = 0; b < edges.size() && !shared; ++b)
        shared = a != b && edges[a][0] == edges[b][1] && edges[a][1] == edges[b][0];
      if (!shared) keep.push_back(make(p, edges[a][0], edges[a][1], i));
    }
    tris = std::move(keep);
  }
  for (const Work& t : tris) {
    if (t.v[0] >= n || t.v[1] >= n || t.v[2] >= n) continue;
    if (std::fabs((p[t.v[1]] - p[t.v[0]]).cross(p[t.v[2]] - p[t.v[0]])) < 1e-9) continue;
    tris_.push_back(Triangle{t.v});
  }
}

int Triangulation::locate(Vec2 p, std::array<double, 3>* weights) const {
  constexpr double kEps = -1e-9;
  for (std::size_t i = 0; i < tris_.size(); ++i) {
    const auto& v = tris_[i].v;
    const auto w = barycentric(p, pts_[v[0]], pts_[v[1]], pts_[v[2]]);
    if (w[0] >= kEps && w[1] >= kEps && w[2] >= kEps) {
      if (weights) *weights = w;
      return static_cast<int>(i);
    }
  }
  return -1;
}

int Triangulation::nearest(Vec2 p) const {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < pts_.size(); ++i) {
    const double d = pts_[i].dist2(p);
    if (d < best_d) { best_d = d; best = static_cast<int>(i); }
  }
  return best;
}

}  // namespace fullback::formation

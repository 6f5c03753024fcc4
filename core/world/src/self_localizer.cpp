#include <fullback/world/self_localizer.h>

#include <array>
#include <cmath>

#include <fullback/sdk/geom/angle.h>
#include <fullback/world/distance_interval.h>
#include <fullback/world/landmarks.h>

namespace fullback::world {
namespace {

constexpr double kDirSigmaDeg = 0.5 / 1.7320508;  // uniform rounding error of +-0.5 deg
constexpr double kDirSigmaRad = kDirSigmaDeg * kDeg2Rad;
constexpr int kMaxFaceCandidates = 8;

struct Mark {
  Vec2 pos;         // own-team frame
  double dist;      // interval centre
  double dist_sigma;
  double dir_deg;   // relative to head
};

struct LineMark {
  bool vertical;
  double value;     // own-team frame coordinate of the line
  double normal;    // own-team frame outward normal
  double a_deg;     // measured angle between the head and the normal
};

struct Problem {
  std::array<Mark, 64> marks{};
  int mark_count = 0;
  std::array<LineMark, 4> lines{};
  int line_count = 0;
};

// Normal from the player towards the line: the outward normal when the player is inside.
double line_normal_from(const LineMark& l, Vec2 p) {
  const double coord = l.vertical ? p.x : p.y;
  const bool outward_positive = std::fabs(normalize_deg(l.normal)) < 1.0 || std::fabs(normalize_deg(l.normal - 90.0)) < 1.0;
  const bool inside = outward_positive ? coord < l.value : coord > l.value;
  return inside ? l.normal : l.normal + 180.0;
}

struct Solve {
  Vec2 pos;
  double face = 0;
  double cost = 0;
  double h[3][3] = {};
};

// Gauss-Newton from (pos, face); returns the final state, cost and normal matrix.
Solve gauss_newton(const Problem& pb, Vec2 pos, double face, const SelfPrior* prior, int iters) {
  Solve s;
  s.pos = pos;
  s.face = face;
  for (int it = 0; it <= iters; ++it) {
    double h[3][3] = {};
    double g[3] = {};
    double cost = 0;
    auto add = [&](double r, double j0, double j1, double j2, double sigma) {
      const double w = 1.0 / (sigma * sigma);
      const double j[3] = {j0, j1, j2};
      for (int a = 0; a < 3; ++a) {
        g[a] += w * j[a] * r;
        for (int b = 0; b < 3; ++b) h[a][b] += w * j[a] * j[b];
      }
      cost += w * r * r;
    };
    for (int i = 0; i < pb.mark_count; ++i) {
      const Mark& m = pb.marks[static_cast<std::size_t>(i)];
      const Vec2 d = m.pos - s.pos;
      const double r2 = std::max(d.length2(), 1e-6);
      const double r = std::sqrt(r2);
      // distance residual: predicted - measured
      add(r - m.dist, -d.x / r, -d.y / r, 0.0, m.dist_sigma);
      // direction residual (radians)
      const double pred = std::atan2(d.y, d.x) - s.face * kDeg2Rad;
      const double res = normalize_rad(pred - m.dir_deg * kDeg2Rad);
      add(res, d.y / r2, -d.x / r2, -1.0, kDirSigmaRad);
    }
    for (int i = 0; i < pb.line_count; ++i) {
      const LineMark& l = pb.lines[static_cast<std::size_t>(i)];
      const double a_pred = normalize_deg(line_normal_from(l, s.pos) - s.face);
      add(normalize_deg(a_pred - l.a_deg) * kDeg2Rad, 0.0, 0.0, -1.0, kDirSigmaRad);
    }
    if (prior != nullptr) {
      if (prior->has_pos) {
        const double sp = std::sqrt(prior->pos_var);
        add(s.pos.x - prior->pos.x, 1.0, 0.0, 0.0, sp);
        add(s.pos.y - prior->pos.y, 0.0, 1.0, 0.0, sp);
      }
      if (prior->has_face) {
        add(normalize_deg(s.face - prior->face) * kDeg2Rad, 0.0, 0.0, 1.0, std::sqrt(prior->face_var) * kDeg2Rad);
      }
    }
    s.cost = cost;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) s.h[a][b] = h[a][b];
    if (it == iters) break;
    // Solve h * dx = -g (3x3, Cramer with a small damping for degenerate geometry).
    double m[3][3];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) m[a][b] = h[a][b] + (a == b ? 1e-9 + 1e-6 * h[a][a] : 0.0);
    const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                       m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    if (!(std::fabs(det) > 1e-300)) break;
    double inv[3][3];
    inv[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) / det;
    inv[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / det;
    inv[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det;
    inv[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) / det;
    inv[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / det;
    inv[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det;
    inv[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) / det;
    inv[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / det;
    inv[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det;
    double dx[3];
    for (int a = 0; a < 3; ++a) dx[a] = -(inv[a][0] * g[0] + inv[a][1] * g[1] + inv[a][2] * g[2]);
    s.pos.x += dx[0];
    s.pos.y += dx[1];
    s.face = normalize_deg(s.face + dx[2] * kRad2Deg);
    if (std::fabs(dx[0]) + std::fabs(dx[1]) < 1e-6 && std::fabs(dx[2]) < 1e-8) {
      it = iters - 1;  // converged: one more pass to refresh cost and normal matrix
    }
  }
  return s;
}

// Position for a given face: weighted mean of every landmark's back-projection.
Vec2 position_for_face(const Problem& pb, double face) {
  Vec2 sum;
  double wsum = 0;
  for (int i = 0; i < pb.mark_count; ++i) {
    const Mark& m = pb.marks[static_cast<std::size_t>(i)];
    const Vec2 p = m.pos - Vec2::polar(m.dist, face + m.dir_deg);
    const double lateral = m.dist * kDirSigmaRad;
    const double w = 1.0 / (m.dist_sigma * m.dist_sigma + lateral * lateral + 1e-6);
    sum += p * w;
    wsum += w;
  }
  return wsum > 0 ? sum / wsum : Vec2{};
}

void invert_var(const double h[3][3], double& pos_var, double& face_var) {
  const double det = h[0][0] * (h[1][1] * h[2][2] - h[1][2] * h[2][1]) -
                     h[0][1] * (h[1][0] * h[2][2] - h[1][2] * h[2][0]) +
                     h[0][2] * (h[1][0] * h[2][1] - h[1][1] * h[2][0]);
  if (!(std::fabs(det) > 1e-300)) {
    pos_var = 1e6;
    face_var = 1e6;
    return;
  }
  const double c00 = (h[1][1] * h[2][2] - h[1][2] * h[2][1]) / det;
  const double c11 = (h[0][0] * h[2][2] - h[0][2] * h[2][0]) / det;
  const double c22 = (h[0][0] * h[1][1] - h[0][1] * h[1][0]) / det;
  pos_var = 0.5 * (std::fabs(c00) + std::fabs(c11));
  face_var = std::fabs(c22) * kRad2Deg * kRad2Deg;
}

// Face directions worth a Gauss-Newton start.
struct FaceCandidates {
  std::array<double, kMaxFaceCandidates> face{};
  int count = 0;
  void add(double f) {
    if (count < kMaxFaceCandidates) face[static_cast<std::size_t>(count++)] = normalize_deg(f);
  }
};

// The identified far landmarks seen, as marks in our frame.
void add_landmark_marks(const protocol::SeeMessage& see, double sign, double qstep_l, Problem& pb) {
  for (int i = 0; i < see.landmark_count && i < static_cast<int>(see.landmarks.size()); ++i) {
    const protocol::SeenLandmark& l = see.landmarks[static_cast<std::size_t>(i)];
    Vec2 g;
    if (l.close || !landmark_global_position(l.id, g)) continue;
    if (!std::isfinite(l.dist) || !std::isfinite(l.dir) || l.dist <= 0.0) continue;
    const DistanceInterval iv = seen_distance_interval(l.dist, qstep_l);
    Mark& m = pb.marks[static_cast<std::size_t>(pb.mark_count++)];
    m.pos = g * sign;
    m.dist = iv.mid();
    m.dist_sigma = std::max(iv.half_width() / 1.7320508, 0.005);
    m.dir_deg = l.dir;
  }
}

// Line marks, and face candidates from lines (inside / outside the pitch; a direction of 0 is
// ambiguous).
void add_line_marks(const protocol::SeeMessage& see, double sign, double frame_rot, Problem& pb, FaceCandidates& cand) {
  for (int i = 0; i < see.line_count && i < 4; ++i) {
    const protocol::SeenLine& sl = see.lines[static_cast<std::size_t>(i)];
    if (!std::isfinite(sl.dir)) continue;
    const LineGeometry lg = line_geometry(sl.id);
    const double normal = lg.outward_normal_deg + frame_rot;
    const double value = lg.value * sign;
    if (sl.dir == 0.0) {
      cand.add(normal - 90.0);
      cand.add(normal + 90.0);
      continue;
    }
    const double a = sl.dir < 0 ? sl.dir + 90.0 : sl.dir - 90.0;
    LineMark& lm = pb.lines[static_cast<std::size_t>(pb.line_count++)];
    lm.vertical = lg.vertical;
    lm.value = value;
    lm.normal = normal;
    lm.a_deg = a;
    cand.add(normal - a);
    cand.add(normal + 180.0 - a);
  }
}

// Face from the pair of identified landmarks farthest apart (needs no line).
void add_landmark_pair_candidate(const Problem& pb, FaceCandidates& cand) {
  if (pb.mark_count < 2) return;
  int bi = 0, bj = 1;
  double best = -1;
  for (int i = 0; i < pb.mark_count; ++i)
    for (int j = i + 1; j < pb.mark_count; ++j) {
      const double d2 = pb.marks[static_cast<std::size_t>(i)].pos.dist2(pb.marks[static_cast<std::size_t>(j)].pos);
      if (d2 > best) { best = d2; bi = i; bj = j; }
    }
  const Mark& a = pb.marks[static_cast<std::size_t>(bi)];
  const Mark& b = pb.marks[static_cast<std::size_t>(bj)];
  const Vec2 rel = Vec2::polar(b.dist, b.dir_deg) - Vec2::polar(a.dist, a.dir_deg);
  cand.add((b.pos - a.pos).dir_deg() - rel.dir_deg());
}

// Candidates differ by tens of degrees when wrong, so their cost before refinement already
// tells them apart: refine only the best one.
Solve refine_best_candidate(const Problem& pb, const FaceCandidates& cand) {
  int best_c = 0;
  double best_cost = 0;
  Vec2 best_p0;
  for (int c = 0; c < cand.count; ++c) {
    const double f = cand.face[static_cast<std::size_t>(c)];
    const Vec2 p0 = position_for_face(pb, f);
    const double cost = gauss_newton(pb, p0, f, nullptr, 0).cost;
    if (c == 0 || cost < best_cost) {
      best_cost = cost;
      best_c = c;
      best_p0 = p0;
    }
  }
  return gauss_newton(pb, best_p0, cand.face[static_cast<std::size_t>(best_c)], nullptr, 6);
}

// Fuses the prior when it agrees with the sighting (3 sigma), e.g. not after a teleport.
void fuse_prior(const Problem& pb, const Solve& best, const SelfPrior& prior, SelfEstimate& out) {
  if (!prior.has_pos && !prior.has_face) return;
  SelfPrior gated = prior;
  if (gated.has_pos && best.pos.dist2(prior.pos) > 9.0 * 2.0 * (out.pos_var + prior.pos_var) + 1e-4) gated.has_pos = false;
  if (gated.has_face) {
    const double df = normalize_deg(best.face - prior.face);
    if (df * df > 9.0 * (out.face_var + prior.face_var) + 0.25) gated.has_face = false;
  }
  if (!gated.has_pos && !gated.has_face) return;
  const Solve s = gauss_newton(pb, best.pos, best.face, &gated, 3);
  if (!std::isfinite(s.pos.x) || !std::isfinite(s.pos.y) || !std::isfinite(s.face)) return;
  out.pos = s.pos;
  out.face = s.face;
  out.used_prior = true;
  invert_var(s.h, out.pos_var, out.face_var);
}

}  // namespace

SelfEstimate localize_self(const protocol::SeeMessage& see, int side_sign, double qstep_l, const SelfPrior& prior) {
  SelfEstimate out;
  Problem pb;
  const double sign = side_sign < 0 ? -1.0 : 1.0;
  const double frame_rot = side_sign < 0 ? 180.0 : 0.0;
  add_landmark_marks(see, sign, qstep_l, pb);
  FaceCandidates cand;
  add_line_marks(see, sign, frame_rot, pb, cand);
  if (prior.has_face) cand.add(prior.face);
  add_landmark_pair_candidate(pb, cand);
  if (pb.mark_count < 2 || cand.count == 0) return out;

  const Solve best = refine_best_candidate(pb, cand);
  if (!std::isfinite(best.pos.x) || !std::isfinite(best.pos.y) || !std::isfinite(best.face)) return out;
  out.ok = true;
  out.pos = best.pos;
  out.face = best.face;
  out.landmarks_used = pb.mark_count;
  invert_var(best.h, out.pos_var, out.face_var);
  fuse_prior(pb, best, prior, out);
  return out;
}

}  // namespace fullback::world

#include <fullback/world/object_filter.h>

#include <cmath>

#include <Eigen/LU>

#include <fullback/sdk/geom/angle.h>

namespace fullback::world {
namespace {

constexpr double kDirSigmaRad = (0.5 / 1.7320508) * kDeg2Rad;

// Rotation from (radial, tangential) into x/y with the given variances.
Eigen::Matrix2d polar_cov(double dir_deg, double var_r, double var_t) {
  const double c = std::cos(dir_deg * kDeg2Rad), s = std::sin(dir_deg * kDeg2Rad);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  Eigen::Matrix2d d = Eigen::Matrix2d::Zero();
  d(0, 0) = var_r;
  d(1, 1) = var_t;
  return r * d * r.transpose();
}

}  // namespace

Vec2 sighting_position(const PolarSighting& s) { return s.observer + Vec2::polar(s.dist, s.dir_global); }

Vec2 sighting_velocity(const PolarSighting& s) {
  // distchg = reported * Q(raw / d, 0.02); dirchg = Q(deg(v_t / d), 0.1) (docs/protocol.md §6.1.7)
  const double rd = s.reported_dist > 1e-6 ? s.reported_dist : s.dist;
  const double radial = s.dist_change / rd * s.dist;
  const double tangential = s.dir_change * kDeg2Rad * s.dist;
  const Vec2 e = Vec2::polar(1.0, s.dir_global);
  const Vec2 n{-e.y, e.x};
  return s.observer_vel + e * radial + n * tangential;
}

void ObjectFilter::reset(Vec2 pos, double pos_var, Vec2 vel, double vel_var) {
  x_ << pos.x, pos.y, vel.x, vel.y;
  p_.setZero();
  p_(0, 0) = p_(1, 1) = pos_var;
  p_(2, 2) = p_(3, 3) = vel_var;
  initialized_ = true;
}

void ObjectFilter::predict(double decay, double rand, double accel_sigma, double persistence) {
  if (!initialized_) return;
  // Pre-decay velocity of this step: v * g; after the step: v * g * decay.
  const double g = (1.0 - persistence) + persistence / std::max(decay, 1e-3);
  Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
  f(0, 2) = g;
  f(1, 3) = g;
  f(2, 2) = g * decay;
  f(3, 3) = g * decay;
  // Noise enters the velocity before the move: p += n, v += decay * n.
  const double speed = std::hypot(x_(2), x_(3)) / std::max(decay, 1e-3);
  const double rr = rand * speed;
  const double q = rr * rr / 4.0 + accel_sigma * accel_sigma;
  Eigen::Matrix4d qm = Eigen::Matrix4d::Zero();
  for (int a = 0; a < 2; ++a) {
    qm(a, a) = q;
    qm(a, a + 2) = qm(a + 2, a) = decay * q;
    qm(a + 2, a + 2) = decay * decay * q;
  }
  x_ = f * x_;
  p_ = f * p_ * f.transpose() + qm;
}

void ObjectFilter::inflate(double pos_var, double vel_var) {
  p_(0, 0) += pos_var;
  p_(1, 1) += pos_var;
  p_(2, 2) += vel_var;
  p_(3, 3) += vel_var;
}

void ObjectFilter::clamp_speed(double max_speed) {
  const double v = std::hypot(x_(2), x_(3));
  if (v > max_speed && v > 0) {
    x_(2) *= max_speed / v;
    x_(3) *= max_speed / v;
  }
}

double ObjectFilter::position_mahalanobis(Vec2 pos, double extra_var) const {
  Eigen::Matrix2d s = p_.topLeftCorner<2, 2>();
  s(0, 0) += extra_var;
  s(1, 1) += extra_var;
  const Eigen::Vector2d d(pos.x - x_(0), pos.y - x_(1));
  return d.dot(s.inverse() * d);
}

void ObjectFilter::stop() {
  x_(2) = x_(3) = 0.0;
  p_.topRightCorner<2, 2>().setZero();
  p_.bottomLeftCorner<2, 2>().setZero();
  p_(2, 3) = p_(3, 2) = 0.0;
  p_(2, 2) = p_(3, 3) = 1e-6;
}

void ObjectFilter::update_velocity(Vec2 vel, double var) {
  if (!initialized_) return;
  Eigen::Matrix<double, 2, 4> h = Eigen::Matrix<double, 2, 4>::Zero();
  h(0, 2) = h(1, 3) = 1.0;
  const Eigen::Matrix2d r = Eigen::Matrix2d::Identity() * var;
  const Eigen::Vector2d y(vel.x - x_(2), vel.y - x_(3));
  const Eigen::Matrix2d s = h * p_ * h.transpose() + r;
  const Eigen::Matrix<double, 4, 2> k = p_ * h.transpose() * s.inverse();
  x_ += k * y;
  p_ = (Eigen::Matrix4d::Identity() - k * h) * p_;
}

bool ObjectFilter::update_cartesian(Vec2 pos, double pos_var, Vec2 vel, double vel_var, double gate_chi2) {
  const bool with_vel = vel_var > 0;
  if (!initialized_) {
    reset(pos, pos_var, with_vel ? vel : Vec2{}, with_vel ? vel_var : 4.0);
    return true;
  }
  const Eigen::Vector2d d(pos.x - x_(0), pos.y - x_(1));
  Eigen::Matrix2d sp = p_.topLeftCorner<2, 2>();
  sp(0, 0) += pos_var;
  sp(1, 1) += pos_var;
  bool consistent = d.dot(sp.inverse() * d) <= gate_chi2;
  if (with_vel) {
    const Eigen::Vector2d dv(vel.x - x_(2), vel.y - x_(3));
    Eigen::Matrix2d sv = p_.bottomRightCorner<2, 2>();
    sv(0, 0) += vel_var;
    sv(1, 1) += vel_var;
    if (dv.dot(sv.inverse() * dv) > gate_chi2) consistent = false;
  }
  if (!consistent) {
    reset(pos, pos_var, with_vel ? vel : this->vel(), with_vel ? vel_var : 4.0);
    return false;
  }
  if (with_vel) {
    Eigen::Matrix4d r = Eigen::Matrix4d::Zero();
    r(0, 0) = r(1, 1) = pos_var;
    r(2, 2) = r(3, 3) = vel_var;
    const Eigen::Vector4d y(pos.x - x_(0), pos.y - x_(1), vel.x - x_(2), vel.y - x_(3));
    const Eigen::Matrix4d k = p_ * (p_ + r).inverse();
    x_ += k * y;
    p_ = (Eigen::Matrix4d::Identity() - k) * p_;
  } else {
    Eigen::Matrix<double, 2, 4> h = Eigen::Matrix<double, 2, 4>::Zero();
    h(0, 0) = h(1, 1) = 1.0;
    const Eigen::Matrix<double, 4, 2> k = p_ * h.transpose() * sp.inverse();
    x_ += k * d;
    p_ = (Eigen::Matrix4d::Identity() - k * h) * p_;
  }
  p_ = 0.5 * (p_ + p_.transpose());
  return true;
}

bool ObjectFilter::update(const PolarSighting& s, double gate_chi2) {
  const Vec2 zp = sighting_position(s);
  // Position noise: distance interval along the line of sight, direction rounding across it,
  // plus the observer's own uncertainty (position, and face rotated over the distance).
  const double face_sd = std::sqrt(s.observer_face_var) * kDeg2Rad;
  const double var_r = s.dist_sigma * s.dist_sigma + s.observer_pos_var;
  const double lat = s.dist * kDirSigmaRad;
  const double var_t = lat * lat + s.dist * s.dist * face_sd * face_sd + s.observer_pos_var;
  const Eigen::Matrix2d rp = polar_cov(s.dir_global, var_r, var_t);

  Vec2 zv;
  Eigen::Matrix2d rv = Eigen::Matrix2d::Zero();
  if (s.has_change) {
    zv = sighting_velocity(s);
    const double sr = 0.01 * s.dist / 1.7320508 + 0.003;       // Q(., 0.02) relative step
    const double st = 0.05 * kDeg2Rad * s.dist / 1.7320508 + 0.003;
    rv = polar_cov(s.dir_global, sr * sr, st * st);
  }
  if (!initialized_) {
    reset(zp, 0, s.has_change ? zv : Vec2{}, 0);
    p_.topLeftCorner<2, 2>() = rp;
    if (s.has_change) p_.bottomRightCorner<2, 2>() = rv;
    else p_(2, 2) = p_(3, 3) = 4.0;
    return true;
  }
  bool consistent = true;
  {
    const Eigen::Vector2d d(zp.x - x_(0), zp.y - x_(1));
    const Eigen::Matrix2d sp = p_.topLeftCorner<2, 2>() + rp;
    if (d.dot(sp.inverse() * d) > gate_chi2) consistent = false;
    if (s.has_change) {
      const Eigen::Vector2d dv(zv.x - x_(2), zv.y - x_(3));
      const Eigen::Matrix2d sv = p_.bottomRightCorner<2, 2>() + rv;
      if (dv.dot(sv.inverse() * dv) > gate_chi2) consistent = false;
    }
  }
  if (!consistent) {
    // Something the model does not know happened: start over from this sighting, keeping the
    // old velocity only as a weak guess.
    const Vec2 old_vel = vel();
    reset(zp, 0, s.has_change ? zv : old_vel, 0);
    p_.topLeftCorner<2, 2>() = rp;
    if (s.has_change) p_.bottomRightCorner<2, 2>() = rv;
    else p_(2, 2) = p_(3, 3) = 4.0;
    return false;
  }
  if (s.has_change) {
    Eigen::Matrix4d r = Eigen::Matrix4d::Zero();
    r.topLeftCorner<2, 2>() = rp;
    r.bottomRightCorner<2, 2>() = rv;
    const Eigen::Vector4d y(zp.x - x_(0), zp.y - x_(1), zv.x - x_(2), zv.y - x_(3));
    const Eigen::Matrix4d sm = p_ + r;
    const Eigen::Matrix4d k = p_ * sm.inverse();
    x_ += k * y;
    p_ = (Eigen::Matrix4d::Identity() - k) * p_;
  } else {
    Eigen::Matrix<double, 2, 4> h = Eigen::Matrix<double, 2, 4>::Zero();
    h(0, 0) = h(1, 1) = 1.0;
    const Eigen::Vector2d y(zp.x - x_(0), zp.y - x_(1));
    const Eigen::Matrix2d sm = h * p_ * h.transpose() + rp;
    const Eigen::Matrix<double, 4, 2> k = p_ * h.transpose() * sm.inverse();
    x_ += k * y;
    p_ = (Eigen::Matrix4d::Identity() - k * h) * p_;
  }
  p_ = 0.5 * (p_ + p_.transpose());
  return true;
}

}  // namespace fullback::world

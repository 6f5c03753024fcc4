#pragma once
// Constant-velocity Kalman filter for a ball or player seen in polar form. The server's motion
// step is p += v; v *= decay (velocity as reported, i.e. after the decay), with noise added
// before the move. Sightings give an anisotropic position measurement (coarse along the line
// of sight from the distance quantisation, fine across it from the 1-degree direction) and,
// when distchg/dirchg are present, a velocity measurement of the same shape.
#include <Eigen/Core>

#include <fullback/sdk/geom/vector2.h>

namespace fullback::world {

/// One polar sighting already turned into the own-team frame.
struct PolarSighting {
  Vec2 observer;            ///< observer position
  Vec2 observer_vel;
  double observer_pos_var = 0;  ///< per-axis
  double observer_face_var = 0; ///< deg^2
  double dir_global = 0;    ///< face + seen dir, degrees
  double dist = 0;          ///< interval centre
  double dist_sigma = 0;    ///< radial sigma of the distance interval
  bool has_change = false;
  double dist_change = 0;   ///< raw distchg as reported
  double reported_dist = 0; ///< the reported distance the distchg was scaled with
  double dir_change = 0;    ///< degrees / cycle
};

class ObjectFilter {
 public:
  void reset(Vec2 pos, double pos_var, Vec2 vel, double vel_var);
  bool initialized() const { return initialized_; }

  /// One server step without observation. `accel_sigma` models unknown accelerations
  /// (kicks, dashes) per axis; `rand` is the movement noise rate (ball_rand / player_rand).
  /// `persistence` in [0, 1] is the expected share of the speed lost to the decay that is
  /// regained by acceleration: 0 for a free ball, near 1 for a player who keeps dashing
  /// (a running player moves v / decay per step, not v).
  void predict(double decay, double rand, double accel_sigma, double persistence = 0.0);

  /// Measurement update; returns false when the sighting was so far from the prediction that
  /// the filter was re-initialised from it (a kick, a teleport or a wrong match).
  bool update(const PolarSighting& s, double gate_chi2 = 25.0);

  /// Update from a position (and, with `vel_var` > 0, a velocity) measured in x/y with the given
  /// per-axis variances, e.g. a teammate's report. Returns false when the measurement was so far
  /// from the estimate that the filter was re-initialised from it.
  bool update_cartesian(Vec2 pos, double pos_var, Vec2 vel, double vel_var, double gate_chi2 = 9.0);

  /// Velocity-only update.
  void update_velocity(Vec2 vel, double var);
  /// The object is known to be at rest (the ball in a set play): velocity 0, position kept.
  void stop();

  /// Squared Mahalanobis distance of a position to the current estimate (for matching).
  double position_mahalanobis(Vec2 pos, double extra_var) const;

  /// Increase the covariance (unmodelled events).
  void inflate(double pos_var, double vel_var);

  Vec2 pos() const { return {x_(0), x_(1)}; }
  Vec2 vel() const { return {x_(2), x_(3)}; }
  double pos_var() const { return 0.5 * (p_(0, 0) + p_(1, 1)); }
  double vel_var() const { return 0.5 * (p_(2, 2) + p_(3, 3)); }
  void set_vel(Vec2 v) { x_(2) = v.x; x_(3) = v.y; }
  void clamp_speed(double max_speed);
  void shift(Vec2 d) { x_(0) += d.x; x_(1) += d.y; }

 private:
  Eigen::Vector4d x_ = Eigen::Vector4d::Zero();
  Eigen::Matrix4d p_ = Eigen::Matrix4d::Identity() * 1e4;
  bool initialized_ = false;
};

/// Helpers to turn a sighting into measurements.
Vec2 sighting_position(const PolarSighting& s);
/// Velocity from distchg / dirchg (valid only if s.has_change).
Vec2 sighting_velocity(const PolarSighting& s);

}  // namespace fullback::world

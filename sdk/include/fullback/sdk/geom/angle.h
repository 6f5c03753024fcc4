#pragma once
// Angle helpers. The server's angles are degrees in [-180, 180], clockwise on a y-down pitch.
#include <cmath>

namespace fullback {

inline constexpr double kDeg2Rad = M_PI / 180.0;
inline constexpr double kRad2Deg = 180.0 / M_PI;

/// Normalises an angle in degrees to [-180, 180).
inline double normalize_deg(double deg) {
  if (deg >= -180.0 && deg < 180.0) return deg;
  deg = std::fmod(deg + 180.0, 360.0);
  if (deg < 0.0) deg += 360.0;
  return deg - 180.0;
}

/// Normalises an angle in radians to [-pi, pi).
inline double normalize_rad(double rad) {
  if (rad >= -M_PI && rad < M_PI) return rad;
  rad = std::fmod(rad + M_PI, 2.0 * M_PI);
  if (rad < 0.0) rad += 2.0 * M_PI;
  return rad - M_PI;
}

/// Smallest absolute difference between two directions, degrees in [0, 180].
inline double angle_diff_deg(double a, double b) { return std::fabs(normalize_deg(a - b)); }

}  // namespace fullback

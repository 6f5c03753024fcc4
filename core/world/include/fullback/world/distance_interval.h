#pragma once
// Inverse of the server's distance quantisation (docs/protocol.md §6.1.5, classic model):
// reported = Q(exp(Q(ln(d), qstep)), 0.1). Given a reported distance, the true distance lies
// in a known interval; its centre and width drive the localisation weights.
namespace fullback::world {

struct DistanceInterval {
  double lo = 0;
  double hi = 0;
  double mid() const { return 0.5 * (lo + hi); }
  double half_width() const { return 0.5 * (hi - lo); }
};

/// Interval of true distances that the server reports as `reported`, for log step `qstep`
/// (quantize_step 0.1 for ball/players, quantize_step_l 0.01 for flags/lines).
DistanceInterval seen_distance_interval(double reported, double qstep);

/// The server's classic quantised distance (for tests and simulation).
double quantize_seen_distance(double true_dist, double qstep);

}  // namespace fullback::world

#include <fullback/world/distance_interval.h>

#include <algorithm>
#include <cmath>

namespace fullback::world {

double quantize_seen_distance(double d, double qstep) {
  const double l = std::rint(std::log(d + 1e-10) / qstep) * qstep;
  return std::rint(std::exp(l) / 0.1) * 0.1;
}

DistanceInterval seen_distance_interval(double r, double qstep) {
  if (!(r > 0.0) || !(qstep > 0.0)) return {0.0, 0.05};
  // exp(k*qstep) must round to r at 0.1, i.e. lie in [r - 0.05, r + 0.05].
  const double low_edge = std::max(r - 0.05, 1e-6);
  const double high_edge = r + 0.05;
  double kmin = std::ceil(std::log(low_edge) / qstep - 1e-9);
  double kmax = std::floor(std::log(high_edge) / qstep + 1e-9);
  if (kmin > kmax) {  // no log bucket maps exactly onto r (rounding ties): use the nearest one
    kmin = kmax = std::rint(std::log(r) / qstep);
  }
  DistanceInterval out{std::exp((kmin - 0.5) * qstep), std::exp((kmax + 0.5) * qstep)};
  out.lo = std::max(0.0, out.lo);
  return out;
}

}  // namespace fullback::world

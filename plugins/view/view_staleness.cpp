#include "view_staleness.h"

#include <algorithm>
#include <cmath>

#include <fullback/sdk/geom/angle.h>

namespace fullback::view {

int StalenessMap::sector_of(double dir_deg) {
  double a = std::fmod(dir_deg + 180.0, 360.0);
  if (a < 0) a += 360.0;
  return std::clamp(static_cast<int>(a / kSectorDeg), 0, kSectors - 1);
}

double StalenessMap::centre_of(int sector) { return -180.0 + (sector + 0.5) * kSectorDeg; }

void StalenessMap::age() {
  for (int& c : counts_) c = std::min(c + 1, kMaxCount);
}

void StalenessMap::mark_seen(double face_dir, double half_width) {
  for (int i = 0; i < kSectors; ++i)
    if (angle_diff_deg(centre_of(i), face_dir) <= half_width) counts_[static_cast<std::size_t>(i)] = 0;
}

double StalenessMap::score(double face_dir, double half_width, const std::array<double, kSectors>& weight) const {
  double s = 0;
  for (int i = 0; i < kSectors; ++i)
    if (angle_diff_deg(centre_of(i), face_dir) <= half_width)
      s += counts_[static_cast<std::size_t>(i)] * weight[static_cast<std::size_t>(i)];
  return s;
}

}  // namespace fullback::view

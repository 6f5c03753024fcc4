#pragma once
// How long ago each global direction (72 sectors of 5 degrees) was inside the view cone, and the
// face direction whose next view cone covers the stalest sectors.
#include <array>
#include <cstdint>

namespace fullback::view {

inline constexpr int kSectors = 72;
inline constexpr double kSectorDeg = 360.0 / kSectors;

class StalenessMap {
 public:
  /// Sector of a global direction (degrees, any range).
  static int sector_of(double dir_deg);
  /// Global direction of a sector's centre, in [-180, 180).
  static double centre_of(int sector);

  /// One cycle passes: every sector gets one cycle older (capped).
  void age();
  /// The cone face_dir +- half_width was seen now.
  void mark_seen(double face_dir, double half_width);
  int count(int sector) const { return counts_[static_cast<std::size_t>(sector)]; }
  int count_at(double dir_deg) const { return count(sector_of(dir_deg)); }

  /// Sum of the counts of the sectors whose centre lies in face_dir +- half_width, each
  /// multiplied by weight[sector] (0 ignores a sector, e.g. one pointing off the pitch).
  double score(double face_dir, double half_width, const std::array<double, kSectors>& weight) const;

 private:
  static constexpr int kMaxCount = 1000;
  std::array<int, kSectors> counts_ = filled(100);  ///< unseen at start: all equally stale
  static constexpr std::array<int, kSectors> filled(int v) {
    std::array<int, kSectors> a{};
    for (auto& x : a) x = v;
    return a;
  }
};

}  // namespace fullback::view

#pragma once
// Command latency after the cycle's sensory message: time from the sense_body's arrival to the
// commands leaving the player, gathered per decision into fixed log-spaced bins (no allocation),
// read as quantiles at exit. In synch mode the side whose commands reach the server first wins a
// simultaneous kick, so an experiment reports this beside its results.
#include <array>
#include <cstdint>

namespace fullback::agent {

class LatencyHistogram {
 public:
  static constexpr int kBins = 240;
  static constexpr double kMinMs = 0.001;  ///< first bin's lower edge; below lands in bin 0
  static constexpr double kMaxMs = 10000;  ///< last bin's upper edge; above lands in the last bin

  void add(double ms);
  std::uint64_t count() const { return count_; }
  /// The q-quantile (0..1) in ms: the geometric centre of the bin holding it (about 3.5 %
  /// resolution), exact min/max at the ends; 0 when empty.
  double quantile(double q) const;
  double max_ms() const { return max_; }

 private:
  std::array<std::uint32_t, kBins> bins_{};
  std::uint64_t count_ = 0;
  double min_ = 0, max_ = 0;
};

}  // namespace fullback::agent

#pragma once
// Summaries of world-model accuracy rows (see fullback/world/accuracy_recorder.h): mean,
// median and 95th percentile, per object kind and distance band (0-10, 10-20, 20-40, 40+ m).
#include <iosfwd>
#include <string>
#include <vector>

#include <fullback/world/accuracy_recorder.h>

namespace fullback::wm_accuracy {

struct ErrorStats {
  std::size_t n = 0;
  double mean = 0, median = 0, p95 = 0;
};

/// Statistics of a sample (empty sample: n = 0, zeros).
ErrorStats error_stats(std::vector<double> values);

inline constexpr int kBandCount = 4;
/// Band index of a distance: 0 = [0,10), 1 = [10,20), 2 = [20,40), 3 = 40+.
int distance_band(double d);
const char* band_name(int band);

struct AccuracySummary {
  ErrorStats self_pos, self_pos_seen, self_body, self_vel;
  ErrorStats ball_pos[kBandCount], ball_pos_seen[kBandCount], ball_vel[kBandCount];
  ErrorStats player_pos_seen[kBandCount];    ///< pos_count == 0
  ErrorStats player_pos_seen_identified[kBandCount];  ///< ... and matched by number
  ErrorStats player_pos_known[kBandCount];   ///< any estimate
  double player_coverage[kBandCount] = {};   ///< share of true players with an estimate
  std::size_t cycles = 0;
};

AccuracySummary summarize(const std::vector<world::AccuracyRow>& rows);
void print_summary(std::ostream& os, const AccuracySummary& s);

/// Reads rows written by AccuracyRecorder; false with `error` (file and line) on bad input.
bool read_accuracy_csv(const std::string& path, std::vector<world::AccuracyRow>& rows, std::string& error);

}  // namespace fullback::wm_accuracy

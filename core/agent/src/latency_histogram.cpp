#include <fullback/agent/latency_histogram.h>

#include <algorithm>
#include <cmath>

namespace fullback::agent {

namespace {
const double kLogMin = std::log(LatencyHistogram::kMinMs);
const double kLogStep = (std::log(LatencyHistogram::kMaxMs) - kLogMin) / LatencyHistogram::kBins;
}  // namespace

void LatencyHistogram::add(double ms) {
  if (!(ms >= 0)) ms = 0;  // NaN or a clock step back: count it as instant
  int bin = ms <= kMinMs ? 0 : static_cast<int>((std::log(ms) - kLogMin) / kLogStep);
  bin = std::clamp(bin, 0, kBins - 1);
  ++bins_[static_cast<std::size_t>(bin)];
  if (count_ == 0 || ms < min_) min_ = ms;
  if (count_ == 0 || ms > max_) max_ = ms;
  ++count_;
}

double LatencyHistogram::quantile(double q) const {
  if (count_ == 0) return 0;
  q = std::clamp(q, 0.0, 1.0);
  // The rank of the quantile, 1-based (nearest-rank definition).
  const auto rank = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(count_))));
  if (rank <= 1) return min_;
  if (rank >= count_) return max_;
  std::uint64_t seen = 0;
  for (int i = 0; i < kBins; ++i) {
    seen += bins_[static_cast<std::size_t>(i)];
    if (seen >= rank) {
      const double centre = std::exp(kLogMin + (i + 0.5) * kLogStep);
      return std::clamp(centre, min_, max_);
    }
  }
  return max_;
}

}  // namespace fullback::agent

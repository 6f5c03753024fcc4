#pragma once
// The simulator's one random engine (docs/physics.md §16). Owned by a Simulator and copied with it,
// so a seed reproduces a match and a copied simulator continues the same random sequence.
#include <cstdint>
#include <random>

namespace fullback::sim {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) : engine_(static_cast<std::mt19937::result_type>(seed ^ (seed >> 32))) {}

  /// U(lo, hi); returns lo without drawing when the interval is empty.
  double uniform(double lo, double hi) {
    if (!(hi > lo)) return lo;
    return std::uniform_real_distribution<double>(lo, hi)(engine_);
  }
  /// true with probability p (p clipped to [0, 1]); draws only for 0 < p < 1.
  bool bernoulli(double p) {
    if (p <= 0.0) return false;
    if (p >= 1.0) return true;
    return std::bernoulli_distribution(p)(engine_);
  }
  /// Integer in [0, n).
  int below(int n) { return n <= 1 ? 0 : std::uniform_int_distribution<int>(0, n - 1)(engine_); }

  std::mt19937& engine() { return engine_; }

 private:
  std::mt19937 engine_;
};

}  // namespace fullback::sim

#include <gtest/gtest.h>

#include <fullback/world/distance_interval.h>

namespace fullback::world {
namespace {

TEST(DistanceInterval, ContainsTheTrueDistanceForFlagsAndMovingObjects) {
  for (const double q : {0.01, 0.1}) {
    for (double d = 0.2; d < 120.0; d *= 1.0037) {
      const double r = quantize_seen_distance(d, q);
      const DistanceInterval iv = seen_distance_interval(r, q);
      EXPECT_LE(iv.lo, d + 1e-9) << "q=" << q << " d=" << d << " r=" << r;
      EXPECT_GE(iv.hi, d - 1e-9) << "q=" << q << " d=" << d << " r=" << r;
      // Never much wider than one log bucket plus the final 0.1 rounding.
      EXPECT_LT(iv.hi - iv.lo, d * q * 1.2 + 0.12) << "q=" << q << " d=" << d;
    }
  }
}

TEST(DistanceInterval, FarFlagIntervalIsOneLogBucket) {
  // 50 m, q = 0.01: the bucket is exp(+-0.005), about +-0.25 m.
  const DistanceInterval iv = seen_distance_interval(quantize_seen_distance(50.0, 0.01), 0.01);
  EXPECT_NEAR(iv.half_width(), 0.25, 0.03);
  EXPECT_NEAR(iv.mid(), 50.0, 0.3);
}

TEST(DistanceInterval, BadInputGivesASmallSafeInterval) {
  const DistanceInterval iv = seen_distance_interval(0.0, 0.1);
  EXPECT_GE(iv.lo, 0.0);
  EXPECT_LE(iv.hi, 0.1);
  const DistanceInterval neg = seen_distance_interval(-3.0, 0.1);
  EXPECT_GE(neg.lo, 0.0);
}

}  // namespace
}  // namespace fullback::world

#include <fullback/agent/latency_histogram.h>

#include <gtest/gtest.h>

#include <limits>

using fullback::agent::LatencyHistogram;

TEST(LatencyHistogram, EmptyIsZero) {
  const LatencyHistogram h;
  EXPECT_EQ(h.count(), 0u);
  EXPECT_EQ(h.quantile(0.5), 0.0);
}

TEST(LatencyHistogram, QuantilesWithinTheBinResolution) {
  LatencyHistogram h;
  // 1..1000 x 0.01 ms: the median is 5 ms, the 99th percentile 9.9 ms.
  for (int i = 1; i <= 1000; ++i) h.add(i * 0.01);
  EXPECT_EQ(h.count(), 1000u);
  EXPECT_NEAR(h.quantile(0.5), 5.0, 5.0 * 0.04);
  EXPECT_NEAR(h.quantile(0.99), 9.9, 9.9 * 0.04);
  EXPECT_DOUBLE_EQ(h.quantile(1.0), 10.0);
  EXPECT_DOUBLE_EQ(h.max_ms(), 10.0);
}

TEST(LatencyHistogram, TailShowsInP99NotP50) {
  LatencyHistogram h;
  for (int i = 0; i < 980; ++i) h.add(0.2);
  for (int i = 0; i < 20; ++i) h.add(40.0);  // 2 % slow decisions
  EXPECT_NEAR(h.quantile(0.5), 0.2, 0.01);
  EXPECT_NEAR(h.quantile(0.99), 40.0, 40.0 * 0.04);
}

TEST(LatencyHistogram, OutOfRangeAndBadValuesAreClamped) {
  LatencyHistogram h;
  h.add(-3.0);
  h.add(std::numeric_limits<double>::quiet_NaN());
  h.add(1e9);
  EXPECT_EQ(h.count(), 3u);
  EXPECT_EQ(h.quantile(0.1), 0.0);
  EXPECT_DOUBLE_EQ(h.quantile(1.0), 1e9);
}

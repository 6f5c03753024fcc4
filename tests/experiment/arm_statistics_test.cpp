#include <fullback/experiment/arm_statistics.h>

#include <gtest/gtest.h>

#include <cmath>

namespace fullback::experiment {
namespace {

TEST(Statistics, StudentTQuantilesAndPValues) {
  EXPECT_NEAR(student_t_quantile(0.975, 9), 2.262, 1e-3);
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.706, 1e-2);
  EXPECT_NEAR(student_t_quantile(0.975, 120), 1.980, 1e-3);
  EXPECT_NEAR(student_t_quantile(0.025, 9), -2.262, 1e-3);
  EXPECT_NEAR(student_t_two_sided_p(2.262, 9), 0.05, 1e-3);
  EXPECT_NEAR(student_t_two_sided_p(0, 9), 1.0, 1e-9);
  EXPECT_NEAR(student_t_two_sided_p(1.96, 5000), 0.05, 1e-3);
}

TEST(Statistics, MeanIntervalOfTenValues) {
  const MeanInterval m = mean_interval({1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
  EXPECT_EQ(m.n, 10);
  EXPECT_DOUBLE_EQ(m.mean, 5.5);
  EXPECT_NEAR(m.sd, 3.02765, 1e-5);
  EXPECT_NEAR(m.ci_low, 5.5 - 2.262157 * 3.02765 / std::sqrt(10.0), 1e-3);
  EXPECT_NEAR(m.ci_high, 5.5 + 2.262157 * 3.02765 / std::sqrt(10.0), 1e-3);
  const MeanInterval one = mean_interval({4});
  EXPECT_EQ(one.ci_low, 4);
  EXPECT_EQ(one.ci_high, 4);
  EXPECT_EQ(mean_interval({}).n, 0);
}

TEST(Statistics, ProportionDifferenceNewcombeAndZTest) {
  // 60/100 vs 40/100: Newcombe's interval [+6.1, +32.8] pp; z = 2.83, p = 0.0047.
  const Difference d = proportion_difference(match::wilson_interval(60, 100), match::wilson_interval(40, 100));
  ASSERT_TRUE(d.defined);
  EXPECT_NEAR(d.value, 0.2, 1e-12);
  EXPECT_NEAR(d.ci_low, 0.0614, 1e-3);
  EXPECT_NEAR(d.ci_high, 0.3281, 1e-3);
  EXPECT_NEAR(d.p_value, 0.0047, 2e-4);
  const Difference same = proportion_difference(match::wilson_interval(30, 100), match::wilson_interval(30, 100));
  EXPECT_NEAR(same.p_value, 1.0, 1e-9);
  EXPECT_LT(same.ci_low, 0);
  EXPECT_GT(same.ci_high, 0);
  EXPECT_FALSE(proportion_difference(match::wilson_interval(0, 0), match::wilson_interval(3, 10)).defined);
}

TEST(Statistics, WelchDifferenceOfMeans) {
  const std::vector<double> a{3, 4, 5, 6, 7}, b{1, 2, 3, 4, 5};
  const Difference d = mean_difference(a, b);
  ASSERT_TRUE(d.defined);
  EXPECT_DOUBLE_EQ(d.value, 2.0);
  // equal variances 2.5, n = 5: t = 2, df = 8, p = 0.0805; interval 2 -+ 2.306 * 1.
  EXPECT_NEAR(d.p_value, 0.0805, 1e-3);
  EXPECT_NEAR(d.ci_low, 2 - 2.306, 2e-3);
  EXPECT_NEAR(d.ci_high, 2 + 2.306, 2e-3);
  EXPECT_FALSE(mean_difference({1}, b).defined);
}

MatchRecord record(int index, int gf, int ga, bool valid = true) {
  MatchRecord r;
  r.result.index = index;
  r.result.valid = valid;
  r.result.goals_for = gf;
  r.result.goals_against = ga;
  r.result.shots_for = gf + 2;
  r.result.shots_against = ga + 1;
  r.arm_latency = {11, 0.2, 2.0 + index, 5.0};
  r.contests_read = true;
  r.contests = 3;
  r.contests_won = 2;
  r.contests_lost = 1;
  return r;
}

TEST(ArmSummary, CountsValidMatchesOnlyAndComparesArms) {
  const ArmSummary a = summarize_arm("a", {record(0, 2, 0), record(1, 1, 1), record(2, 0, 3), record(3, 9, 0, false)});
  EXPECT_EQ(a.matches.played, 4);
  EXPECT_EQ(a.matches.valid, 3);
  EXPECT_EQ(a.matches.wins, 1);
  EXPECT_EQ(a.matches.draws, 1);
  EXPECT_EQ(a.matches.losses, 1);
  EXPECT_DOUBLE_EQ(a.goals_for.mean, 1.0);
  EXPECT_DOUBLE_EQ(a.goals_against.mean, 4.0 / 3);
  EXPECT_DOUBLE_EQ(a.shots_for.mean, 3.0);
  EXPECT_DOUBLE_EQ(a.latency_p99.mean, 3.0);  // 2, 3, 4
  EXPECT_EQ(a.opponent_latency_matches, 0) << "the opponent printed no summaries";
  EXPECT_EQ(a.contests, 9);
  EXPECT_EQ(a.contests_won_share.successes, 6);
  EXPECT_EQ(a.contests_won_share.trials, 9);
  const ArmSummary b = summarize_arm("b", {record(0, 3, 0), record(1, 4, 1), record(2, 2, 0)});
  const ArmComparison c = compare_arms(b, a);
  EXPECT_EQ(c.arm, "b");
  EXPECT_EQ(c.baseline, "a");
  EXPECT_DOUBLE_EQ(c.goals_for.value, 2.0);
  EXPECT_NEAR(c.win_rate.value, 1.0 - 1.0 / 3, 1e-12);
  EXPECT_NEAR(c.expected_win_rate.value, 0.5, 1e-12);
}

}  // namespace
}  // namespace fullback::experiment

#include <fullback/match/match_stats.h>

#include <gtest/gtest.h>

namespace fullback::match {
namespace {

MatchResult game(int gf, int ga) {
  MatchResult r;
  r.valid = true;
  r.goals_for = gf;
  r.goals_against = ga;
  return r;
}

TEST(WilsonInterval, MatchesTheTextbookValue) {
  // 7 of 10: Wilson 95% interval is [0.3968, 0.8922].
  const Proportion p = wilson_interval(7, 10);
  EXPECT_DOUBLE_EQ(p.value, 0.7);
  EXPECT_NEAR(p.ci_low, 0.3968, 1e-4);
  EXPECT_NEAR(p.ci_high, 0.8922, 1e-4);
}

TEST(WilsonInterval, StaysInsideZeroOneAtTheEdges) {
  const Proportion none = wilson_interval(0, 20);
  EXPECT_DOUBLE_EQ(none.ci_low, 0.0);
  EXPECT_GT(none.ci_high, 0.1);
  const Proportion all = wilson_interval(20, 20);
  EXPECT_DOUBLE_EQ(all.ci_high, 1.0);
  EXPECT_LT(all.ci_low, 0.9);
  const Proportion empty = wilson_interval(0, 0);
  EXPECT_EQ(empty.trials, 0);
  EXPECT_DOUBLE_EQ(empty.value, 0.0);
}

TEST(Summarize, CountsResultsAndLeavesDrawsOutOfTheExpectedWinRate) {
  std::vector<MatchResult> rs = {game(2, 0), game(1, 1), game(0, 3), game(4, 1), game(0, 0)};
  MatchResult broken;
  broken.valid = false;
  broken.disconnects = 2;
  rs.push_back(broken);
  const MatchSummary s = summarize(rs);
  EXPECT_EQ(s.played, 6);
  EXPECT_EQ(s.valid, 5);
  EXPECT_EQ(s.invalid, 1);
  EXPECT_EQ(s.wins, 2);
  EXPECT_EQ(s.draws, 2);
  EXPECT_EQ(s.losses, 1);
  EXPECT_DOUBLE_EQ(s.win_rate.value, 2.0 / 5.0);
  EXPECT_DOUBLE_EQ(s.expected_win_rate.value, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.avg_goals_for, 7.0 / 5.0);
  EXPECT_DOUBLE_EQ(s.avg_goals_against, 5.0 / 5.0);
  EXPECT_EQ(s.disconnects, 2);
  EXPECT_EQ(s.goals_for_distribution.at(0), 2);
  EXPECT_EQ(s.goal_difference_distribution.at(0), 2);
  EXPECT_EQ(s.goal_difference_distribution.at(-3), 1);
  EXPECT_DOUBLE_EQ(s.avg_shots_for, -1.0);
}

TEST(Summarize, AveragesShotsOnlyOverMatchesThatReportThem) {
  MatchResult a = game(1, 0);
  a.shots_for = 6;
  a.shots_against = 2;
  MatchResult b = game(0, 0);
  const MatchSummary s = summarize({a, b});
  EXPECT_DOUBLE_EQ(s.avg_shots_for, 6.0);
  EXPECT_DOUBLE_EQ(s.avg_shots_against, 2.0);
}

}  // namespace
}  // namespace fullback::match

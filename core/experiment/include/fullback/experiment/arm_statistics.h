#pragma once
// The numbers of a Table 1-style report: per arm W/D/L, win rate and expected win rate W/(W+L)
// with Wilson intervals (match_stats.h), means with Student-t intervals, and the difference of an
// arm from the baseline arm with its 95% interval and a two-sided test.
#include <string>
#include <vector>

#include <fullback/experiment/match_record.h>
#include <fullback/match/match_stats.h>

namespace fullback::experiment {

/// A mean with its 95% Student-t interval (n < 2: the interval is the mean itself).
struct MeanInterval {
  int n = 0;
  double mean = 0, sd = 0;
  double ci_low = 0, ci_high = 0;
};
MeanInterval mean_interval(const std::vector<double>& x);

/// Two-sided p-value of Student's t with `df` degrees of freedom (df > 0), and its quantile.
double student_t_two_sided_p(double t, double df);
double student_t_quantile(double p, double df);

/// arm minus baseline, with its 95% interval and the two-sided p-value of the test named.
struct Difference {
  double value = 0, ci_low = 0, ci_high = 0;
  double p_value = 1;
  std::string test;
  bool defined = false;  ///< false when a side has no data
};
/// Proportions: Newcombe's hybrid score interval (from both Wilson intervals), pooled z test.
Difference proportion_difference(const match::Proportion& arm, const match::Proportion& baseline);
/// Means: Welch's interval and t test (unequal variances).
Difference mean_difference(const std::vector<double>& arm, const std::vector<double>& baseline);

struct ArmSummary {
  std::string label;
  match::MatchSummary matches;   ///< W/D/L, rates, distributions (valid matches only)
  MeanInterval goals_for, goals_against, goal_difference;
  MeanInterval shots_for, shots_against;       ///< matches with a readable game log
  MeanInterval latency_p50, latency_p99;       ///< per match: the mean of the arm's players
  MeanInterval opponent_latency_p50, opponent_latency_p99;
  int latency_matches = 0, opponent_latency_matches = 0;
  int contests = 0, contests_won = 0, contests_lost = 0;
  match::Proportion contests_won_share;        ///< won / (won + lost): decided contests
  // per-match values of the valid matches, for the differences
  std::vector<double> goals_for_values, goals_against_values, goal_difference_values;
};

ArmSummary summarize_arm(const std::string& label, const std::vector<MatchRecord>& records);

struct ArmComparison {
  std::string arm, baseline;
  Difference win_rate, expected_win_rate, goals_for, goals_against, goal_difference;
};
ArmComparison compare_arms(const ArmSummary& arm, const ArmSummary& baseline);

}  // namespace fullback::experiment

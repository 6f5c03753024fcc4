#include <fullback/experiment/arm_statistics.h>

#include <algorithm>
#include <cmath>

namespace fullback::experiment {

namespace {

constexpr double kZ95 = 1.959963984540054;

double normal_two_sided_p(double z) { return std::erfc(std::fabs(z) / std::sqrt(2.0)); }

/// Student-t density with df degrees of freedom.
double t_density(double x, double df) {
  const double c = std::lgamma((df + 1) / 2) - std::lgamma(df / 2) - 0.5 * std::log(df * M_PI);
  return std::exp(c - (df + 1) / 2 * std::log1p(x * x / df));
}

/// P(0 <= T <= x) for x >= 0 by Simpson's rule (the density is smooth; 2000 steps are plenty for
/// the 1e-4 a report prints).
double t_mass_from_zero(double x, double df) {
  const int n = 2000;
  const double h = x / n;
  double s = t_density(0, df) + t_density(x, df);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4 : 2) * t_density(i * h, df);
  return s * h / 3;
}

}  // namespace

double student_t_two_sided_p(double t, double df) {
  if (!std::isfinite(t)) return 0;
  if (df > 1000) return normal_two_sided_p(t);
  return std::clamp(1.0 - 2.0 * t_mass_from_zero(std::fabs(t), df), 0.0, 1.0);
}

double student_t_quantile(double p, double df) {
  // Bisection on the CDF: F(x) = 0.5 + mass(0..x).
  if (p <= 0) return -INFINITY;
  if (p >= 1) return INFINITY;
  if (p < 0.5) return -student_t_quantile(1 - p, df);
  double lo = 0, hi = 1;
  while (0.5 + t_mass_from_zero(hi, df) < p && hi < 1e6) hi *= 2;
  for (int i = 0; i < 60; ++i) {
    const double mid = (lo + hi) / 2;
    (0.5 + t_mass_from_zero(mid, df) < p ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

MeanInterval mean_interval(const std::vector<double>& x) {
  MeanInterval m;
  m.n = static_cast<int>(x.size());
  if (x.empty()) return m;
  double sum = 0;
  for (double v : x) sum += v;
  m.mean = sum / m.n;
  m.ci_low = m.ci_high = m.mean;
  if (m.n < 2) return m;
  double ss = 0;
  for (double v : x) ss += (v - m.mean) * (v - m.mean);
  m.sd = std::sqrt(ss / (m.n - 1));
  const double half = student_t_quantile(0.975, m.n - 1) * m.sd / std::sqrt(static_cast<double>(m.n));
  m.ci_low = m.mean - half;
  m.ci_high = m.mean + half;
  return m;
}

Difference proportion_difference(const match::Proportion& a, const match::Proportion& b) {
  Difference d;
  d.test = "two-proportion z test (pooled)";
  if (a.trials == 0 || b.trials == 0) return d;
  d.defined = true;
  d.value = a.value - b.value;
  d.ci_low = d.value - std::sqrt((a.value - a.ci_low) * (a.value - a.ci_low) + (b.ci_high - b.value) * (b.ci_high - b.value));
  d.ci_high = d.value + std::sqrt((a.ci_high - a.value) * (a.ci_high - a.value) + (b.value - b.ci_low) * (b.value - b.ci_low));
  const double pooled = static_cast<double>(a.successes + b.successes) / (a.trials + b.trials);
  const double se = std::sqrt(pooled * (1 - pooled) * (1.0 / a.trials + 1.0 / b.trials));
  d.p_value = se > 0 ? normal_two_sided_p(d.value / se) : (d.value == 0 ? 1.0 : 0.0);
  return d;
}

Difference mean_difference(const std::vector<double>& a, const std::vector<double>& b) {
  Difference d;
  d.test = "Welch t test";
  const MeanInterval ma = mean_interval(a), mb = mean_interval(b);
  if (ma.n < 2 || mb.n < 2) {
    if (ma.n > 0 && mb.n > 0) d.value = d.ci_low = d.ci_high = ma.mean - mb.mean;
    return d;
  }
  d.defined = true;
  d.value = ma.mean - mb.mean;
  const double va = ma.sd * ma.sd / ma.n, vb = mb.sd * mb.sd / mb.n;
  const double se = std::sqrt(va + vb);
  if (se == 0) {
    d.ci_low = d.ci_high = d.value;
    d.p_value = d.value == 0 ? 1.0 : 0.0;
    return d;
  }
  const double df = (va + vb) * (va + vb) / (va * va / (ma.n - 1) + vb * vb / (mb.n - 1));
  const double q = df > 1000 ? kZ95 : student_t_quantile(0.975, df);
  d.ci_low = d.value - q * se;
  d.ci_high = d.value + q * se;
  d.p_value = student_t_two_sided_p(d.value / se, df);
  return d;
}

ArmSummary summarize_arm(const std::string& label, const std::vector<MatchRecord>& records) {
  ArmSummary s;
  s.label = label;
  std::vector<match::MatchResult> results;
  std::vector<double> shots_for, shots_against, p50, p99, op50, op99;
  for (const MatchRecord& r : records) {
    results.push_back(r.result);
    if (!r.result.valid) continue;
    s.goals_for_values.push_back(r.result.goals_for);
    s.goals_against_values.push_back(r.result.goals_against);
    s.goal_difference_values.push_back(r.result.goals_for - r.result.goals_against);
    if (r.result.shots_for >= 0 && r.result.shots_against >= 0) {
      shots_for.push_back(r.result.shots_for);
      shots_against.push_back(r.result.shots_against);
    }
    if (r.arm_latency.players > 0) {
      p50.push_back(r.arm_latency.p50_ms);
      p99.push_back(r.arm_latency.p99_ms);
    }
    if (r.opponent_latency.players > 0) {
      op50.push_back(r.opponent_latency.p50_ms);
      op99.push_back(r.opponent_latency.p99_ms);
    }
    if (r.contests_read) {
      s.contests += r.contests;
      s.contests_won += r.contests_won;
      s.contests_lost += r.contests_lost;
    }
  }
  s.matches = match::summarize(results);
  s.goals_for = mean_interval(s.goals_for_values);
  s.goals_against = mean_interval(s.goals_against_values);
  s.goal_difference = mean_interval(s.goal_difference_values);
  s.shots_for = mean_interval(shots_for);
  s.shots_against = mean_interval(shots_against);
  s.latency_p50 = mean_interval(p50);
  s.latency_p99 = mean_interval(p99);
  s.opponent_latency_p50 = mean_interval(op50);
  s.opponent_latency_p99 = mean_interval(op99);
  s.latency_matches = static_cast<int>(p50.size());
  s.opponent_latency_matches = static_cast<int>(op50.size());
  s.contests_won_share = match::wilson_interval(s.contests_won, s.contests_won + s.contests_lost);
  return s;
}

ArmComparison compare_arms(const ArmSummary& arm, const ArmSummary& base) {
  ArmComparison c;
  c.arm = arm.label;
  c.baseline = base.label;
  c.win_rate = proportion_difference(arm.matches.win_rate, base.matches.win_rate);
  c.expected_win_rate = proportion_difference(arm.matches.expected_win_rate, base.matches.expected_win_rate);
  c.goals_for = mean_difference(arm.goals_for_values, base.goals_for_values);
  c.goals_against = mean_difference(arm.goals_against_values, base.goals_against_values);
  c.goal_difference = mean_difference(arm.goal_difference_values, base.goal_difference_values);
  return c;
}

}  // namespace fullback::experiment

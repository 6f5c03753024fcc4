#include <fullback/match/match_stats.h>

#include <algorithm>
#include <cmath>

namespace fullback::match {

Proportion wilson_interval(int successes, int trials, double z) {
  Proportion p;
  p.successes = successes;
  p.trials = trials;
  if (trials <= 0) return p;
  const double n = trials;
  const double phat = successes / n;
  const double z2 = z * z;
  const double denom = 1.0 + z2 / n;
  const double centre = (phat + z2 / (2.0 * n)) / denom;
  const double half = z * std::sqrt(phat * (1.0 - phat) / n + z2 / (4.0 * n * n)) / denom;
  p.value = phat;
  p.ci_low = std::max(0.0, centre - half);
  p.ci_high = std::min(1.0, centre + half);
  return p;
}

MatchSummary summarize(const std::vector<MatchResult>& results) {
  MatchSummary s;
  s.played = static_cast<int>(results.size());
  long goals_for = 0, goals_against = 0, shots_for = 0, shots_against = 0, on_target_for = 0, on_target_against = 0;
  int& shot_matches = s.shot_matches;
  for (const MatchResult& r : results) {
    s.disconnects += r.disconnects;
    if (!r.valid) {
      ++s.invalid;
      continue;
    }
    ++s.valid;
    if (r.goals_for > r.goals_against) ++s.wins;
    else if (r.goals_for < r.goals_against) ++s.losses;
    else ++s.draws;
    goals_for += r.goals_for;
    goals_against += r.goals_against;
    ++s.goals_for_distribution[r.goals_for];
    ++s.goals_against_distribution[r.goals_against];
    ++s.goal_difference_distribution[r.goals_for - r.goals_against];
    if (r.shots_for >= 0 && r.shots_against >= 0) {
      shots_for += r.shots_for;
      shots_against += r.shots_against;
      on_target_for += std::max(0, r.shots_on_target_for);
      on_target_against += std::max(0, r.shots_on_target_against);
      ++shot_matches;
    }
  }
  s.win_rate = wilson_interval(s.wins, s.valid);
  s.expected_win_rate = wilson_interval(s.wins, s.wins + s.losses);
  if (s.valid > 0) {
    s.avg_goals_for = static_cast<double>(goals_for) / s.valid;
    s.avg_goals_against = static_cast<double>(goals_against) / s.valid;
  }
  if (shot_matches > 0) {
    s.avg_shots_for = static_cast<double>(shots_for) / shot_matches;
    s.avg_shots_against = static_cast<double>(shots_against) / shot_matches;
    s.avg_shots_on_target_for = static_cast<double>(on_target_for) / shot_matches;
    s.avg_shots_on_target_against = static_cast<double>(on_target_against) / shot_matches;
  }
  return s;
}

}  // namespace fullback::match

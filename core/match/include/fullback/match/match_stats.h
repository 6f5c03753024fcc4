#pragma once
// Statistics over a series of matches between a team under test ("left") and an opponent,
// as Cyrus's AutoTest2D reports them: W/D/L, win rate, expected win rate W/(W+L) with 95%
// confidence intervals, goal and goal-difference distributions.
#include <map>
#include <string>
#include <vector>

namespace fullback::match {

struct MatchResult {
  int index = 0;
  bool valid = false;          ///< false: the match did not finish (crash, timeout, disconnects)
  std::string invalid_reason;
  int goals_for = 0;           ///< goals of the team under test
  int goals_against = 0;
  int shots_for = -1;          ///< from the match's .rcg (shot_counter.h); -1: no readable log
  int shots_against = -1;
  int shots_on_target_for = -1;
  int shots_on_target_against = -1;
  bool under_test_on_right = false;  ///< the side the team under test played on
  std::string shots_note;      ///< why shots are -1 (the log's error), empty otherwise
  int disconnects = 0;         ///< players of either team that left before the end
  int cycles = 0;
  double wall_seconds = 0;
};

/// A proportion with its 95% Wilson score interval (well-behaved at 0 and 1 and small n).
struct Proportion {
  int successes = 0;
  int trials = 0;
  double value = 0;            ///< successes / trials, 0 when trials == 0
  double ci_low = 0;
  double ci_high = 0;
};

Proportion wilson_interval(int successes, int trials, double z = 1.959963984540054);

struct MatchSummary {
  int played = 0;
  int valid = 0;
  int invalid = 0;
  int wins = 0, draws = 0, losses = 0;
  Proportion win_rate;           ///< wins / valid matches
  Proportion expected_win_rate;  ///< wins / (wins + losses), draws left out
  double avg_goals_for = 0;
  double avg_goals_against = 0;
  int shot_matches = 0;          ///< valid matches with shots (a readable .rcg)
  double avg_shots_for = -1;     ///< -1 when no match reported shots
  double avg_shots_against = -1;
  double avg_shots_on_target_for = -1;
  double avg_shots_on_target_against = -1;
  int disconnects = 0;
  std::map<int, int> goals_for_distribution;      ///< goals -> matches
  std::map<int, int> goals_against_distribution;
  std::map<int, int> goal_difference_distribution;
};

MatchSummary summarize(const std::vector<MatchResult>& results);

}  // namespace fullback::match

#pragma once
// Reports of match analyses (match_analysis.h): Markdown and JSON for one match, and the same
// aggregated over a series, seen from the team under test ("us") against its opponent.
#include <array>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include <fullback/analysis/match_analysis.h>

namespace fullback::analysis {

/// One analysed match of a series and the side the team under test played on.
struct SeriesEntry {
  int index = 0;
  bool under_test_on_right = false;
  MatchAnalysis analysis;
};

/// Sums over a series for one team (its own attacking frame).
struct TeamTotals {
  int matches = 0;
  int goals = 0, shots = 0, shots_on_target = 0;
  int passes = 0, passes_completed = 0, passes_intercepted = 0, passes_out = 0;
  int interceptions = 0, tackles_won = 0, dribbles = 0, offsides = 0, goalie_catches = 0, fouls = 0;
  double control_share_sum = 0;           ///< of the per-match shares of play-on with the ball at a player's feet
  int longest_control = 0;                ///< the series' longest hold by one player (cycles)
  double dribble_metres = 0;
  double possession_sum = 0;              ///< of the per-match shares
  std::array<double, 3> third_share_sum{};  ///< per-match share of play-on in own/middle/attacking third
  /// Shot distance bands (< 10, 10-16.5, 16.5-25, >= 25 m): shots and goals from them.
  std::array<int, 4> band_shots{}, band_goals{};
  std::map<int, std::pair<double, int>> stamina_by_cycle;  ///< span start -> (sum of means, matches)
  std::map<std::string, int> goals_by_finish, goals_by_won_by;  ///< this team's goals
  int goals_won_in_opponent_half = 0;     ///< attacks started in the half they attacked
  std::map<int, int> conceder_lost_by;    ///< at this team's goals: the other side's player who lost the ball, by number
  double defenders_goal_side_sum = 0;     ///< at this team's goals: opponents between the ball and the goal
  double goalie_off_line_sum = 0;
  double nearest_defender_sum = 0;
};

struct SeriesTotals {
  TeamTotals us, them;
  int matches = 0;   ///< analysed (readable logs)
  int unreadable = 0;
};

SeriesTotals aggregate(const std::vector<SeriesEntry>& entries);

/// `under_test`: 0 left, 1 right, -1 when neither side is the team under test.
void write_match_markdown(std::ostream& out, const MatchAnalysis& a, int under_test = -1);
void write_match_json(std::ostream& out, const MatchAnalysis& a);
void write_series_markdown(std::ostream& out, const std::vector<SeriesEntry>& entries, const std::string& us_name,
                           const std::string& them_name);
void write_series_json(std::ostream& out, const std::vector<SeriesEntry>& entries);

}  // namespace fullback::analysis

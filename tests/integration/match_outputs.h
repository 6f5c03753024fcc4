#pragma once
// Readers for what a finished match leaves behind: the players' one-line exit summaries and
// plugin slot statistics (console text of fullback-team / fullback-player), the sim's JSON
// result and the game log (.rcg). Pure text in, values out, so they are tested without a match.
#include <string>
#include <string_view>
#include <vector>

namespace fullback::integration {

/// "fullback-player <team> <who>: cycles=.. missed=.. late=.. lost_commands=.. errors=.. parse_failures=.."
struct PlayerSummary {
  std::string team;
  std::string who;  ///< uniform number, "coach", or "?" when the player never connected
  int cycles = 0, missed = 0, late = 0, lost_commands = 0, errors = 0, parse_failures = 0;
};

/// "[plugin] player N <slot> slot: calls=.. exceptions=.. overruns=.. fallbacks=.. fwm_missing=.. max_ms=.."
struct SlotStats {
  int unum = 0;
  std::string slot;
  long calls = 0, exceptions = 0, overruns = 0, fallbacks = 0, fwm_missing = 0;
  double max_ms = 0;
};

struct ConsoleReport {
  std::vector<PlayerSummary> summaries;
  std::vector<SlotStats> slots;
  /// Lines that tell of a problem: "[plugin] ..." lines other than the role and slot-statistics
  /// ones (load errors, exceptions, overruns), fullback-player warnings and errors, fullback-team
  /// lines other than "started player", and sanitizer reports.
  std::vector<std::string> problems;
};

/// Reads every summary, slot statistics and problem line of a team's console output.
ConsoleReport read_console(std::string_view text);

/// The sim's --result JSON.
struct SimResult {
  std::string team_l, team_r;
  int score_l = 0, score_r = 0;
  int cycles = 0, steps = 0, missed_cycles = 0;
  std::string end_reason;
  int disconnects = 0;              ///< all of them, the byes at time_over included
  int disconnects_during_game = 0;  ///< before time_over
};
/// Throws std::runtime_error when the text is not the sim's result.
SimResult read_sim_result(std::string_view json);

/// What a game log shows.
struct GameLogSummary {
  int shows = 0;                ///< (show ...) lines
  int last_time = -1;           ///< time of the last show
  bool time_over = false;       ///< a (playmode T time_over) line
  int left_players = 0;         ///< most players on the field in one show (they leave at time_over)
  int right_players = 0;
  int kicks = 0;                ///< most kicks in one show: the sum of the players' kick counts
  double ball_max_dist = 0;     ///< farthest the ball got from the centre mark
  double ball_path = 0;         ///< length of the ball's path, show to show
};
GameLogSummary read_game_log(std::string_view text);

}  // namespace fullback::integration

#pragma once
// One finished match of an experiment arm, as stored in <out>/<arm>/match_K/result.txt so that a
// re-run plays only the missing matches. Besides fullback-match's result it keeps what the
// report needs to rule out speed as the cause of a difference: each team's command latency
// (from its players' exit summary lines) and the same-cycle kick contests of the game log.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fullback/experiment/kick_contests.h>
#include <fullback/match/match_stats.h>

namespace fullback::experiment {

/// The players' latency of one team in one match: the mean over its players of their p50 and
/// p99 (latency_p50_ms / latency_p99_ms in "fullback-player ..." lines); players = 0 when the
/// team printed none (e.g. helios-base).
struct TeamLatency {
  int players = 0;
  double p50_ms = 0;
  double p99_ms = 0;
  double max_p99_ms = 0;
};

/// Reads the exit summary lines of a team's console output.
TeamLatency read_team_latency(std::string_view console);

struct MatchRecord {
  match::MatchResult result;     ///< from the team under test's view (goals_for = the arm's)
  int half_time_seconds = 0;     ///< what it was played with: a re-run with other options replays it
  std::string server;
  std::string opponent;          ///< the opponent's team name: another opponent replays it too
  TeamLatency arm_latency, opponent_latency;
  bool contests_read = false;    ///< the game log was readable
  int contests = 0, contests_won = 0, contests_lost = 0;  ///< from the arm's side
};

/// Writes the record atomically (a temporary file renamed), so an interrupted run leaves either
/// the whole record or none.
void write_record(const std::filesystem::path& file, const MatchRecord& r);
/// Reads a record; nullopt when the file is missing or not a complete record (then the match
/// is played again).
std::optional<MatchRecord> read_record(const std::filesystem::path& file);

/// Fills the arm's view of the kick contests from a game log's stats and the arm's side.
void apply_contests(const KickContestReport& log, bool arm_on_right, MatchRecord& r);

}  // namespace fullback::experiment

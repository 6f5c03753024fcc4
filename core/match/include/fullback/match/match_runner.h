#pragma once
// Plays a series of matches between two team start commands on fullback-sim or rcssserver,
// on this machine (several at once on separate port triples) or on a Slurm cluster (see
// series_backend.h), and collects their results.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <fullback/match/backend_options.h>
#include <fullback/match/match_stats.h>
#include <fullback/match/shot_counter.h>

namespace fullback::match {

struct RunnerConfig {
  std::string server;                     ///< executable: fullback-sim or rcssserver
  std::vector<std::string> server_args;   ///< extra server::name=value options
  /// Team start commands (run with /bin/sh -c). Placeholders: {host} {port} {olcoach_port}
  /// {match} {logdir}.
  std::string left_cmd;
  std::string right_cmd;
  std::string left_name = "left";
  std::string right_name = "right";
  int matches = 10;
  int jobs = 1;
  int base_port = 17000;                  ///< match slot k uses base_port + 10 k .. + 2
  int half_time_seconds = 300;            ///< server::half_time (seconds; 300 = 3000 cycles)
  bool synch_mode = true;
  bool alternate_sides = false;           ///< odd matches put the team under test on the right
  double timeout_seconds = 1800;          ///< per match, then the match is invalid
  int min_players = 11;                   ///< per team, else the match is invalid (0: no check)
  double right_team_delay_seconds = 1.5;  ///< so the left command connects first and gets side l
  double team_exit_grace_seconds = 3.0;   ///< after the server exits, before teams are stopped
  std::string out_dir = "match-out";
  ShotOptions shots;                      ///< how shots are counted from each match's .rcg
  /// Where the matches run (default: here, `jobs` at once). A new field above must also be
  /// written and read by series_spec.cpp, which hands the configuration to Slurm tasks.
  BackendOptions backend;
};

/// Called after each finished match with all results so far.
using ProgressFn = std::function<void(const std::vector<MatchResult>& done, int total)>;

/// Plays matches 0..cfg.matches-1 on cfg.backend; results sorted by index, one per match (a
/// match that could not be played is there with valid = false and its reason). Each match
/// writes to cfg.out_dir/match_N/ whatever the backend.
std::vector<MatchResult> run_series(const RunnerConfig& cfg, const ProgressFn& progress);

/// Plays one match (server and both teams on this machine, server ports port..port+2) into
/// cfg.out_dir/match_<index>/ and reads its result. What every backend runs for each match.
MatchResult play_match(const RunnerConfig& cfg, int index, int port);

/// Replaces {name} placeholders; unknown placeholders are left as they are.
std::string expand_placeholders(std::string_view cmd, std::string_view host, int port, int olcoach_port, int match,
                                std::string_view logdir);

/// Reads a server's console output: the last "Score: a - b" line (left first) and the number
/// of player disconnections. Returns false when no score line is present.
struct ServerOutcome {
  int left_goals = 0;
  int right_goals = 0;
  int disconnects = 0;
  int cycles = 0;   ///< last cycle mentioned, 0 if unknown
  /// Teams in the order their first player connected ("A new (vN) player (TEAM UNUM)
  /// connected." on both servers) and how many of their players connected.
  std::string team[2];
  int players[2] = {0, 0};
  bool saw_connections = false;
};
bool parse_server_output(std::string_view text, ServerOutcome& out);

/// Why a match whose server output lists connections is not a fair match: a team that never
/// came or came with fewer than min_players (a team whose players all failed on a config error
/// would otherwise hand the other team the left side and its goals). Empty when it is fine or
/// when the output lists no connections at all (min_players 0 turns the check off).
std::string team_shortfall(const ServerOutcome& o, int min_players);

/// Fills a valid result's shots from its game log. The team under test's side is under_test_on_right,
/// unless the log's team names show the two labels the other way round (a team that connected
/// late got the other side): then the goals are swapped too. Unreadable log: shots stay -1 and
/// shots_note says why.
void apply_game_log(const RcgShotReport& log, std::string_view under_test_name, std::string_view opponent_name,
                    MatchResult& r);

}  // namespace fullback::match

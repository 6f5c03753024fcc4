#pragma once
// Command-line options of fullback-player, parsed without side effects so they are testable.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fullback/agent/log.h>

namespace fullback::agent {

struct PlayerOptions {
  std::string host = "127.0.0.1";
  int port = 6000;              ///< player port; the online coach uses port + 2 unless --port is given
  bool port_given = false;
  std::string team = "Fullback";
  bool goalie = false;
  bool coach = false;           ///< online coach mode
  int reconnect_unum = 0;       ///< > 0: (reconnect TEAM N) instead of init
  double version = 19;          ///< protocol version, 18 or 19
  LogLevel log_level = LogLevel::Warn;
  std::string log_dir;          ///< non-empty: write a per-player debug log there
  std::string team_config;      ///< team configuration file, for a configured DecisionMaker
  std::string wm_accuracy_dir;  ///< non-empty: per-cycle WM-vs-FWM error CSV <team>-<unum>.wm.csv there
  std::string belief_log_dir;   ///< non-empty: per-cycle WM beliefs <team>-<unum>.belief there (replay overlay)
  bool team_talk = true;        ///< say the ball / players and listen to the teammate nearest the ball
  double server_wait_seconds = 5;  ///< no message for this long: the server is gone
  int init_attempts = 5;        ///< init datagrams sent before giving up
  double init_timeout_seconds = 1; ///< wait for an init reply, per attempt
  // Kick-decision dataset (docs/dataset.md); each overrides the team file's [dataset].
  std::string dataset_dir;      ///< non-empty: write the dataset there (turns it on)
  int dataset_match = -1;       ///< >= 0: the match number in every row
  bool dataset_truth = false;   ///< also the fullstate features (.truth.npy)

  /// The port the first datagram goes to.
  int connect_port() const { return coach && !port_given ? port + 2 : port; }
};

struct ParsedOptions {
  enum class Outcome { Run, Help, Error } outcome = Outcome::Run;
  PlayerOptions options;
  std::string error;            ///< what is wrong, naming the option
};

/// Parses arguments (without the program name). Accepts "--name value" and "--name=value".
ParsedOptions parse_player_options(std::span<const std::string_view> args);
/// Same, from main's argc/argv.
ParsedOptions parse_player_options(int argc, const char* const* argv);

std::string player_usage(std::string_view program);

/// True when `team` is a valid team name: 1..15 chars of letters, digits, '_', '-', '+'.
bool valid_team_name(std::string_view team);

}  // namespace fullback::agent

#pragma once
// Command-line options of fullback-coach, parsed without side effects so they are testable.
#include <span>
#include <string>
#include <string_view>

namespace fullback::coach {

struct CoachOptions {
  std::string team_file;            ///< team TOML (roles and [coach]); empty = the built-in 4-3-3
  std::string team_name;            ///< overrides the team file's name
  std::string host;                 ///< empty: the team file's (else 127.0.0.1)
  int port = 0;                     ///< online-coach port; 0: the team file's coach_port (else 6002)
  double version = 0;               ///< 0: the team file's protocol_version (else 19)
  double init_wait_seconds = 10;    ///< keep asking while the server says no_such_team
  double server_wait_seconds = 5;   ///< no message for this long: the server is gone
  bool quiet = false;               ///< no per-change lines
};

struct ParsedCoachOptions {
  enum class Outcome { Run, Help, Error } outcome = Outcome::Run;
  CoachOptions options;
  std::string error;                ///< names the bad option
};

ParsedCoachOptions parse_coach_options(std::span<const std::string_view> args);
std::string coach_usage();

}  // namespace fullback::coach

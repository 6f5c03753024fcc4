#pragma once
// Plays one short synch-mode match on fullback-sim with the real programs (fullback-team with
// its online coach, or built-in fullback-players). Ports: a free triple P, P+1, P+2 is probed
// (fullback-team puts its coach on P + 2), and the sim's own "player port" line confirms it
// bound them, else another triple is tried; so parallel tests and other users never collide.
// Everything the match writes stays in the spec's work_dir.
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "match_outputs.h"

namespace fullback::integration {

/// Where the programs under test are (the build tree's, given by CMake).
struct Programs {
  std::filesystem::path sim, team, player;
  std::filesystem::path plugin_dir;  ///< put on FULLBACK_PLUGIN_PATH for the players
};

struct TeamSpec {
  std::string name;                 ///< team name on the server (the shipped team files all say "Fullback")
  std::filesystem::path team_file;  ///< empty: fullback-players without --team-config (the default team)
};

struct MatchSpec {
  TeamSpec left, right;
  int half_seconds = 10;                  ///< server::half_time: 10 s = 100 cycles a half
  std::vector<std::string> server_args;   ///< extra server::name=value options
  std::filesystem::path work_dir;         ///< created empty; logs, result and game log go here
  std::chrono::seconds timeout{240};      ///< whole match, then everything is stopped
};

struct MatchRun {
  std::string failure;          ///< why the match could not be judged (no ports, timeout, no result); empty when it ran
  int sim_exit = -1;
  int left_exit = -1, right_exit = -1;  ///< the team launchers' exit codes (built-in: the worst player's)
  SimResult result;
  GameLogSummary game_log;
  ConsoleReport left, right;    ///< each team's console: summaries, slot statistics, problems
  std::string sim_console;
  double wall_seconds = 0;
  std::filesystem::path dir;
};

MatchRun play_match(const Programs& programs, const MatchSpec& spec);

}  // namespace fullback::integration

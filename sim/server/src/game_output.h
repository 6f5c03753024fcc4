#pragma once
// What a finished game leaves behind: the game log's file name (rcssserver's incomplete.rcg,
// renamed to "<date>Left_2-vs-Right_1.rcg" at the end) and the JSON result.
#include <string>

#include <fullback/sdk/params.h>
#include <fullback/sim/server/server.h>
#include <fullback/sim/server/server_config.h>

namespace fullback::sim::server {

/// --game-log if given, else game_log_dir / (game_log_fixed_name or "incomplete") + ".rcg".
std::string initial_game_log_path(const ServerConfig& cfg, const ServerParams& sp);

/// Renames the log at `path` to rcssserver's final name (dated if game_log_dated); returns the
/// new path.
std::string rename_finished_log(const std::string& path, const ServerParams& sp, const MatchResult& r);

std::string match_result_json(const MatchResult& r);

}  // namespace fullback::sim::server

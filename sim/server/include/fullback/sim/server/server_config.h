#pragma once
// Command-line configuration of fullback-sim: rcssserver-style `server::name=value` and
// `player::name=value` options (also with a leading - or --) plus our own options.
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include <fullback/sdk/world_state.h>

namespace fullback::sim::server {

struct ServerConfig {
  GameParams params;                ///< server/player params with rcssserver defaults + overrides
  std::optional<std::uint64_t> seed;  ///< --seed N: simulator noise seed (time based otherwise)
  std::string host = "127.0.0.1";   ///< --host: address to bind (loopback by default)
  std::string result_file;          ///< --result FILE: JSON result at the end
  std::string game_log_file;        ///< --game-log FILE: overrides the rcssserver log naming
  int max_cycles = -1;              ///< --max-cycles N: stop after N steps (tests, benchmarks)
  bool quiet = false;               ///< --quiet: no console lines
  bool help = false;
};

/// Parses argv[1..]. On error returns nullopt and sets `error` to a message naming the option.
std::optional<ServerConfig> parse_server_args(std::span<const char* const> args, std::string& error);

/// The --help text.
std::string server_usage();

}  // namespace fullback::sim::server

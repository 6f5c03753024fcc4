#pragma once
// Parsers for the connection messages on the shared ports (docs/protocol.md §2-3): player
// (init ...)/(reconnect ...), online coach (init ...) and trainer (init ...). Each yields
// either a request or the exact error token rcssserver replies with.
#include <optional>
#include <string>
#include <string_view>

namespace fullback::sim::server {

struct PlayerInitRequest {
  bool reconnect = false;
  std::string team;
  double version = 3.0;   ///< no (version ...) clause: protocol 3
  bool goalie = false;
  int unum = 0;           ///< reconnect only
};

struct CoachInitRequest {
  std::string team;       ///< online coach only
  std::string coach_name;
  double version = 5.0;
};

/// Result of a parse: request or error token (e.g. "illegal_command_form").
template <class Request>
struct InitParse {
  std::optional<Request> request;
  std::string_view error;
};

InitParse<PlayerInitRequest> parse_player_init(std::string_view msg);
InitParse<CoachInitRequest> parse_coach_init(std::string_view msg);
/// Trainer: `(init [(version V)])`; default version 3.
InitParse<CoachInitRequest> parse_trainer_init(std::string_view msg);

/// Team names: 1..15 characters from '+'..'_' (ASCII), letters and digits.
bool valid_team_name(std::string_view name);

/// Splits an S-expression message into tokens: "(", ")", quoted strings (with quotes) and words.
/// Returns false on a missing closing quote.
bool tokenize_sexp(std::string_view msg, std::string_view* tokens, std::size_t capacity, std::size_t& count);

}  // namespace fullback::sim::server

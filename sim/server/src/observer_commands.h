#pragma once
// The commands the online coach and the trainer share (docs/protocol.md §11, §12): eye, look,
// team_names, check_ball, done and compression, over a datagram's tokens.
#include <cstddef>
#include <string_view>

#include <fullback/sim/server/sensors.h>

#include "client.h"

namespace fullback::sim::server {

class ServerCore;

/// A tokenised coach or trainer command: tokens[0] is "(", tokens[1] the keyword.
struct ObserverCommand {
  const std::string_view* tokens;
  std::size_t count;
  std::string_view keyword() const { return tokens[1]; }
};

/// Splits `datagram` (up to its NUL) into at most `capacity` tokens; false if it is no
/// "(keyword ...)" form.
bool tokenize_observer_command(std::string_view datagram, std::string_view* tokens, std::size_t capacity,
                               std::size_t& count);

/// Runs the command if it is one of the shared ones (answering `client`) and returns true;
/// `names` are the team names as this observer sees them.
bool run_shared_observer_command(ServerCore& core, Client& client, const ObserverCommand& cmd, const TeamNames& names);

/// Parses a whole token as a number ("+1" allowed).
bool parse_number(std::string_view word, double& value);

}  // namespace fullback::sim::server

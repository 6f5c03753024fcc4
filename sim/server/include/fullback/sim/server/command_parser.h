#pragma once
// Server-side parser for player datagrams: text -> typed commands (docs/protocol.md §7).
// A datagram may hold several commands; they are returned in order up to the first one that
// does not match the grammar, which sets `illegal` (the server executes the earlier ones and
// then answers (error illegal_command_form)). No allocation: results go into a fixed array.
#include <array>
#include <cstddef>
#include <string_view>

#include <fullback/sim/server/client_command.h>

namespace fullback::sim::server {

struct ParsedDatagram {
  static constexpr std::size_t kMaxCommands = 32;
  std::array<ClientCommand, kMaxCommands> commands{};
  std::size_t count = 0;
  bool illegal = false;          ///< a command failed to parse (or too many commands)
  bool not_null_terminated = false;
  bool say_too_long = false;     ///< a say longer than say_msg_size was dropped silently

  void clear() { count = 0; illegal = false; not_null_terminated = false; say_too_long = false; }
};

struct CommandParserOptions {
  int say_msg_size = 10;
};

/// Parses one datagram as received (may end with a NUL; bytes after the first NUL are ignored).
void parse_player_datagram(std::string_view datagram, const CommandParserOptions& opts, ParsedDatagram& out);

/// The characters rcssserver accepts in a player's say message.
bool is_say_char(char c);

}  // namespace fullback::sim::server

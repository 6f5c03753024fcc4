#pragma once
// Encodes player commands into the text the server accepts, rejecting out-of-range
// arguments with a reason instead of letting the server answer (error illegal_command_form).
// Writes into a caller-provided buffer: no allocation.
#include <cstddef>
#include <span>
#include <string_view>

#include <fullback/sdk/commands.h>

namespace fullback::protocol {

struct EncodeResult {
  std::size_t size = 0;          ///< bytes written (no trailing NUL)
  bool ok = true;
  std::string_view error;        ///< static text naming the bad command/argument when !ok
};

/// Limits used for range checks; defaults are rcssserver 19's (server_param).
struct CommandLimits {
  double min_dash_power = 0, max_dash_power = 100;
  double min_dash_angle = -180, max_dash_angle = 180;
  double minpower = -100, maxpower = 100;
  double minmoment = -180, maxmoment = 180;
  double minneckmoment = -180, maxneckmoment = 180;
  double min_catch_angle = -90, max_catch_angle = 90;
  int say_msg_size = 10;
};

/// Encodes every command of a cycle, body command first, as one datagram body. A command
/// that fails its range check makes the whole result !ok (nothing partial is meant to be sent).
/// Order: body, leg dash, turn_neck, change_view, change_focus, pointto, attentionto, say
/// (as helios-base sends them; say last because the unquoted form would swallow the rest).
EncodeResult encode_commands(const CommandSet& cmds, const CommandLimits& limits, std::span<char> out);
/// The same with "(done)" for synch mode, placed before say as helios-base does.
EncodeResult encode_commands(const CommandSet& cmds, const CommandLimits& limits, std::span<char> out,
                             bool with_done);

// Connection-level commands.
EncodeResult encode_init(std::string_view team, double version, bool goalie, std::span<char> out);
EncodeResult encode_reconnect(std::string_view team, int unum, std::span<char> out);
EncodeResult encode_coach_init(std::string_view team, double version, std::span<char> out);
/// Trainer (offline coach): (init (version V)).
EncodeResult encode_trainer_init(double version, std::span<char> out);
EncodeResult encode_bye(std::span<char> out);
EncodeResult encode_done(std::span<char> out);
EncodeResult encode_synch_see(std::span<char> out);
EncodeResult encode_compression(int level, std::span<char> out);
/// (ear (on|off [our|opp] [partial|complete]))
EncodeResult encode_ear(bool on, std::string_view team, std::string_view mode, std::span<char> out);

}  // namespace fullback::protocol

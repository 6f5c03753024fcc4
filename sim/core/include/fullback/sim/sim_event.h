#pragma once
// What a step or a command tells the outside world: referee messages the server turns into
// `(hear T referee MSG)`, and per-command errors it turns into `(error ...)` replies.
#include <cstdint>

#include <fullback/sdk/commands.h>
#include <fullback/sdk/types.h>

namespace fullback::sim {

/// One referee message ("play_on", "goal_l_1", "yellow_card_r_5", "goalie_catch_ball_l", ...).
struct RefereeMessage {
  int time = 0;               ///< the cycle to print in `(hear TIME referee MSG)`
  FixedText<32> text;
};

/// Why a command had no effect. The server replies with an error only for TooManyMoves.
enum class CommandResult : std::uint8_t {
  Done,            ///< executed
  Ignored,         ///< silently ignored (flag already set, frozen, wrong mode, ...)
  Failed,          ///< executed but missed (kick out of range, failed tackle/catch)
  TooManyMoves,    ///< `(error too_many_moves)`
  NoSuchPlayer,
};

}  // namespace fullback::sim

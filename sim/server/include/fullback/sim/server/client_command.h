#pragma once
// Typed player commands as the server receives them (docs/protocol.md §7). Body commands reuse the
// sdk value types; the rest are server-side forms that keep what the text said (team tokens,
// ear switches) so the server can resolve them against the registered teams.
#include <cstdint>
#include <variant>

#include <fullback/sdk/commands.h>

namespace fullback::sim::server {

/// How a command names a team: relative (our/opp), absolute side (l/r), or by name.
struct TeamRef {
  enum class Kind : std::uint8_t { Any, Our, Opp, Left, Right, Name } kind = Kind::Any;
  FixedText<16> name;  ///< for Kind::Name
};

struct LongKick { double power = 0; double dir = 0; };
struct AttentionToCmd { TeamRef team; int unum = 0; };
struct EarCmd {
  bool on = true;
  TeamRef team;             ///< Kind::Any: both teams
  bool partial = true;      ///< the switch applies to partial messages
  bool complete = true;     ///< ... and/or to complete ones
};
struct ClangVer { int min = 0; int max = 0; };
struct SenseBodyReq {};
struct ScoreReq {};
struct SynchSeeReq {};
struct GaussianSeeReq {};
struct CompressionReq { int level = 0; };
struct DoneCmd {};
struct ByeCmd {};

using ClientCommand = std::variant<Dash, BipedalDash, Turn, Kick, Tackle, Catch, Move, LongKick,
                                   TurnNeck, ChangeView, ChangeFocus, Say, PointTo, PointToOff,
                                   AttentionToCmd, AttentionToOff, EarCmd, ClangVer, SenseBodyReq,
                                   ScoreReq, SynchSeeReq, GaussianSeeReq, CompressionReq, DoneCmd,
                                   ByeCmd>;

}  // namespace fullback::sim::server

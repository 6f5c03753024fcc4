#pragma once
// Player commands with rcssserver's immediate semantics (docs/protocol.md §7): kick, tackle, catch
// and move act on receipt; turn and turn_neck set angles committed at the next step; dash is
// queued on the legs and applied at the start of the next step. `index` is the player's slot.
#include <fullback/sdk/commands.h>
#include <fullback/sim/sim_context.h>

namespace fullback::sim {

CommandResult apply_command(SimContext& ctx, int index, const Dash& c);
CommandResult apply_command(SimContext& ctx, int index, const BipedalDash& c);
CommandResult apply_command(SimContext& ctx, int index, const Turn& c);
CommandResult apply_command(SimContext& ctx, int index, const Kick& c);
CommandResult apply_command(SimContext& ctx, int index, const Tackle& c);
CommandResult apply_command(SimContext& ctx, int index, const Catch& c);
CommandResult apply_command(SimContext& ctx, int index, const Move& c);
CommandResult apply_command(SimContext& ctx, int index, const BodyCommand& c);
CommandResult apply_command(SimContext& ctx, int index, const TurnNeck& c);
CommandResult apply_command(SimContext& ctx, int index, const ChangeView& c);
CommandResult apply_command(SimContext& ctx, int index, const ChangeFocus& c);
CommandResult apply_command(SimContext& ctx, int index, const PointTo& c);
CommandResult apply_command(SimContext& ctx, int index, const PointToOff& c);
/// A whole cycle's commands in the order the server would parse one datagram.
CommandResult apply_commands(SimContext& ctx, int index, const CommandSet& c);

/// true if the ball is within the player's kickable area.
bool ball_kickable(const SimContext& ctx, const Player& p);

}  // namespace fullback::sim

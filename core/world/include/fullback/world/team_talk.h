#pragma once
// Who tells the team what (the default say policy, applied by the player session when the
// decision itself said nothing). A listener hears one teammate message per cycle, the
// attentionto target's first (docs/physics.md §11), so:
//   * a player who sees the ball while a teammate has it at his feet reports their two players
//     he sees nearest it beyond the visible distance (the holder sees the ball himself and
//     senses the nearest players; he lacks who is coming);
//   * a player who sees the ball this cycle says it (position, velocity, his own position);
//     when he kicks it, the velocity his kick gives it (fullback/world/kick_model.h), so his
//     listeners know of the kick a cycle before they could see it; not when he tackles or
//     catches (the outcome is not known);
//   * otherwise, on every third cycle (by his number) and only when two teammates are nearer
//     the ball than he is, he reports the two identified players he sees nearest the ball (a
//     listener whose first choice is silent takes a random speaker: the ball seen by someone
//     else matters more, and players near the ball are who the others listen to);
//   * everybody listens first to the teammate nearest the ball, who most likely sees it.
// Messages: fullback/protocol/team_message.h. No allocation.
#include <optional>

#include <fullback/protocol/team_message.h>
#include <fullback/sdk/commands.h>
#include <fullback/sdk/world_state.h>

namespace fullback::world {

/// This cycle's message, or nothing when there is nothing fresh to tell.
std::optional<protocol::TeamMessageText> compose_team_message(const WorldState& ws, const CommandSet& decided);

/// The teammate to listen to first (his number), 0 when no teammate is known.
int attention_target(const WorldState& ws);

}  // namespace fullback::world

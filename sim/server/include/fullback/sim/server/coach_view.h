#pragma once
// The global view of online coaches and the trainer (docs/protocol.md §11): (see_global ...) and
// the body of (ok look ...), in global unmirrored coordinates.
#include <string_view>

#include <fullback/sdk/world_state.h>
#include <fullback/sim/match_state.h>
#include <fullback/sim/server/sensors.h>
#include <fullback/sim/server/text_buffer.h>

namespace fullback::sim::server {

/// head: "see_global" or "ok look". `look` = true keeps only the `t` flag (as (ok look ...)).
void write_global_view(TextBuffer& out, std::string_view head, const MatchState& st, const GameParams& gp,
                       const TeamNames& names, bool look);

/// check_ball classification: in_field, goal_l, goal_r or out_of_field.
std::string_view ball_position_name(const MatchState& st, const GameParams& gp);

}  // namespace fullback::sim::server

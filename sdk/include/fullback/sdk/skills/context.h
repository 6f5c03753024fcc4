#pragma once
// Small accessors the skills share: the parameters a WorldState points to and the self's type.
#include <fullback/sdk/world_state.h>

namespace fullback::skills {

/// True if ws carries parameters and is marked valid; skills write nothing otherwise.
inline bool usable(const WorldState& ws) { return ws.valid && ws.params != nullptr; }
inline const ServerParams& server_params(const WorldState& ws) { return ws.params->server; }
inline const PlayerType& self_type(const WorldState& ws) { return ws.params->type(ws.self.type_id); }
/// Type of another player (type 0 when unknown).
inline const PlayerType& player_type(const WorldState& ws, const PlayerInfo& p) { return ws.params->type(p.type_id); }

/// Number of valid entries of ws.players (clamped: a corrupt count never indexes out of range).
inline int known_players(const WorldState& ws) { return ws.player_count < 0 ? 0 : ws.player_count > kMaxPlayers ? kMaxPlayers : ws.player_count; }

/// Own penalty area in the own-team frame (our goal at x = -52.5).
inline bool in_our_penalty_area(Vec2 p, double margin = 0.0) {
  return p.x <= -52.5 + 16.5 + margin && p.x >= -52.5 - margin && std::fabs(p.y) <= 20.16 + margin;
}
/// Opponents' penalty area in the own-team frame.
inline bool in_their_penalty_area(Vec2 p, double margin = 0.0) {
  return p.x >= 52.5 - 16.5 - margin && p.x <= 52.5 + margin && std::fabs(p.y) <= 20.16 + margin;
}

}  // namespace fullback::skills

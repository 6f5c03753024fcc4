#pragma once
// Everything the physics and referee functions act on, bundled so the free functions below
// can be used without a Simulator (a Simulator owns one of each).
#include <vector>

#include <fullback/sdk/world_state.h>
#include <fullback/sim/match_state.h>
#include <fullback/sim/rng.h>
#include <fullback/sim/sim_event.h>

namespace fullback::sim {

struct SimContext {
  MatchState& state;
  const GameParams& params;
  Rng& rng;
  std::vector<RefereeMessage>& messages;
  bool referee = true;            ///< automatic referees active

  const ServerParams& sp() const { return params.server; }
  const PlayerType& type_of(const Player& p) const { return params.type(p.type); }
  Player& player(int index) { return state.players[index]; }
  /// Queues a referee message at the current time.
  void announce(std::string_view text) {
    RefereeMessage m;
    m.time = state.time;
    m.text.assign(text);
    messages.push_back(m);
  }
};

}  // namespace fullback::sim

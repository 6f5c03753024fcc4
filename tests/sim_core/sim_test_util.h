#pragma once
// Small helpers for the simulator unit tests: a noise-free simulator and stepping utilities.
#include <string>
#include <vector>

#include <fullback/sim/simulator.h>

namespace fullback::sim::test {

/// Default parameters with every noise source off, one player type, no penalty shoot-out.
inline GameParams noise_free_params() {
  GameParams gp;
  auto& sp = gp.server;
  sp.player_rand = sp.ball_rand = sp.kick_rand = 0.0;
  sp.tackle_rand_factor = 0.0;
  sp.wind_none = true;
  sp.penalty_shoot_outs = false;
  sp.foul_detect_probability = 0.0;
  gp.types[0].kick_rand = 0.0;
  gp.types[0].foul_detect_probability = 0.0;
  gp.type_count = 1;
  return gp;
}

/// Every referee message text since the last clear, in order.
inline std::vector<std::string> message_texts(const Simulator& sim) {
  std::vector<std::string> out;
  for (const auto& m : sim.messages()) out.emplace_back(m.text.view());
  return out;
}

/// Steps until the play mode differs from `mode` (at most `max_steps`); returns the steps done.
inline int step_until_mode_changes(Simulator& sim, int max_steps = 100) {
  const PlayMode start = sim.state().play_mode;
  for (int i = 1; i <= max_steps; ++i) {
    sim.step();
    if (sim.state().play_mode != start) return i;
  }
  return -1;
}

inline bool contains(const std::vector<std::string>& v, const std::string& s) {
  for (const auto& x : v) {
    if (x == s) return true;
  }
  return false;
}

}  // namespace fullback::sim::test

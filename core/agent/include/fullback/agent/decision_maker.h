#pragma once
// What the player loop asks once per cycle. The plugin host's role-configured behaviour
// implements it (tests use small ones), so the loop does not know about plugins.
#include <fullback/sdk/commands.h>
#include <fullback/sdk/world_state.h>

namespace fullback::agent {

struct DecisionInput {
  const WorldState& wm;        ///< noisy world model, always present
  const WorldState* fwm;       ///< fullstate world model; nullptr when the server sends no fullstate
  double budget_ms;            ///< wall time the decision may take this cycle
};

class DecisionMaker {
 public:
  virtual ~DecisionMaker() = default;
  /// Fills `out` with this cycle's commands. Must not throw; implementations guard their parts.
  virtual void decide(const DecisionInput& in, CommandSet& out) = 0;
  /// Called once when the player leaves (bye, server gone, signal).
  virtual void on_exit() {}
};

}  // namespace fullback::agent

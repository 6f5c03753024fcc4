#pragma once
// Sees each kick the kick plugin decided, with both worlds of that cycle: how the dataset
// writer gets "noisy view -> what the chain chose". The host's fallback kicks are not shown
// (they are not the plugin's decision). Called on the player's thread, inside its cycle.
#include <fullback/agent/decision_maker.h>
#include <fullback/sdk/kick_decision.h>
#include <fullback/sdk/world_state.h>

namespace fullback::host {

class KickObserver {
 public:
  virtual ~KickObserver() = default;
  /// `decided_on` is the world the kick slot decided on (in.wm or *in.fwm). Must not throw.
  virtual void on_kick(const agent::DecisionInput& in, const WorldState& decided_on, const KickDecision& d) noexcept = 0;
  /// The player leaves: write out what is buffered.
  virtual void finish() noexcept {}
};

}  // namespace fullback::host

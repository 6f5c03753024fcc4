#pragma once
// Turning the chosen first action into this cycle's command (through the SDK skills) and the
// KickDecision label.
#include <fullback/kick_chain/chain_types.h>
#include <fullback/sdk/actions.h>
#include <fullback/sdk/behaviours.h>

namespace fullback::kick_chain {

/// Executes `a` (nullptr: hold, the root was best) on the real world and returns its label.
/// Falls back to hold, then to a clearing kick away from opponents, when a skill finds no plan.
KickDecision execute(const Scene& sc, const ChainAction* a, const WorldView& w, Actions& act);

}  // namespace fullback::kick_chain

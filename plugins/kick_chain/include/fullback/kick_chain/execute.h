#pragma once
// Turning the chosen first action into this cycle's command (through the SDK skills) and the
// KickDecision label.
#include <fullback/kick_chain/chain_config.h>
#include <fullback/kick_chain/chain_types.h>
#include <fullback/kick_chain/evaluator.h>
#include <fullback/sdk/actions.h>
#include <fullback/sdk/behaviours.h>

namespace fullback::kick_chain {

/// Length of the run of dribbles the chain starts with, from `ball`, while they keep (within
/// 40 degrees) the first one's direction; 0 when the path does not start with a dribble.
double carry_length(const ChainPath& path, Vec2 ball);

/// Executes `a` on the real world and returns its label. `a` nullptr: nothing was likely enough
/// (the holder is pressed); with the search's `root` state: a last-resort shot in range, else
/// hold when the held ball stays clear of the opponents, else clear (without `root`: hold).
/// `carry_len`: for a dribble, how far the chain keeps dribbling that way (0: the action's own length).
/// Falls back to hold, then to a clearing kick away from opponents, when a skill finds no plan.
KickDecision execute(const Scene& sc, const ChainConfig& cfg, const PredictState* root, const ChainAction* a, const WorldView& w, Actions& act,
                     double carry_len = 0.0);

}  // namespace fullback::kick_chain

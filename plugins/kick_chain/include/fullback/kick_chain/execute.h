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

/// What the plugin knows beyond the chosen action.
struct ExecuteHints {
  const PredictState* root = nullptr;  ///< the search's root state (nullptr: no search ran)
  double carry_len = 0.0;              ///< a dribble's run (carry_length), 0: its own length
  int max_kicks = 3;                   ///< smart kick budget: fewer when a multi-kick plan is under way
};

/// Executes `a` on the real world and returns its label. `a` nullptr: nothing was likely enough
/// (the holder is pressed); with a root state: a last-resort shot in range, else hold when the
/// held ball stays clear of the opponents, else clear (without one: hold). `kicks_planned` gets
/// the smart kick's plan length for passes and shots (0 otherwise).
KickDecision execute(const Scene& sc, const ChainConfig& cfg, const ChainAction* a, const WorldView& w, Actions& act,
                     const ExecuteHints& hints = {}, int* kicks_planned = nullptr);

}  // namespace fullback::kick_chain

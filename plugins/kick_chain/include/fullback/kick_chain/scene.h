#pragma once
// Building the per-cycle scene and the root state from the world, and advancing a predicted
// state by one action (opponents close in on the ball at their speed).
#include <fullback/kick_chain/chain_config.h>
#include <fullback/kick_chain/chain_types.h>
#include <fullback/sdk/world_view.h>

namespace fullback::kick_chain {

/// Fills sc and root from the world (self is mate 0 and the root holder). False when the world
/// is not usable (no parameters, invalid), in which case nothing should be searched.
bool build_scene(const WorldView& w, const ChainConfig& cfg, Scene& sc, PredictState& root);

/// Their offside line in s: the second-last opponent's x, or the ball's when ahead; never < 0.
double offside_line(const Scene& sc, const PredictState& s);

/// The state after action a: the ball with its next holder, opponents moved towards it.
void apply_action(const Scene& sc, const ChainConfig& cfg, const PredictState& s, const ChainAction& a, PredictState& out);

}  // namespace fullback::kick_chain

#pragma once
// Fields derived from the estimated state just before a decision: ball distance, kickable,
// tackle / foul / catch probabilities, distances of every player to self and ball, and the
// offside line. Shared by the noisy and the fullstate world model.
#include <fullback/sdk/world_state.h>

namespace fullback::world {

/// Probability that a tackle succeeds with the ball at `ball_rel` (ball minus player, rotated
/// into the player's body frame), docs/physics.md §8.1; `exponent` is tackle_exponent or
/// foul_exponent.
double tackle_success_probability(Vec2 ball_rel, const ServerParams& sp, double exponent);

/// Best catch probability over the allowed catch directions (docs/physics.md §9), 0 outside reach.
double catch_success_probability(Vec2 ball_rel, const ServerParams& sp, const PlayerType& type);

void fill_derived(WorldState& ws, const GameParams& params);

}  // namespace fullback::world

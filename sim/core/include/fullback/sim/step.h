#pragma once
// One simulation step in rcssserver's order (docs/physics.md §2).
#include <fullback/sim/sim_context.h>

namespace fullback::sim {

void step(SimContext& ctx);

/// Resolves ball/player and player/player overlaps (docs/physics.md §10), as after every move.
void resolve_collisions(SimContext& ctx);

/// Puts every enabled player back to full stamina (trainer `recover`, kick-off of a half).
void recover_all(SimContext& ctx);

}  // namespace fullback::sim

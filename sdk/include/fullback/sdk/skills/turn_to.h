#pragma once
// Turning the body towards an angle or a point, inertia-aware (docs/physics.md §5.1).
#include <fullback/sdk/commands.h>
#include <fullback/sdk/export.h>
#include <fullback/sdk/world_state.h>

namespace fullback::skills {

/// Writes the Turn that brings the body closest to angle_deg (global, degrees) this cycle.
/// Returns the rotation (degrees, signed) the server will apply; 0 and nothing written when the
/// world state is not usable.
FULLBACK_SDK_API double turn_to_angle(const WorldState& ws, double angle_deg, CommandSet& cmd);
/// Same, facing point as seen from the position the player will be at after this step.
FULLBACK_SDK_API double turn_to_point(const WorldState& ws, Vec2 point, CommandSet& cmd);

}  // namespace fullback::skills

#pragma once
// Moving to a point: turn when the body points too far off, otherwise dash; uses the dash
// direction (sideways, backwards, any angle) for short corrections (docs/physics.md §4, §5.1).
#include <cstdint>

#include <fullback/sdk/commands.h>
#include <fullback/sdk/export.h>
#include <fullback/sdk/world_state.h>

namespace fullback::skills {

struct GoToPointOptions {
  double dist_tolerance = 0.5;       ///< arrived when the stop point is this close to the target
  double max_dash_power = 100.0;
  double min_angle_tolerance = 10.0; ///< degrees: body error always tolerated
  double omni_dash_dist = 1.5;       ///< closer than this: dash in the target's direction, no turn
  double back_dash_dist = 3.0;       ///< closer than this and behind: dash backwards (dir 180)
  bool save_stamina = true;          ///< keep stamina above the effort/recovery decay threshold
};

enum class GoToResult : std::uint8_t { Arrived, Turn, Dash };

/// Writes this cycle's Turn or Dash towards target (nothing when arrived).
FULLBACK_SDK_API GoToResult go_to_point(const WorldState& ws, Vec2 target, const GoToPointOptions& opt,
                                        CommandSet& cmd);
inline GoToResult go_to_point(const WorldState& ws, Vec2 target, CommandSet& cmd) {
  return go_to_point(ws, target, GoToPointOptions{}, cmd);
}

/// Dash power along body-relative dash_dir that brings the player's next position as close to
/// target as one dash can (no overshoot along that direction), limited to max_power.
FULLBACK_SDK_API double dash_power_to_reach(const WorldState& ws, Vec2 target, double dash_dir, double max_power);

}  // namespace fullback::skills

#pragma once
// Smart kick: one to three kicks that leave the ball moving towards a target point with a given
// first speed (docs/physics.md §7). Intermediate kicks park the ball at a safe position inside the
// kickable area: clear of the kicker's body (no collision) and away from opponents.
#include <fullback/sdk/commands.h>
#include <fullback/sdk/export.h>
#include <fullback/sdk/world_state.h>

namespace fullback::skills {

struct SmartKickOptions {
  int max_kicks = 3;               ///< 1..3
  double speed_tolerance = 0.02;   ///< a plan "reaches" the target if within this of first_speed
  double body_margin = 0.15;       ///< intermediate ball: clearance from body and kickable edge
  double opponent_reach = 0.6;     ///< intermediate ball stays this far beyond opponents' kickable area
  bool allow_reduced_speed = true; ///< if no plan reaches first_speed, kick as fast as possible
};

struct KickPlan {
  bool ok = false;           ///< a kick was planned (false: ball not kickable or nothing feasible)
  bool reaches_speed = false;///< the final kick gives first_speed (within tolerance)
  int kicks = 0;             ///< kicks in the plan, this one included
  Kick kick;                 ///< this cycle's kick
  Vec2 next_ball_vel;        ///< ball velocity in the step after this cycle's kick
  Vec2 final_ball_vel;       ///< ball velocity after the plan's last kick
  Vec2 final_ball_pos;       ///< ball position from which the last kick is made
  double min_slack = 0;      ///< smallest unused share of a kick's reach over the plan (robustness)
};

/// Plans without writing a command. first_speed 0 stops the ball (at the position it reaches in
/// the next step).
FULLBACK_SDK_API KickPlan plan_smart_kick(const WorldState& ws, Vec2 target, double first_speed,
                                          const SmartKickOptions& opt = {});
/// Plans and writes this cycle's Kick into cmd when ok.
FULLBACK_SDK_API KickPlan smart_kick(const WorldState& ws, Vec2 target, double first_speed,
                                     const SmartKickOptions& opt, CommandSet& cmd);
inline KickPlan smart_kick(const WorldState& ws, Vec2 target, double first_speed, CommandSet& cmd) {
  return smart_kick(ws, target, first_speed, SmartKickOptions{}, cmd);
}

}  // namespace fullback::skills

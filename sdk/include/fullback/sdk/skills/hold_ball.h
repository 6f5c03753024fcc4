#pragma once
// Hold ball ("keep away"): one kick that parks the ball at a relative position inside the
// kickable area, clear of the body and as far as possible from the nearest opponents, preferably
// one where it is still kickable a step later.
#include <fullback/sdk/commands.h>
#include <fullback/sdk/export.h>
#include <fullback/sdk/world_state.h>

namespace fullback::skills {

struct HoldBallOptions {
  double body_margin = 0.15;    ///< clearance from the body and from the kickable edge
  double opponent_reach = 1.0;  ///< metres an opponent covers beyond its kickable area in a step
  double front_weight = 0.3;    ///< bonus for keeping the ball in front (better kick rate next)
};

struct HoldPlan {
  bool ok = false;             ///< false: not kickable or no reachable position
  Kick kick;
  Vec2 ball_next;              ///< ball position after the step
  Vec2 ball_vel_next;          ///< ball velocity after the step (post decay)
  double clearance = 0;        ///< distance beyond the nearest opponent's reach (capped at 5)
  bool stays_kickable = false; ///< still kickable one more step later without kicking
};

FULLBACK_SDK_API HoldPlan plan_hold_ball(const WorldState& ws, const HoldBallOptions& opt = {});
/// Plans and writes the Kick when ok.
FULLBACK_SDK_API HoldPlan hold_ball(const WorldState& ws, const HoldBallOptions& opt, CommandSet& cmd);
inline HoldPlan hold_ball(const WorldState& ws, CommandSet& cmd) { return hold_ball(ws, HoldBallOptions{}, cmd); }

}  // namespace fullback::skills

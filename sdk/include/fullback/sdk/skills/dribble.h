#pragma once
// Dribble: kick the ball a little ahead so that it is in front of the body again after a few
// dashes towards the target; turn while the ball stays in reach; hold it when neither is safe;
// chase it (self intercept) when it is not kickable.
#include <cstdint>

#include <fullback/sdk/commands.h>
#include <fullback/sdk/export.h>
#include <fullback/sdk/skills/hold_ball.h>
#include <fullback/sdk/skills/self_intercept.h>
#include <fullback/sdk/world_state.h>

namespace fullback::skills {

struct DribbleOptions {
  int dash_steps = 2;           ///< dashes after the kick before the ball is met again (tries fewer)
  double dash_power = 100.0;
  double ahead = 0.55;          ///< ball's distance in front of the body centre when met again
  double angle_tolerance = 12.0;///< degrees of body error accepted before turning
  double body_margin = 0.08;    ///< ball keeps this clearance from the body on its way
  /// Also dash in the kick cycle with a v19 two-leg dash after the kick (docs/protocol.md §7.1 quirk: the
  /// server accepts leg dashes after a kick in the same cycle). Written to
  /// CommandSet::leg_dash_after_kick; needs a server/runtime that passes it on.
  bool dash_with_kick = false;
  SelfInterceptOptions intercept;
  HoldBallOptions hold;
};

enum class DribbleAction : std::uint8_t { None, Kick, Turn, Hold, Intercept };

struct DribbleResult {
  DribbleAction action = DribbleAction::None;
  int dash_steps = 0;   ///< dashes planned after a Kick
  Vec2 ball_meet;       ///< where the ball is expected when met again (Kick)
};

FULLBACK_SDK_API DribbleResult dribble(const WorldState& ws, Vec2 target, const DribbleOptions& opt, CommandSet& cmd);
inline DribbleResult dribble(const WorldState& ws, Vec2 target, CommandSet& cmd) {
  return dribble(ws, target, DribbleOptions{}, cmd);
}

}  // namespace fullback::skills

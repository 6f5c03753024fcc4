#pragma once
// Self intercept: the earliest step at which the player can have the ball inside its kickable
// area (goalie: catchable distance in the own penalty area), by plans of waiting, dashing without
// a turn (forward or at an angle: omni dash), turning then dashing, or turning and running
// backwards, simulated with the player's type (docs/physics.md §3-§5). A player frozen after a tackle
// or a foul (SelfInfo::tackle_expires / foul_charged) only drifts until the freeze ends.
#include <cstdint>

#include <fullback/sdk/commands.h>
#include <fullback/sdk/export.h>
#include <fullback/sdk/world_state.h>

namespace fullback::skills {

struct SelfInterceptOptions {
  int max_steps = 50;            ///< look-ahead limit (at most kMaxInterceptSteps)
  double control_buffer = 0.1;   ///< stay this far inside the kickable/catchable distance
  int omni_max_steps = 4;        ///< angled dashes (no turn) considered up to this step
  int back_dash_max_steps = 6;   ///< backward running considered up to this step
  double max_dash_power = 100.0;
  bool goalie_catch_area = true; ///< a goalie uses its catch distance inside the own penalty area
};

inline constexpr int kMaxInterceptSteps = 100;

enum class InterceptKind : std::uint8_t {
  None,      ///< not reachable within max_steps
  Kickable,  ///< already kickable: nothing to do
  Wait,      ///< the ball comes into reach by inertia alone
  Dash,      ///< dash now (forward or at dash_dir) without turning
  TurnDash,  ///< turn to body_target first, then dash forward
  BackDash,  ///< turn to body_target (facing away) if needed, then dash backwards (dir 180)
};

struct SelfIntercept {
  InterceptKind kind = InterceptKind::None;
  int steps = -1;           ///< cycles until the ball is in reach (0: now)
  int turn_steps = 0;
  int dash_steps = 0;
  double body_target = 0;   ///< global body direction of the plan, degrees
  double dash_dir = 0;      ///< dash direction relative to the body, degrees
  double dash_power = 0;    ///< power of this cycle's dash (dash plans without turns)
  Vec2 ball_pos;            ///< ball position at `steps`
  Vec2 self_pos;            ///< predicted own position at `steps`
  double stamina_left = 0;  ///< estimated stamina at `steps` (dash costs minus recovery)
  bool exhausts = false;    ///< the plan takes stamina below the effort/recovery decay threshold
  bool reachable() const { return kind != InterceptKind::None; }
};

/// Predicts without writing a command.
FULLBACK_SDK_API SelfIntercept predict_self_intercept(const WorldState& ws, const SelfInterceptOptions& opt = {});
/// Predicts and writes this cycle's Turn or Dash of the plan (nothing when kickable or
/// unreachable; a turn towards the ball point while waiting).
FULLBACK_SDK_API SelfIntercept intercept(const WorldState& ws, const SelfInterceptOptions& opt, CommandSet& cmd);
inline SelfIntercept intercept(const WorldState& ws, CommandSet& cmd) { return intercept(ws, SelfInterceptOptions{}, cmd); }

}  // namespace fullback::skills

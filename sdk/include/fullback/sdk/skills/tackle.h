#pragma once
// Tackle: success probability at the current positions (docs/physics.md §8.1) and the tackle
// direction that sends the ball closest to a target direction (§8.2).
#include <fullback/sdk/commands.h>
#include <fullback/sdk/export.h>
#include <fullback/sdk/world_state.h>

namespace fullback::skills {

struct TackleOptions {
  double min_probability = 0.8; ///< do not tackle below this success probability
  bool foul = false;            ///< send (tackle D on): foul exponent when an opponent can kick
  bool avoid_foul = false;      ///< not when the referee may call it a foul (tackle_may_be_foul)
};

struct TacklePlan {
  bool ok = false;          ///< probability >= min_probability
  double probability = 0;
  double dir = 0;           ///< tackle direction relative to the body, degrees
  Vec2 ball_vel;            ///< ball velocity after a successful tackle (noise-free)
};

/// Success probability of a tackle now; foul: with the foul flag (uses foul_exponent when some
/// opponent can kick the ball).
FULLBACK_SDK_API double tackle_probability(const WorldState& ws, bool foul = false);
/// A tackle now may be called a foul (docs/physics.md §8.3): an opponent who can kick the ball
/// stands in front of self on the line to the ball, no farther than the ball. (Whether he
/// dashed lately, the server's last condition, is not known here: assumed.)
FULLBACK_SDK_API bool tackle_may_be_foul(const WorldState& ws);
FULLBACK_SDK_API TacklePlan plan_tackle(const WorldState& ws, Vec2 target, const TackleOptions& opt = {});
/// Plans and writes the Tackle when ok.
FULLBACK_SDK_API TacklePlan tackle(const WorldState& ws, Vec2 target, const TackleOptions& opt, CommandSet& cmd);

}  // namespace fullback::skills

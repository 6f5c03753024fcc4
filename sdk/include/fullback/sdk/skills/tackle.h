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
FULLBACK_SDK_API TacklePlan plan_tackle(const WorldState& ws, Vec2 target, const TackleOptions& opt = {});
/// Plans and writes the Tackle when ok.
FULLBACK_SDK_API TacklePlan tackle(const WorldState& ws, Vec2 target, const TackleOptions& opt, CommandSet& cmd);

}  // namespace fullback::skills

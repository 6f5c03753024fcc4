#pragma once
// Goalie catch (docs/physics.md §9): catch when the ball is catchable with the wanted probability,
// in play_on (or a penalty kick), inside the own penalty area.
#include <fullback/sdk/commands.h>
#include <fullback/sdk/export.h>
#include <fullback/sdk/world_state.h>

namespace fullback::skills {

struct CatchOptions {
  double min_probability = 1.0;
  bool require_penalty_area = true;  ///< a catch outside it is a foul (catch_fault)
};

struct CatchPlan {
  bool ok = false;
  double dir = 0;          ///< catch direction relative to the body, degrees
  double probability = 0;
};

FULLBACK_SDK_API CatchPlan plan_goalie_catch(const WorldState& ws, const CatchOptions& opt = {});
/// Plans and writes the Catch when ok.
FULLBACK_SDK_API CatchPlan goalie_catch(const WorldState& ws, const CatchOptions& opt, CommandSet& cmd);
inline CatchPlan goalie_catch(const WorldState& ws, CommandSet& cmd) { return goalie_catch(ws, CatchOptions{}, cmd); }

}  // namespace fullback::skills

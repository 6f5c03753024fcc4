#pragma once
// A small built-in DecisionMaker, so a team plays without plugins: kick-off positions by
// uniform number, chase and kick towards the opponent goal, hold a 4-4-2 shape otherwise, a
// goalie that stays home and catches, set plays taken by the nearest player, and a neck and
// view that keep the ball in sight. It reads only the WorldState (sdk types).
#include <fullback/agent/decision_maker.h>

namespace fullback::agent {

class BuiltinBehaviour final : public DecisionMaker {
 public:
  void decide(const DecisionInput& in, CommandSet& out) override;

 private:
  void decide_body(const WorldState& wm, CommandSet& out);
  void decide_goalie(const WorldState& wm, CommandSet& out);
  void decide_neck_and_view(const WorldState& wm, CommandSet& out) const;
  /// Before kick-off: move when away from `target`, or now and then while our position is unknown.
  bool needs_move(const WorldState& wm, Vec2 target) const;

  int step_ = 0;                  ///< decisions made; advances also while the cycle is frozen
  int last_move_step_ = -100;
  int last_catch_time_ = -100;
  int set_play_kick_time_ = -100; ///< our last set-play kick: do not touch the ball again soon
};

}  // namespace fullback::agent

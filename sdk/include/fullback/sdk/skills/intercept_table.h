#pragma once
// Intercept table: for the self and every known player of both teams, the estimated number of
// steps to get the ball under control, plus the fastest and second fastest of each side.
// A plain value the caller owns; update() once per cycle (allocates nothing).
#include <array>

#include <fullback/sdk/export.h>
#include <fullback/sdk/skills/self_intercept.h>
#include <fullback/sdk/world_state.h>

namespace fullback::skills {

struct InterceptTableOptions {
  int max_steps = 50;                   ///< look-ahead (at most kMaxInterceptSteps)
  int max_pos_count = 10;               ///< players seen longer ago are not estimated
  double control_buffer = 0.1;          ///< players aim this far inside their kickable distance
  double opponent_reach_per_count = 0.2;///< stale opponents may be closer: + m reach per unseen cycle
  double teammate_steps_per_count = 0.3;///< stale teammates may be farther: + steps per unseen cycle
  int max_count_penalty = 5;            ///< pos_count is capped at this for the two terms above
  int max_body_count = 3;               ///< older body directions are treated as unknown
  int unknown_body_turns = 1;           ///< turns assumed when the body direction is unknown
  int tackle_penalty = 5;               ///< extra steps for a player shown tackling (frozen)
  SelfInterceptOptions self;            ///< options of the self prediction
};

/// One player of the table: index into WorldState::players (-1: self or none) and its steps.
struct InterceptEntry {
  int index = -1;
  int steps = -1;   ///< -1: no such player / unreachable
  Vec2 ball_pos;    ///< ball position at `steps`
  bool valid() const { return steps >= 0; }
};

class FULLBACK_SDK_API InterceptTable {
 public:
  /// Recomputes everything from ws (no-op result with all steps -1 if ws is not usable).
  void update(const WorldState& ws, const InterceptTableOptions& opt = {});
  /// update() unless this table already holds ws's cycle (time and stoppage step); true if it
  /// recomputed. Lets several callers in one cycle share one table without a global cache.
  bool refresh(const WorldState& ws, const InterceptTableOptions& opt = {});

  int time() const { return time_; }
  /// Self prediction (steps -1 when unreachable).
  const SelfIntercept& self() const { return self_; }
  int self_steps() const { return self_.steps; }
  /// Estimated steps of ws.players[index]; -1 for skipped/unknown-side/unreachable players.
  int player_steps(int index) const { return (index >= 0 && index < kMaxPlayers) ? steps_[index] : -1; }

  InterceptEntry first_teammate() const { return mates_[0]; }
  InterceptEntry second_teammate() const { return mates_[1]; }
  InterceptEntry first_opponent() const { return opps_[0]; }
  InterceptEntry second_opponent() const { return opps_[1]; }
  /// Fastest of self and teammates (-1: nobody reaches the ball).
  int our_steps() const;
  int their_steps() const { return opps_[0].steps; }

  /// Ball position after step cycles of free motion (clamped to the look-ahead).
  Vec2 ball_pos_at(int step) const;
  int max_steps() const { return max_steps_; }

 private:
  int estimate(const WorldState& ws, const PlayerInfo& p, bool teammate, const InterceptTableOptions& opt) const;
  void fill_reach(const WorldState& ws);

  int time_ = -1;
  int stoppage_ = -1;
  int max_steps_ = 0;
  SelfIntercept self_;
  std::array<int, kMaxPlayers> steps_{};
  std::array<InterceptEntry, 2> mates_{};
  std::array<InterceptEntry, 2> opps_{};
  std::array<Vec2, kMaxInterceptSteps + 1> ball_{};
  /// reach_[type][k]: distance a player of that type covers from rest with k full dashes.
  std::array<std::array<double, kMaxInterceptSteps + 1>, kMaxPlayerTypes> reach_{};
  int reach_types_ = 0;
};

}  // namespace fullback::skills

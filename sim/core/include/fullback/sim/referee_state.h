#pragma once
// What the referees remember between steps (physics.md §12). Plain values.
#include <array>
#include <cstdint>

#include <fullback/sdk/geom/vector2.h>
#include <fullback/sdk/types.h>

namespace fullback::sim {

inline constexpr int kNoPlayer = -1;

struct OffsideCandidate {
  int player = kNoPlayer;   ///< index into MatchState::players
  Vec2 mark;                ///< where the free kick would be taken (line x, own y)
};

struct RefereeState {
  // Last toucher for ball-out decisions (cleared when leaving play_on).
  int last_toucher = kNoPlayer;
  double last_touch_strength = -1;  ///< strongest kick in the current cycle wins
  int last_touch_time = -1;
  int last_touch_stoppage = -1;

  // Touches in the current cycle (offside, back pass, free-kick fault).
  bool kick_this_cycle_l = false;
  bool kick_this_cycle_r = false;
  int kicks_this_cycle = 0;

  // Back pass: who kicked last among the two teams.
  Side last_kick_side = Side::Neutral;
  int last_kicker = kNoPlayer;
  int last_kick_time = -1;
  Side prev_kick_side = Side::Neutral;   ///< side of the kick before the last one

  // Timers.
  int after_goal_steps = -1;        ///< steps since the goal, -1 when no goal pending
  int infringement_steps = -1;      ///< steps since an offside/fault/back pass/foul call
  int set_play_steps = 0;           ///< steps spent in the current set play (drop ball after drop_ball_time)
  PlayMode infringement_restart = PlayMode::PlayOn;  ///< mode that follows the infringement

  // Free kick fault: the taker of the last set-play kick.
  int set_play_kicker = kNoPlayer;
  bool set_play_kicker_dashed = false;

  // Ball stuck.
  Vec2 stuck_ref;
  int stuck_steps = 0;

  // Offside.
  std::array<OffsideCandidate, 11> offside_candidates{};
  int offside_candidate_count = 0;
  Side offside_candidate_side = Side::Neutral;

  // Indirect free kick: a direct goal does not count until a second player touched the ball.
  bool indirect = false;
  int indirect_kicker = kNoPlayer;

  // Kick-off side of the current half and the next one.
  Side kick_off_side = Side::Left;
  int half = 1;                     ///< 1-based half index (extra halves continue the count)
  bool kicked_off_once = false;
};

}  // namespace fullback::sim

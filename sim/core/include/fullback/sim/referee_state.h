#pragma once
// What the referees remember between steps (docs/physics.md §12), one block per referee. Plain
// values: players are referred to by their slot index in MatchState::players.
#include <array>
#include <cstdint>

#include <fullback/sdk/geom/vector2.h>
#include <fullback/sdk/types.h>

namespace fullback::sim {

inline constexpr int kNoPlayer = -1;

struct TimeRefereeState {
  int half_time_count = 0;          ///< halves finished so far
};

struct BallStuckState {
  Vec2 last_ball_pos;
  int counter = 0;
};

struct OffsideCandidate {
  int player = kNoPlayer;
  Vec2 mark;                        ///< (offside line x, player's y)
};

struct OffsideState {
  std::array<OffsideCandidate, 11> candidates{};
  int candidate_count = 0;
  int last_kick_time = -1;
  int last_kick_stoppage = -1;
  double last_kick_accel = 0;
  Side last_kicker_side = Side::Neutral;
  Vec2 offside_pos;
  int after_offside_steps = 0;
};

struct FreeKickState {
  bool kick_taken = false;          ///< a set-play kick was taken and nobody else touched since
  int kick_taker = kNoPlayer;
  int kick_taker_dashes = 0;        ///< the taker's dash count at the set-play kick
  int goal_kick_count = 0;
  int timer = -1;                   ///< steps left before a drop ball
  int after_fault_steps = 0;
};

struct TouchState {
  int last_touched = kNoPlayer;     ///< last toucher for ball-out decisions
  int last_touched_time = -1;
  double last_touched_accel = 0;
  int last_indirect_kicker = kNoPlayer;
  bool indirect_mode = false;
  int after_goal_steps = 0;
  Vec2 prev_ball_pos;
};

struct CatchRefereeState {
  bool left_touched = false;        ///< touches since the last step's analysis
  bool right_touched = false;
  int last_back_passer = kNoPlayer;
  int before_last_back_passer = kNoPlayer;
  int last_back_passer_time = -1;
  int after_back_pass_steps = 0;
  int after_catch_fault_steps = 0;
};

struct FoulRefereeState {
  int after_foul_steps = 0;
};

struct IllegalDefenseState {
  int last_kick_time = -1;
  Side last_kicker_side = Side::Neutral;
  int left_counter = 0;              ///< consecutive steps with too many left defenders in the zone
  int right_counter = 0;
  int after_call_steps = 0;
};

struct PenaltyState {
  bool started = false;
  bool time_over = false;            ///< the shoot-out is decided; time_over at the next step
  Side pen_side = Side::Left;        ///< the goal used (Left: the goal at x = -52.5)
  Side taker_side = Side::Neutral;   ///< team taking the current kick
  int timer = -1;
  int kicks_taken = 0;
  int last_taker = kNoPlayer;
  std::array<std::uint16_t, 2> taken_mask{0, 0};  ///< per team: bit unum set once he took a kick
  std::array<int, 2> scored{0, 0};   ///< penalty goals [l, r]
  std::array<int, 2> missed{0, 0};
  Vec2 prev_ball_pos;
};

struct RefereeState {
  TimeRefereeState time;
  BallStuckState stuck;
  OffsideState offside;
  FreeKickState free_kick;
  TouchState touch;
  CatchRefereeState catch_;
  FoulRefereeState foul;
  IllegalDefenseState illegal_defense;
  PenaltyState penalty;
};

}  // namespace fullback::sim

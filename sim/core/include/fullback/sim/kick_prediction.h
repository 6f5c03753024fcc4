#pragma once
// "If this player kicks like this, where is the ball in N cycles, and who reaches it first?"
// Runs the kick on a copy of the simulator (so ball physics, posts, collisions with standing
// players and the referee are the real ones) and estimates each player's earliest reach with a
// turn-then-dash model of its type.
#include <array>

#include <fullback/sdk/commands.h>
#include <fullback/sim/simulator.h>

namespace fullback::sim {

inline constexpr int kMaxPredictionCycles = 50;

struct KickPrediction {
  CommandResult kick = CommandResult::Ignored;  ///< what the kick command did on the copy
  int cycles = 0;                               ///< horizon actually simulated
  std::array<Vec2, kMaxPredictionCycles + 1> ball{};  ///< ball position after t steps, t = 0..cycles
  Vec2 final_ball;                              ///< ball[cycles]
  PlayMode final_mode = PlayMode::PlayOn;       ///< play mode after the horizon (e.g. a kick-in)
  int first_player = kNoPlayer;                 ///< slot of the first player able to reach the ball
  int first_cycle = -1;                         ///< steps after the kick at which it gets there
  std::array<int, kPlayerSlots> reach_cycle{};  ///< per slot: earliest reach, -1 = not within the horizon
};

/// Predicts the ball after `cycles` steps (<= kMaxPredictionCycles) if (side, unum) kicks now and
/// every other player stays idle. The given simulator is not changed. `exclude_kicker` leaves
/// the kicker out of the "who reaches it first" race.
KickPrediction predict_kick(const Simulator& sim, Side side, int unum, const Kick& kick, int cycles = 10,
                            bool exclude_kicker = true);

/// Earliest step t in [1, cycles] at which player `p` could have `target[t]` within its kickable
/// area by turning first and then dashing at full power; -1 if none.
int earliest_reach(const Simulator& sim, const Player& p, const Vec2* target, int cycles);

}  // namespace fullback::sim

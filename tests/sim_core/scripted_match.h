#pragma once
// A deterministic 11 v 11 "chase and kick" match for determinism tests and the step benchmark:
// every player turns towards the ball and dashes, and kicks towards the opponent goal when it
// can; the goalies stay near their goal.
#include <cstdint>

#include <fullback/sim/simulator.h>

namespace fullback::sim::test {

/// Default server parameters (noise on), 18 generated player types, 22 players placed in a
/// 4-4-2-like shape, kick-off done.
/// half_time_s <= 0: no time limit (for long benchmark runs).
Simulator make_scripted_match(std::uint64_t seed, bool with_types = true, int half_time_s = 300);

/// Gives every enabled player its commands for this cycle (one body command, sometimes a
/// turn_neck), as a client would between two steps. everyone_chases = false: only the nearest
/// player of each team chases the ball, the others keep a shape shifted with the ball.
void command_scripted_players(Simulator& sim, bool everyone_chases = true);

/// Kicks off again after half time or a goal-less pause, so long runs keep playing.
void keep_playing(Simulator& sim);

}  // namespace fullback::sim::test

#pragma once
// The intercept model the generators share: how many cycles a player needs to get to a point
// (per player type, from the scene's reach tables) and the first cycle any opponent can touch a
// ball moving along a path. Pure functions; nothing is cached between calls.
#include <array>
#include <cmath>

#include <fullback/kick_chain/chain_config.h>
#include <fullback/kick_chain/chain_types.h>

namespace fullback::kick_chain {

inline constexpr int kNever = 1000;  ///< "no opponent gets there"

/// Distance by a plain square root: Vec2::dist's std::hypot (overflow-safe, slow) took a third
/// of the search time, and pitch coordinates never overflow.
inline double fast_dist(Vec2 a, Vec2 b) { return std::sqrt(a.dist2(b)); }



/// Ball (or dribbler) positions at cycles 0..steps after the (last) kick.
struct BallPath {
  std::array<Vec2, kMaxSteps + 1> pos{};
  int steps = 0;
};

/// A kicked ball: start, first velocity, `steps` cycles (clamped to kMaxSteps).
void fill_kick_path(const Scene& sc, Vec2 start, Vec2 first_vel, int steps, BallPath& out);
/// A dribble: straight from start to end at `speed` metres per cycle.
void fill_carry_path(Vec2 start, Vec2 end, double speed, BallPath& out);

/// Cycles for a player of scene type t to cover `dist` metres (turns first); kNever if beyond the tables.
int steps_to_cover(const Scene& sc, int type, double dist, int turn_steps);
/// Cycles for teammate `mate` of state s to control a ball at p.
int mate_reach_steps(const Scene& sc, const ChainConfig& cfg, const PredictState& s, int mate, Vec2 p);

/// Earliest cycle (in path time, 0 = the last kick) at which an opponent can control the ball:
/// on the path (cycles 1..steps, or 0 during `delay` kick cycles before it), and, with
/// `include_end`, at the path's end point afterwards. kNever when none can. Returns early with a
/// value <= `give_up` as soon as some opponent is that fast (the caller rejects the action then).
int opponents_reach(const Scene& sc, const ChainConfig& cfg, const PredictState& s, const BallPath& path, int delay,
                    bool include_end, int give_up = -1);
/// Smallest step margin whose success reaches cfg.min_success.
int min_margin(const ChainConfig& cfg);

/// Success of an action whose holder controls the ball `margin` cycles before the first opponent.
double success_from_margin(int margin, double steepness);

/// Speed one kick gives in direction dir_unit: the real kick at the root, a nominal one deeper.
double one_kick_speed(const Scene& sc, const ChainConfig& cfg, bool root, Vec2 dir_unit);
/// Kicks a smart kick needs for first_speed (1..3).
int kicks_needed(const Scene& sc, const ChainConfig& cfg, bool root, Vec2 dir_unit, double first_speed);

inline bool in_pitch(Vec2 p, double margin = 0.0) { return p.x > -52.5 + margin && p.x < 52.5 - margin && p.y > -34.0 + margin && p.y < 34.0 - margin; }
inline bool in_their_penalty_area(Vec2 p) { return p.x > 36.0 && p.x <= 52.5 && p.y > -20.16 && p.y < 20.16; }

}  // namespace fullback::kick_chain

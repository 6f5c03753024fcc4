#pragma once
// Every tunable of the chain: search budget, generator gating and sampling, the intercept
// model and the evaluator weights, each written once, in the table below: key, type, default,
// range and doc. ChainConfig's members and their defaults, from_params (reading and range
// checks) and kChainParamSpecs (what `fullback-plugin info` and the unknown-key message show)
// are all made from it. config/kick_chain/chain.toml, the params file a role may name, holds the
// same values (a test reads every key of it back).
#include <array>
#include <cstddef>
#include <initializer_list>
#include <string>
#include <vector>

#include <fullback/sdk/plugin.h>

namespace fullback::kick_chain {

inline constexpr int kMaxSamples = 12;  ///< capacity of each sample list (angles, distances, ...)
inline constexpr double kEvalWeightMax = 1e7;  ///< bound of the evaluator's unbounded weights

/// A short fixed list of numbers from a TOML array.
struct Samples {
  std::array<double, kMaxSamples> v{};
  int n = 0;
  const double* begin() const { return v.data(); }
  const double* end() const { return v.data() + n; }
  bool operator==(const Samples&) const = default;
  static constexpr Samples of(std::initializer_list<double> xs) {
    Samples s;
    for (double x : xs) s.v[static_cast<std::size_t>(s.n++)] = x;
    return s;
  }
};

// The chain's parameters, one row a key, in reading order:
//   NUM(key, int|double, default, min, max, doc)    a number in [min, max]
//   LIST(key, min, max, doc, default values...)     1..kMaxSamples numbers, each in [min, max]
//   FLAG(key, default, doc)                         true or false
// Search; generator gating (the deepest chain position, 1 = first action, each runs at; 0: off);
// passes; dribble and hold; shoot; the last resorts of a pressed holder; the intercept model.
#define FULLBACK_CHAIN_PARAMS(NUM, LIST, FLAG) \
  NUM(max_depth, int, 3, 1, 6, "longest chain (actions), 1..6") \
  NUM(max_nodes, int, 500, 1, 20000, "nodes evaluated per decision, 1..20000") \
  NUM(time_budget_ms, double, 5.0, 0.05, 80.0, "wall-clock budget of one search, ms") \
  NUM(synch_time_budget_ms, double, 40.0, 0.05, 80.0, "... in synch mode (a cap: max_nodes binds, whatever the machine's load)") \
  NUM(direct_pass_max_depth, int, 3, 0, 6, "deepest chain position of direct passes (0: off)") \
  NUM(lead_pass_max_depth, int, 3, 0, 6, "... of lead passes") \
  NUM(through_pass_max_depth, int, 2, 0, 6, "... of through passes") \
  NUM(cross_max_depth, int, 2, 0, 6, "... of crosses") \
  NUM(dribble_max_depth, int, 3, 0, 6, "... of dribbles") \
  NUM(hold_max_depth, int, 1, 0, 6, "... of hold") \
  NUM(shoot_max_depth, int, 4, 0, 6, "... of shoots") \
  NUM(pass_min_dist, double, 3.0, 0.0, 20.0, "shortest pass, m") \
  NUM(pass_max_dist, double, 40.0, 1.0, 80.0, "longest pass, m") \
  LIST(pass_end_speeds, 0.2, 3.0, "ball speeds at a standing receiver (direct passes)", 1.0, 1.6) \
  LIST(lead_dists, 0.5, 20.0, "lead pass points: distances from the receiver, m", 3.0, 6.0) \
  LIST(lead_angles, -180.0, 180.0, "lead pass points: directions from +x, degrees", -45.0, 0.0, 45.0) \
  LIST(through_dists, 0.5, 30.0, "through pass points: metres beyond the offside line", 5.0, 10.0) \
  NUM(receive_speed_max, double, 2.2, 0.2, 3.0, "fastest ball a receiver controls, m/cycle") \
  NUM(cross_end_speed_max, double, 2.6, 0.2, 3.0, "fastest ball at the receiver of a cross") \
  NUM(cross_min_x, double, 30.0, -52.5, 52.5, "crosses start beyond this x") \
  NUM(cross_min_abs_y, double, 12.0, 0.0, 34.0, "crosses start wider than this |y|") \
  NUM(predicted_kick_speed, double, 2.4, 0.5, 3.0, "one-kick ball speed assumed in predicted states") \
  LIST(dribble_dists, 0.5, 30.0, "dribble lengths, m", 3.0, 6.0, 9.0) \
  LIST(dribble_angles, -180.0, 180.0, "dribble directions from +x, degrees", -60.0, -30.0, 0.0, 30.0, 60.0) \
  NUM(dribble_speed, double, 0.75, 0.1, 1.2, "metres per cycle with the ball") \
  NUM(dribble_dash_steps_max, int, 5, 1, 10, "dashes after a dribble kick (execution), scaled by the dribble's length, 1..10") \
  NUM(hold_steps, int, 2, 1, 10, "cycles a hold keeps the ball") \
  NUM(shoot_max_dist, double, 28.0, 1.0, 60.0, "no shots from farther, m") \
  NUM(shoot_points, int, 9, 1, kMaxSamples, "points sampled across the goal mouth, 1..12") \
  NUM(shoot_speed, double, 3.0, 0.5, 3.0, "first speed of a shot (capped by what the kicks reach)") \
  NUM(shoot_min_one_kick_speed, double, 2.0, 0.5, 3.0, "when the full-speed shot needs more kicks, a one-kick shot at least this fast is tried too") \
  NUM(last_resort_shot_margin, int, 3, 0, 50, "pressed holder, nothing likely: shoot unless an opponent gets to the shot this many cycles before it scores") \
  NUM(pressed_hold_clearance, double, 0.3, -10.0, 5.0, "pressed holder, no shot: hold only when the held ball stays this far (m) beyond the opponents' reach, else clear") \
  NUM(last_resort_pass_margin, int, 1, 0, 50, "pressed holder, no shot, hold not safe: pass to the likeliest teammate unless his opponent is this many cycles early, else clear") \
  NUM(last_resort_pass_min_x, double, -15.0, -60.0, 60.0, "... only from this ball x on (nearer our goal the clearance is safer)") \
  FLAG(look_at_pass_target, true, "while a pass takes more kicks, turn the neck to its target (the view slot keeps it: tactical kick_neck)") \
  NUM(opponent_dist_bonus, double, 0.5, 0.0, 5.0, "opponents reach this much beyond their kickable area, m") \
  NUM(opponent_reach_per_count, double, 0.2, 0.0, 2.0, "+ m of reach per cycle an opponent was not seen") \
  NUM(opponent_turn_steps, int, 1, 0, 5, "cycles an opponent loses before dashing") \
  NUM(receiver_turn_steps, int, 1, 0, 5, "cycles a receiver loses before dashing") \
  NUM(opponent_stale_cap, int, 5, 0, 50, "... counting at most this many cycles") \
  NUM(opponent_reach_per_step, double, 0.0, 0.0, 1.0, "+ m of reach per cycle the ball travels (their anticipation, players we do not know of)") \
  NUM(mate_max_pos_count, int, 5, 0, 1000, "teammates seen longer ago are not passed to") \
  FLAG(pass_to_goalie, false, "passes to our goalie are generated (he may not catch a teammate's pass; under pressure his clearance is the first touch of their attack)") \
  NUM(risk_steepness, double, 0.8, 0.01, 10.0, "success = 1 - exp(-steepness * step margin)") \
  NUM(min_success, double, 0.45, 0.0, 1.0, "actions with a lower success are not generated") \
  NUM(opponent_chase, double, 1.0, 0.0, 1.5, "share of full speed the chasing opponents close in on the ball") \
  NUM(opponent_chasers, int, 2, 0, kMaxOpps, "the opponents nearest the ball's new place that chase it") \
  NUM(opponent_shift, double, 0.3, 0.0, 1.5, "share of full speed the other opponents shift towards the ball")

// The evaluator's weights, keys "eval_<member>" (EvalWeights), in the NUM form above.
#define FULLBACK_CHAIN_EVAL_PARAMS(NUM) \
  NUM(ball_x, double, 1.0, -kEvalWeightMax, kEvalWeightMax, "evaluator: per metre of ball x") \
  NUM(goal_dist, double, 1.0, -kEvalWeightMax, kEvalWeightMax, "evaluator: per metre closer than eval_goal_dist_ref to their goal") \
  NUM(goal_dist_ref, double, 40.0, 0.0, 200.0, "evaluator: reference distance, m") \
  NUM(shoot_possible, double, 60.0, -kEvalWeightMax, kEvalWeightMax, "evaluator: times the best shot's success from the holder") \
  NUM(shoot_possible_dist, double, 22.0, 0.0, 60.0, "evaluator: shots looked for within this distance, m") \
  NUM(shoot, double, 300.0, -kEvalWeightMax, kEvalWeightMax, "evaluator: a shoot is worth this times its success") \
  NUM(risk, double, 40.0, -kEvalWeightMax, kEvalWeightMax, "evaluator: penalty per unit failure probability of each action") \
  NUM(risk_near_goal, double, 0.0, 0.0, 100.0, "evaluator: the risk penalty grows by this factor for a ball lost at our goal, linearly to nothing at eval_risk_near_goal_dist") \
  NUM(risk_near_goal_dist, double, 35.0, 1.0, 120.0, "evaluator: ... distance from our goal, m") \
  NUM(pressure, double, 2.0, -kEvalWeightMax, kEvalWeightMax, "evaluator: penalty per opponent near the ball (scaled)") \
  NUM(pressure_radius, double, 4.0, 0.1, 20.0, "evaluator: pressure radius, m") \
  NUM(time, double, 0.2, -kEvalWeightMax, kEvalWeightMax, "evaluator: penalty per cycle of the chain") \
  NUM(hold, double, 0.0, -kEvalWeightMax, kEvalWeightMax, "evaluator: penalty per hold of the path (their block gets organised while we wait)") \
  NUM(hold_min_x, double, -52.5, -52.5, 52.5, "evaluator: ... for holds with the ball beyond this x (a ball lost upfield costs less)") \
  NUM(out_of_pitch, double, -1000.0, -kEvalWeightMax, kEvalWeightMax, "evaluator: terminal value, ball out of the pitch") \
  NUM(own_goal, double, -10000.0, -kEvalWeightMax, kEvalWeightMax, "evaluator: terminal value, ball in our goal area")

#define FULLBACK_CHAIN_NUM_MEMBER(key, type, def, lo, hi, doc) type key = def;
#define FULLBACK_CHAIN_LIST_MEMBER(key, lo, hi, doc, ...) Samples key = Samples::of({__VA_ARGS__});
#define FULLBACK_CHAIN_FLAG_MEMBER(key, def, doc) bool key = def;

struct EvalWeights {
  FULLBACK_CHAIN_EVAL_PARAMS(FULLBACK_CHAIN_NUM_MEMBER)
  bool operator==(const EvalWeights&) const = default;
};

struct ChainConfig {
  FULLBACK_CHAIN_PARAMS(FULLBACK_CHAIN_NUM_MEMBER, FULLBACK_CHAIN_LIST_MEMBER, FULLBACK_CHAIN_FLAG_MEMBER)
  EvalWeights eval;

  /// Reads and validates every key (throws ParamError naming file:line:col). When `params_file`
  /// is set, that flat TOML file gives the base values and the role's own keys override them.
  static ChainConfig from_params(const Params& p);
  bool operator==(const ChainConfig&) const = default;
};

#undef FULLBACK_CHAIN_NUM_MEMBER
#undef FULLBACK_CHAIN_LIST_MEMBER
#undef FULLBACK_CHAIN_FLAG_MEMBER

#define FULLBACK_CHAIN_NUM_SPEC(key, type, def, lo, hi, doc) ParamSpec{#key, #type, #def, doc},
#define FULLBACK_CHAIN_LIST_SPEC(key, lo, hi, doc, ...) ParamSpec{#key, "double[]", "[" #__VA_ARGS__ "]", doc},
#define FULLBACK_CHAIN_FLAG_SPEC(key, def, doc) ParamSpec{#key, "bool", #def, doc},
#define FULLBACK_CHAIN_EVAL_SPEC(key, type, def, lo, hi, doc) ParamSpec{"eval_" #key, #type, #def, doc},

/// The documented parameter list (for `fullback-plugin info` and the unknown-key message).
inline constexpr std::array kChainParamSpecs{
    ParamSpec{"params_file", "path", "", "flat TOML file with base values (e.g. config/kick_chain/chain.toml); keys here override it"},
    FULLBACK_CHAIN_PARAMS(FULLBACK_CHAIN_NUM_SPEC, FULLBACK_CHAIN_LIST_SPEC, FULLBACK_CHAIN_FLAG_SPEC)
    FULLBACK_CHAIN_EVAL_PARAMS(FULLBACK_CHAIN_EVAL_SPEC)
};

#undef FULLBACK_CHAIN_NUM_SPEC
#undef FULLBACK_CHAIN_LIST_SPEC
#undef FULLBACK_CHAIN_FLAG_SPEC
#undef FULLBACK_CHAIN_EVAL_SPEC

}  // namespace fullback::kick_chain

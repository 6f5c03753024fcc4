#pragma once
// Every tunable of the chain: search budget, generator gating and sampling, the intercept
// model and the evaluator weights. Read from the plugin's Params (and an optional params file,
// config/kick_chain/chain.toml); the defaults below are the documented defaults of that file.
#include <array>
#include <string>
#include <vector>

#include <fullback/sdk/plugin.h>

namespace fullback::kick_chain {

inline constexpr int kMaxSamples = 12;  ///< capacity of each sample list (angles, distances, ...)

/// A short fixed list of numbers from a TOML array.
struct Samples {
  std::array<double, kMaxSamples> v{};
  int n = 0;
  const double* begin() const { return v.data(); }
  const double* end() const { return v.data() + n; }
  bool operator==(const Samples&) const = default;
};

struct EvalWeights {
  double ball_x = 1.0;             ///< per metre of ball x
  double goal_dist = 1.0;          ///< per metre closer than goal_dist_ref to their goal
  double goal_dist_ref = 40.0;
  double shoot_possible = 60.0;    ///< times the best shot's success from the holder
  double shoot_possible_dist = 22.0;  ///< shots from farther are not looked for
  double shoot = 300.0;            ///< a shoot action is worth this times its success
  double risk = 40.0;              ///< per unit of failure probability of each action of the path
  double pressure = 8.0;           ///< per opponent inside pressure_radius (scaled by closeness)
  double pressure_radius = 4.0;
  double time = 0.2;               ///< per cycle the chain takes
  double out_of_pitch = -1000.0;   ///< terminal: the ball leaves the pitch
  double own_goal = -10000.0;      ///< terminal: the ball ends in our goal area
  bool operator==(const EvalWeights&) const = default;
};

struct ChainConfig {
  // Search.
  int max_depth = 3;
  int max_nodes = 500;
  double time_budget_ms = 5.0;
  // Generator gating: the deepest chain position (1 = first action) each runs at; 0 disables.
  int direct_pass_max_depth = 3;
  int lead_pass_max_depth = 3;
  int through_pass_max_depth = 2;
  int cross_max_depth = 2;
  int dribble_max_depth = 3;
  int hold_max_depth = 1;
  int shoot_max_depth = 4;
  // Passes.
  double pass_min_dist = 3.0;
  double pass_max_dist = 40.0;
  Samples pass_end_speeds;         ///< ball speed when it reaches a standing receiver
  Samples lead_dists;              ///< metres from the receiver
  Samples lead_angles;             ///< degrees from the attack direction (+x)
  Samples through_dists;           ///< metres beyond the offside line
  double receive_speed_max = 2.2;  ///< a faster ball cannot be controlled (crosses: cross_end_speed_max)
  double cross_end_speed_max = 2.6;
  double cross_min_x = 30.0;
  double cross_min_abs_y = 12.0;
  double predicted_kick_speed = 2.4;  ///< one-kick speed of a holder in a predicted state
  // Dribble and hold.
  Samples dribble_dists;
  Samples dribble_angles;          ///< degrees from the attack direction
  double dribble_speed = 0.75;     ///< metres per cycle with the ball (kicks included)
  int dribble_dash_steps_max = 5;  ///< execution: dashes after each dribble kick, for the longest dribbles
  int hold_steps = 2;
  // Shoot.
  double shoot_max_dist = 28.0;
  int shoot_points = 9;
  double shoot_speed = 3.0;
  double shoot_min_one_kick_speed = 2.0;  ///< a one-kick shot is also tried when at least this fast
  int last_resort_shot_margin = 3;    ///< pressed, nothing likely: shoot if no opponent is this many cycles early
  double pressed_hold_clearance = 0.3;  ///< pressed, no shot: hold only with this clearance (m), else clear
  int last_resort_pass_margin = 1;      ///< pressed, no shot, no safe hold: pass unless his opponent is this many cycles early
  double last_resort_pass_min_x = -15.0;  ///< ... from this ball x on (nearer our goal: clear)
  bool look_at_pass_target = true;  ///< a pass needing more kicks: turn the neck to its target meanwhile
  // Intercept model.
  double opponent_dist_bonus = 0.5;   ///< opponents reach this much farther than their kickable area
  double opponent_reach_per_count = 0.2;  ///< + metres per cycle an opponent was not seen (up to 5)
  int opponent_turn_steps = 1;        ///< cycles an opponent loses before dashing
  int receiver_turn_steps = 1;
  int mate_max_pos_count = 5;         ///< teammates seen longer ago are not passed to
  double risk_steepness = 0.8;        ///< success = 1 - exp(-steepness * step margin)
  double min_success = 0.45;          ///< actions below are not generated
  double opponent_chase = 1.0;        ///< share of full speed the chasers close in on the ball
  int opponent_chasers = 2;           ///< the opponents nearest the ball's new place chase it
  double opponent_shift = 0.3;        ///< share of full speed the others shift towards it
  EvalWeights eval;

  /// Reads and validates every key (throws ParamError naming file:line:col). When `params_file`
  /// is set, that flat TOML file gives the base values and the role's own keys override them.
  static ChainConfig from_params(const Params& p);
  bool operator==(const ChainConfig&) const = default;
};

/// The documented parameter list (for `fullback-plugin info` and the unknown-key message).
/// Defaults here, in ChainConfig and in config/kick_chain/chain.toml agree (a test checks it).
inline constexpr std::array kChainParamSpecs{
    ParamSpec{"params_file", "path", "", "flat TOML file with base values (e.g. config/kick_chain/chain.toml); keys here override it"},
    ParamSpec{"max_depth", "int", "3", "longest chain (actions), 1..6"},
    ParamSpec{"max_nodes", "int", "500", "nodes evaluated per decision, 1..20000"},
    ParamSpec{"time_budget_ms", "double", "5.0", "wall-clock budget of one search, ms"},
    ParamSpec{"direct_pass_max_depth", "int", "3", "deepest chain position of direct passes (0: off)"},
    ParamSpec{"lead_pass_max_depth", "int", "3", "... of lead passes"},
    ParamSpec{"through_pass_max_depth", "int", "2", "... of through passes"},
    ParamSpec{"cross_max_depth", "int", "2", "... of crosses"},
    ParamSpec{"dribble_max_depth", "int", "3", "... of dribbles"},
    ParamSpec{"hold_max_depth", "int", "1", "... of hold"},
    ParamSpec{"shoot_max_depth", "int", "4", "... of shoots"},
    ParamSpec{"pass_min_dist", "double", "3.0", "shortest pass, m"},
    ParamSpec{"pass_max_dist", "double", "40.0", "longest pass, m"},
    ParamSpec{"pass_end_speeds", "double[]", "[1.0, 1.6]", "ball speeds at a standing receiver (direct passes)"},
    ParamSpec{"lead_dists", "double[]", "[3.0, 6.0]", "lead pass points: distances from the receiver, m"},
    ParamSpec{"lead_angles", "double[]", "[-45.0, 0.0, 45.0]", "lead pass points: directions from +x, degrees"},
    ParamSpec{"through_dists", "double[]", "[5.0, 10.0]", "through pass points: metres beyond the offside line"},
    ParamSpec{"receive_speed_max", "double", "2.2", "fastest ball a receiver controls, m/cycle"},
    ParamSpec{"cross_end_speed_max", "double", "2.6", "fastest ball at the receiver of a cross"},
    ParamSpec{"cross_min_x", "double", "30.0", "crosses start beyond this x"},
    ParamSpec{"cross_min_abs_y", "double", "12.0", "crosses start wider than this |y|"},
    ParamSpec{"predicted_kick_speed", "double", "2.4", "one-kick ball speed assumed in predicted states"},
    ParamSpec{"dribble_dists", "double[]", "[3.0, 6.0, 9.0]", "dribble lengths, m"},
    ParamSpec{"dribble_angles", "double[]", "[-60.0, -30.0, 0.0, 30.0, 60.0]", "dribble directions from +x, degrees"},
    ParamSpec{"dribble_speed", "double", "0.75", "metres per cycle with the ball"},
    ParamSpec{"dribble_dash_steps_max", "int", "5", "dashes after a dribble kick (execution), scaled by the dribble's length, 1..10"},
    ParamSpec{"hold_steps", "int", "2", "cycles a hold keeps the ball"},
    ParamSpec{"shoot_max_dist", "double", "28.0", "no shots from farther, m"},
    ParamSpec{"shoot_points", "int", "9", "points sampled across the goal mouth, 1..12"},
    ParamSpec{"shoot_speed", "double", "3.0", "first speed of a shot (capped by what the kicks reach)"},
    ParamSpec{"shoot_min_one_kick_speed", "double", "2.0", "when the full-speed shot needs more kicks, a one-kick shot at least this fast is tried too"},
    ParamSpec{"last_resort_shot_margin", "int", "3", "pressed holder, nothing likely: shoot unless an opponent gets to the shot this many cycles before it scores"},
    ParamSpec{"pressed_hold_clearance", "double", "0.3", "pressed holder, no shot: hold only when the held ball stays this far (m) beyond the opponents' reach, else clear"},
    ParamSpec{"last_resort_pass_margin", "int", "1", "pressed holder, no shot, hold not safe: pass to the likeliest teammate unless his opponent is this many cycles early, else clear"},
    ParamSpec{"last_resort_pass_min_x", "double", "-15.0", "... only from this ball x on (nearer our goal the clearance is safer)"},
    ParamSpec{"look_at_pass_target", "bool", "true", "while a pass takes more kicks, turn the neck to its target (the view slot keeps it: tactical kick_neck)"},
    ParamSpec{"opponent_dist_bonus", "double", "0.5", "opponents reach this much beyond their kickable area, m"},
    ParamSpec{"opponent_reach_per_count", "double", "0.2", "+ m of reach per cycle an opponent was not seen (<= 5)"},
    ParamSpec{"opponent_turn_steps", "int", "1", "cycles an opponent loses before dashing"},
    ParamSpec{"receiver_turn_steps", "int", "1", "cycles a receiver loses before dashing"},
    ParamSpec{"mate_max_pos_count", "int", "5", "teammates seen longer ago are not passed to"},
    ParamSpec{"risk_steepness", "double", "0.8", "success = 1 - exp(-steepness * step margin)"},
    ParamSpec{"min_success", "double", "0.45", "actions with a lower success are not generated"},
    ParamSpec{"opponent_chase", "double", "1.0", "share of full speed the chasing opponents close in on the ball"},
    ParamSpec{"opponent_chasers", "int", "2", "the opponents nearest the ball's new place that chase it"},
    ParamSpec{"opponent_shift", "double", "0.3", "share of full speed the other opponents shift towards the ball"},
    ParamSpec{"eval_ball_x", "double", "1.0", "evaluator: per metre of ball x"},
    ParamSpec{"eval_goal_dist", "double", "1.0", "evaluator: per metre closer than eval_goal_dist_ref to their goal"},
    ParamSpec{"eval_goal_dist_ref", "double", "40.0", "evaluator: reference distance, m"},
    ParamSpec{"eval_shoot_possible", "double", "60.0", "evaluator: times the best shot's success from the holder"},
    ParamSpec{"eval_shoot_possible_dist", "double", "22.0", "evaluator: shots looked for within this distance, m"},
    ParamSpec{"eval_shoot", "double", "300.0", "evaluator: a shoot is worth this times its success"},
    ParamSpec{"eval_risk", "double", "40.0", "evaluator: penalty per unit failure probability of each action"},
    ParamSpec{"eval_pressure", "double", "8.0", "evaluator: penalty per opponent near the ball (scaled)"},
    ParamSpec{"eval_pressure_radius", "double", "4.0", "evaluator: pressure radius, m"},
    ParamSpec{"eval_time", "double", "0.2", "evaluator: penalty per cycle of the chain"},
    ParamSpec{"eval_out_of_pitch", "double", "-1000.0", "evaluator: terminal value, ball out of the pitch"},
    ParamSpec{"eval_own_goal", "double", "-10000.0", "evaluator: terminal value, ball in our goal area"},
};

}  // namespace fullback::kick_chain

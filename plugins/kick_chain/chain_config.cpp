#include <fullback/kick_chain/chain_config.h>
#include <fullback/kick_chain/chain_types.h>

#include <fstream>
#include <optional>
#include <sstream>

namespace fullback::kick_chain {
namespace {

// Reads each key from the role's own params, else from the params file, else the fallback.
class LayeredParams {
 public:
  LayeredParams(const Params& own, const Params* file) : own_(own), file_(file) {}

  template <class T>
  T get(std::string_view key, const ParamOptions<T>& opt) const {
    // Both are read: that validates the file's value and marks the key read in each table.
    const T own = own_.get<T>(key, opt);
    if (file_ && file_->has(key)) {
      T from_file = file_->get<T>(key, opt);
      if (!own_.has(key)) return from_file;
    }
    return own;
  }

  Samples samples(std::string_view key, std::vector<double> fallback, double min, double max) const {
    const Params& src = (!own_.has(key) && file_ && file_->has(key)) ? *file_ : own_;
    const auto v = get<std::vector<double>>(key, {.min = min, .max = max, .fallback = std::move(fallback)});
    if (v.empty() || v.size() > static_cast<std::size_t>(kMaxSamples)) {
      const ParamValue* pv = src.find(key);
      throw ParamError((pv ? pv->where.str() : std::string("<params>")) + ": key '" + std::string(key) + "' for " +
                       src.owner() + " needs 1 to " + std::to_string(kMaxSamples) + " values, has " +
                       std::to_string(v.size()));
    }
    Samples s;
    for (double x : v) s.v[static_cast<std::size_t>(s.n++)] = x;
    return s;
  }

 private:
  const Params& own_;
  const Params* file_;
};

std::optional<Params> load_params_file(const Params& p) {
  const std::string path = p.get_path("params_file", {.fallback = std::string{}});
  if (path.empty()) return std::nullopt;
  std::ifstream in(path);
  if (!in) {
    const ParamValue* pv = p.find("params_file");
    throw ParamError((pv ? pv->where.str() : std::string("<params>")) + ": key 'params_file' for " + p.owner() +
                     ": cannot read '" + path + "'");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return Params::from_toml(text.str(), path, p.owner() + " (params_file)");
}

}  // namespace

ChainConfig ChainConfig::from_params(const Params& p) {
  const std::optional<Params> file = load_params_file(p);
  const LayeredParams r(p, file ? &*file : nullptr);
  ChainConfig c;
  const auto i = [&](const char* k, int fb, int lo, int hi) { return r.get<int>(k, {.min = lo, .max = hi, .fallback = fb}); };
  const auto d = [&](const char* k, double fb, double lo, double hi) {
    return r.get<double>(k, {.min = lo, .max = hi, .fallback = fb});
  };
  constexpr double kBig = 1e7;

  c.max_depth = i("max_depth", 3, 1, 6);
  c.max_nodes = i("max_nodes", 500, 1, 20000);
  c.time_budget_ms = d("time_budget_ms", 5.0, 0.05, 80.0);
  c.direct_pass_max_depth = i("direct_pass_max_depth", 3, 0, 6);
  c.lead_pass_max_depth = i("lead_pass_max_depth", 3, 0, 6);
  c.through_pass_max_depth = i("through_pass_max_depth", 2, 0, 6);
  c.cross_max_depth = i("cross_max_depth", 2, 0, 6);
  c.dribble_max_depth = i("dribble_max_depth", 3, 0, 6);
  c.hold_max_depth = i("hold_max_depth", 1, 0, 6);
  c.shoot_max_depth = i("shoot_max_depth", 4, 0, 6);
  c.pass_min_dist = d("pass_min_dist", 3.0, 0.0, 20.0);
  c.pass_max_dist = d("pass_max_dist", 40.0, 1.0, 80.0);
  c.pass_end_speeds = r.samples("pass_end_speeds", {1.0, 1.6}, 0.2, 3.0);
  c.lead_dists = r.samples("lead_dists", {3.0, 6.0}, 0.5, 20.0);
  c.lead_angles = r.samples("lead_angles", {-45.0, 0.0, 45.0}, -180.0, 180.0);
  c.through_dists = r.samples("through_dists", {5.0, 10.0}, 0.5, 30.0);
  c.receive_speed_max = d("receive_speed_max", 2.2, 0.2, 3.0);
  c.cross_end_speed_max = d("cross_end_speed_max", 2.6, 0.2, 3.0);
  c.cross_min_x = d("cross_min_x", 30.0, -52.5, 52.5);
  c.cross_min_abs_y = d("cross_min_abs_y", 12.0, 0.0, 34.0);
  c.predicted_kick_speed = d("predicted_kick_speed", 2.4, 0.5, 3.0);
  c.dribble_dists = r.samples("dribble_dists", {3.0, 6.0, 9.0}, 0.5, 30.0);
  c.dribble_angles = r.samples("dribble_angles", {-60.0, -30.0, 0.0, 30.0, 60.0}, -180.0, 180.0);
  c.dribble_speed = d("dribble_speed", 0.75, 0.1, 1.2);
  c.dribble_dash_steps_max = i("dribble_dash_steps_max", 5, 1, 10);
  c.hold_steps = i("hold_steps", 2, 1, 10);
  c.shoot_max_dist = d("shoot_max_dist", 28.0, 1.0, 60.0);
  c.shoot_points = i("shoot_points", 9, 1, kMaxSamples);
  c.shoot_speed = d("shoot_speed", 3.0, 0.5, 3.0);
  c.shoot_min_one_kick_speed = d("shoot_min_one_kick_speed", 2.0, 0.5, 3.0);
  c.last_resort_shot_margin = i("last_resort_shot_margin", 3, 0, 50);
  c.pressed_hold_clearance = d("pressed_hold_clearance", 0.3, -10.0, 5.0);
  c.last_resort_pass_margin = i("last_resort_pass_margin", 1, 0, 50);
  c.last_resort_pass_min_x = d("last_resort_pass_min_x", -15.0, -60.0, 60.0);
  c.look_at_pass_target = r.get<bool>("look_at_pass_target", {.fallback = true});
  c.opponent_dist_bonus = d("opponent_dist_bonus", 0.5, 0.0, 5.0);
  c.opponent_reach_per_count = d("opponent_reach_per_count", 0.2, 0.0, 2.0);
  c.opponent_turn_steps = i("opponent_turn_steps", 1, 0, 5);
  c.receiver_turn_steps = i("receiver_turn_steps", 1, 0, 5);
  c.mate_max_pos_count = i("mate_max_pos_count", 5, 0, 1000);
  c.risk_steepness = d("risk_steepness", 0.8, 0.01, 10.0);
  c.min_success = d("min_success", 0.45, 0.0, 1.0);
  c.opponent_chase = d("opponent_chase", 1.0, 0.0, 1.5);
  c.opponent_chasers = i("opponent_chasers", 2, 0, kMaxOpps);
  c.opponent_shift = d("opponent_shift", 0.3, 0.0, 1.5);
  EvalWeights& e = c.eval;
  e.ball_x = d("eval_ball_x", 1.0, -kBig, kBig);
  e.goal_dist = d("eval_goal_dist", 1.0, -kBig, kBig);
  e.goal_dist_ref = d("eval_goal_dist_ref", 40.0, 0.0, 200.0);
  e.shoot_possible = d("eval_shoot_possible", 60.0, -kBig, kBig);
  e.shoot_possible_dist = d("eval_shoot_possible_dist", 22.0, 0.0, 60.0);
  e.shoot = d("eval_shoot", 300.0, -kBig, kBig);
  e.risk = d("eval_risk", 40.0, -kBig, kBig);
  e.pressure = d("eval_pressure", 8.0, -kBig, kBig);
  e.pressure_radius = d("eval_pressure_radius", 4.0, 0.1, 20.0);
  e.time = d("eval_time", 0.2, -kBig, kBig);
  e.out_of_pitch = d("eval_out_of_pitch", -1000.0, -kBig, kBig);
  e.own_goal = d("eval_own_goal", -10000.0, -kBig, kBig);

  if (c.pass_min_dist >= c.pass_max_dist) {
    const ParamValue* pv = p.find("pass_min_dist");
    throw ParamError((pv ? pv->where.str() : p.table_pos().str()) + ": key 'pass_min_dist' for " + p.owner() +
                     " must be below pass_max_dist");
  }
  if (file) {
    std::vector<std::string> declared;
    for (const ParamSpec& s : kChainParamSpecs) declared.emplace_back(s.name);
    file->check_all_read(declared);  // typos in the params file are errors too
  }
  return c;
}

}  // namespace fullback::kick_chain

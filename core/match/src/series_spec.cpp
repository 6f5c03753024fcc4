#include <fullback/match/series_spec.h>

#include <cstdio>
#include <fstream>
#include <ostream>

#include <toml++/toml.h>

namespace fullback::match {

namespace {

/// Reads required keys of one table with their types checked; the first problem is kept.
class Reader {
 public:
  Reader(const std::string& path, const toml::table& t) : path_(path), t_(t) {}

  template <typename T>
  void get(std::string_view key, T& dst) {
    if (!error_.empty()) return;
    const toml::node* n = t_.get(key);
    if (!n) {
      error_ = path_ + ": missing key '" + std::string(key) + "'";
      return;
    }
    if constexpr (std::is_same_v<T, bool>) {
      if (auto v = n->value_exact<bool>()) return void(dst = *v);
    } else if constexpr (std::is_same_v<T, int>) {
      if (auto v = n->value_exact<int64_t>()) return void(dst = static_cast<int>(*v));
    } else if constexpr (std::is_same_v<T, double>) {
      if (auto v = n->value<double>()) return void(dst = *v);
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (auto v = n->value_exact<std::string>()) return void(dst = *v);
    } else {
      static_assert(std::is_same_v<T, std::vector<std::string>>);
      if (const toml::array* a = n->as_array()) {
        dst.clear();
        for (const toml::node& e : *a) {
          const auto v = e.value_exact<std::string>();
          if (!v) break;
          dst.push_back(*v);
        }
        if (dst.size() == a->size()) return;
      }
    }
    error_ = path_ + ":" + std::to_string(n->source().begin.line) + ": key '" + std::string(key) +
             "' has the wrong type";
  }
  const std::string& error() const { return error_; }

 private:
  const std::string& path_;
  const toml::table& t_;
  std::string error_;
};

std::string parse(const std::string& path, toml::table& out) {
  try {
    out = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    return path + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description());
  }
  return {};
}

}  // namespace

void write_series_spec(std::ostream& out, const RunnerConfig& cfg) {
  toml::array server_args;
  for (const std::string& a : cfg.server_args) server_args.push_back(a);
  toml::table t{
      {"server", cfg.server},
      {"server_args", std::move(server_args)},
      {"left_cmd", cfg.left_cmd},
      {"right_cmd", cfg.right_cmd},
      {"left_name", cfg.left_name},
      {"right_name", cfg.right_name},
      {"matches", cfg.matches},
      {"base_port", cfg.base_port},
      {"half_time_seconds", cfg.half_time_seconds},
      {"synch_mode", cfg.synch_mode},
      {"alternate_sides", cfg.alternate_sides},
      {"timeout_seconds", cfg.timeout_seconds},
      {"min_players", cfg.min_players},
      {"right_team_delay_seconds", cfg.right_team_delay_seconds},
      {"team_exit_grace_seconds", cfg.team_exit_grace_seconds},
      {"out_dir", cfg.out_dir},
      {"shots", toml::table{{"goal_margin", cfg.shots.goal_margin},
                            {"kick_tolerance", cfg.shots.kick_tolerance},
                            {"velocity_jump", cfg.shots.velocity_jump},
                            {"max_flight_cycles", cfg.shots.max_flight_cycles},
                            {"repeat_window_cycles", cfg.shots.repeat_window_cycles}}},
  };
  out << "# A match series for fullback-match-task (written by fullback-match's slurm backend)\n" << t << '\n';
}

std::string read_series_spec(const std::string& path, RunnerConfig& out) {
  toml::table t;
  if (std::string e = parse(path, t); !e.empty()) return e;
  Reader r(path, t);
  r.get("server", out.server);
  r.get("server_args", out.server_args);
  r.get("left_cmd", out.left_cmd);
  r.get("right_cmd", out.right_cmd);
  r.get("left_name", out.left_name);
  r.get("right_name", out.right_name);
  r.get("matches", out.matches);
  r.get("base_port", out.base_port);
  r.get("half_time_seconds", out.half_time_seconds);
  r.get("synch_mode", out.synch_mode);
  r.get("alternate_sides", out.alternate_sides);
  r.get("timeout_seconds", out.timeout_seconds);
  r.get("min_players", out.min_players);
  r.get("right_team_delay_seconds", out.right_team_delay_seconds);
  r.get("team_exit_grace_seconds", out.team_exit_grace_seconds);
  r.get("out_dir", out.out_dir);
  if (!r.error().empty()) return r.error();
  const toml::table* shots = t["shots"].as_table();
  if (!shots) return path + ": missing table [shots]";
  Reader s(path, *shots);
  s.get("goal_margin", out.shots.goal_margin);
  s.get("kick_tolerance", out.shots.kick_tolerance);
  s.get("velocity_jump", out.shots.velocity_jump);
  s.get("max_flight_cycles", out.shots.max_flight_cycles);
  s.get("repeat_window_cycles", out.shots.repeat_window_cycles);
  return s.error();
}

void write_match_result(std::ostream& out, const MatchResult& r) {
  toml::table t{
      {"index", r.index},
      {"valid", r.valid},
      {"invalid_reason", r.invalid_reason},
      {"goals_for", r.goals_for},
      {"goals_against", r.goals_against},
      {"shots_for", r.shots_for},
      {"shots_against", r.shots_against},
      {"shots_on_target_for", r.shots_on_target_for},
      {"shots_on_target_against", r.shots_on_target_against},
      {"under_test_on_right", r.under_test_on_right},
      {"shots_note", r.shots_note},
      {"disconnects", r.disconnects},
      {"cycles", r.cycles},
      {"wall_seconds", r.wall_seconds},
  };
  out << t << '\n';
}

std::string read_match_result(const std::string& path, MatchResult& out) {
  toml::table t;
  if (std::string e = parse(path, t); !e.empty()) return e;
  Reader r(path, t);
  r.get("index", out.index);
  r.get("valid", out.valid);
  r.get("invalid_reason", out.invalid_reason);
  r.get("goals_for", out.goals_for);
  r.get("goals_against", out.goals_against);
  r.get("shots_for", out.shots_for);
  r.get("shots_against", out.shots_against);
  r.get("shots_on_target_for", out.shots_on_target_for);
  r.get("shots_on_target_against", out.shots_on_target_against);
  r.get("under_test_on_right", out.under_test_on_right);
  r.get("shots_note", out.shots_note);
  r.get("disconnects", out.disconnects);
  r.get("cycles", out.cycles);
  r.get("wall_seconds", out.wall_seconds);
  return r.error();
}

std::string save_match_result(const std::string& path, const MatchResult& r) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::trunc);
    if (!f) return tmp + ": cannot write";
    write_match_result(f, r);
    f.flush();
    if (!f) return tmp + ": write failed";
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) return path + ": cannot rename " + tmp + " to it";
  return {};
}

}  // namespace fullback::match

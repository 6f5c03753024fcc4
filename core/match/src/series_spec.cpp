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

/// Collects fields into a table (toml++ keeps a table's keys sorted, so the order of the lists
/// below is not the file's).
class Writer {
 public:
  template <typename T>
  void operator()(std::string_view key, const T& value) {
    if constexpr (std::is_same_v<T, std::vector<std::string>>) {
      toml::array a;
      for (const std::string& e : value) a.push_back(e);
      t_.insert_or_assign(key, std::move(a));
    } else {
      t_.insert_or_assign(key, value);
    }
  }
  toml::table& table() { return t_; }

 private:
  toml::table t_;
};

// Each record's fields, named once: the writer and the reader walk the same list.
template <class Config, class Visit>  // Config: RunnerConfig or const RunnerConfig
void runner_fields(Config& c, Visit&& f) {
  f("server", c.server);
  f("server_args", c.server_args);
  f("left_cmd", c.left_cmd);
  f("right_cmd", c.right_cmd);
  f("left_name", c.left_name);
  f("right_name", c.right_name);
  f("matches", c.matches);
  f("base_port", c.base_port);
  f("half_time_seconds", c.half_time_seconds);
  f("synch_mode", c.synch_mode);
  f("alternate_sides", c.alternate_sides);
  f("timeout_seconds", c.timeout_seconds);
  f("min_players", c.min_players);
  f("right_team_delay_seconds", c.right_team_delay_seconds);
  f("team_exit_grace_seconds", c.team_exit_grace_seconds);
  f("out_dir", c.out_dir);
}

template <class Shots, class Visit>
void shot_fields(Shots& s, Visit&& f) {
  f("goal_margin", s.goal_margin);
  f("kick_tolerance", s.kick_tolerance);
  f("velocity_jump", s.velocity_jump);
  f("max_flight_cycles", s.max_flight_cycles);
  f("repeat_window_cycles", s.repeat_window_cycles);
}

template <class Result, class Visit>
void result_fields(Result& r, Visit&& f) {
  f("index", r.index);
  f("valid", r.valid);
  f("invalid_reason", r.invalid_reason);
  f("goals_for", r.goals_for);
  f("goals_against", r.goals_against);
  f("shots_for", r.shots_for);
  f("shots_against", r.shots_against);
  f("shots_on_target_for", r.shots_on_target_for);
  f("shots_on_target_against", r.shots_on_target_against);
  f("under_test_on_right", r.under_test_on_right);
  f("shots_note", r.shots_note);
  f("disconnects", r.disconnects);
  f("cycles", r.cycles);
  f("wall_seconds", r.wall_seconds);
}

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
  Writer w;
  runner_fields(cfg, w);
  Writer shots;
  shot_fields(cfg.shots, shots);
  w.table().insert_or_assign("shots", std::move(shots.table()));
  out << "# A match series for fullback-match-task (written by fullback-match's slurm backend)\n" << w.table() << '\n';
}

std::string read_series_spec(const std::string& path, RunnerConfig& out) {
  toml::table t;
  if (std::string e = parse(path, t); !e.empty()) return e;
  Reader r(path, t);
  runner_fields(out, [&r](std::string_view key, auto& dst) { r.get(key, dst); });
  if (!r.error().empty()) return r.error();
  const toml::table* shots = t["shots"].as_table();
  if (!shots) return path + ": missing table [shots]";
  Reader s(path, *shots);
  shot_fields(out.shots, [&s](std::string_view key, auto& dst) { s.get(key, dst); });
  return s.error();
}

void write_match_result(std::ostream& out, const MatchResult& r) {
  Writer w;
  result_fields(r, w);
  out << w.table() << '\n';
}

std::string read_match_result(const std::string& path, MatchResult& out) {
  toml::table t;
  if (std::string e = parse(path, t); !e.empty()) return e;
  Reader r(path, t);
  result_fields(out, [&r](std::string_view key, auto& dst) { r.get(key, dst); });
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

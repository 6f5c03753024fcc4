#include <fullback/experiment/experiment_config.h>

#include <cctype>
#include <fstream>
#include <set>
#include <sstream>

#include <toml++/toml.h>

namespace fullback::experiment {

namespace fs = std::filesystem;

std::string expand_build(std::string_view text, const fs::path& build_dir) {
  std::string out;
  constexpr std::string_view kKey = "{build}";
  for (std::size_t i = 0; i < text.size();) {
    if (text.substr(i, kKey.size()) == kKey) {
      out += build_dir.string();
      i += kKey.size();
    } else {
      out += text[i++];
    }
  }
  return out;
}

const TeamSpec& ExperimentConfig::baseline_arm() const {
  for (const TeamSpec& a : arms)
    if (a.label == baseline) return a;
  return arms.front();
}

namespace {

/// 'key' (built by appending: GCC 12 warns falsely on a char literal + std::string + ...).
std::string quoted(std::string_view key) {
  std::string s;
  s.reserve(key.size() + 2);
  s += '\'';
  s += key;
  s += '\'';
  return s;
}

/// Reads fields of one table with "<file>:<line>: ..." errors.
class Reader {
 public:
  Reader(const toml::table& t, std::string file, std::string where) : t_(t), file_(std::move(file)), where_(std::move(where)) {}

  [[noreturn]] void fail(const toml::node* n, const std::string& what) const {
    const int line = n ? static_cast<int>(n->source().begin.line) : static_cast<int>(t_.source().begin.line);
    throw ConfigError(file_ + ":" + std::to_string(line) + ": " + where_ + ": " + what);
  }

  std::optional<std::string> str(std::string_view key) {
    seen_.insert(std::string(key));
    const toml::node* n = t_.get(key);
    if (!n) return std::nullopt;
    if (!n->is_string()) fail(n, quoted(key) + " must be a string");
    return n->as_string()->get();
  }
  std::optional<bool> boolean(std::string_view key) {
    seen_.insert(std::string(key));
    const toml::node* n = t_.get(key);
    if (!n) return std::nullopt;
    if (!n->is_boolean()) fail(n, quoted(key) + " must be true or false");
    return n->as_boolean()->get();
  }
  std::optional<double> number(std::string_view key, double lo, double hi) {
    seen_.insert(std::string(key));
    const toml::node* n = t_.get(key);
    if (!n) return std::nullopt;
    double v = 0;
    if (n->is_integer()) v = static_cast<double>(n->as_integer()->get());
    else if (n->is_floating_point()) v = n->as_floating_point()->get();
    else fail(n, quoted(key) + " must be a number");
    if (!(v >= lo && v <= hi))
      fail(n, quoted(key) + " = " + std::to_string(v) + " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
    return v;
  }
  std::optional<int> integer(std::string_view key, int lo, int hi) {
    const toml::node* n = t_.get(key);
    if (n && !n->is_integer()) fail(n, quoted(key) + " must be an integer");
    const auto v = number(key, lo, hi);
    return v ? std::optional<int>(static_cast<int>(*v)) : std::nullopt;
  }
  std::vector<std::string> strings(std::string_view key) {
    seen_.insert(std::string(key));
    std::vector<std::string> out;
    const toml::node* n = t_.get(key);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) fail(n, quoted(key) + " must be an array of strings");
    for (const toml::node& e : *a) {
      if (!e.is_string()) fail(&e, quoted(key) + " must hold strings only");
      out.push_back(e.as_string()->get());
    }
    return out;
  }
  void mark(std::string_view key) { seen_.insert(std::string(key)); }
  /// Unknown keys are errors: a typo must not silently play the wrong experiment.
  void check_unknown() const {
    for (const auto& [k, v] : t_)
      if (!seen_.count(std::string(k.str()))) fail(&v, "unknown key '" + std::string(k.str()) + "'");
  }

 private:
  const toml::table& t_;
  std::string file_, where_;
  std::set<std::string> seen_;
};

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}

/// The [team] name of a team file, or "" when it has none or cannot be read.
std::string team_file_name(const fs::path& p) {
  try {
    const toml::table t = toml::parse_file(p.string());
    if (auto n = t["team"]["name"].value<std::string>()) return *n;
  } catch (const std::exception&) {
  }
  return {};
}

bool valid_team_name(const std::string& n) {
  if (n.empty() || n.size() > 15) return false;
  for (char c : n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '+')) return false;
  return true;
}

TeamSpec read_team(const toml::table& t, const std::string& file, const std::string& where, const fs::path& base,
                   const fs::path& build, bool is_arm) {
  Reader r(t, file, where);
  TeamSpec s;
  if (is_arm) {
    const auto name = r.str("name");
    if (!name || name->empty()) r.fail(nullptr, "needs a 'name'");
    s.label = *name;
  } else {
    s.label = r.str("label").value_or("");
  }
  const auto team = r.str("team");
  const auto command = r.str("command");
  s.team_name = r.str("team_name").value_or("");
  if (team.has_value() == command.has_value()) r.fail(t.get(team ? "team" : "command"), "give exactly one of 'team' (a team file) or 'command'");
  if (team) {
    const fs::path p = fs::weakly_canonical(base / expand_build(*team, build));
    if (!fs::exists(p)) r.fail(t.get("team"), "team file '" + p.string() + "' does not exist");
    if (s.team_name.empty()) s.team_name = team_file_name(p);
    if (s.team_name.empty()) r.fail(t.get("team"), "team file '" + p.string() + "' has no [team] name; set 'team_name'");
    s.command = quote((build / "bin" / "fullback-team").string()) + " --team " + quote(p.string()) +
                " --host {host} --port {port} --coach-port {olcoach_port} --team-name " + quote(s.team_name);
  } else {
    if (s.team_name.empty()) r.fail(t.get("command"), "a 'command' team needs its 'team_name' (the name it connects with)");
    s.command = expand_build(*command, build);
  }
  if (!valid_team_name(s.team_name))
    r.fail(t.get("team_name"), "team name '" + s.team_name + "' is not 1..15 letters, digits, '_', '-', '+'");
  if (s.label.empty()) s.label = s.team_name;
  s.fullstate = r.boolean("fullstate").value_or(false);
  s.server_args = r.strings("server_args");
  if (is_arm) {
    r.mark("paper");
    if (const toml::node* pn = t.get("paper")) {
      const toml::table* pt = pn->as_table();
      if (!pt) r.fail(pn, "'paper' must be a table");
      Reader pr(*pt, file, where + ".paper");
      s.paper.win_rate = pr.number("win_rate", 0, 100);
      s.paper.expected_win_rate = pr.number("expected_win_rate", 0, 100);
      s.paper.goals_for = pr.number("goals_for", 0, 100);
      s.paper.goals_against = pr.number("goals_against", 0, 100);
      s.paper.source = pr.str("source").value_or("");
      pr.check_unknown();
    }
  }
  r.check_unknown();
  return s;
}

}  // namespace

ExperimentConfig parse_experiment(std::string_view text, const fs::path& source_name, const fs::path& base_dir,
                                  const fs::path& build_dir) {
  const std::string file = source_name.string();
  toml::table root;
  try {
    root = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw ConfigError(file + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  ExperimentConfig c;
  c.file = source_name;
  Reader top(root, file, "top level");
  top.mark("experiment");
  top.mark("opponent");
  top.mark("arm");
  top.check_unknown();

  const toml::table* ex = root["experiment"].as_table();
  if (!ex) throw ConfigError(file + ":1: missing the [experiment] table");
  Reader r(*ex, file, "[experiment]");
  c.name = r.str("name").value_or(source_name.stem().string());
  c.description = r.str("description").value_or("");
  if (auto s = r.str("server")) c.server = expand_build(*s, build_dir);
  c.server_args = r.strings("server_args");
  c.matches = r.integer("matches", 1, 100000).value_or(c.matches);
  c.half_time_seconds = r.integer("half_time", 1, 100000).value_or(c.half_time_seconds);
  c.jobs = r.integer("jobs", 1, 256).value_or(c.jobs);
  c.base_port = r.integer("base_port", 1024, 60000).value_or(c.base_port);
  c.alternate_sides = r.boolean("alternate_sides").value_or(true);
  c.synch_mode = r.boolean("synch_mode").value_or(true);
  c.timeout_seconds = r.number("timeout", 1, 1e6).value_or(c.timeout_seconds);
  c.out_dir = r.str("out").value_or("experiment-out/" + c.name);
  c.baseline = r.str("baseline").value_or("");
  r.check_unknown();

  const toml::table* opp = root["opponent"].as_table();
  if (!opp) throw ConfigError(file + ":1: missing the [opponent] table");
  c.opponent = read_team(*opp, file, "[opponent]", base_dir, build_dir, false);

  const toml::array* arms = root["arm"].as_array();
  if (!arms || arms->empty()) throw ConfigError(file + ":1: needs at least one [[arm]]");
  std::set<std::string> labels;
  for (std::size_t i = 0; i < arms->size(); ++i) {
    const toml::table* t = (*arms)[i].as_table();
    const std::string where = "[[arm]] " + std::to_string(i + 1);
    if (!t) throw ConfigError(file + ": " + where + " is not a table");
    TeamSpec a = read_team(*t, file, where, base_dir, build_dir, true);
    const int line = static_cast<int>(t->source().begin.line);
    if (!labels.insert(a.label).second)
      throw ConfigError(file + ":" + std::to_string(line) + ": " + where + ": arm name '" + a.label + "' is used twice");
    if (a.team_name == c.opponent.team_name)
      throw ConfigError(file + ":" + std::to_string(line) + ": " + where + ": team name '" + a.team_name +
                        "' is the opponent's; the server needs two names (set 'team_name')");
    c.arms.push_back(std::move(a));
  }
  if (!c.baseline.empty() && !labels.count(c.baseline))
    throw ConfigError(file + ": [experiment] baseline '" + c.baseline + "' names no arm");
  if (c.baseline.empty()) c.baseline = c.arms.front().label;
  return c;
}

ExperimentConfig load_experiment(const fs::path& file, const fs::path& build_dir) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file.string() + ": cannot read the experiment file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_experiment(ss.str(), file, fs::absolute(file).parent_path(), build_dir);
}

}  // namespace fullback::experiment

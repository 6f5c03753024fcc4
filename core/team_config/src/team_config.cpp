#include <fullback/team_config/team_config.h>

#include <algorithm>
#include <set>

#include <toml++/toml.h>

namespace fullback::host {

namespace fs = std::filesystem;

std::string_view slot_name(Slot s) {
  switch (s) {
    case Slot::Move: return "move";
    case Slot::Kick: return "kick";
    case Slot::View: return "view";
  }
  return "?";
}

const PlayerConfig& TeamConfig::player(int unum) const {
  for (const auto& p : players)
    if (p.unum == unum) return p;
  throw ConfigError(file.string() + ": no player " + std::to_string(unum) + " in [players]");
}

const RoleConfig& TeamConfig::role_of(int unum) const {
  const PlayerConfig& p = player(unum);
  auto it = roles.find(p.role);
  if (it == roles.end()) throw ConfigError(p.pos.str() + ": player " + std::to_string(unum) + " has unknown role '" + p.role + "'");
  return it->second;
}

std::vector<int> TeamConfig::start_order() const {
  std::vector<int> order;
  for (const auto& p : players)
    if (roles.at(p.role).goalie) order.push_back(p.unum);
  for (const auto& p : players)
    if (!roles.at(p.role).goalie) order.push_back(p.unum);
  return order;
}

namespace {

SourcePos pos_of(const toml::node& n, const std::string& file) {
  const auto& s = n.source();
  return SourcePos{s.path ? *s.path : file, static_cast<int>(s.begin.line), static_cast<int>(s.begin.column)};
}

[[noreturn]] void fail(const SourcePos& p, const std::string& msg) { throw ConfigError(p.str() + ": " + msg); }

toml::table parse_file(const fs::path& file, const SourcePos& referenced_from) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    if (referenced_from.line > 0) fail(referenced_from, "file not found: " + file.string());
    throw ConfigError(file.string() + ": file not found");
  }
  try {
    return toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    fail(SourcePos{file.string(), static_cast<int>(e.source().begin.line), static_cast<int>(e.source().begin.column)},
         std::string(e.description()));
  }
}

// Reads one table, remembering the keys it was asked for; finish() rejects the others.
class TableReader {
 public:
  TableReader(const toml::table& t, std::string file, std::string where)
      : t_(t), file_(std::move(file)), where_(std::move(where)) {}
  SourcePos pos() const { return pos_of(t_, file_); }
  SourcePos pos(const toml::node& n) const { return pos_of(n, file_); }
  const toml::node* node(std::string_view key) {
    read_.insert(std::string(key));
    return t_.get(key);
  }
  template <class T>
  std::optional<T> opt(std::string_view key, const char* type_desc) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    if constexpr (std::is_same_v<T, double>) {
      if (auto v = n->value<double>()) return *v;
    } else {
      if (auto v = n->value_exact<T>()) return *v;
    }
    fail(pos(*n), "'" + std::string(key) + "' in " + where_ + " must be " + type_desc);
  }
  template <class T>
  T req(std::string_view key, const char* type_desc) {
    auto v = opt<T>(key, type_desc);
    if (!v) fail(pos(), "missing key '" + std::string(key) + "' in " + where_);
    return *v;
  }
  const toml::table* table(std::string_view key) {
    const toml::node* n = node(key);
    if (!n) return nullptr;
    if (!n->as_table()) fail(pos(*n), "'" + std::string(key) + "' in " + where_ + " must be a table");
    return n->as_table();
  }
  const toml::array* array(std::string_view key) {
    const toml::node* n = node(key);
    if (!n) return nullptr;
    if (!n->as_array()) fail(pos(*n), "'" + std::string(key) + "' in " + where_ + " must be an array");
    return n->as_array();
  }
  void finish() const {
    for (const auto& [k, n] : t_) {
      const std::string key(k.str());
      if (read_.count(key)) continue;
      std::string known;
      for (const auto& r : read_) known += (known.empty() ? "" : ", ") + r;
      const SourcePos at = k.source().begin.line > 0
                               ? SourcePos{k.source().path ? *k.source().path : file_, static_cast<int>(k.source().begin.line),
                                           static_cast<int>(k.source().begin.column)}
                               : pos(n);
      fail(at, "unknown key '" + key + "' in " + where_ + " (known: " + known + ")");
    }
  }
  const std::string& file() const { return file_; }

 private:
  const toml::table& t_;
  std::string file_;
  std::string where_;
  std::set<std::string> read_;
};

using ParamValues = std::map<std::string, ParamValue, std::less<>>;

// Adds the parameters of `t` to `values`, except the keys in `skip`; a key already there is an error.
void add_param_values(const toml::table& t, const std::string& file, ParamValues& values,
                      std::initializer_list<std::string_view> skip = {}) {
  for (const auto& [k, n] : t) {
    if (std::find(skip.begin(), skip.end(), k.str()) != skip.end()) continue;
    ParamValue v;
    v.where = pos_of(n, file);
    v.key_where = k.source().begin.line > 0
                      ? SourcePos{k.source().path ? *k.source().path : file, static_cast<int>(k.source().begin.line),
                                  static_cast<int>(k.source().begin.column)}
                      : v.where;
    const std::string key(k.str());
    if (auto b = n.value_exact<bool>()) v.data = *b;
    else if (auto i = n.value_exact<std::int64_t>()) v.data = *i;
    else if (auto d = n.value_exact<double>()) v.data = *d;
    else if (auto s = n.value_exact<std::string>()) v.data = *s;
    else if (const auto* arr = n.as_array()) {
      std::vector<double> xs;
      for (const auto& el : *arr) {
        auto x = el.value<double>();
        if (!x) fail(pos_of(el, file), "parameter '" + key + "': arrays may hold numbers only");
        xs.push_back(*x);
      }
      v.data = std::move(xs);
    } else {
      fail(v.where, "parameter '" + key + "': tables are not parameters");
    }
    if (values.count(key)) fail(v.key_where, "parameter '" + key + "' is given twice");
    values.emplace(key, std::move(v));
  }
}

Params params_from_table(const toml::table* t, const std::string& file, const SourcePos& slot_pos) {
  ParamValues values;
  if (!t) return Params(std::move(values), "plugin", slot_pos);
  add_param_values(*t, file, values);
  return Params(std::move(values), "plugin", pos_of(*t, file));
}

std::optional<WorldSource> parse_world(std::string_view s) {
  if (s == "noisy") return WorldSource::Noisy;
  if (s == "fullstate") return WorldSource::Fullstate;
  return std::nullopt;
}

struct WorldDefaults {
  WorldSource world[3] = {WorldSource::Noisy, WorldSource::Noisy, WorldSource::Noisy};
  SourcePos pos[3];
};

// [coach]: read after [roles] and [players], so that role names and shirt numbers can be checked.
void read_coach(const toml::table& t, const std::string& file, TeamConfig& cfg) {
  TableReader r(t, file, "[coach]");
  CoachConfig& c = cfg.coach;
  c.pos = r.pos();
  c.enabled = r.opt<bool>("enabled", "true or false").value_or(c.enabled);
  if (const toml::table* w = r.table("wants")) {
    std::string role_names;
    for (const auto& [name, role] : cfg.roles) role_names += (role_names.empty() ? "" : ", ") + name;
    for (const auto& [k, n] : *w) {
      const std::string role(k.str());
      const SourcePos at = pos_of(n, file);
      if (!cfg.roles.count(role)) fail(at, "[coach.wants] names role '" + role + "', which is not in [roles] (known: " + role_names + ")");
      const auto v = n.value_exact<std::string>();
      if (!v || (*v != "speed" && *v != "stamina" && *v != "default"))
        fail(at, "[coach.wants] " + role + " must be \"speed\", \"stamina\" or \"default\"");
      c.wants[role] = *v == "speed" ? CoachWant::Speed : *v == "stamina" ? CoachWant::Stamina : CoachWant::Default;
    }
  }
  if (const toml::array* a = r.array("order")) {
    for (const auto& el : *a) {
      const auto u = el.value_exact<std::int64_t>();
      if (!u || *u < 1 || *u > 11) fail(pos_of(el, file), "[coach] order must hold shirt numbers 1..11");
      if (std::find(c.order.begin(), c.order.end(), static_cast<int>(*u)) != c.order.end())
        fail(pos_of(el, file), "[coach] order lists " + std::to_string(*u) + " twice");
      c.order.push_back(static_cast<int>(*u));
    }
  }
  const auto number = [&](std::string_view key, double& dst, double lo, double hi, const char* range) {
    if (auto v = r.opt<double>(key, "a number")) {
      if (!(*v >= lo && *v <= hi)) fail(r.pos(*t.get(key)), "[coach] " + std::string(key) + " must be " + range);
      dst = *v;
    }
  };
  number("speed_tolerance", c.speed_tolerance, 0.0, 1.0, "in [0, 1] (m/cycle)");
  number("stamina_weight", c.stamina_weight, 0.0, 100.0, "in [0, 100]");
  number("kick_weight", c.kick_weight, 0.0, 100.0, "in [0, 100]");
  number("speed_weight", c.speed_weight, 0.0, 100.0, "in [0, 100]");
  c.substitute_tired = r.opt<bool>("substitute_tired", "true or false").value_or(c.substitute_tired);
  number("tired_distance", c.tired_distance, 1.0, 1e6, "in [1, 1e6] (metres)");
  if (auto v = r.opt<std::int64_t>("substitute_from_cycle", "an integer")) {
    if (*v < 0 || *v > 1000000) fail(r.pos(*t.get("substitute_from_cycle")), "[coach] substitute_from_cycle must be in [0, 1000000]");
    c.substitute_from_cycle = static_cast<int>(*v);
  }
  r.finish();
}

std::string resolve_plugin(const std::string& plugin, const std::string& file) {
  if (plugin.find('/') == std::string::npos) return plugin;
  const fs::path p(plugin);
  return p.is_absolute() ? plugin : (fs::path(file).parent_path() / p).lexically_normal().string();
}

SlotConfig read_slot(const toml::table& t, const std::string& file, const std::string& where, Slot slot,
                     const WorldDefaults& defaults) {
  TableReader r(t, file, where);
  SlotConfig c;
  c.plugin = resolve_plugin(r.req<std::string>("plugin", "a string (plugin name or path)"), file);
  c.plugin_pos = r.pos(*t.get("plugin"));
  const auto si = static_cast<std::size_t>(slot);
  c.world = defaults.world[si];
  c.world_pos = defaults.pos[si];
  if (auto w = r.opt<std::string>("world", "\"noisy\" or \"fullstate\"")) {
    const auto ws = parse_world(*w);
    if (!ws) fail(r.pos(*t.get("world")), "world in " + where + " must be \"noisy\" or \"fullstate\", got \"" + *w + "\"");
    c.world = *ws;
    c.world_pos = r.pos(*t.get("world"));
  }
  if (auto share = r.opt<double>("budget_share", "a number in (0, 1]")) {
    if (!(*share > 0.0 && *share <= 1.0)) fail(r.pos(*t.get("budget_share")), "budget_share in " + where + " must be in (0, 1]");
    c.budget_share = *share;
  }
  c.params = params_from_table(r.table("params"), file, r.pos());
  r.finish();
  return c;
}

RoleConfig read_role(const toml::table& t, const std::string& file, const std::string& name, const WorldDefaults& defaults) {
  const std::string where = "role '" + name + "'";
  TableReader r(t, file, where);
  RoleConfig role;
  role.name = name;
  role.pos = r.pos();
  role.goalie = r.opt<bool>("goalie", "true or false").value_or(false);
  for (Slot s : {Slot::Move, Slot::Kick, Slot::View}) {
    const std::string key(slot_name(s));
    if (const toml::table* st = r.table(key)) {
      auto& dst = s == Slot::Move ? role.move : s == Slot::Kick ? role.kick : role.view;
      dst = read_slot(*st, file, "[" + key + "] of " + where, s, defaults);
    }
  }
  if (const toml::table* preds = r.table("predictors")) {
    for (const auto& [k, n] : *preds) {
      const std::string pname(k.str());
      const auto* pt = n.as_table();
      if (!pt) fail(pos_of(n, file), "predictor '" + pname + "' of " + where + " must be a table");
      TableReader pr(*pt, file, "[predictors." + pname + "] of " + where);
      PredictorConfig pc;
      pc.name = pname;
      pc.plugin = resolve_plugin(pr.req<std::string>("plugin", "a string (plugin name or path)"), file);
      pc.plugin_pos = pr.pos(*pt->get("plugin"));
      if (auto w = pr.opt<std::string>("world", "\"noisy\" or \"fullstate\"")) {
        pc.world = parse_world(*w);
        if (!pc.world) fail(pr.pos(*pt->get("world")), "world in [predictors." + pname + "] of " + where + " must be \"noisy\" or \"fullstate\", got \"" + *w + "\"");
        pc.world_pos = pr.pos(*pt->get("world"));
      }
      // The plugin's parameters: the table's own keys (weights = ...) and its [params] table.
      ParamValues values;
      for (const auto& kv : *pt) pr.node(kv.first.str());  // every other key is a parameter
      add_param_values(*pt, file, values, {"plugin", "world", "params"});
      if (const toml::table* extra = pr.table("params")) add_param_values(*extra, file, values);
      pc.params = Params(std::move(values), "plugin", pr.pos());
      pr.finish();
      role.predictors.push_back(std::move(pc));
    }
  }
  r.finish();
  return role;
}

}  // namespace

RoleConfig load_role_file(const fs::path& file, std::string role_name) {
  const toml::table t = parse_file(file, {});
  return read_role(t, file.string(), role_name, WorldDefaults{});
}

namespace {

fs::path resolve_against(const fs::path& base, const std::string& p) {
  const fs::path path(p);
  return path.is_absolute() ? path : (base / path).lexically_normal();
}

void read_team(const toml::table& t, const std::string& file, TeamConfig& cfg) {
  TableReader tr(t, file, "[team]");
  cfg.team_name = tr.opt<std::string>("name", "a string").value_or(cfg.team_name);
  if (cfg.team_name.empty() || cfg.team_name.size() > 15 || cfg.team_name.find_first_of(" ()\"") != std::string::npos)
    fail(tr.pos(*t.get("name")), "team name must be 1-15 characters without spaces, quotes or parentheses");
  tr.finish();
}

void read_server(const toml::table& t, const std::string& file, TeamConfig& cfg) {
  TableReader sr(t, file, "[server]");
  cfg.host = sr.opt<std::string>("host", "a string").value_or(cfg.host);
  cfg.port = static_cast<int>(sr.opt<std::int64_t>("port", "an integer").value_or(cfg.port));
  cfg.coach_port = static_cast<int>(sr.opt<std::int64_t>("coach_port", "an integer").value_or(cfg.coach_port));
  cfg.protocol_version = static_cast<int>(sr.opt<std::int64_t>("protocol_version", "an integer").value_or(cfg.protocol_version));
  if (cfg.protocol_version != 18 && cfg.protocol_version != 19)
    fail(sr.pos(*t.get("protocol_version")), "protocol_version must be 18 or 19");
  sr.finish();
}

void read_plugins(const toml::table& t, const std::string& file, const fs::path& base, TeamConfig& cfg) {
  TableReader pr(t, file, "[plugins]");
  if (const toml::array* a = pr.array("paths")) {
    for (const auto& el : *a) {
      auto s = el.value_exact<std::string>();
      if (!s) fail(pos_of(el, file), "[plugins] paths must hold strings");
      cfg.plugin_paths.push_back(resolve_against(base, *s));
    }
  }
  cfg.unload_plugins = pr.opt<bool>("unload", "true or false").value_or(false);
  pr.finish();
}

void read_log(const toml::table& t, const std::string& file, const fs::path& base, TeamConfig& cfg) {
  TableReader lr(t, file, "[log]");
  if (auto d = lr.opt<std::string>("dir", "a string")) cfg.log_dir = resolve_against(base, *d);
  cfg.log_level = lr.opt<std::string>("level", "a string").value_or(cfg.log_level);
  static constexpr std::string_view kLevels[] = {"error", "warn", "info", "debug"};
  if (std::find(std::begin(kLevels), std::end(kLevels), cfg.log_level) == std::end(kLevels))
    fail(lr.pos(*t.get("level")), "log level must be error, warn, info or debug");
  lr.finish();
}

WorldDefaults read_worlds(const toml::table& t, const std::string& file) {
  WorldDefaults worlds;
  TableReader wr(t, file, "[worlds]");
  for (Slot s : {Slot::Move, Slot::Kick, Slot::View}) {
    if (auto w = wr.opt<std::string>(slot_name(s), "\"noisy\" or \"fullstate\"")) {
      const toml::node& n = *t.get(slot_name(s));
      const auto ws = parse_world(*w);
      if (!ws) fail(wr.pos(n), "[worlds] " + std::string(slot_name(s)) + " must be \"noisy\" or \"fullstate\", got \"" + *w + "\"");
      worlds.world[static_cast<std::size_t>(s)] = *ws;
      worlds.pos[static_cast<std::size_t>(s)] = wr.pos(n);
    }
  }
  wr.finish();
  return worlds;
}

// [roles]: each a role file name (relative to the team file) or an inline table.
void read_roles(const toml::table& roles, const std::string& file, const fs::path& base, const WorldDefaults& worlds,
                TeamConfig& cfg) {
  for (const auto& [k, n] : roles) {
    const std::string name(k.str());
    if (auto rel = n.value_exact<std::string>()) {
      const fs::path rp = resolve_against(base, *rel);
      const toml::table rt = parse_file(rp, pos_of(n, file));
      cfg.roles.emplace(name, read_role(rt, rp.string(), name, worlds));
    } else if (const auto* t = n.as_table()) {
      cfg.roles.emplace(name, read_role(*t, file, name, worlds));
    } else {
      fail(pos_of(n, file), "role '" + name + "' must be a role file name or a table");
    }
  }
}

int shirt_number(const std::string& key) {
  try {
    std::size_t used = 0;
    const int unum = std::stoi(key, &used);
    return used == key.size() ? unum : 0;
  } catch (const std::exception&) {
    return 0;
  }
}

// [players]: all eleven, each with a known role, exactly one of them a goalie.
void read_players(const toml::table& players, const std::string& file, TeamConfig& cfg) {
  std::string role_names;
  for (const auto& [name, role] : cfg.roles) role_names += (role_names.empty() ? "" : ", ") + name;
  for (const auto& [k, n] : players) {
    PlayerConfig p;
    p.pos = pos_of(n, file);
    const std::string key(k.str());
    p.unum = shirt_number(key);
    if (p.unum < 1 || p.unum > 11) fail(p.pos, "[players] keys are shirt numbers 1..11, got '" + key + "'");
    auto role = n.value_exact<std::string>();
    if (!role) fail(p.pos, "player " + key + " must name a role (a string)");
    p.role = *role;
    if (!cfg.roles.count(p.role)) fail(p.pos, "player " + key + " has role '" + p.role + "', which is not in [roles] (known: " + role_names + ")");
    cfg.players.push_back(std::move(p));
  }
  std::sort(cfg.players.begin(), cfg.players.end(), [](const auto& a, const auto& b) { return a.unum < b.unum; });
  if (cfg.players.size() != 11) fail(pos_of(players, file), "[players] must list all 11 players, found " + std::to_string(cfg.players.size()));
  int goalies = 0;
  for (const auto& p : cfg.players) goalies += cfg.roles.at(p.role).goalie ? 1 : 0;
  if (goalies != 1) fail(pos_of(players, file), "exactly one player must have a goalie role (goalie = true), found " + std::to_string(goalies));
}

void read_dataset(const toml::table& t, const std::string& file, const fs::path& base, TeamConfig& cfg) {
  TableReader dr(t, file, "[dataset]");
  DatasetConfig& d = cfg.dataset;
  d.pos = dr.pos();
  d.enabled = dr.opt<bool>("enabled", "true or false").value_or(true);
  if (auto dir = dr.opt<std::string>("dir", "a string")) d.dir = resolve_against(base, *dir);
  d.truth = dr.opt<bool>("truth", "true or false").value_or(false);
  if (auto n = dr.opt<std::int64_t>("flush_rows", "an integer")) {
    if (*n < 1 || *n > 100000) fail(dr.pos(*t.get("flush_rows")), "[dataset] flush_rows must be 1..100000");
    d.flush_rows = static_cast<int>(*n);
  }
  if (auto n = dr.opt<std::int64_t>("match", "an integer")) {
    if (*n < 0 || *n > 16000000) fail(dr.pos(*t.get("match")), "[dataset] match must be 0..16000000");
    d.match = static_cast<int>(*n);
  }
  dr.finish();
}

}  // namespace

TeamConfig load_team_config(const fs::path& path) {
  TeamConfig cfg;
  cfg.file = path;
  const std::string file = path.string();
  const toml::table root = parse_file(path, {});
  const fs::path base = path.parent_path();
  TableReader r(root, file, "the team file");

  if (const toml::table* t = r.table("team")) read_team(*t, file, cfg);
  if (const toml::table* t = r.table("server")) read_server(*t, file, cfg);
  if (const toml::table* t = r.table("plugins")) read_plugins(*t, file, base, cfg);
  if (const toml::table* t = r.table("log")) read_log(*t, file, base, cfg);
  WorldDefaults worlds;
  if (const toml::table* t = r.table("worlds")) worlds = read_worlds(*t, file);
  const toml::table* roles = r.table("roles");
  if (!roles) fail(SourcePos{file, 1, 1}, "missing [roles] table");
  read_roles(*roles, file, base, worlds, cfg);
  r.node("roles");
  const toml::table* players = r.table("players");
  if (!players) fail(SourcePos{file, 1, 1}, "missing [players] table (unum = \"role\" for 1..11)");
  read_players(*players, file, cfg);
  if (const toml::table* t = r.table("coach")) read_coach(*t, file, cfg);
  if (const toml::table* t = r.table("dataset")) read_dataset(*t, file, base, cfg);
  r.finish();
  return cfg;
}

}  // namespace fullback::host

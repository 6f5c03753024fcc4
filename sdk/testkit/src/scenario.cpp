#include <fullback/testkit/scenario.h>

#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fullback/sdk/plugin_params.h>
#include <toml++/toml.h>

namespace fullback::testkit {

Scenario::Scenario() {
  state_.valid = true;
  state_.time = 1;
  state_.play_mode = PlayMode::PlayOn;
  state_.self.side = Side::Left;
  state_.self.unum = 1;
  state_.self.pos_count = state_.self.vel_count = state_.self.body_count = 0;
  state_.ball.pos_count = state_.ball.vel_count = 0;
}
Scenario::Scenario(const Scenario&) = default;
Scenario& Scenario::operator=(const Scenario&) = default;

Scenario& Scenario::time(int cycle) { state_.time = cycle; return *this; }
Scenario& Scenario::play_mode(PlayMode m) { state_.play_mode = m; return *this; }
Scenario& Scenario::source(WorldSource s) { state_.source = s; return *this; }
Scenario& Scenario::side(Side s) {
  state_.self.side = s;
  return *this;
}
Scenario& Scenario::self(int unum, Vec2 pos, double body, Vec2 vel) {
  state_.self.unum = unum;
  state_.self.pos = pos;
  state_.self.body = body;
  state_.self.vel = vel;
  return *this;
}
Scenario& Scenario::goalie(bool g) { state_.self.goalie = g; return *this; }
Scenario& Scenario::neck(double n) { state_.self.neck = n; return *this; }
Scenario& Scenario::view_width(ViewWidth w) { state_.self.view_width = w; return *this; }
Scenario& Scenario::stamina(double s) { state_.self.stamina = s; return *this; }
Scenario& Scenario::ball(Vec2 pos, Vec2 vel, int pos_count) {
  state_.ball.pos = pos;
  state_.ball.vel = vel;
  state_.ball.pos_count = pos_count;
  state_.ball.vel_count = pos_count;
  return *this;
}

PlayerInfo& Scenario::add_player(Relation rel, int unum, Vec2 pos, Vec2 vel, int pos_count) {
  if (state_.player_count >= kMaxPlayers) throw std::length_error("Scenario: more than 22 other players");
  relation_[static_cast<std::size_t>(state_.player_count)] = rel;
  PlayerInfo& p = state_.players[static_cast<std::size_t>(state_.player_count++)];
  p = PlayerInfo{};
  p.unum = unum;
  p.pos = pos;
  p.vel = vel;
  p.type_id = 0;
  p.pos_count = p.vel_count = p.body_count = p.face_count = pos_count;
  p.body = vel.length() > 0 ? vel.dir_deg() : 0.0;
  return p;
}

// Players are stored by their relation to self; state() gives them sides from self's side.
Scenario& Scenario::teammate(int unum, Vec2 pos, Vec2 vel, int pos_count) {
  add_player(Relation::Teammate, unum, pos, vel, pos_count);
  return *this;
}
Scenario& Scenario::goalie_teammate(int unum, Vec2 pos, int pos_count) {
  add_player(Relation::Teammate, unum, pos, {}, pos_count).goalie = true;
  return *this;
}
Scenario& Scenario::opponent(int unum, Vec2 pos, bool is_goalie, Vec2 vel, int pos_count) {
  add_player(Relation::Opponent, unum, pos, vel, pos_count).goalie = is_goalie;
  return *this;
}
Scenario& Scenario::unknown_player(Vec2 pos, int pos_count) {
  add_player(Relation::Unknown, 0, pos, {}, pos_count);
  return *this;
}

const WorldState& Scenario::state() const {
  WorldState& s = state_;
  s.params = &params_;
  SelfInfo& me = s.self;
  const Side ours = me.side == Side::Right ? Side::Right : Side::Left;
  me.side = ours;
  const PlayerType& type = params_.type(me.type_id);
  me.face = me.body + me.neck;
  me.ball_dist = me.pos.dist(s.ball.pos);
  me.kickable = s.ball.pos_valid() && me.ball_dist <= type.kickable_area(params_.server.ball_size);
  for (int i = 0; i < s.player_count; ++i) {
    PlayerInfo& p = s.players[static_cast<std::size_t>(i)];
    const Relation rel = relation_[static_cast<std::size_t>(i)];
    p.side = rel == Relation::Teammate ? ours : rel == Relation::Opponent ? opposite(ours) : Side::Neutral;
    p.dist_from_self = p.pos.dist(me.pos);
    p.dist_from_ball = p.pos.dist(s.ball.pos);
  }
  return s;
}

namespace {

// Reads a scenario table, rejecting keys nobody reads (a typo would silently change a test).
class Reader {
 public:
  Reader(const toml::table& t, std::string file, std::string what) : t_(t), file_(std::move(file)), what_(std::move(what)) {}
  ~Reader() = default;
  const toml::node* node(std::string_view key) {
    read_.insert(std::string(key));
    return t_.get(key);
  }
  [[noreturn]] void fail(const toml::node& n, const std::string& msg) const {
    SourcePos p{file_, static_cast<int>(n.source().begin.line), static_cast<int>(n.source().begin.column)};
    throw ParamError(p.str() + ": " + msg);
  }
  double number(std::string_view key, double fallback) {
    const toml::node* n = node(key);
    if (!n) return fallback;
    if (auto v = n->value<double>()) return *v;
    fail(*n, what_ + "." + std::string(key) + " must be a number");
  }
  int integer(std::string_view key, int fallback) {
    const toml::node* n = node(key);
    if (!n) return fallback;
    if (auto v = n->value_exact<std::int64_t>()) return static_cast<int>(*v);
    fail(*n, what_ + "." + std::string(key) + " must be an integer");
  }
  bool boolean(std::string_view key, bool fallback) {
    const toml::node* n = node(key);
    if (!n) return fallback;
    if (auto v = n->value_exact<bool>()) return *v;
    fail(*n, what_ + "." + std::string(key) + " must be true or false");
  }
  std::string string(std::string_view key, std::string fallback) {
    const toml::node* n = node(key);
    if (!n) return fallback;
    if (auto v = n->value_exact<std::string>()) return *v;
    fail(*n, what_ + "." + std::string(key) + " must be a string");
  }
  Vec2 vec(std::string_view key, Vec2 fallback) {
    const toml::node* n = node(key);
    if (!n) return fallback;
    const auto* a = n->as_array();
    if (!a || a->size() != 2 || !(*a)[0].value<double>() || !(*a)[1].value<double>())
      fail(*n, what_ + "." + std::string(key) + " must be [x, y]");
    return {*(*a)[0].value<double>(), *(*a)[1].value<double>()};
  }
  void check_unknown() const {
    for (const auto& [k, n] : t_)
      if (!read_.count(std::string(k.str()))) fail(n, "unknown key '" + std::string(k.str()) + "' in " + what_);
  }
  const toml::table& table() const { return t_; }

 private:
  const toml::table& t_;
  std::string file_;
  std::string what_;
  std::set<std::string> read_;
};

}  // namespace

Scenario Scenario::from_toml(std::string_view text, std::string_view source_name) {
  const std::string file(source_name);
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    SourcePos p{file, static_cast<int>(e.source().begin.line), static_cast<int>(e.source().begin.column)};
    throw ParamError(p.str() + ": " + std::string(e.description()));
  }
  Scenario s;
  Reader r(root, file, "scenario");
  s.time(r.integer("time", 1));
  const auto pm_name = r.string("play_mode", "play_on");
  const auto pm = parse_play_mode(pm_name);
  if (!pm) r.fail(*root.get("play_mode"), "unknown play_mode '" + pm_name + "'");
  s.play_mode(*pm);
  const auto src = r.string("source", "noisy");
  if (src != "noisy" && src != "fullstate") r.fail(*root.get("source"), "source must be \"noisy\" or \"fullstate\"");
  s.source(src == "fullstate" ? WorldSource::Fullstate : WorldSource::Noisy);
  const auto side = r.string("side", "left");
  if (side != "left" && side != "right") r.fail(*root.get("side"), "side must be \"left\" or \"right\"");
  s.side(side == "right" ? Side::Right : Side::Left);

  const auto sub_table = [&](std::string_view key) -> const toml::table* {
    const toml::node* n = r.node(key);
    if (!n) return nullptr;
    if (!n->as_table()) r.fail(*n, std::string(key) + " must be a table");
    return n->as_table();
  };
  if (const toml::table* t = sub_table("self")) {
    Reader sr(*t, file, "self");
    s.self(sr.integer("unum", 1), sr.vec("pos", {}), sr.number("body", 0), sr.vec("vel", {}));
    s.goalie(sr.boolean("goalie", false));
    s.neck(sr.number("neck", 0));
    s.stamina(sr.number("stamina", 8000));
    const auto vw = sr.string("view_width", "normal");
    const auto w = parse_view_width(vw);
    if (!w) sr.fail(*t->get("view_width"), "view_width must be narrow, normal or wide");
    s.view_width(*w);
    sr.check_unknown();
  }
  if (const toml::table* t = sub_table("ball")) {
    Reader br(*t, file, "ball");
    s.ball(br.vec("pos", {}), br.vec("vel", {}), br.integer("pos_count", 0));
    br.check_unknown();
  }
  const auto players = [&](std::string_view key, Relation kind) {
    const toml::node* n = r.node(key);
    if (!n) return;
    const auto* arr = n->as_array();
    if (!arr) r.fail(*n, std::string(key) + " must be an array of tables ([[" + std::string(key) + "]])");
    for (const auto& el : *arr) {
      const auto* t = el.as_table();
      if (!t) r.fail(el, std::string(key) + " entries must be tables");
      Reader pr(*t, file, std::string(key));
      const int unum = kind == Relation::Unknown ? 0 : pr.integer("unum", 0);
      const Vec2 pos = pr.vec("pos", {});
      const Vec2 vel = pr.vec("vel", {});
      const int count = pr.integer("pos_count", 0);
      PlayerInfo& p = s.add_player(kind, unum, pos, vel, count);
      p.goalie = pr.boolean("goalie", false);
      p.body = pr.number("body", p.body);
      pr.check_unknown();
    }
  };
  players("teammates", Relation::Teammate);
  players("opponents", Relation::Opponent);
  players("unknown", Relation::Unknown);
  r.check_unknown();
  return s;
}

Scenario Scenario::from_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ParamError(file.string() + ": cannot open scenario file");
  std::ostringstream text;
  text << in.rdbuf();
  return from_toml(text.str(), file.string());
}

}  // namespace fullback::testkit

#include "fixture_replay.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <fullback/param_wire/param_table.h>
#include <fullback/sdk/geom/angle.h>

#include "sexp.h"

namespace fullback::sim::test {
namespace {

using param_wire::ParamSetResult;
using param_wire::set_param;

std::pair<Side, int> parse_player_key(const std::string& key) {
  if (key.size() < 2 || (key[0] != 'l' && key[0] != 'r')) throw std::runtime_error("bad player key " + key);
  return {key[0] == 'l' ? Side::Left : Side::Right, std::stoi(key.substr(1))};
}

PlayMode parse_mode(const std::string& name) {
  if (name == "goalie_catch_ball_l") return PlayMode::FreeKick_l;
  if (name == "goalie_catch_ball_r") return PlayMode::FreeKick_r;
  auto m = parse_play_mode(name);
  if (!m) throw std::runtime_error("unknown play mode " + name);
  return *m;
}

// fullstate shows a free kick after a catch as goalie_catch_ball_<side>.
std::string shown_mode(const MatchState& s) {
  if (s.ball_holder != kNoPlayer && (s.play_mode == PlayMode::FreeKick_l || s.play_mode == PlayMode::FreeKick_r)) {
    return s.play_mode == PlayMode::FreeKick_l ? "goalie_catch_ball_l" : "goalie_catch_ball_r";
  }
  return std::string(play_mode_name(s.play_mode));
}

double angle_error(double a, double b) { return std::fabs(normalize_deg(a - b)); }

class Replayer {
 public:
  Replayer(const std::vector<Json>& lines, const ReplayTolerance& tol, const std::function<void(GameParams&)>& tweak)
      : lines_(lines), tol_(tol), tweak_(tweak) {}

  ReplayErrors run() {
    const Json& header = lines_.at(0);
    GameParams gp = params_from_header(header);
    if (tweak_) tweak_(gp);
    SimulatorOptions opt;
    opt.seed = 42;
    opt.referee = !gp.server.coach || gp.server.coach_w_referee;
    Simulator sim(gp, opt);
    left_team_ = header["teams"]["l"].text();
    right_team_ = header["teams"]["r"].text();
    init_state(sim, lines_.at(1));
    for (std::size_t r = 1; r < lines_.size(); ++r) {
      const Json& rec = lines_[r];
      if (r > 1) {
        compare(sim, rec, "step " + rec["step"].text());
        compare_messages(sim, rec);
      }
      sim.clear_messages();
      if (rec.has("trainer")) {
        for (const Json& t : rec["trainer"].array()) apply_trainer_command(sim, t[0].text(), left_team_, right_team_);
        if (rec.has("after_trainer")) compare_positions(sim, rec["after_trainer"], "after_trainer " + rec["step"].text());
      }
      if (rec.has("cmd")) {
        for (const auto& [key, cmd] : rec["cmd"].object()) {
          const auto [side, unum] = parse_player_key(key);
          apply_player_datagram(sim, side, unum, cmd.text());
        }
      }
      if (r + 1 < lines_.size()) sim.step();
    }
    return errors_;
  }

 private:
  void fail(const std::string& what) {
    if (errors_.failures.size() < 12) errors_.failures.push_back(what);
  }

  void init_state(Simulator& sim, const Json& rec) {
    MatchState& s = sim.mutable_state();
    for (const auto& [key, pj] : rec["players"].object()) {
      const auto [side, unum] = parse_player_key(key);
      const bool goalie = pj.has("goalie") && pj["goalie"].boolean();
      sim.add_player(side, unum, goalie);
      Player& p = s.player(side, unum);
      p.pos = {pj["x"].number(), pj["y"].number()};
      p.vel = {pj["vx"].number(), pj["vy"].number()};
      p.body = p.body_next = pj["body"].number();
      p.neck = p.neck_next = pj["neck"].number();
      p.stamina = pj["stamina"].number();
      p.effort = pj["effort"].number();
      p.recovery = pj["recovery"].number();
      p.capacity = pj["capacity"].number();
      if (main_ == nullptr || key == "l1") main_key_ = key;
      main_ = &p;
    }
    s.time = static_cast<int>(rec["time"].number());
    s.play_mode = parse_mode(rec["playmode"].text());
    s.score = {static_cast<int>(rec["score"][0].number()), static_cast<int>(rec["score"][1].number())};
    const Json& b = rec["ball"];
    s.ball.pos = {b["x"].number(), b["y"].number()};
    s.ball.vel = {b["vx"].number(), b["vy"].number()};
    s.referee.touch.prev_ball_pos = s.ball.pos;
    s.referee.stuck.last_ball_pos = s.ball.pos;
  }

  void check(double err, double tol, double& worst, const std::string& what) {
    if (err > worst) worst = err;
    if (err > tol) {
      std::ostringstream o;
      o << what << " error " << err;
      fail(o.str());
    }
  }

  void compare_positions(const Simulator& sim, const Json& rec, const std::string& where) {
    const MatchState& s = sim.state();
    const Json& b = rec["ball"];
    check(std::hypot(s.ball.pos.x - b["x"].number(), s.ball.pos.y - b["y"].number()), tol_.pos, errors_.pos,
          where + " ball pos");
    check(std::hypot(s.ball.vel.x - b["vx"].number(), s.ball.vel.y - b["vy"].number()), tol_.vel, errors_.vel,
          where + " ball vel");
    for (const auto& [key, pj] : rec["players"].object()) {
      const auto [side, unum] = parse_player_key(key);
      const Player& p = s.player(side, unum);
      check(std::hypot(p.pos.x - pj["x"].number(), p.pos.y - pj["y"].number()), tol_.pos, errors_.pos,
            where + " " + key + " pos");
      check(std::hypot(p.vel.x - pj["vx"].number(), p.vel.y - pj["vy"].number()), tol_.vel, errors_.vel,
            where + " " + key + " vel");
      // after_trainer shows the stored (uncommitted) body after a trainer move.
      check(angle_error(p.body, pj["body"].number()), tol_.angle, errors_.angle, where + " " + key + " body");
      check(angle_error(p.neck, pj["neck"].number()), tol_.angle, errors_.angle, where + " " + key + " neck");
    }
  }

  void compare(const Simulator& sim, const Json& rec, const std::string& where) {
    ++errors_.records;
    const MatchState& s = sim.state();
    compare_positions(sim, rec, where);
    for (const auto& [key, pj] : rec["players"].object()) {
      const auto [side, unum] = parse_player_key(key);
      const Player& p = s.player(side, unum);
      const double st = pj["stamina"].number();
      check(std::fabs(p.stamina - st), tol_.stamina + 5e-6 * std::fabs(st), errors_.stamina, where + " " + key + " stamina");
      check(std::fabs(p.effort - pj["effort"].number()), 1e-6, errors_.stamina, where + " " + key + " effort");
      check(std::fabs(p.recovery - pj["recovery"].number()), 1e-6, errors_.stamina, where + " " + key + " recovery");
      const double cap = pj["capacity"].number();
      check(std::fabs(p.capacity - cap), tol_.stamina + 5e-6 * cap, errors_.stamina, where + " " + key + " capacity");
      bool k = false, t = false;
      if (pj.has("flags")) {
        for (const Json& f : pj["flags"].array()) {
          if (f.text() == "k") k = true;
          if (f.text() == "t") t = true;
        }
      }
      if (k != p.kicked() || t != p.tackling()) {
        ++errors_.flag_mismatches;
        fail(where + " " + key + " flags");
      }
      if (rec.has("sense_body") && rec["sense_body"].has(key)) compare_sense_body(p, rec["sense_body"][key].text(), where + " " + key);
      if (key == main_key_ && rec.has("counts")) {
        const Json& c = rec["counts"];
        const int mine[9] = {p.counts.kick, p.counts.dash, p.counts.turn, p.counts.catch_, p.counts.move,
                             p.counts.turn_neck, p.counts.change_view, p.counts.say, p.counts.change_focus};
        for (int i = 0; i < 9; ++i) {
          if (mine[i] != static_cast<int>(c[i].number())) {
            ++errors_.count_mismatches;
            fail(where + " counter " + std::to_string(i) + " = " + std::to_string(mine[i]));
            break;
          }
        }
      }
    }
    const std::string mode = shown_mode(s);
    if (mode != rec["playmode"].text()) {
      ++errors_.mode_mismatches;
      fail(where + " play mode " + mode + " != " + rec["playmode"].text());
    }
    if (s.score[0] != static_cast<int>(rec["score"][0].number()) ||
        s.score[1] != static_cast<int>(rec["score"][1].number())) {
      ++errors_.score_mismatches;
      fail(where + " score");
    }
    if (s.time != static_cast<int>(rec["time"].number())) {
      ++errors_.time_mismatches;
      fail(where + " time " + std::to_string(s.time));
    }
  }

  // The parts of sense_body that come from the simulation state rather than the sensor code.
  void compare_sense_body(const Player& p, const std::string& sb, const std::string& where) {
    const auto c = sb.find("(collision ");
    const auto t = sb.find("(tackle (expires ");
    if (c == std::string::npos || t == std::string::npos) return;
    const std::string coll = sb.substr(c, sb.find(") (foul", c) - c);
    const bool ball = coll.find("(ball)") != std::string::npos;
    const bool player = coll.find("(player)") != std::string::npos;
    const bool post = coll.find("(post)") != std::string::npos;
    int expires = -1, count = -1;
    std::sscanf(sb.c_str() + t, "(tackle (expires %d) (count %d))", &expires, &count);
    ++errors_.sense_body_checked;
    if (ball != p.collided_ball || player != p.collided_player || post != p.collided_post ||
        expires != p.tackle_cycles || count != p.counts.tackle) {
      ++errors_.sense_body_mismatches;
      fail(where + " sense_body " + coll + " tackle " + std::to_string(p.tackle_cycles) + "/" +
           std::to_string(p.counts.tackle));
    }
  }

  void compare_messages(const Simulator& sim, const Json& rec) {
    std::vector<std::string> expected;
    if (rec.has("msgs") && rec["msgs"].has(main_key_)) {
      for (const Json& m : rec["msgs"][main_key_].array()) {
        const auto items = parse_sexps(m.text());
        if (items.size() == 1 && items[0].items.size() == 4 && items[0].head() == "hear" &&
            items[0].items[2].atom == "referee") {
          expected.push_back(items[0].items[1].atom + " " + items[0].items[3].atom);
        }
      }
    }
    std::vector<std::string> got;
    for (const RefereeMessage& m : sim.messages()) got.push_back(std::to_string(m.time) + " " + std::string(m.text.view()));
    if (got != expected) {
      ++errors_.message_mismatches;
      std::string g, e;
      for (auto& x : got) g += "[" + x + "]";
      for (auto& x : expected) e += "[" + x + "]";
      fail("step " + rec["step"].text() + " referee messages " + g + " != " + e);
    }
  }

  const std::vector<Json>& lines_;
  ReplayTolerance tol_;
  std::function<void(GameParams&)> tweak_;
  ReplayErrors errors_;
  std::string left_team_, right_team_;
  const Player* main_ = nullptr;
  std::string main_key_;
};

}  // namespace

GameParams params_from_header(const Json& header) {
  GameParams gp;
  for (const Json& opt : header["server_options"].array()) {
    const std::string& o = opt.text();
    const auto eq = o.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = o.substr(0, eq), value = o.substr(eq + 1);
    if (key.rfind("server::", 0) == 0) {
      if (set_param(gp.server, key.substr(8), value) != ParamSetResult::Ok) {
        throw std::runtime_error("bad server option " + o);
      }
    } else if (key.rfind("player::", 0) == 0) {
      if (set_param(gp.player, key.substr(8), value) != ParamSetResult::Ok) {
        throw std::runtime_error("bad player option " + o);
      }
    }
  }
  PlayerType t;
  for (const auto& [name, v] : header["player_type_0"].object()) {
    if (set_param(t, name, v.text()) != ParamSetResult::Ok) throw std::runtime_error("bad player_type field " + name);
  }
  gp.types[0] = t;
  gp.type_count = 1;
  return gp;
}

void apply_player_datagram(Simulator& sim, Side side, int unum, const std::string& datagram) {
  for (const Sexp& c : parse_sexps(datagram)) {
    const std::string& name = c.head();
    const std::size_t n = c.items.size();
    if (name == "dash") {
      sim.apply_body(side, unum, Dash{c.num(1), n > 2 ? c.num(2) : 0.0});
    } else if (name == "turn") {
      sim.apply_body(side, unum, Turn{c.num(1)});
    } else if (name == "kick") {
      sim.apply_body(side, unum, Kick{c.num(1), c.num(2)});
    } else if (name == "tackle") {
      Tackle t{c.num(1), std::nullopt};
      if (n > 2) t.foul = c.items[2].atom == "on" || c.items[2].atom == "true";
      sim.apply_body(side, unum, t);
    } else if (name == "catch") {
      sim.apply_body(side, unum, Catch{c.num(1)});
    } else if (name == "move") {
      sim.apply_body(side, unum, Move{c.num(1), c.num(2)});
    } else if (name == "turn_neck") {
      sim.turn_neck(side, unum, TurnNeck{c.num(1)});
    } else {
      throw std::runtime_error("unsupported player command " + name);
    }
  }
}

void apply_trainer_command(Simulator& sim, const std::string& command, const std::string& left_team,
                           const std::string& right_team) {
  for (const Sexp& c : parse_sexps(command)) {
    const std::string& name = c.head();
    if (name == "change_mode") {
      sim.change_mode(parse_mode(c.items.at(1).atom));
    } else if (name == "recover") {
      sim.recover();
    } else if (name == "move") {
      const Sexp& obj = c.items.at(1);
      const std::size_t n = c.items.size() - 2;  // numbers after the object
      const Vec2 pos{c.num(2), c.num(3)};
      if (obj.head() == "ball") {
        sim.move_ball(pos, n >= 5 ? Vec2{c.num(5), c.num(6)} : Vec2{});
      } else {
        const std::string& team = obj.items.at(1).atom;
        const Side side = team == left_team ? Side::Left : team == right_team ? Side::Right : Side::Neutral;
        const int unum = std::stoi(obj.items.at(2).atom);
        if (side == Side::Neutral) continue;
        std::optional<double> body;
        std::optional<Vec2> vel;
        if (n >= 3) body = c.num(4);
        if (n >= 5) vel = Vec2{c.num(5), c.num(6)};
        sim.move_player(side, unum, pos, body, vel);
      }
    } else {
      throw std::runtime_error("unsupported trainer command " + name);
    }
  }
}

ReplayErrors replay_fixture(const std::string& path, const ReplayTolerance& tol,
                            const std::function<void(GameParams&)>& tweak) {
  const std::vector<Json> lines = read_json_lines(path);
  if (lines.size() < 2) throw std::runtime_error(path + ": no records");
  return Replayer(lines, tol, tweak).run();
}

}  // namespace fullback::sim::test

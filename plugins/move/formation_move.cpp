// formation (move): home positions from a formation file (Delaunay interpolation of ball-position
// samples, one formation per situation), interception by the fastest teammate, blocking of the
// ball holder by the nearest defender, stamina-aware positioning, and the goalie's line and catch.
#include <algorithm>
#include <array>
#include <optional>
#include <string>

#include <fullback/sdk/plugin.h>
#include <fullback/sdk/skills/skills.h>

#include "formation.h"
#include "move_tactics.h"
#include "last_toucher.h"
#include "restart_taker.h"

namespace {

using namespace fullback;
using formation::FormationSet;
using formation::Situation;

class FormationMove final : public MoveBehaviour {
 public:
  static constexpr std::array kParams{
      ParamSpec{"formation", "path", "", "formation file (TOML, relative to the role file)"},
      ParamSpec{"intercept", "bool", "true", "the fastest teammate to the ball intercepts it"},
      ParamSpec{"intercept_margin", "int", "3", "intercept also when up to this many steps slower than the opponents"},
      ParamSpec{"block", "bool", "true", "the nearest defender blocks an opponent that controls the ball"},
      ParamSpec{"block_dist", "double", "2.0", "block point: metres from the threat towards our goal"},
      ParamSpec{"press_dist", "double", "3.0", "a blocker this close to the threat goes for the ball"},
      ParamSpec{"chase_dist", "double", "8.0", "the nearest teammate behind a dribbler presses it from this close (0: off)"},
      ParamSpec{"block_max_x", "double", "10", "block only threats with x below this"},
      ParamSpec{"tackle_probability", "double", "0.8", "tackle while blocking when at least this likely"},
      ParamSpec{"avoid_foul_x", "double", "-52.5", "with the ball below this x, no tackle the referee may call a foul (in our penalty area: their indirect free kick there)"},
      ParamSpec{"dash_power", "double", "100", "dash power when rested or urgent"},
      ParamSpec{"low_stamina", "double", "0.5", "share of stamina_max below which positioning slows down"},
      ParamSpec{"low_stamina_power", "double", "50", "positioning dash power when the stamina is low"},
      ParamSpec{"urgent_ball_x", "double", "-30", "ball x below which positioning is urgent (full power)"},
      ParamSpec{"tolerance", "double", "1.0", "distance (m) counted as arrived home"},
      ParamSpec{"tolerance_rate", "double", "0.07", "home tolerance grows by this per metre of ball distance ..."},
      ParamSpec{"max_tolerance", "double", "3.5", "... up to this (m)"},
      ParamSpec{"capacity_saving", "bool", "true", "scale positioning power down when the stamina capacity will not last the half"},
      ParamSpec{"min_capacity_power", "double", "25", "positioning dash power never drops below this for the capacity"},
      ParamSpec{"offside_clamp", "bool", "true", "keep homes in their half behind the offside line"},
      ParamSpec{"attack_depth", "double", "-1", "our ball: stand this far (m) behind their offside line when the home is nearer our goal (<0: off)"},
      ParamSpec{"attack_depth_min_ball_x", "double", "-20", "... once the ball is beyond this x"},
      ParamSpec{"mark", "bool", "true", "their ball: mark the free opponent nearest to the home (goal side)"},
      ParamSpec{"mark_radius", "double", "10", "mark only opponents this close to the home (m)"},
      ParamSpec{"mark_dist", "double", "1.5", "mark point: metres from the opponent, goal side leaning to the ball"},
      ParamSpec{"mark_max_x", "double", "0", "mark only opponents with x below this"},
      ParamSpec{"set_play_mark_radius", "double", "-1", "their restart: mark opponents this close to the home instead (<0: mark_radius)"},
      ParamSpec{"set_play_urgent_x", "double", "-52.5", "their restart with the ball below this x: positioning at full power"},
      ParamSpec{"goalie_dist", "double", "3.0", "goalie: metres from the goal centre towards the ball"},
      ParamSpec{"goalie_catch_probability", "double", "0.9", "goalie: catch when at least this likely"},
      ParamSpec{"goalie_no_back_pass", "bool", "true", "goalie: no catch of a ball a teammate touched last (back pass: their indirect free kick)"},
      ParamSpec{"goalie_save", "bool", "true", "goalie: a ball on its way into our goal is met at the first point of its path he can reach"},
      ParamSpec{"goalie_save_min_speed", "double", "1.0", "goalie: ... when it is at least this fast (m/cycle)"},
  };

  FormationMove(const PluginContext&, const Params& p)
      : formations_(FormationSet::load_file(p.get_path("formation"))),
        intercept_(p.get<bool>("intercept", {.fallback = true})),
        intercept_margin_(p.get<int>("intercept_margin", {.min = 0, .max = 50, .fallback = 3})),
        block_(p.get<bool>("block", {.fallback = true})),
        block_dist_(p.get<double>("block_dist", {.min = 0.3, .max = 20, .fallback = 2.0})),
        press_dist_(p.get<double>("press_dist", {.min = 0, .max = 20, .fallback = 3.0})),
        chase_dist_(p.get<double>("chase_dist", {.min = 0, .max = 30, .fallback = 8.0})),
        block_max_x_(p.get<double>("block_max_x", {.min = -52.5, .max = 52.5, .fallback = 10})),
        tackle_prob_(p.get<double>("tackle_probability", {.min = 0, .max = 1, .fallback = 0.8})),
        avoid_foul_x_(p.get<double>("avoid_foul_x", {.min = -52.5, .max = 52.5, .fallback = -52.5})),
        power_(p.get<double>("dash_power", {.min = 0, .max = 100, .fallback = 100})),
        low_stamina_(p.get<double>("low_stamina", {.min = 0, .max = 1, .fallback = 0.5})),
        low_power_(p.get<double>("low_stamina_power", {.min = 0, .max = 100, .fallback = 50})),
        urgent_x_(p.get<double>("urgent_ball_x", {.min = -52.5, .max = 52.5, .fallback = -30})),
        tolerance_(p.get<double>("tolerance", {.min = 0.1, .max = 10, .fallback = 1.0})),
        tolerance_rate_(p.get<double>("tolerance_rate", {.min = 0, .max = 1, .fallback = 0.07})),
        max_tolerance_(p.get<double>("max_tolerance", {.min = 0.1, .max = 20, .fallback = 3.5})),
        capacity_saving_(p.get<bool>("capacity_saving", {.fallback = true})),
        min_capacity_power_(p.get<double>("min_capacity_power", {.min = 0, .max = 100, .fallback = 25})),
        offside_clamp_(p.get<bool>("offside_clamp", {.fallback = true})),
        attack_depth_(p.get<double>("attack_depth", {.min = -1, .max = 30, .fallback = -1})),
        attack_depth_min_ball_x_(p.get<double>("attack_depth_min_ball_x", {.min = -52.5, .max = 52.5, .fallback = -20})),
        mark_(p.get<bool>("mark", {.fallback = true})),
        mark_radius_(p.get<double>("mark_radius", {.min = 0, .max = 60, .fallback = 10})),
        mark_dist_(p.get<double>("mark_dist", {.min = 0.5, .max = 10, .fallback = 1.5})),
        mark_max_x_(p.get<double>("mark_max_x", {.min = -52.5, .max = 52.5, .fallback = 0})),
        set_play_mark_radius_(p.get<double>("set_play_mark_radius", {.min = -1, .max = 60, .fallback = -1})),
        set_play_urgent_x_(p.get<double>("set_play_urgent_x", {.min = -52.5, .max = 52.5, .fallback = -52.5})),
        goalie_dist_(p.get<double>("goalie_dist", {.min = 0.5, .max = 5.5, .fallback = 3.0})),
        catch_prob_(p.get<double>("goalie_catch_probability", {.min = 0, .max = 1, .fallback = 0.9})),
        no_back_pass_(p.get<bool>("goalie_no_back_pass", {.fallback = true})),
        save_(p.get<bool>("goalie_save", {.fallback = true})),
        save_min_speed_(p.get<double>("goalie_save_min_speed", {.min = 0, .max = 3, .fallback = 1.0})) {}

  void decide(const WorldView& w, Actions& act) override {
    const WorldState& ws = w.state();
    if (!skills::usable(ws)) return;
    taker_.update(w);
    last_toucher_.update(w);
    const Situation sit = formation::situation_of(w.play_mode(), w.our_side());
    const BallInfo& ball = w.ball();
    const Vec2 ball_pos = ball.pos_valid() ? ball.pos : Vec2{};

    if (w.is_before_kick_off() || w.play_mode() == PlayMode::Goal_l || w.play_mode() == PlayMode::Goal_r) {
      // Teleport into the own half (what the rules allow before a kick-off), then face the ball.
      Vec2 spot = formations_.of(sit).position(w.self().unum, Vec2{});
      spot.x = std::min(spot.x, -0.5);
      if (w.self().pos.dist(spot) > tolerance_) act.move(spot);
      else act.turn_to(ball_pos);
      return;
    }

    table_.refresh(ws);
    if (w.self().goalie) {
      goalie(w, act, ball_pos);
      return;
    }
    if (w.is_play_on()) {
      if (intercept_ && self_fastest_teammate(w) && self_in_time() && run_intercept(ws, act)) return;
      if (block_ && defend(w, act)) return;
    } else if (w.is_our_set_play() && self_takes_restart(w)) {
      // The kicker of our restart walks to the ball; the kick slot takes over once kickable.
      if (go(ws, act, ball_pos, w.self_type().kickable_area() * 0.5, power_)) return;
      act.turn_to(ball_pos);
      return;
    }
    go_home(w, act, sit, ball_pos);
  }

 private:
  /// No teammate reaches the ball sooner (ties go to self); the taker of our last restart is
  /// left out while it may not touch the ball (free_kick_fault), so another one goes instead.
  bool self_fastest_teammate(const WorldView& w) const {
    if (taker_.self_is_taker(w)) return false;
    const int self = table_.self_steps();
    if (self < 0) return false;
    const WorldState& ws = w.state();
    for (int i = 0; i < ws.player_count && i < kMaxPlayers; ++i) {
      const PlayerInfo& p = ws.players[static_cast<std::size_t>(i)];
      if (p.side != w.our_side() || taker_.is_taker(p, w)) continue;
      const int steps = table_.player_steps(i);
      if (steps >= 0 && steps < self) return false;
    }
    return true;
  }

  /// We get to the ball first.
  bool our_ball() const {
    const int theirs = table_.their_steps(), ours = table_.our_steps();
    return ours >= 0 && (theirs < 0 || ours <= theirs);
  }

  /// Self goes to the ball of our restart: the nearest of us, unless barred as the taker of
  /// this goal kick (then the nearest of the others).
  bool self_takes_restart(const WorldView& w) const {
    if (taker_.self_is_taker(w)) return false;
    if (w.self_nearest_to_ball()) return true;
    if (taker_.taker() == 0) return false;
    const double mine = w.self().pos.dist(w.ball().pos);
    for (const PlayerInfo& m : w.teammates())
      if (!taker_.is_taker(m, w) && m.pos.dist(w.ball().pos) < mine) return false;
    return true;
  }

  /// Not hopelessly late: an opponent much faster gets blocked rather than chased.
  bool self_in_time() const {
    const int theirs = table_.their_steps();
    return theirs < 0 || table_.self_steps() <= 3 || table_.self_steps() < theirs + intercept_margin_;
  }

  skills::TackleOptions tackle_options(const WorldState& ws) const {
    return {.min_probability = tackle_prob_, .avoid_foul = ws.ball.pos.x < avoid_foul_x_};
  }

  bool run_intercept(const WorldState& ws, Actions& act) {
    CommandSet tmp;
    skills::intercept(ws, tmp);
    return skills::forward_body(tmp, act);
  }

  /// The opponents reach the ball first and we are the nearest outfield teammate to where the
  /// fastest opponent gets it: stand between it and our goal (tackle when likely to win it).
  bool defend(const WorldView& w, Actions& act) {
    const int theirs = table_.their_steps();
    const int ours = table_.our_steps();
    if (theirs < 0 || (ours >= 0 && ours <= theirs)) return false;
    const auto opp = table_.first_opponent();
    if (opp.index < 0) return false;
    const Vec2 threat = opp.ball_pos;
    if (threat.x > block_max_x_) return false;
    const double my_dist = w.self().pos.dist(threat);
    const Vec2 spot = formation::block_point(threat, w.our_goal(), block_dist_);
    switch (formation::defend_role(w.self().pos, teammate_spots(w), threat, spot, w.our_goal(), chase_dist_)) {
      case formation::DefendRole::None: return false;
      case formation::DefendRole::Chaser: {
        // Behind the dribbler: press it from behind (tackle when likely), the blocker is in front.
        const WorldState& ws = w.state();
        CommandSet tmp;
        if (w.self().tackle_probability >= tackle_prob_ && tackle_prob_ > 0 &&
            skills::tackle(ws, w.their_goal(), tackle_options(ws), tmp).ok && skills::forward_body(tmp, act))
          return true;
        if (run_intercept(ws, act)) return true;
        if (!go(ws, act, threat, 0.5, power_)) act.turn_to(threat);
        return true;
      }
      case formation::DefendRole::Blocker: break;
    }
    const WorldState& ws = w.state();
    if (w.self().tackle_probability >= tackle_prob_ && tackle_prob_ > 0) {
      CommandSet tmp;
      if (skills::tackle(ws, w.their_goal(), tackle_options(ws), tmp).ok && skills::forward_body(tmp, act))
        return true;
    }
    // Goal-side and close: challenge for the ball rather than wait for the dribbler.
    if (my_dist <= press_dist_ && w.self().pos.dist(w.our_goal()) < threat.dist(w.our_goal()) && run_intercept(ws, act))
      return true;
    if (!go(ws, act, spot, 0.5, power_)) act.turn_to(threat);
    return true;
  }

  /// Outfield teammates' positions (fixed buffer: no allocation per cycle).
  const formation::Spots& teammate_spots(const WorldView& w) {
    spots_.count = 0;
    for (const PlayerInfo& m : w.teammates())
      if (!m.goalie && spots_.count < formation::Spots::kMax) spots_.pos[static_cast<std::size_t>(spots_.count++)] = m.pos;
    return spots_;
  }

  void goalie(const WorldView& w, Actions& act, Vec2 ball_pos) {
    const WorldState& ws = w.state();
    if (w.is_play_on() || w.is_penalty_mode()) {
      CommandSet tmp;
      if (!(no_back_pass_ && last_toucher_.ours(w)) && skills::goalie_catch(ws, {.min_probability = catch_prob_}, tmp).ok &&
          skills::forward_body(tmp, act))
        return;
      if (save_ && w.is_play_on() && save(w, act)) return;
      const int self = table_.self_steps();
      const int theirs = table_.their_steps();
      if (intercept_ && self >= 0 && self_fastest_teammate(w) && (theirs < 0 || self <= theirs) &&
          skills::in_our_penalty_area(table_.self().ball_pos, -1.0) && run_intercept(ws, act))
        return;
    }
    if (w.is_our_set_play() && self_takes_restart(w) && skills::in_our_penalty_area(ball_pos)) {
      // Our goal kick or free kick from the hands: the goalie takes it.
      if (!go(ws, act, ball_pos, w.self_type().kickable_area() * 0.5, power_)) act.turn_to(ball_pos);
      return;
    }
    const ServerParams& sp = w.server_params();
    const Vec2 spot = formation::goalie_point(ball_pos, w.our_goal(), goalie_dist_, sp.goal_width * 0.5 - 0.5);
    if (!go(ws, act, spot, 0.5, power_)) act.turn_to(ball_pos);
  }

  /// A shot on our goal: run at full power to where its path first comes within catching reach
  /// (the positioning spot follows the ball too slowly for a shot; the intercept table wants
  /// the ball at the feet, not in the hands).
  bool save(const WorldView& w, Actions& act) {
    const BallInfo& b = w.ball();
    if (!b.pos_valid() || b.vel_count > 2 || b.vel.length() < save_min_speed_) return false;
    const ServerParams& sp = w.server_params();
    const double speed = std::min(w.self_type().player_speed_max, 1.0) * 0.9;
    const formation::SaveTarget t = formation::save_target(b.pos, b.vel, sp.ball_decay, w.self().pos, speed,
                                                           sp.catchable_area_l, w.our_goal().x, sp.goal_width * 0.5);
    if (!t.on_goal) return false;
    if (!go(w.state(), act, t.point, 0.3, 100.0)) act.turn_to(b.pos);
    return true;
  }

  void go_home(const WorldView& w, Actions& act, Situation sit, Vec2 ball_pos) {
    const WorldState& ws = w.state();
    // In play on, positions follow where the ball will be controlled next, not where it is.
    Vec2 focus = ball_pos;
    if (w.is_play_on()) {
      int step = table_.max_steps();
      for (int s : {table_.self_steps(), table_.first_teammate().steps, table_.their_steps()})
        if (s >= 0) step = std::min(step, s);
      focus = table_.ball_pos_at(step);
    }
    Vec2 home = formations_.of(sit).position(w.self().unum, focus);
    if (attack_depth_ >= 0.0 && w.is_play_on() && our_ball() && focus.x > attack_depth_min_ball_x_ &&
        ws.offside_line_count < kNeverSeen)
      // Depth: a receiver on their line gives the holder through balls into the space behind it.
      home.x = std::max(home.x, ws.offside_line_x - attack_depth_);
    if (offside_clamp_ && ws.offside_line_count < kNeverSeen && home.x > 0 && home.x > ws.offside_line_x - 0.5)
      home.x = std::max(ws.offside_line_x - 0.5, 0.0);
    bool urgent = false;
    if (const auto mark = mark_point(w, home, ball_pos)) {
      home = *mark;
      urgent = ball_pos.x < 0;
    }
    if (w.is_their_set_play()) {
      // Keep the distance the rules ask at their restarts.
      const double keep = w.server_params().offside_kick_margin + 0.5;
      if (home.dist(ball_pos) < keep) home = ball_pos + (home - ball_pos == Vec2{} ? Vec2{-1, 0} : home - ball_pos).with_length(keep);
    }
    // Their restart near our goal: they take their time to place runners behind our line (no
    // offside from a kick-in), so we get back at full speed too.
    urgent = urgent || ball_pos.x < urgent_x_ || (w.is_their_set_play() && ball_pos.x < set_play_urgent_x_);
    const ServerParams& sp = w.server_params();
    double power = formation::positioning_dash_power(power_, low_power_, w.self().stamina, low_stamina_ * sp.stamina_max, urgent);
    if (capacity_saving_ && !urgent) {
      const int left = formation::cycles_left_in_half(ws.time, sp.half_time, sp.simulator_step, sp.nr_normal_halfs);
      const double share = formation::capacity_share(w.self().stamina_capacity, w.self_type().stamina_inc_max, left);
      power = std::min(power, std::max(min_capacity_power_, power * share));
    }
    const double tol = w.is_play_on() ? formation::home_tolerance(tolerance_, tolerance_rate_, max_tolerance_, w.self().pos.dist(ball_pos))
                                      : tolerance_;
    if (!go(ws, act, home, tol, power)) act.turn_to(ball_pos);
  }

  /// Their ball (they reach it first, or their restart): the opponent nearest to our home within
  /// mark_radius that no teammate stands nearer to, other than the one getting the ball (the
  /// blocker's), gets marked: mark_dist from it towards our goal, leaning towards the ball.
  std::optional<Vec2> mark_point(const WorldView& w, Vec2 home, Vec2 ball_pos) const {
    if (!mark_) return std::nullopt;
    const int theirs = table_.their_steps(), ours = table_.our_steps();
    const bool their_ball = w.is_their_set_play() || (w.is_play_on() && theirs >= 0 && (ours < 0 || theirs < ours));
    if (!their_ball) return std::nullopt;
    const WorldState& ws = w.state();
    const int holder = w.is_play_on() ? table_.first_opponent().index : -1;
    const PlayerInfo* best = nullptr;
    double best_d = w.is_their_set_play() && set_play_mark_radius_ >= 0.0 ? set_play_mark_radius_ : mark_radius_;
    for (int i = 0; i < ws.player_count && i < kMaxPlayers; ++i) {
      const PlayerInfo& o = ws.players[static_cast<std::size_t>(i)];
      if (o.side == Side::Neutral || o.side == w.our_side() || o.goalie || i == holder || o.pos_count > 10) continue;
      if (o.pos.x > mark_max_x_ || o.pos.dist(ball_pos) < 3.0) continue;
      const double d = o.pos.dist(home);
      if (d >= best_d) continue;
      // A teammate clearly nearer to it marks it (1 m of slack keeps two from swapping back and forth).
      const double mine = w.self().pos.dist(o.pos);
      bool taken = false;
      for (const PlayerInfo& m : w.teammates())
        if (!m.goalie && m.pos.dist(o.pos) < mine - 1.0) { taken = true; break; }
      if (taken) continue;
      best = &o;
      best_d = d;
    }
    if (!best) return std::nullopt;
    const Vec2 to_goal = (w.our_goal() - best->pos).normalized();
    const Vec2 to_ball = ball_pos.dist(best->pos) > 0.1 ? (ball_pos - best->pos).normalized() : Vec2{};
    const Vec2 dir = (to_goal + to_ball * 0.5).normalized();
    return best->pos + dir * mark_dist_;
  }

  /// go_to_point through Actions; false when already there.
  static bool go(const WorldState& ws, Actions& act, Vec2 target, double tolerance, double power) {
    CommandSet tmp;
    skills::GoToPointOptions opt;
    opt.dist_tolerance = tolerance;
    opt.max_dash_power = power;
    if (skills::go_to_point(ws, target, opt, tmp) == skills::GoToResult::Arrived) return false;
    return skills::forward_body(tmp, act);
  }

  FormationSet formations_;
  formation::Spots spots_;
  skills::InterceptTable table_;
  formation::RestartTaker taker_;
  formation::LastToucher last_toucher_;
  bool intercept_;
  int intercept_margin_;
  bool block_;
  double block_dist_, press_dist_, chase_dist_, block_max_x_, tackle_prob_, avoid_foul_x_;
  double power_, low_stamina_, low_power_, urgent_x_, tolerance_;
  double tolerance_rate_, max_tolerance_;
  bool capacity_saving_;
  double min_capacity_power_;
  bool offside_clamp_;
  double attack_depth_, attack_depth_min_ball_x_;
  bool mark_;
  double mark_radius_, mark_dist_, mark_max_x_;
  double set_play_mark_radius_, set_play_urgent_x_;
  double goalie_dist_, catch_prob_;
  bool no_back_pass_;
  bool save_;
  double save_min_speed_;
};

}  // namespace

FULLBACK_PLUGIN(move, "formation", FormationMove)

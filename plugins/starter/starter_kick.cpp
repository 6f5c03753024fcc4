// starter_kick (kick): shoot when close to goal, pass to a free teammate ahead when pressed,
// dribble forward otherwise. At our own restarts it never dribbles: one kick sends the ball
// away (a pass or a long ball), since the taker may not touch it again after a dash before
// another player has (free_kick_fault).
#include <algorithm>
#include <array>
#include <cmath>

#include <fullback/sdk/plugin.h>
#include <fullback/sdk/skills/skills.h>

namespace {

using namespace fullback;

class StarterKick final : public KickBehaviour {
 public:
  static constexpr std::array kParams{
      ParamSpec{"shoot_dist", "double", "25", "shoot when the goal is closer than this (m)"},
      ParamSpec{"shoot_speed", "double", "3.0", "first ball speed of a shot (m/cycle)"},
      ParamSpec{"pressure_dist", "double", "4", "an opponent this close means pressed (m)"},
      ParamSpec{"pass_speed", "double", "2.0", "first ball speed of a pass"},
      ParamSpec{"dribble_speed", "double", "0.7", "first ball speed of a dribble kick"},
      ParamSpec{"restart_min_free", "double", "3.0", "our restart: pass only to a teammate whose nearest opponent is farther than this (m), else a long ball"},
      ParamSpec{"restart_end_speed", "double", "1.0", "our restart: ball speed left when the pass reaches him (m/cycle)"},
      ParamSpec{"open_clear", "bool", "false", "our restart's long ball goes in the open direction (-50..50 deg) the opponents are farthest from, not straight ahead"},
      ParamSpec{"play_on_open_clear", "bool", "false", "so does a pressed holder's clearance in play on (else towards their corner of the penalty area)"},
      ParamSpec{"goalie_catch", "bool", "false", "goalie: catch a kickable ball in play on inside the penalty area when an opponent is nearer to it than any teammate (not a back pass)"},
      ParamSpec{"goalie_catch_probability", "double", "0.8", "... when at least this likely"},
  };

  StarterKick(const PluginContext&, const Params& p)
      : shoot_dist_(p.get<double>("shoot_dist", {.min = 0, .max = 60, .fallback = 25})),
        shoot_speed_(p.get<double>("shoot_speed", {.min = 0.1, .max = 3.0, .fallback = 3.0})),
        pressure_dist_(p.get<double>("pressure_dist", {.min = 0, .max = 20, .fallback = 4})),
        pass_speed_(p.get<double>("pass_speed", {.min = 0.1, .max = 3.0, .fallback = 2.0})),
        dribble_speed_(p.get<double>("dribble_speed", {.min = 0.1, .max = 3.0, .fallback = 0.7})),
        restart_min_free_(p.get<double>("restart_min_free", {.min = 0, .max = 50, .fallback = 3.0})),
        restart_end_speed_(p.get<double>("restart_end_speed", {.min = 0, .max = 3.0, .fallback = 1.0})),
        open_clear_(p.get<bool>("open_clear", {.fallback = false})),
        play_on_open_clear_(p.get<bool>("play_on_open_clear", {.fallback = false})),
        catch_(p.get<bool>("goalie_catch", {.fallback = false})),
        catch_prob_(p.get<double>("goalie_catch_probability", {.min = 0, .max = 1, .fallback = 0.8})) {}

  KickDecision decide(const WorldView& w, Actions& act) override {
    const Vec2 ball = w.ball().pos;
    KickDecision d;
    if (catch_ && should_catch(w)) {
      // A ball in the hands is safe; a clearance from the goal line under pressure was the
      // first touch of a quarter of the goals helios-base scored against the default team.
      CommandSet tmp;
      if (skills::goalie_catch(w.state(), {.min_probability = catch_prob_}, tmp).ok && skills::forward_body(tmp, act))
        return make(KickDescription::Hold, 0, ball, 0.0, ball);
    }
    if (ball.dist(w.their_goal()) < shoot_dist_) {
      // Aim at the post farther from their goalie.
      const PlayerInfo* keeper = w.their_goalie();
      const double post_y = (keeper && keeper->pos.y > 0) ? -6.0 : 6.0;
      return make(KickDescription::Shoot, 0, {52.5, post_y}, shoot_speed_, ball);
    }
    if (w.is_our_set_play()) return restart_kick(w, ball);
    double opp_dist = 0;
    const bool pressed = w.nearest_opponent_to(ball, &opp_dist) && opp_dist < pressure_dist_;
    if (pressed) {
      if (const PlayerInfo* mate = free_teammate_ahead(w)) {
        d = make(KickDescription::DirectPass, mate->unum, mate->pos, pass_speed_, ball);
        return d;
      }
      const Vec2 corner{52.5, ball.y > 0 ? 20.0 : -20.0};
      return make(KickDescription::Clear, 0, play_on_open_clear_ ? open_lane_target(w, ball) : corner, 3.0, ball);
    }
    return make(KickDescription::Dribble, 0, ball + Vec2{5.0, 0.0}, dribble_speed_, ball);
  }

 private:
  /// The restart: a pass to the freest teammate within reach (forward ones preferred), fast
  /// enough to get there, or else a long ball forward.
  KickDecision restart_kick(const WorldView& w, Vec2 ball) const {
    const PlayerInfo* best = nullptr;
    double best_score = 0;
    for (const PlayerInfo& m : w.teammates()) {
      const double d = m.pos.dist(ball);
      if (m.goalie || m.pos_count > 5 || d < 5.0 || d > 30.0) continue;
      double free = 100.0;
      if (!w.nearest_opponent_to(m.pos, &free)) free = 100.0;
      const double score = std::min(free, 15.0) + 0.2 * (m.pos.x - ball.x);
      if (free > restart_min_free_ && (!best || score > best_score)) { best = &m; best_score = score; }
    }
    if (best) {
      // Arrives with restart_end_speed left: distance covered is (v0 - v_end) / (1 - decay).
      const double decay = w.server_params().ball_decay;
      const double speed = std::clamp(best->pos.dist(ball) * (1.0 - decay) + restart_end_speed_, pass_speed_, 3.0);
      return make(KickDescription::DirectPass, best->unum, best->pos, speed, ball);
    }
    return make(KickDescription::Clear, 0, clear_target(w, ball, {52.5, ball.y > 0 ? 15.0 : -15.0}), 3.0, ball);
  }

  static KickDecision make(KickDescription desc, int unum, Vec2 target, double speed, Vec2 ball) {
    KickDecision d;
    d.category = kick_description_category(desc);
    d.target_unum = unum;
    d.description = desc;
    d.target = target;
    d.first_kick_dir = (target - ball).dir_deg();
    d.first_kick_speed = speed;
    return d;
  }
  // The teammate ahead of the ball (within 30 m) whose nearest opponent is farthest away.
  const PlayerInfo* free_teammate_ahead(const WorldView& w) const {
    const Vec2 ball = w.ball().pos;
    const PlayerInfo* best = nullptr;
    double best_free = pressure_dist_;
    for (const PlayerInfo& m : w.teammates()) {
      if (m.pos.x <= ball.x || m.pos.dist(ball) > 30.0 || m.pos_count > 5) continue;
      double free = 100.0;
      if (!w.nearest_opponent_to(m.pos, &free)) free = 100.0;
      if (free > best_free) { best = &m; best_free = free; }
    }
    return best;
  }

  /// Where our restart's long ball goes: `fixed`, or with open_clear the open lane's target;
  /// the goalie's straight long balls from the hands went to their forwards 10 m out.
  /// (In play on, a field player clearing wide handed helios-base the ball on our wings.)
  Vec2 clear_target(const WorldView& w, Vec2 ball, Vec2 fixed) const {
    return open_clear_ ? open_lane_target(w, ball) : fixed;
  }
  /// 40 m along the direction (-50..50 degrees from +x, 10 apart) whose lane the opponents are
  /// farthest from over its first 30 m, an opponent beside the lane at distance t along it
  /// being allowed t/3 m (it closes in while the ball travels).
  static Vec2 open_lane_target(const WorldView& w, Vec2 ball) {
    double best_margin = -1e9, best_dir = 0.0;
    for (int k = -5; k <= 5; ++k) {
      const double dir = 10.0 * k;
      const Vec2 u = Vec2::polar(1.0, dir);
      double margin = 30.0;
      const auto narrow = [&](const PlayerInfo& o) {
        const Vec2 d = o.pos - ball;
        const double t = d.dot(u);
        if (t >= -1.0 && t <= 30.0) margin = std::min(margin, std::abs(d.cross(u)) - std::max(t, 0.0) / 3.0);
      };
      for (const PlayerInfo& o : w.opponents()) narrow(o);
      for (const PlayerInfo& o : w.unknown_players()) narrow(o);  // a side not seen: maybe theirs
      margin -= 0.02 * std::abs(dir);  // equal lanes: the straighter one
      if (margin > best_margin) best_margin = margin, best_dir = dir;
    }
    return ball + Vec2::polar(40.0, best_dir);
  }

  /// Play on, goalie, ball in our penalty area and an opponent nearer to it than any outfield
  /// teammate: the ball came from them (a teammate's back pass may not be caught).
  static bool should_catch(const WorldView& w) {
    if (!w.self().goalie || !w.is_play_on() || !skills::in_our_penalty_area(w.ball().pos)) return false;
    double opp = 0;
    if (!w.nearest_opponent_to(w.ball().pos, &opp)) return false;
    for (const PlayerInfo& m : w.teammates())
      if (!m.goalie && m.pos.dist(w.ball().pos) <= opp) return false;
    return true;
  }

  double shoot_dist_, shoot_speed_, pressure_dist_, pass_speed_, dribble_speed_;
  double restart_min_free_, restart_end_speed_;
  bool open_clear_, play_on_open_clear_;
  bool catch_;
  double catch_prob_;
};

}  // namespace

FULLBACK_PLUGIN(kick, "starter_kick", StarterKick)

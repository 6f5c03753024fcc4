// starter_positioning (move): each player has a home position (from its parameters) that shifts
// with the ball; the teammate nearest to the ball chases it. Before kick-off it moves home.
// The taker of our restart does not chase the ball it kicked until another player has been at
// it (touching it again after a dash would be a free_kick_fault); the others chase it instead.
#include <algorithm>
#include <array>
#include <vector>

#include <fullback/sdk/geom/rect.h>
#include <fullback/sdk/plugin.h>

namespace {

using namespace fullback;

class StarterPositioning final : public MoveBehaviour {
 public:
  static constexpr std::array kParams{
      ParamSpec{"home_x", "double[]", "4-3-3", "home x of players 1..11 (own half is x < 0)"},
      ParamSpec{"home_y", "double[]", "4-3-3", "home y of players 1..11"},
      ParamSpec{"ball_follow_x", "double", "0.5", "how far homes shift per metre of ball x"},
      ParamSpec{"ball_follow_y", "double", "0.3", "how far homes shift per metre of ball y"},
      ParamSpec{"chase", "bool", "true", "the teammate nearest to the ball goes for it"},
      ParamSpec{"dash_power", "double", "100", "dash power towards the target"},
      ParamSpec{"tolerance", "double", "1.0", "distance (m) counted as arrived"},
  };

  StarterPositioning(const PluginContext&, const Params& p)
      : home_x_(p.get<std::vector<double>>("home_x", {.min = -52.5, .max = 52.5, .fallback = kHomeX})),
        home_y_(p.get<std::vector<double>>("home_y", {.min = -34, .max = 34, .fallback = kHomeY})),
        follow_x_(p.get<double>("ball_follow_x", {.min = 0, .max = 1, .fallback = 0.5})),
        follow_y_(p.get<double>("ball_follow_y", {.min = 0, .max = 1, .fallback = 0.3})),
        chase_(p.get<bool>("chase", {.fallback = true})),
        power_(p.get<double>("dash_power", {.min = 0, .max = 100, .fallback = 100})),
        tolerance_(p.get<double>("tolerance", {.min = 0.1, .max = 10, .fallback = 1.0})) {
    if (home_x_.size() != 11 || home_y_.size() != 11)
      throw ParamError(p.table_pos().str() + ": home_x and home_y for " + p.owner() + " need 11 values each");
  }

  void decide(const WorldView& w, Actions& act) override {
    const Vec2 home = home_of(w.self().unum);
    if (w.is_before_kick_off() || w.play_mode() == PlayMode::Goal_l || w.play_mode() == PlayMode::Goal_r) {
      // Teleport home (own half, as the rules want before a kick-off), then face the ball.
      const Vec2 spot{std::min(home.x, -1.0), home.y};
      if (w.self().pos.dist(spot) > tolerance_) act.move(spot);
      else act.turn_to(w.ball().pos);
      return;
    }
    track_restart_taker(w);
    const BallInfo& ball = w.ball();
    if (chase_ && ball.pos_valid() && nearest_allowed(w) && !w.is_their_set_play()) {
      act.go_to(ball.pos + ball.vel, 0.3, power_);  // one cycle ahead: a crude intercept
      return;
    }
    const Vec2 target = position_for(w);
    if (!act.go_to(target, tolerance_, power_)) act.turn_to(ball.pos);
  }

  /// Home shifted with the ball, kept on the pitch.
  Vec2 position_for(const WorldView& w) const {
    const Vec2 home = home_of(w.self().unum);
    const Vec2 ball = w.ball().pos_valid() ? w.ball().pos : Vec2{};
    const Vec2 p{home.x + follow_x_ * ball.x, home.y + follow_y_ * ball.y};
    return Rect2{{-51.0, -32.0}, {51.0, 32.0}}.clamp(p);
  }

 private:
  /// Who kicked our restart: the teammate (or self) nearest to the ball in our set play when
  /// play turns on. Forgotten once another player is at the ball, play stops, or after a while.
  void track_restart_taker(const WorldView& w) {
    const WorldState& ws = w.state();
    const int self = ws.self.unum;
    if (w.is_our_set_play()) {
      taker_ = 0;
      double mate_d = 0;
      const PlayerInfo* mate = w.nearest_teammate_to(w.ball().pos, &mate_d);
      restart_nearest_ = (w.self_nearest_to_ball() || !mate) ? self : mate->unum;
    } else if (w.is_play_on()) {
      if (last_mode_ != PlayMode::PlayOn && restart_nearest_ != 0) {
        taker_ = restart_nearest_;
        taker_since_ = ws.time;
      }
      restart_nearest_ = 0;
      if (taker_ != 0 && (ws.time - taker_since_ > kTakerMemory || someone_else_at_ball(w))) taker_ = 0;
    } else {
      taker_ = 0;
      restart_nearest_ = 0;
    }
    last_mode_ = ws.play_mode;
  }

  bool someone_else_at_ball(const WorldView& w) const {
    const Vec2 ball = w.ball().pos;
    const double reach = w.self_type().kickable_area() + 0.3;
    if (taker_ != w.self().unum && w.self().pos.dist(ball) < reach) return true;
    for (const PlayerInfo& p : PlayerRange(w.state(), PlayerRange::Filter::All)) {
      const bool is_taker = p.side == w.our_side() && p.unum == taker_;
      if (!is_taker && p.pos_count < kNeverSeen && p.pos.dist(ball) < reach) return true;
    }
    return false;
  }

  /// Nearest to the ball of the teammates allowed to touch it (the restart taker is not).
  bool nearest_allowed(const WorldView& w) const {
    const WorldState& ws = w.state();
    if (taker_ == 0) return w.self_nearest_to_ball();
    if (taker_ == ws.self.unum) return false;
    const double self_d = ws.self.pos.dist(w.ball().pos);
    for (const PlayerInfo& m : w.teammates())
      if (m.unum != taker_ && m.pos_count < kNeverSeen && m.pos.dist(w.ball().pos) < self_d) return false;
    return true;
  }

  Vec2 home_of(int unum) const {
    const auto i = static_cast<std::size_t>(std::clamp(unum, 1, 11) - 1);
    return {home_x_[i], home_y_[i]};
  }
  // A 4-3-3 around the centre circle.
  static inline const std::vector<double> kHomeX{-50, -35, -35, -35, -35, -20, -20, -20, -8, -8, -8};
  static inline const std::vector<double> kHomeY{0, -20, -7, 7, 20, -12, 0, 12, -18, 0, 18};

  static constexpr int kTakerMemory = 50;  ///< cycles after which the taker may chase again

  std::vector<double> home_x_, home_y_;
  double follow_x_, follow_y_;
  bool chase_;
  double power_, tolerance_;
  PlayMode last_mode_ = PlayMode::BeforeKickOff;
  int restart_nearest_ = 0;  ///< self or teammate nearest to the ball in our set play (0: unknown)
  int taker_ = 0;            ///< who kicked our last restart, while it may not touch the ball
  int taker_since_ = 0;
};

}  // namespace

FULLBACK_PLUGIN(move, "starter_positioning", StarterPositioning)

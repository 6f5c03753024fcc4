// my_kick: a kick plugin to start from. It shoots at the far post when close enough to goal
// and dribbles towards the goal otherwise.
#include <array>

#include <fullback/sdk/plugin.h>

namespace {

using namespace fullback;

class MyKick final : public KickBehaviour {
 public:
  // Documented parameters (shown by `fullback-plugin info`). Reads go through Params.
  static constexpr std::array kParams{
      ParamSpec{"shoot_dist", "double", "20", "shoot when the goal is closer than this (m)"},
  };

  MyKick(const PluginContext&, const Params& p)
      : shoot_dist_(p.get<double>("shoot_dist", {.min = 0, .max = 60, .fallback = 20})) {}

  KickDecision decide(const WorldView& w, Actions&) override {
    const Vec2 ball = w.ball().pos;
    KickDecision d;
    if (ball.dist(w.their_goal()) < shoot_dist_) {
      d.category = KickDecision::Category::Shoot;
      d.description = KickDescription::Shoot;
      d.target = {52.5, ball.y > 0 ? -6.0 : 6.0};
      d.first_kick_speed = 3.0;
    } else {
      d.category = KickDecision::Category::Dribble;
      d.description = KickDescription::Dribble;
      d.target = ball + (w.their_goal() - ball).with_length(4.0);
      d.first_kick_speed = 0.8;
    }
    d.first_kick_dir = (d.target - ball).dir_deg();
    return d;  // no command written: the host kicks with first_kick_dir / first_kick_speed
  }

 private:
  double shoot_dist_;
};

}  // namespace

FULLBACK_PLUGIN(kick, "my_kick", MyKick)

#include <fullback/kick_chain/evaluator.h>

#include <algorithm>
#include <cmath>

#include <fullback/kick_chain/generators.h>
#include <fullback/kick_chain/reach_model.h>

namespace fullback::kick_chain {

double evaluate(const Scene& sc, const ChainConfig& cfg, const PredictState& s, const ChainPath& path) {
  const EvalWeights& w = cfg.eval;
  // Each action's failure priced by where the ball would be lost (half way along it): a ball
  // lost near our goal is a chance for them, one lost upfield is not.
  // A shot's own failure is priced by its success, not here.
  const ChainAction* last = path.last();
  const bool shoots = last && last->kind == ActionKind::Shoot;
  double risk = 0.0;
  int holds = 0;
  Vec2 from = sc.root_ball;
  const Vec2 our_goal{-52.5, 0.0};
  for (int i = 0; i < path.length - (shoots ? 1 : 0); ++i) {
    const ChainAction& a = *path.actions[static_cast<std::size_t>(i)];
    double weight = 1.0;
    if (w.risk_near_goal > 0.0) {
      const double d = fast_dist((from + a.target) * 0.5, our_goal);
      weight += w.risk_near_goal * std::max(0.0, 1.0 - d / w.risk_near_goal_dist);
    }
    risk += (1.0 - a.success) * weight;
    if (a.kind == ActionKind::Hold && a.target.x > w.hold_min_x) ++holds;
    from = a.target;
  }
  // Holding costs more than its cycles: their block gets organised while we wait.
  const double waiting = w.hold * holds;
  if (shoots) return w.shoot * last->success - w.risk * risk - w.time * s.time - waiting;
  const Vec2 ball = s.ball;
  if (ball.x <= -52.5 + 1.0 && std::fabs(ball.y) < sc.goal_half_width + 1.0) return w.own_goal;
  if (std::fabs(ball.x) > 52.5 || std::fabs(ball.y) > 34.0) return w.out_of_pitch;
  const Vec2 goal{52.5, 0.0};
  const double goal_dist = fast_dist(ball, goal);
  double v = w.ball_x * ball.x + w.goal_dist * std::max(0.0, w.goal_dist_ref - goal_dist);
  if (goal_dist < w.shoot_possible_dist && w.shoot_possible != 0.0)
    v += w.shoot_possible * best_shot(sc, cfg, s, path.length == 0).success;
  if (w.pressure != 0.0) {
    const double r = w.pressure_radius;
    for (int i = 0; i < sc.opp_count; ++i) {
      const double d = fast_dist(s.opps[static_cast<std::size_t>(i)], ball);
      if (d < r) v -= w.pressure * (1.0 - d / r);
    }
  }
  return v - w.risk * risk - w.time * s.time - waiting;
}

}  // namespace fullback::kick_chain

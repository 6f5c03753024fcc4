// Dribbles: carry the ball in several directions and lengths; fails when an opponent can reach
// the ball's path before the dribbler gets past that point.
#include <fullback/kick_chain/generators.h>
#include <fullback/kick_chain/reach_model.h>

namespace fullback::kick_chain {

void generate_dribbles(const Scene& sc, const ChainConfig& cfg, const PredictState& s, int depth, ActionBuffer& out) {
  if (depth > cfg.dribble_max_depth || (depth == 1 && sc.restart)) return;
  const Vec2 from = s.ball;
  BallPath path;
  const int margin = min_margin(cfg);
  for (double ang : cfg.dribble_angles) {
    const Vec2 dir = Vec2::polar(1.0, ang);
    for (double d : cfg.dribble_dists) {
      const Vec2 target = from + dir * d;
      if (!in_pitch(target, 1.0)) continue;
      fill_carry_path(from, target, cfg.dribble_speed, path);
      const int opp = opponents_reach(sc, cfg, s, path, 0, true, path.steps + margin - 1);
      const double success = success_from_margin(opp - path.steps, cfg.risk_steepness);
      if (success < cfg.min_success || success <= 0.0) continue;
      ChainAction a;
      a.kind = ActionKind::Dribble;
      a.from = a.to = static_cast<std::int8_t>(s.holder);
      a.target = target;
      a.first_speed = cfg.dribble_speed;
      a.first_dir = ang;
      a.kicks = 1;
      a.steps = path.steps;
      a.success = success;
      out.push(a);
    }
  }
}

}  // namespace fullback::kick_chain

// Hold: keep the ball at the feet for a few cycles; fails when an opponent gets to it sooner.
#include <fullback/kick_chain/generators.h>
#include <fullback/kick_chain/reach_model.h>

namespace fullback::kick_chain {

void generate_hold(const Scene& sc, const ChainConfig& cfg, const PredictState& s, int depth, ActionBuffer& out) {
  if (depth > cfg.hold_max_depth || (depth == 1 && sc.restart)) return;
  BallPath path;
  path.steps = cfg.hold_steps;
  for (int n = 0; n <= path.steps; ++n) path.pos[static_cast<std::size_t>(n)] = s.ball;
  const int opp = opponents_reach(sc, cfg, s, path, 0, true, path.steps + min_margin(cfg) - 1);
  const double success = success_from_margin(opp - path.steps, cfg.risk_steepness);
  if (success < cfg.min_success || success <= 0.0) return;
  ChainAction a;
  a.kind = ActionKind::Hold;
  a.from = a.to = static_cast<std::int8_t>(s.holder);
  a.target = s.ball;
  a.kicks = 0;
  a.steps = cfg.hold_steps;
  a.success = success;
  out.push(a);
}

}  // namespace fullback::kick_chain

#include <fullback/sdk/skills/goalie_catch.h>

#include <fullback/sdk/skills/context.h>
#include <fullback/sdk/skills/physics.h>

namespace fullback::skills {

CatchPlan plan_goalie_catch(const WorldState& ws, const CatchOptions& opt) {
  CatchPlan plan;
  if (!usable(ws) || !ws.self.goalie) return plan;
  const PlayMode pm = ws.play_mode;
  if (pm != PlayMode::PlayOn && pm != PlayMode::PenaltyTaken_l && pm != PlayMode::PenaltyTaken_r) return plan;
  if (opt.require_penalty_area && !in_our_penalty_area(ws.ball.pos)) return plan;
  const ServerParams& sp = server_params(ws);
  const Vec2 b = to_body_frame(ws.ball.pos, ws.self.pos, ws.self.body);
  plan.dir = best_catch_dir(sp, self_type(ws), b);
  plan.probability = catch_probability(sp, self_type(ws), b, plan.dir);
  plan.ok = plan.probability > 0.0 && plan.probability >= opt.min_probability - 1e-12;
  return plan;
}

CatchPlan goalie_catch(const WorldState& ws, const CatchOptions& opt, CommandSet& cmd) {
  CatchPlan plan = plan_goalie_catch(ws, opt);
  if (plan.ok) cmd.body = Catch{plan.dir};
  return plan;
}

}  // namespace fullback::skills

#include <fullback/sdk/skills/hold_ball.h>

#include <algorithm>

#include <fullback/sdk/skills/context.h>
#include <fullback/sdk/skills/physics.h>

#include "kick_model.h"

namespace fullback::skills {

HoldPlan plan_hold_ball(const WorldState& ws, const HoldBallOptions& opt) {
  HoldPlan plan;
  if (!usable(ws)) return plan;
  const ServerParams& sp = server_params(ws);
  const PlayerType& type = self_type(ws);
  const detail::KickModel m{sp, type, ws.self.body};
  const detail::KickPhase ph0{ws.self.pos, ws.self.vel, ws.ball.pos, ws.ball.vel};
  if (m.max_accel(ph0) <= 0.0) return plan;

  constexpr double kClearCap = 5.0;
  const double kickable = type.kickable_area(sp.ball_size);
  const Vec2 p1 = ph0.self_pos + ph0.self_vel;
  const Vec2 p2 = p1 + ph0.self_vel * type.player_decay;
  double best_score = -1e18;
  for (const Vec2& q : detail::safe_ball_grid(sp, type, opt.body_margin)) {
    const Vec2 v1 = p1 + q - ph0.ball_pos;
    if (!m.reachable(ph0, v1)) continue;
    const Vec2 b1 = p1 + q;
    const Vec2 v1_next = v1 * sp.ball_decay;
    const double clear = std::min(detail::opponent_clearance(ws, b1, opt.opponent_reach), kClearCap);
    const double d2 = (b1 + v1_next).dist(p2);
    const bool stays = d2 >= m.collide_dist() + 0.05 && d2 <= kickable - opt.body_margin;
    const double front = to_body_frame(b1, p1, ws.self.body).x / kickable;
    // Out of the opponents' reach first; then keep it close and slow.
    const double safety = clear < 0.0 ? clear - 10.0 : std::min(clear, 1.5);
    const double score = safety + (stays ? 0.5 : 0.0) - 0.3 * v1_next.length() + opt.front_weight * front;
    if (score > best_score) {
      best_score = score;
      plan.ok = true;
      plan.kick = m.kick_for(ph0, v1 - ph0.ball_vel);
      plan.ball_next = b1;
      plan.ball_vel_next = v1_next;
      plan.clearance = clear;
      plan.stays_kickable = stays;
    }
  }
  return plan;
}

HoldPlan hold_ball(const WorldState& ws, const HoldBallOptions& opt, CommandSet& cmd) {
  HoldPlan plan = plan_hold_ball(ws, opt);
  if (plan.ok) cmd.body = plan.kick;
  return plan;
}

}  // namespace fullback::skills

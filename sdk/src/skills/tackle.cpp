#include <fullback/sdk/skills/tackle.h>

#include <cmath>

#include <fullback/sdk/geom/angle.h>
#include <fullback/sdk/skills/context.h>
#include <fullback/sdk/skills/physics.h>
#include <fullback/sdk/world_view.h>

namespace fullback::skills {
namespace {

bool opponent_can_kick(const WorldState& ws) {
  const WorldView w(ws);
  for (int i = 0, n = known_players(ws); i < n; ++i) {
    const PlayerInfo& p = ws.players[i];
    if (p.side == ws.self.side || p.side == Side::Neutral || p.pos_count > 1) continue;
    if (w.at_ball(p)) return true;
  }
  return false;
}

}  // namespace

bool tackle_may_be_foul(const WorldState& ws) {
  if (!usable(ws)) return false;
  const WorldView w(ws);
  const Vec2 to_ball = ws.ball.pos - ws.self.pos;
  const double ball_dist = to_ball.length();
  if (ball_dist < 1e-6) return false;
  const Vec2 dir = to_ball / ball_dist;
  const double self_size = ws.params->type(ws.self.type_id).player_size;
  for (int i = 0, n = known_players(ws); i < n; ++i) {
    const PlayerInfo& p = ws.players[i];
    if (p.side == ws.self.side || p.side == Side::Neutral || p.pos_count > 1) continue;
    if (!w.at_ball(p)) continue;
    const PlayerType& t = ws.params->type(p.type_id);
    const Vec2 rel = p.pos - ws.self.pos;
    const double along = rel.x * dir.x + rel.y * dir.y;
    const double lateral = std::fabs(rel.x * dir.y - rel.y * dir.x);
    if (along > 0.0 && rel.length() <= ball_dist && lateral <= t.player_size + self_size) return true;
  }
  return false;
}

double tackle_probability(const WorldState& ws, bool foul) {
  if (!usable(ws)) return 0.0;
  const Vec2 b = to_body_frame(ws.ball.pos, ws.self.pos, ws.self.body);
  return tackle_success_probability(server_params(ws), b, foul && opponent_can_kick(ws));
}

TacklePlan plan_tackle(const WorldState& ws, Vec2 target, const TackleOptions& opt) {
  TacklePlan plan;
  if (!usable(ws)) return plan;
  const ServerParams& sp = server_params(ws);
  const Vec2 b = to_body_frame(ws.ball.pos, ws.self.pos, ws.self.body);
  plan.probability = tackle_probability(ws, opt.foul);
  const double want = (target - ws.ball.pos).dir_deg();
  double best = 1e9;
  // 1-degree scan: the result direction is not a closed form of the tackle direction once the
  // ball's own velocity is added.
  for (int d = -180; d < 180; ++d) {
    const Vec2 vel = ball_velocity_after_kick(sp, ws.ball.vel, tackle_accel(sp, ws.self.body, b, d));
    const double score = angle_diff_deg(vel.dir_deg(), want) - 0.01 * vel.length();
    if (score < best) {
      best = score;
      plan.dir = d;
      plan.ball_vel = vel;
    }
  }
  plan.ok = plan.probability > 0.0 && plan.probability >= opt.min_probability && !(opt.avoid_foul && tackle_may_be_foul(ws));
  return plan;
}

TacklePlan tackle(const WorldState& ws, Vec2 target, const TackleOptions& opt, CommandSet& cmd) {
  TacklePlan plan = plan_tackle(ws, target, opt);
  if (plan.ok) cmd.body = Tackle{plan.dir, opt.foul ? std::optional<bool>(true) : std::nullopt};
  return plan;
}

}  // namespace fullback::skills

#include <fullback/sdk/skills/dribble.h>

#include <algorithm>
#include <cmath>

#include <fullback/sdk/geom/angle.h>
#include <fullback/sdk/skills/context.h>
#include <fullback/sdk/skills/physics.h>
#include <fullback/sdk/skills/turn_to.h>

#include "kick_model.h"

namespace fullback::skills {

DribbleResult dribble(const WorldState& ws, Vec2 target, const DribbleOptions& opt, CommandSet& cmd) {
  DribbleResult res;
  if (!usable(ws)) return res;
  const ServerParams& sp = server_params(ws);
  const PlayerType& type = self_type(ws);
  const SelfInfo& me = ws.self;
  const detail::KickModel m{sp, type, me.body};
  const detail::KickPhase ph0{me.pos, me.vel, ws.ball.pos, ws.ball.vel};

  if (m.max_accel(ph0) <= 0.0) {
    res.action = intercept(ws, opt.intercept, cmd).reachable() ? DribbleAction::Intercept : DribbleAction::None;
    return res;
  }
  const double kickable = type.kickable_area(sp.ball_size);
  const Vec2 p1 = me.pos + me.vel;
  const double err = normalize_deg((target - p1).dir_deg() - me.body);
  if (std::fabs(err) > opt.angle_tolerance) {
    const double d1 = (ws.ball.pos + ws.ball.vel).dist(p1);
    if (d1 >= m.collide_dist() + 0.05 && d1 <= kickable - 0.1) {
      turn_to_point(ws, target, cmd);
      res.action = DribbleAction::Turn;
    } else {
      res.action = hold_ball(ws, opt.hold, cmd).ok ? DribbleAction::Hold : DribbleAction::None;
    }
    return res;
  }

  // Own positions: the kick step drifts, then dashes along the body.
  std::array<Vec2, 16> self_at{};
  const int max_dash = std::clamp(opt.dash_steps, 0, 14);
  const Vec2 accel = dash_accel(sp, type, me.body, opt.dash_power, 0.0, me.effort);
  {
    Vec2 pos = me.pos, vel = me.vel;
    self_at[0] = pos;
    if (opt.dash_with_kick) vel = player_velocity_after_accel(sp, type, vel, accel);
    pos += vel;
    vel *= type.player_decay;
    self_at[1] = pos;
    for (int k = 2; k <= max_dash + 1; ++k) {
      vel = player_velocity_after_accel(sp, type, vel, accel);
      pos += vel;
      vel *= type.player_decay;
      self_at[k] = pos;
    }
  }
  const Vec2 forward = Vec2::polar(1.0, me.body);
  for (int n = max_dash; n >= 0; --n) {
    const int meet = n + 1;
    const Vec2 goal = self_at[meet] + forward * opt.ahead;
    const Vec2 v0 = (goal - ws.ball.pos) / decay_sum(sp.ball_decay, meet);
    if (!m.reachable(ph0, v0)) continue;
    bool clear = true;
    for (int k = 1; k <= meet && clear; ++k) {
      const Vec2 b = ws.ball.pos + v0 * decay_sum(sp.ball_decay, k);
      clear = b.dist(self_at[k]) >= m.collide_dist() + opt.body_margin;
    }
    if (!clear) continue;
    if (detail::opponent_clearance(ws, ws.ball.pos + v0, opt.hold.opponent_reach * 0.5) < 0.0) continue;
    cmd.body = m.kick_for(ph0, v0 - ws.ball.vel);
    if (opt.dash_with_kick) {
      const LegCommand leg{std::clamp(opt.dash_power, sp.min_dash_power, sp.max_dash_power), 0.0};
      cmd.leg_dash_after_kick = BipedalDash{leg, leg};
    }
    res.action = DribbleAction::Kick;
    res.dash_steps = n;
    res.ball_meet = goal;
    return res;
  }
  res.action = hold_ball(ws, opt.hold, cmd).ok ? DribbleAction::Hold : DribbleAction::None;
  return res;
}

}  // namespace fullback::skills

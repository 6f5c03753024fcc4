#include <fullback/sdk/skills/self_intercept.h>

#include <algorithm>
#include <cmath>

#include <fullback/sdk/geom/angle.h>
#include <fullback/sdk/skills/context.h>
#include <fullback/sdk/skills/physics.h>
#include <fullback/sdk/skills/turn_to.h>

namespace fullback::skills {
namespace {

struct Sim {
  const ServerParams& sp;
  const PlayerType& type;
  const SelfInfo& me;
  double max_power;
  int frozen;  ///< steps at the start in which commands are ignored (tackle / foul freeze)

  /// Drifts through the freeze, runs `turns` turns towards body_target, then dashes in dash_dir
  /// until step n; true if some constant dash power puts the ball at ball_n within control.
  /// power: that power (the one closest to the ball); end: own position at n.
  bool run(int n, int turns, double body_target, double dash_dir, Vec2 ball_n, double control, double& power,
           Vec2& end) const {
    Vec2 pos = me.pos, vel = me.vel;
    double body = me.body;
    if (frozen + turns >= n) return false;  // no step left to dash
    for (int i = 0; i < frozen; ++i) {
      pos += vel;
      vel *= type.player_decay;
    }
    for (int i = 0; i < turns; ++i) {
      const double lim = max_turn_angle(sp, type, vel.length());
      body = normalize_deg(body + std::clamp(normalize_deg(body_target - body), -lim, lim));
      pos += vel;
      vel *= type.player_decay;
    }
    if (angle_diff_deg(body, body_target) > 1e-3) return false;
    const double dir = round_dash_dir(sp, dash_dir);
    const Vec2 accel = dash_accel(sp, type, body, max_power, dir, me.effort);
    Vec2 ipos = pos, ivel = vel;  // the same steps without dashing
    for (int i = frozen + turns; i < n; ++i) {
      vel = player_velocity_after_accel(sp, type, vel, accel);
      pos += vel;
      vel *= type.player_decay;
      ipos += ivel;
      ivel *= type.player_decay;
    }
    // Dash displacement scales about linearly with power: find the share f of full power that
    // brings the player closest to the ball, and accept if that is within control.
    const Vec2 r0 = ball_n - ipos;
    const Vec2 full = pos - ipos;
    const double full2 = full.length2();
    const double f = full2 > 1e-12 ? std::clamp(r0.dot(full) / full2, 0.0, 1.0) : 0.0;
    if ((r0 - full * f).length() > control) return false;
    power = max_power * f;
    end = ipos + full * f;
    return true;
  }
};

}  // namespace

SelfIntercept predict_self_intercept(const WorldState& ws, const SelfInterceptOptions& opt) {
  SelfIntercept r;
  if (!usable(ws) || !ws.ball.pos_valid()) return r;
  const ServerParams& sp = server_params(ws);
  const PlayerType& type = self_type(ws);
  const SelfInfo& me = ws.self;
  const int frozen = std::max({0, me.tackle_expires, me.foul_charged});
  const Sim sim{sp, type, me, std::clamp(opt.max_dash_power, 0.0, sp.max_dash_power), frozen};
  const double kickable = type.kickable_area(sp.ball_size);
  const Vec2 ball_vel = ws.ball.vel_count < kNeverSeen ? ws.ball.vel : Vec2{};
  const int max_steps = std::clamp(opt.max_steps, 0, kMaxInterceptSteps);
  const bool goalie = me.goalie && opt.goalie_catch_area;
  const double catch_dist = reliable_catch_dist(sp, type);
  const double top_speed = std::max(type.player_speed_max, me.vel.length());

  if (me.pos.dist(ws.ball.pos) <= kickable) {
    r.kind = InterceptKind::Kickable;
    r.steps = 0;
    r.ball_pos = ws.ball.pos;
    r.self_pos = me.pos;
    r.body_target = me.body;
    return r;
  }
  auto found = [&](InterceptKind k, int n, int turns, double body_target, double dir, double power, Vec2 ball,
                   Vec2 end) {
    r.kind = k;
    r.steps = n;
    r.turn_steps = turns;
    r.dash_steps = (k == InterceptKind::Wait) ? 0 : n - turns;
    r.body_target = body_target;
    r.dash_dir = dir;
    r.dash_power = power;
    r.ball_pos = ball;
    r.self_pos = end;
    // Stamina: each dash costs its power, each step recovers up to recovery * stamina_inc_max.
    double stamina = me.stamina;
    const double inc = me.recovery * type.stamina_inc_max;
    const double threshold = std::max(sp.recover_dec_thr, sp.effort_dec_thr) * sp.stamina_max;
    for (int i = 0; i < n; ++i) {
      if (i >= n - r.dash_steps) stamina = std::max(0.0, stamina - dash_stamina_cost(power));
      r.exhausts |= stamina <= threshold;
      stamina = std::min(sp.stamina_max, stamina + inc);
    }
    r.stamina_left = stamina;
  };

  for (int n = 1; n <= max_steps; ++n) {
    const Vec2 ball_n = inertia_point(ws.ball.pos, ball_vel, n, sp.ball_decay);
    double control = kickable;
    if (goalie && in_our_penalty_area(ball_n)) control = std::max(control, catch_dist);
    control -= opt.control_buffer;
    // No plan moves the player faster than its top speed: skip hopeless steps cheaply.
    if (me.pos.dist(ball_n) - control > n * top_speed) continue;
    const Vec2 drift = inertia_point(me.pos, me.vel, n, type.player_decay);
    const double to_ball = (ball_n - drift).dir_deg();
    if (drift.dist(ball_n) <= control) {
      found(InterceptKind::Wait, n, 0, me.body, 0.0, 0.0, ball_n, drift);
      return r;
    }
    double power = 0;
    Vec2 end;
    if (sim.run(n, 0, me.body, 0.0, ball_n, control, power, end)) {
      found(InterceptKind::Dash, n, 0, me.body, 0.0, power, ball_n, end);
      return r;
    }
    if (n <= opt.omni_max_steps) {
      const double dir = round_dash_dir(sp, to_ball - me.body);
      if (std::fabs(dir) >= 1.0 && sim.run(n, 0, me.body, dir, ball_n, control, power, end)) {
        found(InterceptKind::Dash, n, 0, me.body, dir, power, ball_n, end);
        return r;
      }
    }
    // Turn towards where the player will be when the dashing starts.
    const double speed = me.vel.length() * decay_pow(type.player_decay, frozen);
    int turns = turn_steps_needed(sp, type, normalize_deg(to_ball - me.body), speed);
    if (frozen + turns < n) {
      const Vec2 start = inertia_point(me.pos, me.vel, frozen + turns, type.player_decay);
      const double face = (ball_n - start).dir_deg();
      turns = turn_steps_needed(sp, type, normalize_deg(face - me.body), speed);
      if (frozen + turns < n && sim.run(n, turns, face, 0.0, ball_n, control, power, end)) {
        found(InterceptKind::TurnDash, n, turns, face, 0.0, power, ball_n, end);
        return r;
      }
    }
    if (n <= opt.back_dash_max_steps) {
      const double back = normalize_deg(to_ball + 180.0);
      const int bturns = turn_steps_needed(sp, type, normalize_deg(back - me.body), speed);
      if (frozen + bturns < n && sim.run(n, bturns, back, 180.0, ball_n, control, power, end)) {
        found(InterceptKind::BackDash, n, bturns, back, 180.0, power, ball_n, end);
        return r;
      }
    }
  }
  return r;
}

SelfIntercept intercept(const WorldState& ws, const SelfInterceptOptions& opt, CommandSet& cmd) {
  const SelfIntercept r = predict_self_intercept(ws, opt);
  if (ws.self.tackle_expires > 0 || ws.self.foul_charged > 0) return r;  // commands are ignored
  switch (r.kind) {
    case InterceptKind::None:
    case InterceptKind::Kickable:
      break;
    case InterceptKind::Wait:
      turn_to_point(ws, r.ball_pos, cmd);
      break;
    case InterceptKind::Dash:
      cmd.body = Dash{r.dash_power, r.dash_dir};
      break;
    case InterceptKind::TurnDash:
    case InterceptKind::BackDash:
      if (r.turn_steps > 0)
        turn_to_angle(ws, r.body_target, cmd);
      else
        cmd.body = Dash{r.dash_power, r.dash_dir};
      break;
  }
  return r;
}

}  // namespace fullback::skills

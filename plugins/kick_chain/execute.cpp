#include <fullback/kick_chain/execute.h>

#include <algorithm>
#include <cmath>
#include <variant>

#include <fullback/kick_chain/generators.h>
#include <fullback/kick_chain/reach_model.h>
#include <fullback/sdk/geom/angle.h>
#include <fullback/sdk/geom/segment.h>
#include <fullback/sdk/skills/actions_bridge.h>
#include <fullback/sdk/skills/dribble.h>
#include <fullback/sdk/skills/hold_ball.h>
#include <fullback/sdk/skills/physics.h>
#include <fullback/sdk/skills/smart_kick.h>

namespace fullback::kick_chain {
namespace {

using Cat = KickDecision::Category;

KickDecision label(Cat c, int unum, KickDescription desc, Vec2 target, double dir, double speed) {
  KickDecision d;
  d.category = c;
  d.target_unum = unum;
  d.description = desc;
  d.target = target;
  d.first_kick_dir = dir;
  d.first_kick_speed = speed;
  return d;
}

// Ball velocity right after a kick command (noise-free), for dribble/hold labels.
Vec2 kick_effect(const WorldState& ws, const Kick& k) {
  const ServerParams& sp = ws.params->server;
  const PlayerType& type = ws.params->type(ws.self.type_id);
  const double rate = skills::kick_power_rate(sp, type, skills::to_body_frame(ws.ball.pos, ws.self.pos, ws.self.body));
  const Vec2 accel = Vec2::polar(k.power * rate, ws.self.body + k.dir);
  const Vec2 vel = ws.ball.vel_count < kNeverSeen ? ws.ball.vel : Vec2{};
  return skills::ball_velocity_after_kick(sp, vel, accel);
}

// Away from the nearest opponents, forward, as hard as one kick goes: a softer clearance that
// stops in their half gives the ball to their deep defence.
KickDecision clear_ball(const WorldView& w, Actions& act) {
  const Vec2 ball = w.ball().pos;
  const double reach = 25.0;
  const double speed = w.server_params().ball_speed_max;
  double best_score = -1e9;
  Vec2 best{52.5, ball.y};
  for (int k = -4; k <= 4; ++k) {
    const Vec2 t = ball + Vec2::polar(reach, k * 20.0);
    if (std::fabs(t.y) > 32.0) continue;
    double nearest = 1e9;
    for (const PlayerInfo& o : w.opponents()) {
      const Segment2 seg{ball, t};
      nearest = std::min(nearest, seg.dist(o.pos));
    }
    const double score = std::min(nearest, 10.0) + 0.05 * t.x;
    if (score > best_score) { best_score = score; best = t; }
  }
  CommandSet tmp;
  skills::SmartKickOptions opt;
  opt.max_kicks = 1;
  skills::smart_kick(w.state(), best, speed, opt, tmp);
  skills::forward_body(tmp, act);
  return label(Cat::Clear, 0, KickDescription::Clear, best, (best - ball).dir_deg(), speed);
}

KickDecision hold(const WorldView& w, Actions& act, double min_clearance = -1e9) {
  CommandSet tmp;
  const skills::HoldPlan plan = skills::hold_ball(w.state(), tmp);
  if (!plan.ok || plan.clearance < min_clearance) return clear_ball(w, act);
  skills::forward_body(tmp, act);
  const double decay = w.server_params().ball_decay;
  const Vec2 first = plan.ball_vel_next / (decay > 0 ? decay : 1.0);
  return label(Cat::Hold, 0, KickDescription::Hold, w.ball().pos, first.dir_deg(), first.length());
}

}  // namespace

double carry_length(const ChainPath& path, Vec2 ball) {
  double len = 0.0;
  Vec2 from = ball;
  double first_dir = 0.0;
  for (int i = 0; i < path.length; ++i) {
    const ChainAction& a = *path.actions[static_cast<std::size_t>(i)];
    if (a.kind != ActionKind::Dribble) break;
    const double dir = (a.target - from).dir_deg();
    if (i == 0) first_dir = dir;
    else if (std::fabs(normalize_deg(dir - first_dir)) > 40.0) break;
    len += from.dist(a.target);
    from = a.target;
  }
  return len;
}

KickDecision execute(const Scene& sc, const ChainConfig& cfg, const ChainAction* a, const WorldView& w, Actions& act,
                     const ExecuteHints& hints, int* kicks_planned) {
  const WorldState& ws = w.state();
  if (kicks_planned) *kicks_planned = 0;
  ChainAction last_shot, last_pass;
  if (a == nullptr && hints.root != nullptr && !sc.restart) {
    // Nothing is likely enough: the holder is pressed. In range, a shot (the lane the opponents
    // reach latest) beats losing the ball; elsewhere hold only when the opponents cannot get to
    // the held ball, else kick it away.
    int margin = 0;
    last_shot = last_resort_shot(sc, cfg, *hints.root, margin);
    if (margin > -kNever && margin >= -cfg.last_resort_shot_margin) {
      a = &last_shot;
    } else {
      // Out of range: the teammate most likely to get a quick pass, when not hopeless, rather
      // than a blind clearing kick (away from our goal only: there the clearance is safer).
      last_pass = last_resort_pass(sc, cfg, *hints.root, margin);
      const bool hold_ok = skills::plan_hold_ball(ws).clearance >= cfg.pressed_hold_clearance;
      if (!hold_ok && ws.ball.pos.x >= cfg.last_resort_pass_min_x && margin > -kNever &&
          margin >= -cfg.last_resort_pass_margin)
        a = &last_pass;
      else
        return hold(w, act, cfg.pressed_hold_clearance);
    }
  }
  if (a == nullptr || a->kind == ActionKind::Hold) return hold(w, act);
  if (a->kind == ActionKind::Dribble) {
    CommandSet tmp;
    // The chain timed the dribble at dribble_speed, kicks included: one kick, then the dashes
    // that cover the run (a long run into free space kicks the ball farther ahead), so the
    // dribbler runs instead of stopping to kick every other cycle.
    skills::DribbleOptions opt;
    const double len = std::max(hints.carry_len, ws.ball.pos.dist(a->target));
    const int cycles = static_cast<int>(std::ceil(len / std::max(cfg.dribble_speed, 0.1) - 1e-6));
    opt.dash_steps = std::clamp(cycles - 1, 1, cfg.dribble_dash_steps_max);
    const skills::DribbleResult r = skills::dribble(ws, a->target, opt, tmp);
    if (r.action == skills::DribbleAction::None || !tmp.has_body()) return hold(w, act);
    skills::forward_body(tmp, act);
    double dir = a->first_dir, speed = 0.0;
    if (const Kick* k = std::get_if<Kick>(&tmp.body)) {
      const Vec2 v = kick_effect(ws, *k);
      dir = v.dir_deg();
      speed = v.length();
    }
    return label(Cat::Dribble, 0, KickDescription::Dribble, a->target, dir, speed);
  }
  CommandSet tmp;
  skills::SmartKickOptions opt;
  opt.max_kicks = std::clamp(hints.max_kicks, 1, 3);
  const skills::KickPlan plan = skills::smart_kick(ws, a->target, a->first_speed, opt, tmp);
  if (!plan.ok) return hold(w, act);
  if (kicks_planned) *kicks_planned = plan.kicks;
  skills::forward_body(tmp, act);
  const bool shoot = a->kind == ActionKind::Shoot;
  // Kicks still to come: see the receiver's area once more before the ball goes (the view slot
  // keeps this neck turn and only chooses the width).
  if (!shoot && plan.kicks > 1 && cfg.look_at_pass_target) act.look_at_dir((a->target - ws.self.pos).dir_deg());
  const int unum = shoot ? 0 : sc.mate_unum[static_cast<std::size_t>(a->to)];
  return label(shoot ? Cat::Shoot : Cat::Pass, unum, kick_description(a->kind), a->target, a->first_dir, a->first_speed);
}

}  // namespace fullback::kick_chain

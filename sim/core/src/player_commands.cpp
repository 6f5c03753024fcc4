#include <fullback/sim/player_commands.h>

#include <algorithm>
#include <cmath>

#include <fullback/sim/field.h>
#include <fullback/sim/referee.h>
#include <fullback/sim/step.h>

#include "motion.h"
#include "play_mode_rules.h"

namespace fullback::sim {
namespace {

using detail::polar_rad;

void dash_leg(SimContext& ctx, Player& p, PendingLeg& leg, double power, double dir) {
  if (leg.used) return;
  const auto& sp = ctx.sp();
  leg.used = true;
  leg.dash = true;
  leg.power = std::clamp(power, sp.min_dash_power, sp.max_dash_power);
  double d = std::clamp(dir, sp.min_dash_angle, sp.max_dash_angle);
  if (sp.dash_angle_step >= field::kEps) d = sp.dash_angle_step * std::rint(d / sp.dash_angle_step);
  leg.dir = d;
  p.dash_cycles = 1;
  p.body_done = true;
}

void mark_legs(Player& p) {
  p.leg_l.used = true;
  p.leg_r.used = true;
}

double speed_rate(const SimContext& ctx) {
  const auto& sp = ctx.sp();
  return 0.5 + 0.5 * (detail::len(ctx.state.ball.vel) / (sp.ball_speed_max * sp.ball_decay));
}

// Non-finite arguments (NaN, inf) would poison the state; the command is ignored instead.
template <class... T>
bool finite(T... v) {
  return (std::isfinite(v) && ...);
}

}  // namespace

bool ball_kickable(const SimContext& ctx, const Player& p) {
  const double r = ctx.type_of(p).kickable_area(ctx.sp().ball_size);
  return p.pos.dist2(ctx.state.ball.pos) <= r * r;
}

CommandResult apply_command(SimContext& ctx, int index, const Dash& c) {
  if (!finite(c.power, c.dir)) return CommandResult::Ignored;
  Player& p = ctx.player(index);
  if (p.body_done) return CommandResult::Ignored;
  dash_leg(ctx, p, p.leg_l, c.power, c.dir);
  dash_leg(ctx, p, p.leg_r, c.power, c.dir);
  return CommandResult::Done;
}

CommandResult apply_command(SimContext& ctx, int index, const BipedalDash& c) {
  if ((c.left && !finite(c.left->power, c.left->dir)) || (c.right && !finite(c.right->power, c.right->dir))) {
    return CommandResult::Ignored;
  }
  // Leg forms only check the legs' own marks (docs/protocol.md §7.1 quirk).
  Player& p = ctx.player(index);
  bool any = false;
  if (c.left && !p.leg_l.used) {
    dash_leg(ctx, p, p.leg_l, c.left->power, c.left->dir);
    any = true;
  }
  if (c.right && !p.leg_r.used) {
    dash_leg(ctx, p, p.leg_r, c.right->power, c.right->dir);
    any = true;
  }
  return any ? CommandResult::Done : CommandResult::Ignored;
}

CommandResult apply_command(SimContext& ctx, int index, const Turn& c) {
  if (!finite(c.moment)) return CommandResult::Ignored;
  Player& p = ctx.player(index);
  if (p.body_done) return CommandResult::Ignored;
  const auto& sp = ctx.sp();
  mark_legs(p);
  const double moment = std::clamp(c.moment, sp.minmoment, sp.maxmoment) * kDeg2Rad;
  const double r = detail::player_rand(ctx, p);
  const double noise = 1.0 + ctx.rng.uniform(-r, r);
  const double turn = noise * moment / (1.0 + ctx.type_of(p).inertia_moment * detail::len(p.vel));
  p.body_next = normalize_rad(p.body * kDeg2Rad + turn) * kRad2Deg;
  ++p.counts.turn;
  p.body_done = true;
  return CommandResult::Done;
}

CommandResult apply_command(SimContext& ctx, int index, const Kick& c) {
  if (!finite(c.power, c.dir)) return CommandResult::Ignored;
  Player& p = ctx.player(index);
  if (p.body_done) return CommandResult::Ignored;
  auto& s = ctx.state;
  const auto& sp = ctx.sp();
  const auto& t = ctx.type_of(p);
  p.body_done = true;
  p.kick_cycles = 1;
  const double power = std::clamp(c.power, sp.minpower, sp.maxpower);
  const double dir = std::clamp(c.dir, sp.minmoment, sp.maxmoment) * kDeg2Rad;
  if (detail::kick_forbidden(s.play_mode)) {
    p.kick_fault = true;
    return CommandResult::Ignored;
  }
  if (!ball_kickable(ctx, p)) {
    p.kick_fault = true;
    if (ctx.referee) referee::on_failed_kick(ctx, index);
    return CommandResult::Failed;
  }
  const double body = p.body * kDeg2Rad;
  const Vec2 rpos = s.ball.pos - p.pos;
  const double dir_diff = std::fabs(normalize_rad(detail::dir_rad(rpos) - body));
  const double dist_ball = detail::len(rpos) - t.player_size - sp.ball_size;
  const double eff = power * t.kick_power_rate *
                     (1.0 - 0.25 * dir_diff / M_PI - 0.25 * dist_ball / t.kickable_margin);
  Vec2 accel = polar_rad(eff, body + dir);
  const double pos_rate = 0.5 + 0.25 * (dir_diff / M_PI + dist_ball / t.kickable_margin);
  const double max_rand = detail::kick_rand(ctx, p) * (power / sp.maxpower) * (pos_rate + speed_rate(ctx));
  const double nr = ctx.rng.uniform(0.0, max_rand);
  const double na = ctx.rng.uniform(-M_PI, M_PI);
  accel += polar_rad(nr, na);

  s.ball_holder = kNoPlayer;
  s.ball.accel += accel;
  if (ctx.referee) referee::on_kick(ctx, index, detail::len(accel));
  ++p.counts.kick;
  return CommandResult::Done;
}

CommandResult apply_command(SimContext& ctx, int index, const Tackle& c) {
  if (!finite(c.dir)) return CommandResult::Ignored;
  Player& p = ctx.player(index);
  if (p.body_done) return CommandResult::Ignored;
  auto& s = ctx.state;
  const auto& sp = ctx.sp();
  mark_legs(p);
  p.body_done = true;
  p.tackle_cycles = sp.tackle_cycles;
  ++p.counts.tackle;

  const double body = p.body * kDeg2Rad;
  const Vec2 b = detail::rotate_rad(s.ball.pos - p.pos, -body);
  const double td = b.x > 0.0 ? sp.tackle_dist : sp.tackle_back_dist;
  if (std::fabs(td) <= 1.0e-5) {
    p.tackle_fault = true;
    return CommandResult::Failed;
  }
  double exponent = sp.tackle_exponent;
  bool foul = false;
  if (c.foul.value_or(false)) {
    for (int i = 0; i < kPlayerSlots; ++i) {
      const Player& o = s.players[i];
      if (o.enabled && o.side != p.side && ball_kickable(ctx, o)) {
        foul = true;
        exponent = sp.foul_exponent;
        break;
      }
    }
  }
  const double prob = std::pow(std::fabs(b.x) / td, exponent) + std::pow(std::fabs(b.y) / sp.tackle_width, exponent);
  if (prob >= 1.0 || !ctx.rng.bernoulli(1.0 - prob)) {
    p.tackle_fault = true;
    if (ctx.referee) referee::on_failed_tackle(ctx, index, foul);
    return CommandResult::Failed;
  }
  if (detail::tackle_forbidden(s.play_mode)) return CommandResult::Done;
  if (foul) p.tackle_cycles = 0;

  const double angle = std::clamp(c.dir, sp.minmoment, sp.maxmoment) * kDeg2Rad;
  double eff = (sp.max_back_tackle_power +
                (sp.max_tackle_power - sp.max_back_tackle_power) * (1.0 - std::fabs(angle) / M_PI)) *
               sp.tackle_power_rate;
  eff *= 1.0 - 0.5 * (std::fabs(detail::dir_rad(b)) / M_PI);
  Vec2 accel = polar_rad(eff, angle + body);
  const double pos_rate = 0.5 + 0.5 * (1.0 - prob);
  const double max_rand = detail::kick_rand(ctx, p) * sp.tackle_rand_factor * (pos_rate + speed_rate(ctx));
  const double nr = ctx.rng.uniform(0.0, max_rand);
  const double na = ctx.rng.uniform(-M_PI, M_PI);
  accel += polar_rad(nr, na);

  s.ball_holder = kNoPlayer;
  s.ball.accel += accel;
  if (ctx.referee) referee::on_tackle(ctx, index, detail::len(accel), foul);
  return CommandResult::Done;
}

CommandResult apply_command(SimContext& ctx, int index, const Catch& c) {
  if (!finite(c.dir)) return CommandResult::Ignored;
  Player& p = ctx.player(index);
  if (p.body_done) return CommandResult::Ignored;
  auto& s = ctx.state;
  const auto& sp = ctx.sp();
  const auto& t = ctx.type_of(p);
  const double dir = std::clamp(c.dir, sp.min_catch_angle, sp.max_catch_angle);
  p.body_done = true;
  if (!p.goalie || p.catch_ban > 0 || (s.play_mode != PlayMode::PlayOn && !detail::is_penalty_mode(s.play_mode))) {
    return CommandResult::Ignored;
  }
  p.catch_ban = sp.catch_ban_cycle;
  const double delta = sp.catchable_area_l * (t.catchable_area_l_stretch - 1.0);
  const double l_max = sp.catchable_area_l + delta;
  const double l_min = sp.catchable_area_l - delta;
  const double half_w = sp.catchable_area_w * 0.5;
  const double catch_angle = p.body * kDeg2Rad + std::clamp(dir, sp.minmoment, sp.maxmoment) * kDeg2Rad;
  const Vec2 r = detail::rotate_rad(s.ball.pos - p.pos, -catch_angle);
  if (!(r.x >= 0.0 && r.x <= l_max && r.y >= -half_w && r.y <= half_w)) return CommandResult::Failed;

  double prob = sp.catch_probability;
  if (!(r.x <= l_min)) {
    prob = sp.catch_probability - sp.catch_probability * ((r.x - l_min) / (l_max - l_min));
    prob = std::clamp(prob, 0.0, 1.0);
  }
  const bool success = ctx.rng.bernoulli(prob);
  ++p.counts.catch_;
  p.goalie_moves = 0;
  if (success) {
    Vec2 to_ball = s.ball.pos - p.pos;
    const double mag = detail::len(to_ball) - sp.ball_size - t.player_size;
    to_ball = detail::with_len(to_ball, mag);
    p.pos += to_ball;
    p.body_next = to_ball.dir_deg();
    p.vel = {};
    if (!detail::is_penalty_mode(s.play_mode)) {
      ctx.announce(p.side == Side::Left ? "goalie_catch_ball_l" : "goalie_catch_ball_r");
    }
    resolve_collisions(ctx);
    if (ctx.referee) {
      referee::on_ball_touched(ctx, index);
      referee::on_ball_caught(ctx, index);
    }
    if (s.play_mode == PlayMode::FreeKick_l || s.play_mode == PlayMode::FreeKick_r) s.ball_holder = index;
    return CommandResult::Done;
  }
  // Punch: the ball's velocity component along the catch direction is reversed.
  Vec2 v = detail::rotate_rad(s.ball.vel, -catch_angle);
  v.x = -v.x;
  v = detail::rotate_rad(v, catch_angle);
  s.ball.accel += v - s.ball.vel;
  if (ctx.referee) {
    referee::on_ball_touched(ctx, index);
    referee::on_ball_punched(ctx, index);
  }
  return CommandResult::Failed;
}

CommandResult apply_command(SimContext& ctx, int index, const Move& c) {
  if (!finite(c.x, c.y)) return CommandResult::Ignored;
  Player& p = ctx.player(index);
  if (p.body_done) return CommandResult::Ignored;
  auto& s = ctx.state;
  const double sign = side_sign(p.side);
  const PlayMode m = s.play_mode;
  if (m == PlayMode::BeforeKickOff || m == PlayMode::Goal_l || m == PlayMode::Goal_r) {
    p.pos = {c.x * sign, c.y * sign};
    resolve_collisions(ctx);
  } else if ((m == PlayMode::FreeKick_l || m == PlayMode::FreeKick_r) && s.ball_holder == index) {
    const int max_moves = ctx.sp().goalie_max_moves;
    if (max_moves >= 0 && p.goalie_moves >= max_moves) return CommandResult::TooManyMoves;
    p.pos = {c.x * sign, c.y * sign};
    ++p.goalie_moves;
  } else {
    return CommandResult::Ignored;
  }
  mark_legs(p);
  p.body_done = true;
  ++p.counts.move;
  return CommandResult::Done;
}

CommandResult apply_command(SimContext& ctx, int index, const BodyCommand& c) {
  return std::visit(
      [&](const auto& cmd) -> CommandResult {
        if constexpr (std::is_same_v<std::decay_t<decltype(cmd)>, std::monostate>) {
          return CommandResult::Ignored;
        } else {
          return apply_command(ctx, index, cmd);
        }
      },
      c);
}

CommandResult apply_command(SimContext& ctx, int index, const TurnNeck& c) {
  if (!finite(c.moment)) return CommandResult::Ignored;
  Player& p = ctx.player(index);
  if (p.neck_done) return CommandResult::Ignored;
  const auto& sp = ctx.sp();
  p.neck_next = std::clamp(p.neck + std::clamp(c.moment, sp.minneckmoment, sp.maxneckmoment), sp.minneckang,
                           sp.maxneckang);
  ++p.counts.turn_neck;
  p.neck_done = true;
  return CommandResult::Done;
}

CommandResult apply_command(SimContext& ctx, int index, const ChangeView& c) {
  Player& p = ctx.player(index);
  if (c.quality) {
    // (change_view W Q): low quality is refused with synch see; the focus is not re-clipped.
    if (p.synch_see && *c.quality != ViewQuality::High) return CommandResult::Ignored;
    p.view_width = c.width;
    p.view_quality = *c.quality;
  } else {
    // (change_view W): high quality, focus direction clipped to the new half angle.
    p.view_width = c.width;
    p.view_quality = ViewQuality::High;
    const double half = p.visible_angle(ctx.sp().visible_angle) * 0.5;
    p.focus_dir = std::clamp(p.focus_dir, -half, half);
  }
  ++p.counts.change_view;
  return CommandResult::Done;
}

CommandResult apply_command(SimContext& ctx, int index, const ChangeFocus& c) {
  if (!finite(c.ddist, c.ddir)) return CommandResult::Ignored;
  Player& p = ctx.player(index);
  const double half = p.visible_angle(ctx.sp().visible_angle) * 0.5;
  p.focus_dist = std::clamp(p.focus_dist + c.ddist, 0.0, 40.0);
  p.focus_dir = std::clamp(normalize_deg(p.focus_dir + c.ddir), -half, half);
  ++p.counts.change_focus;
  return CommandResult::Done;
}

CommandResult apply_command(SimContext& ctx, int index, const PointTo& c) {
  if (!finite(c.dist, c.dir)) return CommandResult::Ignored;
  Player& p = ctx.player(index);
  if (p.arm_timer < ctx.sp().point_to_ban) return CommandResult::Ignored;
  p.arm_target = p.pos + Vec2::polar(c.dist, p.body + p.neck + c.dir);
  p.arm_timer = 0;
  ++p.counts.point_to;
  return CommandResult::Done;
}

CommandResult apply_command(SimContext& ctx, int index, const PointToOff&) {
  Player& p = ctx.player(index);
  if (p.arm_timer < ctx.sp().point_to_ban) return CommandResult::Ignored;
  p.arm_target = {};
  p.arm_timer = ctx.sp().point_to_duration;
  ++p.counts.point_to;
  return CommandResult::Done;
}

CommandResult apply_commands(SimContext& ctx, int index, const CommandSet& c) {
  const CommandResult body = apply_command(ctx, index, c.body);
  if (c.leg_dash_after_kick) apply_command(ctx, index, *c.leg_dash_after_kick);
  if (c.turn_neck) apply_command(ctx, index, *c.turn_neck);
  if (c.change_view) apply_command(ctx, index, *c.change_view);
  if (c.change_focus) apply_command(ctx, index, *c.change_focus);
  if (c.say) ++ctx.player(index).counts.say;
  if (const auto* pt = std::get_if<PointTo>(&c.arm)) apply_command(ctx, index, *pt);
  if (const auto* off = std::get_if<PointToOff>(&c.arm)) apply_command(ctx, index, *off);
  return body;
}

}  // namespace fullback::sim

// Fouls and cards after successful tackles (docs/physics.md §8.3).
#include <cmath>
#include <cstdio>

#include <fullback/sim/player_commands.h>
#include <fullback/sim/referee.h>

#include "motion.h"
#include "play_mode_rules.h"
#include "referee_actions.h"

namespace fullback::sim::detail::foul_referee {
namespace {

constexpr int kAfterFoulWait = 30;
constexpr int kClearPlayerTime = 5;

}  // namespace

FoulCall check_foul(SimContext& ctx, int tackler_index, bool foul) {
  auto& s = ctx.state;
  const Player& tackler = s.players[tackler_index];
  const double detect_p = ctx.type_of(tackler).foul_detect_probability;
  const double red_p = ctx.sp().red_card_probability;
  const double ball_dist2 = tackler.pos.dist2(s.ball.pos);
  const double ball_angle = dir_rad(s.ball.pos - tackler.pos);
  const double tackler_size = ctx.type_of(tackler).player_size;
  FoulCall call;
  for (Player& p : s.players) {
    if (!p.enabled || p.side == tackler.side || !ball_kickable(ctx, p)) continue;
    bool pre_check = false;
    if (foul) {
      p.foul_cycles = ctx.sp().foul_cycles;
      p.body_done = true;
      if (ctx.rng.bernoulli(detect_p)) {
        pre_check = true;
        call.charge = true;
      }
    }
    if (!p.dashed()) continue;
    Vec2 rel = p.pos - tackler.pos;
    if (rel.length2() > ball_dist2) continue;
    rel = rotate_rad(rel, -ball_angle);
    if (rel.x < 0.0 || std::fabs(rel.y) > ctx.type_of(p).player_size + tackler_size) continue;
    if (std::fabs(normalize_rad(p.body * kDeg2Rad - ball_angle)) > M_PI * 0.5) continue;
    if (foul) {
      if (pre_check) {
        call.yellow = true;
        if (ctx.rng.bernoulli(red_p)) {
          call.yellow = false;
          call.red = true;
        }
      }
    } else if (ctx.rng.bernoulli(detect_p)) {
      call.charge = true;
      if (ctx.rng.bernoulli(red_p)) call.yellow = true;
    }
  }
  return call;
}

namespace {

void call_foul(SimContext& ctx, const Player& tackler) {
  Vec2 pos = move_out_of_goal_area(Side::Neutral, truncate_to_pitch(tackler.pos));
  ctx.state.ball_holder = kNoPlayer;
  if (tackler.side == Side::Left) {
    pos = move_out_of_penalty(Side::Right, pos);
    place_ball(ctx, PlayMode::FoulCharge_l, Side::Right, pos);
  } else {
    pos = move_out_of_penalty(Side::Left, pos);
    place_ball(ctx, PlayMode::FoulCharge_r, Side::Left, pos);
  }
  ctx.state.referee.foul.after_foul_steps = 0;
}

void send_off(Player& p) {
  p.card = Card::Red;
  p.enabled = false;
}

void give_card(SimContext& ctx, Player& p, bool red) {
  char buf[32];
  if (!p.enabled) return;
  if (red) {
    std::snprintf(buf, sizeof buf, "red_card_%c_%d", side_char(p.side), p.unum);
    ctx.announce(buf);
    send_off(p);
    return;
  }
  std::snprintf(buf, sizeof buf, "yellow_card_%c_%d", side_char(p.side), p.unum);
  ctx.announce(buf);
  if (p.card == Card::Yellow) {
    std::snprintf(buf, sizeof buf, "red_card_%c_%d", side_char(p.side), p.unum);
    ctx.announce(buf);
    send_off(p);
  } else {
    p.card = Card::Yellow;
    ++p.yellow_cards;
  }
}

}  // namespace

void on_tackle(SimContext& ctx, int tackler, bool foul) {
  if (is_penalty_mode(ctx.state.play_mode)) return;
  const FoulCall call = check_foul(ctx, tackler, foul);
  Player& t = ctx.state.players[tackler];
  if (call.red || call.yellow || call.charge) call_foul(ctx, t);
  if (call.red) give_card(ctx, t, true);
  else if (call.yellow) give_card(ctx, t, false);
}

void analyse(SimContext& ctx) {
  auto& s = ctx.state;
  auto& st = s.referee.foul;
  const PlayMode pm = s.play_mode;
  Side offender;
  if (pm == PlayMode::FoulCharge_l || pm == PlayMode::FoulPush_l) offender = Side::Left;
  else if (pm == PlayMode::FoulCharge_r || pm == PlayMode::FoulPush_r) offender = Side::Right;
  else return;
  ++st.after_foul_steps;
  if (st.after_foul_steps > kAfterFoulWait - kClearPlayerTime) clear_players_from_ball(ctx, offender);
  if (st.after_foul_steps > kAfterFoulWait) {
    const bool in_area = in_penalty_area(ctx, offender, s.ball.pos);
    const bool left_kicks = offender == Side::Right;
    referee::change_play_mode(ctx, in_area ? (left_kicks ? PlayMode::IndFreeKick_l : PlayMode::IndFreeKick_r)
                                           : (left_kicks ? PlayMode::FreeKick_l : PlayMode::FreeKick_r));
  }
}

void on_play_mode_change(SimContext& ctx, PlayMode mode) {
  if (mode == PlayMode::FoulCharge_l || mode == PlayMode::FoulCharge_r || mode == PlayMode::FoulPush_l ||
      mode == PlayMode::FoulPush_r) {
    ctx.state.referee.foul.after_foul_steps = 0;
  }
}

}  // namespace fullback::sim::detail::foul_referee

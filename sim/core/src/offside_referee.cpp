// Offside (docs/physics.md §12.9): candidates are marked at every kick, called when one of them
// plays the ball.
#include <algorithm>
#include <cmath>

#include <fullback/sim/field.h>
#include <fullback/sim/referee.h>

#include "motion.h"
#include "play_mode_rules.h"
#include "referee_actions.h"

namespace fullback::sim::detail::offside_referee {
namespace {

using namespace field;

constexpr int kAfterOffsideWait = 30;
constexpr int kClearPlayerTime = 5;

void call_offside(SimContext& ctx) {
  auto& s = ctx.state;
  auto& st = s.referee.offside;
  if (is_penalty_mode(s.play_mode) || st.last_kicker_side == Side::Neutral) return;
  const Vec2 mark = st.offside_pos;
  const double m = ctx.sp().ckick_margin;
  const double ga_x = kHalfLength - kGoalAreaLength;
  const double ga_y = kGoalAreaWidth / 2.0;
  auto in_goal_area = [&](double sign) {
    return sign * mark.x >= ga_x && sign * mark.x <= kHalfLength && std::fabs(mark.y) <= ga_y;
  };
  Vec2 pos;
  if (mark.x > kHalfLength || in_goal_area(1.0)) {
    pos = {ga_x, (mark.y > 0 ? 1.0 : -1.0) * ga_y};
  } else if (mark.x < -kHalfLength || in_goal_area(-1.0)) {
    pos = {-ga_x, (mark.y > 0 ? 1.0 : -1.0) * ga_y};
  } else {
    const double hx = kHalfLength - m, hy = kHalfWidth - m;
    if (std::fabs(mark.x) > hx || std::fabs(mark.y) > hy) {
      // nearest edge of the shrunk pitch (rcssserver RArea::nearestEdge)
      const double dx = std::min(std::fabs(mark.x + hx), std::fabs(mark.x - hx));
      const double dy = std::min(std::fabs(mark.y + hy), std::fabs(mark.y - hy));
      if (dx < dy) pos = {std::fabs(mark.x + hx) < std::fabs(mark.x - hx) ? -hx : hx, std::clamp(mark.y, -hy, hy)};
      else pos = {std::clamp(mark.x, -hx, hx), std::fabs(mark.y + hy) < std::fabs(mark.y - hy) ? -hy : hy};
    } else {
      pos = mark;
    }
  }
  if (st.last_kicker_side == Side::Left) place_ball(ctx, PlayMode::Offside_l, Side::Right, pos);
  else place_ball(ctx, PlayMode::Offside_r, Side::Left, pos);
  s.ball_holder = kNoPlayer;
  st.candidate_count = 0;
  place_players_in_field(ctx);
  st.after_offside_steps = 0;
}

// Offenders near the mark or beyond it are pushed back while the offside call runs.
void check_players_after_offside(SimContext& ctx) {
  auto& s = ctx.state;
  const auto& st = s.referee.offside;
  Side offender;
  double left, right;
  if (s.play_mode == PlayMode::Offside_r) {
    offender = Side::Right;
    left = st.offside_pos.x;
    right = kHalfLength;
  } else if (s.play_mode == PlayMode::Offside_l) {
    offender = Side::Left;
    left = -kHalfLength;
    right = st.offside_pos.x;
  } else {
    return;
  }
  const double margin = ctx.sp().offside_kick_margin;
  for (Player& p : s.players) {
    if (!p.enabled || p.side != offender) continue;
    if (dist(p.pos, st.offside_pos) <= 2.5) {
      Vec2 d = p.pos - st.offside_pos;
      if (d.x == 0.0 && d.y == 0.0) d = {kEps, kEps};
      move_player_to(p, st.offside_pos + with_len(d, 2.5));
    }
    const bool inside = p.pos.x >= left && p.pos.x <= right && p.pos.y >= -kHalfWidth && p.pos.y <= kHalfWidth;
    if (!inside) {
      Vec2 edge{std::fabs(p.pos.x - left) < std::fabs(p.pos.x - right) ? left : right,
                std::clamp(p.pos.y, -kHalfWidth, kHalfWidth)};
      edge.x += (offender == Side::Right ? margin : -margin);
      move_player_to(p, edge);
    }
  }
}

}  // namespace

void on_kick(SimContext& ctx, int kicker, double accel) {
  if (!ctx.sp().use_offside) return;
  auto& s = ctx.state;
  auto& st = s.referee.offside;
  if (st.last_kick_time == s.time && st.last_kick_stoppage == s.stoppage_time) {
    st.last_kicker_side = Side::Neutral;
    st.candidate_count = 0;
    return;
  }
  if (st.last_kick_time != s.time) st.last_kick_accel = 0.0;
  st.last_kick_time = s.time;
  st.last_kick_stoppage = s.stoppage_time;
  const Player& k = s.players[kicker];
  if (st.last_kick_accel < accel) {
    st.last_kicker_side = k.side;
    st.last_kick_accel = accel;
  }
  for (int i = 0; i < st.candidate_count; ++i) {
    if (st.candidates[i].player == kicker) {
      st.offside_pos = st.candidates[i].mark;
      call_offside(ctx);
      return;
    }
  }
  st.candidate_count = 0;
  const PlayMode pm = s.play_mode;
  if (is_goal_kick(pm) || pm == PlayMode::KickIn_l || pm == PlayMode::KickIn_r || pm == PlayMode::CornerKick_l ||
      pm == PlayMode::CornerKick_r) {
    return;
  }
  const double sign = side_sign(k.side);  // work in the kicker's attacking frame
  double first = 0.0, second = 0.0;
  for (const Player& p : s.players) {
    if (!p.enabled || p.side == k.side) continue;
    const double x = p.pos.x * sign;
    if (x > second) {
      second = x;
      if (second > first) std::swap(first, second);
    }
  }
  const double line = std::max(second, s.ball.pos.x * sign);
  for (int i = 0; i < kPlayerSlots; ++i) {
    const Player& p = s.players[i];
    if (!p.enabled || p.side != k.side || p.unum == k.unum) continue;
    if (p.pos.x * sign > line && st.candidate_count < static_cast<int>(st.candidates.size())) {
      st.candidates[st.candidate_count++] = {i, {line * sign, p.pos.y}};
    }
  }
}

void on_failed_action(SimContext& ctx, int kicker) {
  if (!ctx.sp().use_offside) return;
  auto& s = ctx.state;
  auto& st = s.referee.offside;
  const double area = ctx.sp().offside_active_area_size;
  for (int i = 0; i < st.candidate_count; ++i) {
    const auto& c = st.candidates[i];
    if (c.player == kicker && s.players[kicker].pos.dist2(s.ball.pos) < area * area) {
      st.offside_pos = c.mark;
      call_offside(ctx);
      return;
    }
  }
}

void analyse(SimContext& ctx) {
  auto& s = ctx.state;
  auto& st = s.referee.offside;
  if (!ctx.sp().use_offside || is_penalty_mode(s.play_mode)) return;
  const PlayMode pm = s.play_mode;
  if (pm == PlayMode::BeforeKickOff || pm == PlayMode::KickOff_l || pm == PlayMode::KickOff_r) {
    if (ctx.sp().forbid_kick_off_offside) place_players_in_their_field(ctx);
    return;
  }
  if (pm == PlayMode::Offside_l || pm == PlayMode::Offside_r) {
    const Side offender = pm == PlayMode::Offside_l ? Side::Left : Side::Right;
    ++st.after_offside_steps;
    if (st.after_offside_steps > kAfterOffsideWait - kClearPlayerTime) clear_players_from_ball(ctx, offender);
    check_players_after_offside(ctx);
    if (st.after_offside_steps > kAfterOffsideWait) {
      referee::change_play_mode(ctx, offender == Side::Left ? PlayMode::FreeKick_r : PlayMode::FreeKick_l);
    }
    return;
  }
  if (pm != PlayMode::PlayOn) st.candidate_count = 0;
}

void on_play_mode_change(SimContext& ctx, PlayMode mode) {
  if (mode != PlayMode::PlayOn) ctx.state.referee.offside.candidate_count = 0;
}

}  // namespace fullback::sim::detail::offside_referee

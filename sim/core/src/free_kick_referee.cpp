// Set plays (docs/physics.md §12.5, §12.6): clearing opponents from the ball, the switch to play_on,
// the drop-ball timer, goal-kick rules and the free-kick fault (double touch after a dash).
#include <algorithm>
#include <cmath>

#include <fullback/sim/field.h>
#include <fullback/sim/referee.h>

#include "motion.h"
#include "play_mode_rules.h"
#include "referee_actions.h"

namespace fullback::sim::detail::free_kick_referee {
namespace {

using namespace field;

constexpr int kAfterFaultWait = 30;
constexpr int kClearPlayerTime = 5;

void call_free_kick_fault(SimContext& ctx, Side side, Vec2 pos) {
  pos = move_out_of_penalty(side, truncate_to_pitch(pos));
  ctx.state.ball_holder = kNoPlayer;
  if (side == Side::Left) place_ball(ctx, PlayMode::FreeKickFault_l, Side::Right, pos);
  else if (side == Side::Right) place_ball(ctx, PlayMode::FreeKickFault_r, Side::Left, pos);
  ctx.state.referee.free_kick.after_fault_steps = 0;
}

bool goal_kick_against(PlayMode pm, Side toucher) {
  return (pm == PlayMode::GoalKick_l && toucher != Side::Left) || (pm == PlayMode::GoalKick_r && toucher != Side::Right);
}

// Opponents are kept out of the penalty area (grown by their size) during a goal kick.
void place_players_for_goal_kick(SimContext& ctx) {
  auto& s = ctx.state;
  const bool left_kick = s.play_mode == PlayMode::GoalKick_l;
  const Side opp = left_kick ? Side::Right : Side::Left;
  const double oppsign = side_sign(opp);
  const double in_x = kHalfLength - kPenaltyAreaLength;
  const double left = left_kick ? -kHalfLength : in_x;
  const double right = left_kick ? -in_x : kHalfLength;
  const double top = -kPenaltyAreaWidth / 2, bottom = kPenaltyAreaWidth / 2;
  for (Player& p : s.players) {
    if (!p.enabled || p.side != opp) continue;
    const double size = ctx.type_of(p).player_size;
    const double l = left - size, r = right + size, t = top - size, b = bottom + size;
    if (!(p.pos.x >= l && p.pos.x <= r && p.pos.y >= t && p.pos.y <= b)) continue;
    Vec2 q;
    const double dx = std::min(std::fabs(p.pos.x - l), std::fabs(p.pos.x - r));
    const double dy = std::min(std::fabs(p.pos.y - t), std::fabs(p.pos.y - b));
    if (dx < dy) q = {std::fabs(p.pos.x - l) < std::fabs(p.pos.x - r) ? l : r, std::clamp(p.pos.y, t, b)};
    else q = {std::clamp(p.pos.x, l, r), std::fabs(p.pos.y - t) < std::fabs(p.pos.y - b) ? t : b};
    if (q.x * oppsign >= kHalfLength) q.x = (kHalfLength - kPenaltyAreaLength - size) * oppsign;
    move_player_to(p, q);
  }
}

void check_double_touch(SimContext& ctx, int player) {
  auto& st = ctx.state.referee.free_kick;
  if (!st.kick_taken) return;
  if (st.kick_taker == player && ctx.sp().free_kick_faults) {
    const Player& k = ctx.state.players[player];
    if (k.counts.dash > st.kick_taker_dashes) call_free_kick_fault(ctx, k.side, ctx.state.ball.pos);
  } else if (st.kick_taker != player) {
    st.kick_taken = false;
  }
}

}  // namespace

void on_kick(SimContext& ctx, int kicker) {
  auto& s = ctx.state;
  auto& st = s.referee.free_kick;
  const PlayMode pm = s.play_mode;
  if (is_penalty_mode(pm)) return;
  const Player& k = s.players[kicker];
  if (is_goal_kick(pm)) {
    if (goal_kick_against(pm, k.side)) {
      award_goal_kick(ctx, opposite(k.side), s.ball.pos);
      st.goal_kick_count = -1;
      st.kick_taken = false;
      return;
    }
    if (st.kick_taken) {
      const Player& taker = s.players[st.kick_taker];
      if (st.kick_taker != kicker) {
        if (ctx.sp().proper_goal_kicks) award_goal_kick(ctx, taker.side, s.ball.pos);
      } else if (st.kick_taker_dashes != taker.counts.dash) {
        if (ctx.sp().free_kick_faults) call_free_kick_fault(ctx, k.side, s.ball.pos);
        else if (ctx.sp().proper_goal_kicks) award_goal_kick(ctx, taker.side, s.ball.pos);
      }
    }
    st.kick_taken = true;
    st.kick_taker = kicker;
    st.kick_taker_dashes = k.counts.dash;
  } else if (pm == PlayMode::Offside_l || pm == PlayMode::Offside_r) {
    // nothing
  } else if (pm != PlayMode::PlayOn) {
    st.kick_taken = true;
    st.kick_taker = kicker;
    st.kick_taker_dashes = k.counts.dash;
    referee::change_play_mode(ctx, PlayMode::PlayOn);
  } else {
    check_double_touch(ctx, kicker);
  }
}

void on_ball_touched(SimContext& ctx, int player) {
  auto& s = ctx.state;
  auto& st = s.referee.free_kick;
  if (goal_kick_against(s.play_mode, s.players[player].side)) {
    award_goal_kick(ctx, opposite(s.players[player].side), s.ball.pos);
    st.goal_kick_count = -1;
    st.kick_taken = false;
    return;
  }
  check_double_touch(ctx, player);
}

void analyse(SimContext& ctx) {
  auto& s = ctx.state;
  auto& st = s.referee.free_kick;
  const PlayMode pm = s.play_mode;
  if (is_penalty_mode(pm)) return;
  if (pm == PlayMode::FreeKickFault_l || pm == PlayMode::FreeKickFault_r) {
    const Side offender = pm == PlayMode::FreeKickFault_l ? Side::Left : Side::Right;
    ++st.after_fault_steps;
    if (st.after_fault_steps > kAfterFaultWait - kClearPlayerTime) clear_players_from_ball(ctx, offender);
    if (st.after_fault_steps > kAfterFaultWait) {
      referee::change_play_mode(ctx, offender == Side::Left ? PlayMode::FreeKick_r : PlayMode::FreeKick_l);
    }
    return;
  }
  if (pm == PlayMode::BackPass_l || pm == PlayMode::BackPass_r || pm == PlayMode::CatchFault_l ||
      pm == PlayMode::CatchFault_r) {
    return;
  }
  if (is_goal_kick(pm)) {
    place_players_for_goal_kick(ctx);
    place_players_in_field(ctx);
    if (!in_penalty_area(ctx, Side::Neutral, s.ball.pos)) {
      referee::change_play_mode(ctx, PlayMode::PlayOn);
    } else if (st.kick_taken && ctx.sp().proper_goal_kicks) {
      if (len(s.ball.vel) < ctx.sp().stopped_ball_vel) {
        const Side taker = s.players[st.kick_taker].side;
        if (st.goal_kick_count >= ctx.sp().max_goal_kicks) award_free_kick(ctx, opposite(taker), s.ball.pos);
        else award_goal_kick(ctx, taker, s.ball.pos);
      }
    } else {
      if (st.timer > -1) --st.timer;
      if (st.timer == 0) award_drop_ball(ctx, s.ball.pos);
    }
    return;
  }
  const bool stopped = pm == PlayMode::BeforeKickOff || pm == PlayMode::TimeOver || is_stoppage_mode(pm);
  if (pm != PlayMode::PlayOn && !stopped && (s.ball.vel.x != 0.0 || s.ball.vel.y != 0.0)) {
    referee::change_play_mode(ctx, PlayMode::PlayOn);
  }
  place_players_in_field(ctx);
  const bool infringement = is_stoppage_mode(pm) && pm != PlayMode::Goal_l && pm != PlayMode::Goal_r;
  if (pm != PlayMode::PlayOn && pm != PlayMode::TimeOver && !infringement) {
    clear_players_from_ball(ctx, opposite(s.kick_off_side));
  }
  if (is_free_kick(pm)) {
    if (st.timer > -1) --st.timer;
    if (st.timer == 0) award_drop_ball(ctx, s.ball.pos);
  }
}

void on_play_mode_change(SimContext& ctx, PlayMode mode) {
  auto& s = ctx.state;
  auto& st = s.referee.free_kick;
  if (mode != PlayMode::PlayOn) st.kick_taken = false;
  switch (mode) {
    case PlayMode::KickOff_l: case PlayMode::KickIn_l: case PlayMode::FreeKick_l: case PlayMode::IndFreeKick_l:
    case PlayMode::CornerKick_l: case PlayMode::GoalKick_l:
      clear_players_from_ball(ctx, Side::Right);
      break;
    case PlayMode::KickOff_r: case PlayMode::KickIn_r: case PlayMode::FreeKick_r: case PlayMode::IndFreeKick_r:
    case PlayMode::CornerKick_r: case PlayMode::GoalKick_r:
      clear_players_from_ball(ctx, Side::Left);
      break;
    case PlayMode::DropBall:
      clear_players_from_ball(ctx, Side::Neutral);
      break;
    default:
      break;
  }
  // rcssserver compares with the mode already set, so every goal kick counts one more.
  if (is_goal_kick(mode)) {
    st.timer = ctx.sp().drop_ball_time;
    ++st.goal_kick_count;
  } else {
    st.goal_kick_count = 0;
  }
  if (is_free_kick(mode)) st.timer = ctx.sp().drop_ball_time;
  if (!is_free_kick(mode) && !is_goal_kick(mode)) st.timer = -1;
  if (mode == PlayMode::FreeKickFault_l || mode == PlayMode::FreeKickFault_r) {
    s.ball_holder = kNoPlayer;
    st.after_fault_steps = 0;
  }
}

}  // namespace fullback::sim::detail::free_kick_referee

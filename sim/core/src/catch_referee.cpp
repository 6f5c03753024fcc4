// Goalie catches (docs/physics.md §12.7): catch outside the penalty area, carrying the ball out,
// back passes.
#include <fullback/sim/referee.h>

#include "play_mode_rules.h"
#include "referee_actions.h"

namespace fullback::sim::detail::catch_referee {
namespace {

constexpr int kAfterBackPassWait = 30;
constexpr int kAfterCatchFaultWait = 30;
constexpr int kClearPlayerTime = 5;

void call_back_pass(SimContext& ctx, Side side) {
  auto& s = ctx.state;
  const Vec2 pos = move_out_of_goal_area(side, truncate_to_pitch(s.ball.pos));
  s.ball_holder = kNoPlayer;
  if (side == Side::Left) place_ball(ctx, PlayMode::BackPass_l, Side::Right, pos);
  else place_ball(ctx, PlayMode::BackPass_r, Side::Left, pos);
  s.referee.catch_.last_back_passer = kNoPlayer;
  s.referee.catch_.after_back_pass_steps = 0;
}

void call_catch_fault(SimContext& ctx, Side side, Vec2 pos) {
  auto& s = ctx.state;
  pos = move_out_of_penalty(side, truncate_to_pitch(pos));
  s.ball_holder = kNoPlayer;
  if (side == Side::Left) place_ball(ctx, PlayMode::CatchFault_l, Side::Right, pos);
  else if (side == Side::Right) place_ball(ctx, PlayMode::CatchFault_r, Side::Left, pos);
  s.referee.catch_.after_catch_fault_steps = 0;
}

bool no_rules_mode(PlayMode m) { return m == PlayMode::Goal_l || m == PlayMode::Goal_r || m == PlayMode::TimeOver; }

Side side_of(const SimContext& ctx, int player) {
  return player == kNoPlayer ? Side::Neutral : ctx.state.players[player].side;
}

void mark_touch(SimContext& ctx, int player) {
  auto& st = ctx.state.referee.catch_;
  if (ctx.state.players[player].side == Side::Left) st.left_touched = true;
  else st.right_touched = true;
}

}  // namespace

void on_kick(SimContext& ctx, int kicker) {
  auto& st = ctx.state.referee.catch_;
  mark_touch(ctx, kicker);
  if (st.left_touched && st.right_touched) {
    st.last_back_passer = kNoPlayer;
    st.before_last_back_passer = kNoPlayer;
    return;
  }
  if (st.last_back_passer != kicker) {
    st.before_last_back_passer = st.last_back_passer;
    st.last_back_passer = kicker;
  }
  st.last_back_passer_time = ctx.state.time;
}

void on_ball_touched(SimContext& ctx, int player) {
  auto& st = ctx.state.referee.catch_;
  mark_touch(ctx, player);
  if (st.left_touched && st.right_touched) {
    st.last_back_passer = kNoPlayer;
    st.before_last_back_passer = kNoPlayer;
  }
}

void on_ball_caught(SimContext& ctx, int goalie) {
  auto& s = ctx.state;
  auto& st = s.referee.catch_;
  if (is_penalty_mode(s.play_mode)) return;
  const Side side = s.players[goalie].side;
  if (!no_rules_mode(s.play_mode) && !in_penalty_area(ctx, side, s.ball.pos)) {
    call_catch_fault(ctx, side, s.ball.pos);
    return;
  }
  if (ctx.sp().back_passes && !no_rules_mode(s.play_mode) && side_of(ctx, st.last_back_passer) == side) {
    const bool goalie_after_opponent = st.last_back_passer == goalie && st.before_last_back_passer != kNoPlayer &&
                                       side_of(ctx, st.before_last_back_passer) != side;
    const bool same_cycle = s.time == st.last_back_passer_time &&
                            (st.before_last_back_passer == kNoPlayer ||
                             side_of(ctx, st.before_last_back_passer) != side);
    if (!goalie_after_opponent && !same_cycle) {
      call_back_pass(ctx, side);
      return;
    }
  }
  st.last_back_passer = kNoPlayer;
  st.before_last_back_passer = kNoPlayer;
  award_free_kick(ctx, side, s.ball.pos);
}

void on_ball_punched(SimContext& ctx, int goalie) {
  auto& s = ctx.state;
  auto& st = s.referee.catch_;
  if (is_penalty_mode(s.play_mode)) return;
  const Side side = s.players[goalie].side;
  if (!no_rules_mode(s.play_mode) && !in_penalty_area(ctx, side, s.ball.pos)) {
    call_catch_fault(ctx, side, s.ball.pos);
    return;
  }
  if (!no_rules_mode(s.play_mode) && s.time != st.last_back_passer_time && side_of(ctx, st.last_back_passer) == side &&
      ctx.sp().back_passes) {
    const bool goalie_after_opponent = st.last_back_passer == goalie && st.before_last_back_passer != kNoPlayer &&
                                       side_of(ctx, st.before_last_back_passer) != side;
    if (!goalie_after_opponent) call_back_pass(ctx, side);
    return;
  }
  st.last_back_passer = kNoPlayer;
  st.before_last_back_passer = kNoPlayer;
}

void analyse(SimContext& ctx) {
  auto& s = ctx.state;
  auto& st = s.referee.catch_;
  const PlayMode pm = s.play_mode;
  st.left_touched = false;
  st.right_touched = false;
  if (is_penalty_mode(pm)) return;
  auto countdown = [&](int& steps, Side offender, int wait, PlayMode next) {
    ++steps;
    if (steps > wait - kClearPlayerTime) clear_players_from_ball(ctx, offender);
    if (steps > wait) referee::change_play_mode(ctx, next);
  };
  switch (pm) {
    case PlayMode::BackPass_l:
      countdown(st.after_back_pass_steps, Side::Left, kAfterBackPassWait, PlayMode::IndFreeKick_r);
      return;
    case PlayMode::BackPass_r:
      countdown(st.after_back_pass_steps, Side::Right, kAfterBackPassWait, PlayMode::IndFreeKick_l);
      return;
    case PlayMode::CatchFault_l:
      countdown(st.after_catch_fault_steps, Side::Left, kAfterCatchFaultWait, PlayMode::FreeKick_r);
      return;
    case PlayMode::CatchFault_r:
      countdown(st.after_catch_fault_steps, Side::Right, kAfterCatchFaultWait, PlayMode::FreeKick_l);
      return;
    default:
      break;
  }
  if (s.ball_holder != kNoPlayer && !no_rules_mode(pm) &&
      !in_penalty_area(ctx, s.players[s.ball_holder].side, s.ball.pos)) {
    call_catch_fault(ctx, s.players[s.ball_holder].side, s.ball.pos);
  }
}

void on_play_mode_change(SimContext& ctx, PlayMode mode) {
  auto& s = ctx.state;
  auto& st = s.referee.catch_;
  if (mode != PlayMode::PlayOn) {
    st.before_last_back_passer = kNoPlayer;
    st.last_back_passer = kNoPlayer;
  }
  // rcssserver tests the left modes twice here, so only they release the ball and reset.
  if (mode == PlayMode::BackPass_l) {
    s.ball_holder = kNoPlayer;
    st.after_back_pass_steps = 0;
  } else if (mode == PlayMode::CatchFault_l) {
    s.ball_holder = kNoPlayer;
    st.after_catch_fault_steps = 0;
  }
}

}  // namespace fullback::sim::detail::catch_referee

// Goals and the ball leaving the pitch (docs/physics.md §12.3, §12.4), with the last toucher and the
// indirect-free-kick rule.
#include <cmath>
#include <cstdio>

#include <fullback/sim/field.h>
#include <fullback/sim/referee.h>

#include "play_mode_rules.h"
#include "referee_actions.h"

namespace fullback::sim::detail::touch_referee {
namespace {

using namespace field;

constexpr int kAfterGoalWait = 50;

// Did the ball cross the goal line of `goal_side` (the goal at x = -52.585 for Left) between
// prev and now, inside the posts?
bool cross_goal_line(const SimContext& ctx, Side goal_side, Vec2 prev) {
  const Vec2 now = ctx.state.ball.pos;
  const double line = kHalfLength + ctx.sp().ball_size;
  const double half_goal = ctx.sp().goal_width * 0.5 + kGoalPostRadius;
  const double sign = side_sign(goal_side);
  if (prev.x == now.x) return false;
  if (std::fabs(now.x) <= line) return false;
  if (std::fabs(prev.x) > line) return false;
  if (sign * now.x >= 0) return false;
  if (std::fabs(prev.y) > half_goal && std::fabs(prev.x) > kHalfLength) return false;
  const double gradient = (now.y - prev.y) / (now.x - prev.x);
  const double offset = prev.y - gradient * prev.x;
  const double x = line * -sign;
  return std::fabs(gradient * x + offset) <= half_goal;
}

void announce_goal(SimContext& ctx, Side side) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "goal_%c_%d", side_char(side), ctx.state.score[side == Side::Left ? 0 : 1]);
  ctx.announce(buf);
}

bool check_goal(SimContext& ctx) {
  auto& s = ctx.state;
  auto& st = s.referee.touch;
  const auto& sp = ctx.sp();
  if (s.play_mode == PlayMode::Goal_l || s.play_mode == PlayMode::Goal_r || s.play_mode == PlayMode::TimeOver) {
    return false;
  }
  if (st.indirect_mode) return false;
  if (std::fabs(s.ball.pos.x) <= kHalfLength + sp.ball_size) return false;
  const Side holder = s.ball_holder == kNoPlayer ? Side::Neutral : s.players[s.ball_holder].side;
  const int half = sp.half_time * 1000 / sp.simulator_step;
  const bool golden_end = sp.half_time >= 0 && sp.golden_goal && s.time >= half * sp.nr_normal_halfs;
  for (const Side goal : {Side::Left, Side::Right}) {
    if ((holder == Side::Neutral || holder == goal) && cross_goal_line(ctx, goal, st.prev_ball_pos) &&
        !is_penalty_mode(s.play_mode)) {
      const Side scorer = opposite(goal);
      ++s.score[scorer == Side::Left ? 0 : 1];
      announce_goal(ctx, scorer);
      st.after_goal_steps = 0;
      place_ball(ctx, goal, s.ball.pos);  // the conceding side kicks off
      if (golden_end) referee::change_play_mode(ctx, PlayMode::TimeOver);
      else referee::change_play_mode(ctx, scorer == Side::Left ? PlayMode::Goal_l : PlayMode::Goal_r);
      return true;
    }
  }
  return false;
}

void analyse_impl(SimContext& ctx) {
  auto& s = ctx.state;
  auto& st = s.referee.touch;
  const auto& sp = ctx.sp();
  if (is_penalty_mode(s.play_mode)) return;
  if (s.play_mode == PlayMode::Goal_l || s.play_mode == PlayMode::Goal_r) {
    if (++st.after_goal_steps > kAfterGoalWait) {
      const bool left_scored = s.play_mode == PlayMode::Goal_l;
      place_ball(ctx, left_scored ? PlayMode::KickOff_r : PlayMode::KickOff_l,
                 left_scored ? Side::Right : Side::Left, {0.0, 0.0});
      place_players_in_their_field(ctx);
    }
    return;
  }
  if (check_goal(ctx)) return;
  if (s.play_mode == PlayMode::TimeOver) return;
  const Vec2 b = s.ball.pos;
  const Side last = st.last_touched == kNoPlayer ? Side::Neutral : s.players[st.last_touched].side;
  const double line_x = kHalfLength + sp.ball_size;
  if (std::fabs(b.x) > line_x) {
    if (b.x > line_x) {
      if (last == Side::Right) award_corner_kick(ctx, Side::Left, b);
      else if (s.ball_holder == kNoPlayer) award_goal_kick(ctx, Side::Right, b);
    } else if (b.x < kHalfLength - sp.ball_size) {
      if (last == Side::Left) award_corner_kick(ctx, Side::Right, b);
      else if (s.ball_holder == kNoPlayer) award_goal_kick(ctx, Side::Left, b);
    }
  } else if (std::fabs(b.y) > kHalfWidth + sp.ball_size) {
    if (last == Side::Neutral) award_drop_ball(ctx, b);
    else award_kick_in(ctx, opposite(last), b);
  }
}

}  // namespace

void on_kick(SimContext& ctx, int kicker, double accel) {
  auto& s = ctx.state;
  auto& st = s.referee.touch;
  if (std::fabs(s.ball.pos.x) > kHalfLength + ctx.sp().ball_size) return;
  if (s.play_mode == PlayMode::PlayOn && st.last_indirect_kicker != kNoPlayer && st.last_indirect_kicker != kicker) {
    st.last_indirect_kicker = kNoPlayer;
    st.indirect_mode = false;
  }
  if (st.indirect_mode) st.last_indirect_kicker = kicker;
  if (st.last_touched_time == s.time && st.last_touched_accel <= accel) {
    st.last_touched = kicker;
    st.last_touched_accel = accel;
  } else if (st.last_touched_time < s.time) {
    st.last_touched = kicker;
    st.last_touched_time = s.time;
    st.last_touched_accel = accel;
  }
}

void analyse(SimContext& ctx) {
  analyse_impl(ctx);
  ctx.state.referee.touch.prev_ball_pos = ctx.state.ball.pos;
}

void on_play_mode_change(SimContext& ctx, PlayMode mode) {
  auto& st = ctx.state.referee.touch;
  if (mode != PlayMode::PlayOn) st.last_touched = kNoPlayer;
  if (mode == PlayMode::IndFreeKick_l || mode == PlayMode::IndFreeKick_r) {
    st.last_indirect_kicker = kNoPlayer;
    st.indirect_mode = true;
  } else if (mode != PlayMode::PlayOn && mode != PlayMode::DropBall) {
    st.last_indirect_kicker = kNoPlayer;
    st.indirect_mode = false;
  }
}

}  // namespace fullback::sim::detail::touch_referee

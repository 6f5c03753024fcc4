// Illegal defense (docs/physics.md §12.10): too many defenders in the zone in front of their goal for
// too long while the opponents have the ball in that half. Off unless illegal_defense_number > 0.
#include <cmath>

#include <fullback/sim/field.h>
#include <fullback/sim/referee.h>

#include "play_mode_rules.h"
#include "referee_actions.h"

namespace fullback::sim::detail::illegal_defense_referee {
namespace {

constexpr int kAfterCallWait = 30;
constexpr int kClearPlayerTime = 5;

bool enabled(const SimContext& ctx) { return ctx.sp().illegal_defense_number != 0; }

}  // namespace

void on_kick(SimContext& ctx, int kicker) {
  if (!enabled(ctx)) return;
  auto& st = ctx.state.referee.illegal_defense;
  const Side side = ctx.state.players[kicker].side;
  if (st.last_kick_time == ctx.state.time && (side != st.last_kicker_side || st.last_kicker_side == Side::Neutral)) {
    st.last_kicker_side = Side::Neutral;  // both teams touched it in this cycle
    return;
  }
  st.last_kick_time = ctx.state.time;
  st.last_kicker_side = side;
}

void analyse(SimContext& ctx) {
  if (!enabled(ctx)) return;
  auto& s = ctx.state;
  auto& st = s.referee.illegal_defense;
  const PlayMode pm = s.play_mode;
  if (is_penalty_mode(pm)) return;
  if (pm == PlayMode::IllegalDefense_l || pm == PlayMode::IllegalDefense_r) {
    const Side offender = pm == PlayMode::IllegalDefense_l ? Side::Left : Side::Right;
    ++st.after_call_steps;
    if (st.after_call_steps > kAfterCallWait - kClearPlayerTime) clear_players_from_ball(ctx, offender);
    if (st.after_call_steps > kAfterCallWait) {
      referee::change_play_mode(ctx, offender == Side::Left ? PlayMode::FreeKick_r : PlayMode::FreeKick_l);
    }
    return;
  }
  if (pm != PlayMode::PlayOn) return;
  const auto& sp = ctx.sp();
  const double left_x = -field::kHalfLength + sp.illegal_defense_dist_x;
  const double right_x = field::kHalfLength - sp.illegal_defense_dist_x;
  const double half_width = sp.illegal_defense_width * 0.5;
  int left = 0, right = 0;
  for (const Player& p : s.players) {
    if (!p.enabled || std::fabs(p.pos.y) >= half_width) continue;
    if (p.side == Side::Left && st.last_kicker_side == Side::Right && s.ball.pos.x < 0.0 && p.pos.x < left_x) ++left;
    if (p.side == Side::Right && st.last_kicker_side == Side::Left && s.ball.pos.x > 0.0 && p.pos.x > right_x) ++right;
  }
  st.left_counter = left >= sp.illegal_defense_number ? st.left_counter + 1 : 0;
  st.right_counter = right >= sp.illegal_defense_number ? st.right_counter + 1 : 0;
  if (st.left_counter >= sp.illegal_defense_duration) {
    s.ball_holder = kNoPlayer;
    place_ball(ctx, PlayMode::IllegalDefense_l, Side::Right, {-41.5, 0.0});
    st.left_counter = 0;
    st.after_call_steps = 0;
  }
  if (st.right_counter >= sp.illegal_defense_duration) {
    s.ball_holder = kNoPlayer;
    place_ball(ctx, PlayMode::IllegalDefense_r, Side::Left, {41.5, 0.0});
    st.right_counter = 0;
    st.after_call_steps = 0;
  }
}

void on_play_mode_change(SimContext& ctx, PlayMode mode) {
  if (mode == PlayMode::IllegalDefense_l || mode == PlayMode::IllegalDefense_r) {
    ctx.state.referee.illegal_defense.after_call_steps = 0;
  }
}

}  // namespace fullback::sim::detail::illegal_defense_referee

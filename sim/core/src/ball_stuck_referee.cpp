// Drop ball when the ball stays in a small area for drop_ball_time steps (docs/physics.md §12.8).
#include "referee_actions.h"

namespace fullback::sim::detail::ball_stuck_referee {

void analyse(SimContext& ctx) {
  auto& s = ctx.state;
  auto& st = s.referee.stuck;
  const auto& sp = ctx.sp();
  if (sp.ball_stuck_area <= 0.0 || sp.drop_ball_time <= 0) return;
  if (s.play_mode != PlayMode::PlayOn) {
    st.last_ball_pos = s.ball.pos;
    st.counter = 0;
    return;
  }
  if (s.ball.pos.dist2(st.last_ball_pos) <= sp.ball_stuck_area * sp.ball_stuck_area) {
    if (++st.counter >= sp.drop_ball_time) {
      st.last_ball_pos = s.ball.pos;
      st.counter = 0;
      award_drop_ball(ctx, s.ball.pos);
    }
  } else {
    st.last_ball_pos = s.ball.pos;
    st.counter = 0;
  }
}

}  // namespace fullback::sim::detail::ball_stuck_referee

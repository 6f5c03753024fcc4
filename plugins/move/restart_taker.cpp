#include "restart_taker.h"

namespace fullback::formation {

void RestartTaker::update(const WorldView& w) {
  const WorldState& ws = w.state();
  if (w.is_our_set_play()) {
    if (last_mode_ != ws.play_mode) {
      spot_ = w.ball().pos;
      kicked_ = false;
      taker_ = 0;
    }
    const bool goal_kick = ws.play_mode == PlayMode::GoalKick_l || ws.play_mode == PlayMode::GoalKick_r;
    if (goal_kick && !kicked_ && nearest_ != 0 && w.ball().pos.dist(spot_) > 0.3) {
      kicked_ = true;
      taker_ = nearest_;
      since_ = ws.time;
    }
    if (!kicked_) {
      const PlayerInfo* mate = w.nearest_teammate_to(w.ball().pos);
      nearest_ = (w.self_nearest_to_ball() || !mate) ? ws.self.unum : mate->unum;
    } else if (taker_ != 0 && someone_else_at_ball(w)) {
      taker_ = 0;
    }
  } else if (w.is_play_on()) {
    if (last_mode_ != PlayMode::PlayOn && nearest_ != 0 && !kicked_) {
      taker_ = nearest_;
      since_ = ws.time;
    }
    kicked_ = false;
    nearest_ = 0;
    if (taker_ != 0 && (ws.time - since_ > memory_ || someone_else_at_ball(w))) taker_ = 0;
  } else {
    taker_ = 0;
    nearest_ = 0;
    kicked_ = false;
  }
  last_mode_ = ws.play_mode;
}

bool RestartTaker::someone_else_at_ball(const WorldView& w) const {
  const Vec2 ball = w.ball().pos;
  // A little more than the kickable distance: a touch may have happened between our sees.
  const double reach = w.self_type().kickable_area(w.server_params().ball_size) + 0.3;
  if (!self_is_taker(w) && w.self().pos.dist(ball) < reach) return true;
  for (const PlayerInfo& p : PlayerRange(w.state(), PlayerRange::Filter::All))
    if (!is_taker(p, w) && p.pos_count < kNeverSeen && p.pos.dist(ball) < reach) return true;
  return false;
}

}  // namespace fullback::formation

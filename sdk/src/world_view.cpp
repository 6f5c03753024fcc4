#include <fullback/sdk/world_view.h>

#include <cmath>

namespace fullback {

namespace {
// The server defaults, for a state that carries no parameters (never written to).
const GameParams kDefaultGameParams{};

const PlayerInfo* nearest(const PlayerRange& range, Vec2 p, double* dist) {
  const PlayerInfo* best = nullptr;
  double best_d2 = 0;
  for (const PlayerInfo& pl : range) {
    if (!(pl.pos_count < kNeverSeen)) continue;
    const double d2 = pl.pos.dist2(p);
    if (!best || d2 < best_d2) { best = &pl; best_d2 = d2; }
  }
  if (dist) *dist = best ? std::sqrt(best_d2) : 0.0;
  return best;
}

const PlayerInfo* by_unum(const PlayerRange& range, int unum) {
  if (unum <= 0) return nullptr;
  for (const PlayerInfo& pl : range)
    if (pl.unum == unum) return &pl;
  return nullptr;
}

bool is_restart(PlayMode m) {
  switch (m) {
    case PlayMode::KickOff_l: case PlayMode::KickOff_r: case PlayMode::KickIn_l: case PlayMode::KickIn_r:
    case PlayMode::FreeKick_l: case PlayMode::FreeKick_r: case PlayMode::CornerKick_l: case PlayMode::CornerKick_r:
    case PlayMode::GoalKick_l: case PlayMode::GoalKick_r: case PlayMode::IndFreeKick_l: case PlayMode::IndFreeKick_r:
    case PlayMode::GoalieCatchBall_l: case PlayMode::GoalieCatchBall_r: case PlayMode::PenaltyKick_l:
    case PlayMode::PenaltyKick_r:
      return true;
    default:
      return false;
  }
}

// Modes named after the offender: the restart belongs to the other side.
bool is_offence(PlayMode m) {
  switch (m) {
    case PlayMode::Offside_l: case PlayMode::Offside_r: case PlayMode::FoulCharge_l: case PlayMode::FoulCharge_r:
    case PlayMode::FoulPush_l: case PlayMode::FoulPush_r: case PlayMode::FoulMultipleAttack_l:
    case PlayMode::FoulMultipleAttack_r: case PlayMode::FoulBallout_l: case PlayMode::FoulBallout_r:
    case PlayMode::BackPass_l: case PlayMode::BackPass_r: case PlayMode::FreeKickFault_l:
    case PlayMode::FreeKickFault_r: case PlayMode::CatchFault_l: case PlayMode::CatchFault_r:
    case PlayMode::IllegalDefense_l: case PlayMode::IllegalDefense_r:
      return true;
    default:
      return false;
  }
}

// The side that restarts play in a set-play mode; Neutral when the mode is no set play.
Side restart_side(PlayMode m) {
  if (is_restart(m)) return play_mode_side(m);
  if (is_offence(m)) return opposite(play_mode_side(m));
  return Side::Neutral;
}
}  // namespace

const PlayerInfo* WorldView::teammate(int unum) const { return by_unum(teammates(), unum); }
const PlayerInfo* WorldView::opponent(int unum) const { return by_unum(opponents(), unum); }

const PlayerInfo* WorldView::their_goalie() const {
  for (const PlayerInfo& pl : opponents())
    if (pl.goalie) return &pl;
  return nullptr;
}

const PlayerInfo* WorldView::nearest_teammate_to(Vec2 p, double* dist) const { return nearest(teammates(), p, dist); }
const PlayerInfo* WorldView::nearest_opponent_to(Vec2 p, double* dist) const { return nearest(opponents(), p, dist); }

bool WorldView::self_nearest_to_ball() const {
  const double self_d = s_->self.pos.dist(s_->ball.pos);
  double mate_d = 0;
  const PlayerInfo* mate = nearest_teammate_to(s_->ball.pos, &mate_d);
  return !mate || self_d <= mate_d;
}

bool WorldView::at_ball(const PlayerInfo& p, double slack) const {
  return p.pos.dist(s_->ball.pos) <= player_type(p.type_id).kickable_area(server_params().ball_size) + slack;
}

bool WorldView::is_our_kick_off() const {
  const PlayMode m = s_->play_mode;
  return (m == PlayMode::KickOff_l || m == PlayMode::KickOff_r) && play_mode_side(m) == our_side();
}
bool WorldView::is_their_kick_off() const {
  const PlayMode m = s_->play_mode;
  return (m == PlayMode::KickOff_l || m == PlayMode::KickOff_r) && play_mode_side(m) != our_side();
}
bool WorldView::is_our_set_play() const {
  const Side s = restart_side(s_->play_mode);
  return s != Side::Neutral && s == our_side();
}
bool WorldView::is_their_set_play() const {
  const Side s = restart_side(s_->play_mode);
  return s != Side::Neutral && s != our_side();
}
bool WorldView::is_penalty_mode() const {
  const auto i = static_cast<int>(s_->play_mode);
  return (i >= static_cast<int>(PlayMode::PenaltySetup_l) && i <= static_cast<int>(PlayMode::PenaltyScore_r)) ||
         s_->play_mode == PlayMode::PenaltyKick_l || s_->play_mode == PlayMode::PenaltyKick_r;
}

const GameParams& WorldView::game_params() const { return s_->params ? *s_->params : kDefaultGameParams; }

}  // namespace fullback

#include "referee_actions.h"

#include <algorithm>
#include <cmath>

#include <fullback/sim/field.h>
#include <fullback/sim/referee.h>
#include <fullback/sim/step.h>

#include "motion.h"
#include "play_mode_rules.h"

namespace fullback::sim::detail {

using namespace field;

Vec2 truncate_to_pitch(Vec2 p) {
  p.x = std::clamp(p.x, -kHalfLength, kHalfLength);
  p.y = std::clamp(p.y, -kHalfWidth, kHalfWidth);
  return p;
}

Vec2 move_out_of_penalty(Side side, Vec2 p) {
  const double front = kHalfLength - kPenaltyAreaLength;
  const double half_w = kPenaltyAreaWidth * 0.5;
  if (side != Side::Right && p.x <= -front && std::fabs(p.y) <= half_w) {
    p.x = -front + kEps;
    p.y = p.y > 0 ? half_w + kEps : -half_w - kEps;
  }
  if (side != Side::Left && p.x >= front && std::fabs(p.y) <= half_w) {
    p.x = front - kEps;
    p.y = p.y > 0 ? half_w + kEps : -half_w - kEps;
  }
  return p;
}

Vec2 move_out_of_goal_area(Side side, Vec2 p) {
  const double front = kHalfLength - kGoalAreaLength;
  const double half_w = kGoalAreaWidth * 0.5;
  if (side != Side::Right && p.x <= -front && std::fabs(p.y) <= half_w) p.x = -front + kEps;
  if (side != Side::Left && p.x >= front && std::fabs(p.y) <= half_w) p.x = front - kEps;
  return p;
}

bool in_penalty_area(const SimContext& ctx, Side side, Vec2 p) {
  const double bs = ctx.sp().ball_size;
  const double half_len = (kPenaltyAreaLength + 2 * bs) * 0.5;
  const double half_w = (kPenaltyAreaWidth + 2 * bs) * 0.5;
  const double cx = kHalfLength - kPenaltyAreaLength / 2.0;
  auto in = [&](double center_x) {
    return p.x >= center_x - half_len && p.x <= center_x + half_len && p.y >= -half_w && p.y <= half_w;
  };
  if (side != Side::Right && in(-cx)) return true;
  if (side != Side::Left && in(cx)) return true;
  return false;
}

void place_ball(SimContext& ctx, Side kick_off_side, Vec2 pos) {
  auto& b = ctx.state.ball;
  b.pos = pos;
  b.vel = {};
  b.accel = {};
  ctx.state.kick_off_side = kick_off_side;
}

void place_ball(SimContext& ctx, PlayMode mode, Side kick_off_side, Vec2 pos) {
  place_ball(ctx, kick_off_side, pos);
  if (is_penalty_mode(ctx.state.play_mode) && (mode == PlayMode::PlayOn || mode == PlayMode::DropBall)) {
    return;  // never play_on during a penalty shoot-out
  }
  referee::change_play_mode(ctx, mode);
}


void award_free_kick(SimContext& ctx, Side side, Vec2 pos) {
  pos = move_out_of_penalty(opposite(side), truncate_to_pitch(pos));
  if (side == Side::Left) place_ball(ctx, PlayMode::FreeKick_l, Side::Left, pos);
  else if (side == Side::Right) place_ball(ctx, PlayMode::FreeKick_r, Side::Right, pos);
}

void award_goal_kick(SimContext& ctx, Side side, Vec2 pos) {
  pos.y = pos.y > 0 ? kGoalAreaWidth * 0.5 : -kGoalAreaWidth * 0.5;
  ctx.state.ball_holder = kNoPlayer;
  if (side == Side::Left) {
    pos.x = -kHalfLength + kGoalAreaLength;
    place_ball(ctx, PlayMode::GoalKick_l, Side::Left, pos);
  } else {
    pos.x = kHalfLength - kGoalAreaLength;
    place_ball(ctx, PlayMode::GoalKick_r, Side::Right, pos);
  }
}

void award_drop_ball(SimContext& ctx, Vec2 pos) {
  ctx.state.ball_holder = kNoPlayer;
  pos = move_out_of_penalty(Side::Neutral, truncate_to_pitch(pos));
  place_ball(ctx, PlayMode::DropBall, Side::Neutral, pos);
  place_players_in_field(ctx);
  if (!is_penalty_mode(ctx.state.play_mode)) referee::change_play_mode(ctx, PlayMode::PlayOn);
}

void award_kick_in(SimContext& ctx, Side side, Vec2 pos) {
  ctx.state.ball_holder = kNoPlayer;
  pos = truncate_to_pitch(pos);
  place_ball(ctx, side == Side::Left ? PlayMode::KickIn_l : PlayMode::KickIn_r, side, pos);
}

void award_corner_kick(SimContext& ctx, Side side, Vec2 pos) {
  ctx.state.ball_holder = kNoPlayer;
  const double m = ctx.sp().ckick_margin;
  pos.y = pos.y > 0 ? kHalfWidth - m : -kHalfWidth + m;
  if (side == Side::Left) {
    pos.x = kHalfLength - m;
    place_ball(ctx, PlayMode::CornerKick_l, Side::Left, pos);
  } else {
    pos.x = -kHalfLength + m;
    place_ball(ctx, PlayMode::CornerKick_r, Side::Right, pos);
  }
}

void move_player_to(Player& p, Vec2 pos) { p.pos = pos; }

void place_player(Player& p, Vec2 pos) {
  p.pos = pos;
  p.vel = {};
  p.accel = {};
}

void place_players_in_field(SimContext& ctx) {
  const double mx = kHalfLength + kPitchMargin;
  const double my = kHalfWidth + kPitchMargin;
  for (Player& p : ctx.state.players) {
    if (!p.enabled) continue;
    if (p.pos.x >= -mx && p.pos.x <= mx && p.pos.y >= -my && p.pos.y <= my) continue;
    // Nearest edge of the pitch + margin rectangle (rcssserver RArea::nearestEdge).
    const double dx = std::min(std::fabs(p.pos.x + mx), std::fabs(p.pos.x - mx));
    const double dy = std::min(std::fabs(p.pos.y + my), std::fabs(p.pos.y - my));
    Vec2 q;
    if (dx < dy) {
      q.x = std::fabs(p.pos.x + mx) < std::fabs(p.pos.x - mx) ? -mx : mx;
      q.y = std::clamp(p.pos.y, -my, my);
    } else {
      q.x = std::clamp(p.pos.x, -mx, mx);
      q.y = std::fabs(p.pos.y + my) < std::fabs(p.pos.y - my) ? -my : my;
    }
    move_player_to(p, q);
  }
}

void place_players_in_their_field(SimContext& ctx) {
  auto& s = ctx.state;
  const bool kick_off_offside = ctx.sp().forbid_kick_off_offside &&
                                (s.play_mode == PlayMode::KickOff_l || s.play_mode == PlayMode::KickOff_r);
  for (Player& p : s.players) {
    if (!p.enabled) continue;
    const double size = ctx.type_of(p).player_size;
    if (p.side == Side::Left && p.pos.x > 0) {
      if (kick_off_offside) move_player_to(p, {-size, p.pos.y});
      else move_player_to(p, {ctx.rng.uniform(-kHalfLength, 0.0), ctx.rng.uniform(-kHalfWidth, kHalfWidth)});
    } else if (p.side == Side::Right && p.pos.x < 0) {
      if (kick_off_offside) move_player_to(p, {size, p.pos.y});
      else move_player_to(p, {ctx.rng.uniform(0.0, kHalfLength), ctx.rng.uniform(-kHalfWidth, kHalfWidth)});
    }
    if (p.side != s.kick_off_side) {
      const double r = kKickOffClearDistance + size;
      if (len(p.pos) <= r) {
        Vec2 d = p.pos;
        if (d.x == 0.0 && d.y == 0.0) d = {kEps, kEps};
        move_player_to(p, with_len(d, r));
      }
    }
  }
}

void clear_players_from_ball(SimContext& ctx, Side side) {
  auto& s = ctx.state;
  const PlayMode pm = s.play_mode;
  const Vec2 ball = s.ball.pos;
  const bool near_goal_area =
      pm == PlayMode::IllegalDefense_l || pm == PlayMode::IllegalDefense_r || pm == PlayMode::BackPass_l ||
      pm == PlayMode::BackPass_r ||
      ((pm == PlayMode::FoulCharge_l || pm == PlayMode::FoulPush_l) && in_penalty_area(ctx, Side::Left, ball)) ||
      ((pm == PlayMode::FoulCharge_r || pm == PlayMode::FoulPush_r) && in_penalty_area(ctx, Side::Right, ball));
  const double clear_dist = near_goal_area ? kGoalAreaLength : kKickOffClearDistance;
  const bool indirect = pm == PlayMode::BackPass_l || pm == PlayMode::BackPass_r || pm == PlayMode::FoulCharge_l ||
                        pm == PlayMode::FoulCharge_r || pm == PlayMode::FoulPush_l || pm == PlayMode::FoulPush_r ||
                        pm == PlayMode::IndFreeKick_l || pm == PlayMode::IndFreeKick_r;
  const double max_x = kHalfLength + kPitchMargin;
  const double max_y = kHalfWidth + kPitchMargin;
  const bool ball_at_corner = std::fabs(ball.x) > max_x - clear_dist && std::fabs(ball.y) > max_y - clear_dist;
  auto mirror = [&](Vec2 q) { return ball - (q - ball); };

  for (int loop = 0; loop < 10; ++loop) {
    bool exist = false;
    for (Player& p : s.players) {
      if (!p.enabled) continue;
      if (side != Side::Neutral && p.side != side) continue;
      if (indirect && std::fabs(p.pos.x) >= kHalfLength) continue;
      const double r = clear_dist + ctx.type_of(p).player_size;
      if (dist(ball, p.pos) > r) continue;
      Vec2 d = p.pos - ball;
      if (d.x == 0.0 && d.y == 0.0) d = {kEps, kEps};
      Vec2 q = ball + with_len(d, r + 1.0e-5);
      if (ball_at_corner && std::fabs(q.x) > kHalfLength && std::fabs(q.y) > kHalfWidth) q = mirror(q);
      if (indirect && std::fabs(q.x) > kHalfLength) {
        const double tangent = (q.y - ball.y) / (q.x - ball.x);
        q.x = kHalfLength * (q.x > 0.0 ? 1.0 : -1.0);
        q.y = ball.y + tangent * (q.x - ball.x);
      }
      if (std::fabs(q.x) > max_x) {
        const double theta = std::acos((max_x - std::fabs(ball.x)) / r);
        const double ty = std::fabs(r * std::sin(theta));
        q.x = q.x < 0.0 ? -max_x : max_x;
        q.y = ball.y + (q.y < ball.y ? -ty - 1.0e-5 : ty + 1.0e-5);
      }
      if (std::fabs(q.y) > max_y) {
        const double theta = std::acos((max_y - std::fabs(ball.y)) / r);
        const double tx = std::fabs(r * std::sin(theta));
        q.x = ball.x + (q.x < ball.x ? -tx - 1.0e-5 : tx + 1.0e-5);
        q.y = q.y < 0.0 ? -max_y : max_y;
      }
      if (std::fabs(q.x) > max_x || std::fabs(q.y) > max_y) q = mirror(q);
      place_player(p, q);
      exist = true;
    }
    if (!exist) break;
    resolve_collisions(ctx);
  }
}

void announce_play_mode(SimContext& ctx, PlayMode mode) {
  if (mode == PlayMode::Goal_l || mode == PlayMode::Goal_r) return;
  ctx.announce(play_mode_name(mode));
}

}  // namespace fullback::sim::detail

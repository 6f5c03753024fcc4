#include <fullback/world/derived_state.h>

#include <algorithm>
#include <cmath>

#include <fullback/sdk/geom/angle.h>

namespace fullback::world {

double tackle_success_probability(Vec2 b, const ServerParams& sp, double exponent) {
  const double td = b.x > 0 ? sp.tackle_dist : sp.tackle_back_dist;
  if (std::fabs(td) <= 1e-5) return 0.0;
  const double fail = std::pow(std::fabs(b.x) / td, exponent) + std::pow(std::fabs(b.y) / sp.tackle_width, exponent);
  return fail < 1.0 ? 1.0 - fail : 0.0;
}

double catch_success_probability(Vec2 b, const ServerParams& sp, const PlayerType& type) {
  const double s = type.catchable_area_l_stretch;
  const double l_max = sp.catchable_area_l * s;
  const double l_min = sp.catchable_area_l * (2.0 - s);
  const double half_w = sp.catchable_area_w * 0.5;
  // The catch direction is chosen freely within [min_catch_angle, max_catch_angle].
  const double dir = std::clamp(b.dir_deg(), sp.min_catch_angle, sp.max_catch_angle);
  const Vec2 r = b.rotated_deg(-dir);
  if (!(r.x >= 0 && r.x <= l_max && std::fabs(r.y) <= half_w)) return 0.0;
  if (r.x <= l_min) return sp.catch_probability;
  if (l_max - l_min < 1e-9) return sp.catch_probability;
  return std::clamp(sp.catch_probability * (1.0 - (r.x - l_min) / (l_max - l_min)), 0.0, 1.0);
}

void fill_derived(WorldState& ws, const GameParams& params) {
  const ServerParams& sp = params.server;
  SelfInfo& self = ws.self;
  const PlayerType& type = params.type(self.type_id);
  const bool ball_known = ws.ball.pos_count < 30;
  const Vec2 rel = ws.ball.pos - self.pos;
  self.ball_dist = rel.length();
  self.kickable = ball_known && self.ball_dist <= type.kickable_area(sp.ball_size);
  const Vec2 body_rel = rel.rotated_deg(-self.body);
  self.tackle_probability = ball_known ? tackle_success_probability(body_rel, sp, sp.tackle_exponent) : 0.0;
  self.foul_probability = ball_known ? tackle_success_probability(body_rel, sp, sp.foul_exponent) : 0.0;
  self.catch_probability = 0.0;
  if (self.goalie && ball_known) {
    // Own penalty area in the own-team frame.
    const bool in_area = ws.ball.pos.x < -52.5 + 16.5 && std::fabs(ws.ball.pos.y) < 20.16;
    if (in_area) self.catch_probability = catch_success_probability(body_rel, sp, type);
  }
  // Offside line: second-last opponent (largest x values, starting at 0), at least the ball.
  const Side their = opposite(self.side);
  double first = 0.0, second = 0.0;
  int first_count = kNeverSeen, second_count = kNeverSeen;
  for (int i = 0; i < ws.player_count; ++i) {
    PlayerInfo& p = ws.players[static_cast<std::size_t>(i)];
    p.dist_from_self = p.pos.dist(self.pos);
    p.dist_from_ball = p.pos.dist(ws.ball.pos);
    if (p.side != their || p.pos_count >= kNeverSeen) continue;
    if (p.pos.x > first) {
      second = first;
      second_count = first_count;
      first = p.pos.x;
      first_count = p.pos_count;
    } else if (p.pos.x > second) {
      second = p.pos.x;
      second_count = p.pos_count;
    }
  }
  ws.offside_line_x = second;
  ws.offside_line_count = second_count;
  if (ball_known && ws.ball.pos.x > ws.offside_line_x) {
    ws.offside_line_x = ws.ball.pos.x;
    ws.offside_line_count = ws.ball.pos_count;
  }
}

}  // namespace fullback::world

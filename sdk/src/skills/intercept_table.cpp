#include <fullback/sdk/skills/intercept_table.h>

#include <algorithm>
#include <cmath>

#include <fullback/sdk/geom/angle.h>
#include <fullback/sdk/skills/context.h>
#include <fullback/sdk/skills/physics.h>

namespace fullback::skills {
namespace {

void insert_fastest(std::array<InterceptEntry, 2>& best, int index, int steps, Vec2 ball) {
  if (steps < 0) return;
  if (!best[0].valid() || steps < best[0].steps) {
    best[1] = best[0];
    best[0] = {index, steps, ball};
  } else if (!best[1].valid() || steps < best[1].steps) {
    best[1] = {index, steps, ball};
  }
}

}  // namespace

int InterceptTable::our_steps() const {
  if (self_.steps < 0) return mates_[0].steps;
  if (!mates_[0].valid()) return self_.steps;
  return std::min(self_.steps, mates_[0].steps);
}

Vec2 InterceptTable::ball_pos_at(int step) const { return ball_[std::clamp(step, 0, max_steps_)]; }

void InterceptTable::fill_reach(const WorldState& ws) {
  // Recomputed each update: parameters may change between cycles (player types arrive late);
  // 18 types x 100 steps is a few microseconds.
  const ServerParams& sp = ws.params->server;
  reach_types_ = std::clamp(ws.params->type_count, 1, kMaxPlayerTypes);
  for (int t = 0; t < reach_types_; ++t) {
    const PlayerType& type = ws.params->types[t];
    const Vec2 accel = dash_accel(sp, type, 0.0, sp.max_dash_power, 0.0, type.effort_max);
    Vec2 pos, vel;
    reach_[t][0] = 0.0;
    for (int k = 1; k <= max_steps_; ++k) {
      vel = player_velocity_after_accel(sp, type, vel, accel);
      pos += vel;
      vel *= type.player_decay;
      reach_[t][k] = pos.x;
    }
  }
}

int InterceptTable::estimate(const WorldState& ws, const PlayerInfo& p, bool teammate,
                             const InterceptTableOptions& opt) const {
  const ServerParams& sp = ws.params->server;
  const int type_id = (p.type_id >= 0 && p.type_id < reach_types_) ? p.type_id : 0;
  const PlayerType& type = ws.params->types[type_id];
  const int count = std::min(p.pos_count, opt.max_count_penalty);
  const double bonus = teammate ? 0.0 : count * opt.opponent_reach_per_count;
  const int penalty = (teammate ? static_cast<int>(std::ceil(count * opt.teammate_steps_per_count)) : 0) +
                      (p.tackling ? opt.tackle_penalty : 0);
  const Vec2 vel = p.vel_count < kNeverSeen ? p.vel : Vec2{};
  const bool body_known = p.body_count <= opt.max_body_count;
  const double kickable = type.kickable_area(sp.ball_size);
  const double catch_dist = reliable_catch_dist(sp, type);
  const double speed = vel.length();

  for (int n = 0; n <= max_steps_; ++n) {
    const Vec2 ball_n = ball_[n];
    double control = kickable;
    if (p.goalie && (teammate ? in_our_penalty_area(ball_n) : in_their_penalty_area(ball_n)))
      control = std::max(control, catch_dist);
    control += bonus - (n > 0 ? opt.control_buffer : 0.0);
    const Vec2 drift = inertia_point(p.pos, vel, n, type.player_decay);
    const double dist = drift.dist(ball_n);
    if (dist <= control) return std::min(n + penalty, max_steps_);
    if (dist - control > reach_[type_id][n]) continue;  // even without turning: too far
    int turns = opt.unknown_body_turns;
    if (body_known) {
      const double diff = angle_diff_deg((ball_n - drift).dir_deg(), p.body);
      turns = (diff < 90.0 && dist * std::sin(diff * kDeg2Rad) <= control)
                  ? 0
                  : turn_steps_needed(sp, type, diff, speed);
    }
    const int dashes = n - turns - penalty;
    if (dashes <= 0) continue;
    if (reach_[type_id][dashes] >= dist - control) return n;
  }
  return -1;
}

bool InterceptTable::refresh(const WorldState& ws, const InterceptTableOptions& opt) {
  if (time_ == ws.time && stoppage_ == ws.stoppage_steps) return false;
  update(ws, opt);
  return true;
}

void InterceptTable::update(const WorldState& ws, const InterceptTableOptions& opt) {
  time_ = ws.time;
  stoppage_ = ws.stoppage_steps;
  self_ = SelfIntercept{};
  steps_.fill(-1);
  mates_ = {};
  opps_ = {};
  max_steps_ = std::clamp(opt.max_steps, 0, kMaxInterceptSteps);
  if (!usable(ws) || !ws.ball.pos_valid()) {
    max_steps_ = 0;
    ball_[0] = ws.ball.pos;
    return;
  }
  const double decay = ws.params->server.ball_decay;
  const Vec2 vel = ws.ball.vel_count < kNeverSeen ? ws.ball.vel : Vec2{};
  Vec2 pos = ws.ball.pos, v = vel;
  for (int n = 0; n <= max_steps_; ++n) {
    ball_[n] = pos;
    pos += v;
    v *= decay;
  }
  fill_reach(ws);

  SelfInterceptOptions self_opt = opt.self;
  self_opt.max_steps = std::min(self_opt.max_steps, max_steps_);
  self_ = predict_self_intercept(ws, self_opt);

  const int count = known_players(ws);
  for (int i = 0; i < count; ++i) {
    const PlayerInfo& p = ws.players[i];
    if (p.side == Side::Neutral || p.pos_count > opt.max_pos_count) continue;
    const bool mate = p.side == ws.self.side;
    steps_[i] = estimate(ws, p, mate, opt);
    if (steps_[i] >= 0) insert_fastest(mate ? mates_ : opps_, i, steps_[i], ball_[steps_[i]]);
  }
}

}  // namespace fullback::skills

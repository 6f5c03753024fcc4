// Passes: direct (to the receiver's feet), lead (to points around him) and through (into the
// space behind their offside line). The receiver's reach step is compared with every opponent's
// reach step on the ball's path.
#include <algorithm>
#include <cmath>

#include <fullback/kick_chain/generators.h>
#include <fullback/kick_chain/reach_model.h>
#include <fullback/sdk/skills/physics.h>

namespace fullback::kick_chain {
namespace {

struct PassContext {
  const Scene& sc;
  const ChainConfig& cfg;
  const PredictState& s;
  bool root;
  Vec2 from;
  int margin;  ///< min_margin(cfg), once per generator call (it takes a logarithm)
};

// Checks one pass and pushes it when it is likely enough. `first_speed` is the ball's speed
// after the last kick; the receiver meets the ball at `target`.
void try_pass(const PassContext& c, ActionKind kind, int mate, Vec2 target, double first_speed, double end_speed_max,
              ActionBuffer& out) {
  const double dist = fast_dist(c.from, target);
  if (dist < c.cfg.pass_min_dist || dist > c.cfg.pass_max_dist || !in_pitch(target, 0.5)) return;
  first_speed = std::min(first_speed, c.sc.ball_speed_max);
  const int ball_steps = skills::ball_steps_to_travel(first_speed, dist, c.sc.ball_decay);
  if (ball_steps < 1 || ball_steps > kMaxSteps) return;
  const double end_speed = first_speed * skills::decay_pow(c.sc.ball_decay, ball_steps - 1);
  if (end_speed > end_speed_max) return;
  const Vec2 dir = (target - c.from) / dist;
  const int kicks = kicks_needed(c.sc, c.cfg, c.root, dir, first_speed);
  const int delay = kicks - 1;
  const int recv = mate_reach_steps(c.sc, c.cfg, c.s, mate, target) - delay;
  if (recv > ball_steps + 1) return;  // the ball would roll past before he gets there
  BallPath path;
  fill_kick_path(c.sc, c.from, dir * first_speed, ball_steps, path);
  const int arrive = std::max(ball_steps, recv);
  const int opp = opponents_reach(c.sc, c.cfg, c.s, path, delay, true, arrive + c.margin - 1);
  const double success = success_from_margin(opp - arrive, c.cfg.risk_steepness);
  if (success < c.cfg.min_success || success <= 0.0) return;
  ChainAction a;
  a.kind = kind;
  a.from = static_cast<std::int8_t>(c.s.holder);
  a.to = static_cast<std::int8_t>(mate);
  a.target = target;
  a.first_speed = first_speed;
  a.first_dir = dir.dir_deg();
  a.kicks = kicks;
  a.steps = delay + arrive;
  a.success = success;
  out.push(a);
}

// First speed that brings the ball to `target` when the receiver gets there (never faster than
// what he can control, nor slower than needed to arrive at all).
double timed_speed(const PassContext& c, int mate, Vec2 target, double end_speed_max) {
  const double dist = fast_dist(c.from, target);
  const int recv = std::max(1, mate_reach_steps(c.sc, c.cfg, c.s, mate, target));
  const double timed = skills::first_speed_for_distance(dist, recv, c.sc.ball_decay);
  const double controllable = skills::first_speed_for_end_speed(dist, end_speed_max, c.sc.ball_decay);
  return std::min({timed, controllable, c.sc.ball_speed_max});
}

bool onside(const PredictState& s, Vec2 p) { return p.x <= s.offside_x + 1e-9 || p.x <= s.ball.x; }

}  // namespace

void generate_passes(const Scene& sc, const ChainConfig& cfg, const PredictState& s, int depth, ActionBuffer& out) {
  const bool direct = depth <= cfg.direct_pass_max_depth;
  const bool lead = depth <= cfg.lead_pass_max_depth;
  const bool through = depth <= cfg.through_pass_max_depth;
  if (!direct && !lead && !through) return;
  const PassContext c{sc, cfg, s, depth == 1, s.ball, min_margin(cfg)};
  for (int m = 0; m < sc.mate_count; ++m) {
    const auto um = static_cast<std::size_t>(m);
    if (m == s.holder || !sc.mate_usable[um]) continue;
    const Vec2 mp = s.mates[um];
    if (!onside(s, mp)) continue;
    const double dist = fast_dist(c.from, mp);
    if (dist > cfg.pass_max_dist + 10.0) continue;
    if (direct) {
      for (double end : cfg.pass_end_speeds) {
        const double first = skills::first_speed_for_end_speed(dist, end, sc.ball_decay);
        try_pass(c, ActionKind::DirectPass, m, mp, first, cfg.receive_speed_max, out);
      }
    }
    if (lead) {
      for (double ang : cfg.lead_angles) {
        for (double d : cfg.lead_dists) {
          const Vec2 t = mp + Vec2::polar(d, ang);
          try_pass(c, ActionKind::LeadPass, m, t, timed_speed(c, m, t, cfg.receive_speed_max), cfg.receive_speed_max, out);
        }
      }
    }
    if (through && mp.x > s.offside_x - 15.0 && s.offside_x < 47.0) {
      for (double d : cfg.through_dists) {
        const Vec2 t{std::min(s.offside_x + d, 50.0), mp.y * 0.85};
        if (t.x <= mp.x + 1.0) continue;
        try_pass(c, ActionKind::ThroughPass, m, t, timed_speed(c, m, t, cfg.receive_speed_max), cfg.receive_speed_max, out);
      }
    }
  }
}

ChainAction last_resort_pass(const Scene& sc, const ChainConfig& cfg, const PredictState& s, int& margin) {
  ChainAction best;
  best.kind = ActionKind::DirectPass;
  best.success = 0.0;
  margin = -kNever;
  const Vec2 from = s.ball;
  BallPath path;
  for (int m = 0; m < sc.mate_count; ++m) {
    const auto um = static_cast<std::size_t>(m);
    if (m == s.holder || !sc.mate_usable[um]) continue;
    const Vec2 mp = s.mates[um];
    if (!onside(s, mp)) continue;
    const double dist = fast_dist(from, mp);
    if (dist < cfg.pass_min_dist || dist > cfg.pass_max_dist || !in_pitch(mp, 0.5)) continue;
    const Vec2 dir = (mp - from) / dist;
    const double one = one_kick_speed(sc, cfg, true, dir);
    const double speed = std::min(skills::first_speed_for_end_speed(dist, cfg.pass_end_speeds.v[0], sc.ball_decay), one);
    if (speed < 0.5) continue;
    const int steps = skills::ball_steps_to_travel(speed, dist, sc.ball_decay);
    if (steps < 1 || steps > kMaxSteps) continue;
    fill_kick_path(sc, from, dir * speed, steps, path);
    const int arrive = std::max(steps, mate_reach_steps(sc, cfg, s, m, mp));
    const int mg = opponents_reach(sc, cfg, s, path, 0, true) - arrive;
    // Ties go forward.
    if (mg > margin || (mg == margin && mp.x > best.target.x)) {
      margin = mg;
      best.from = static_cast<std::int8_t>(s.holder);
      best.to = static_cast<std::int8_t>(m);
      best.target = mp;
      best.first_speed = speed;
      best.first_dir = dir.dir_deg();
      best.kicks = 1;
      best.steps = arrive;
      best.success = success_from_margin(mg, cfg.risk_steepness);
    }
  }
  return best;
}

void generate_crosses(const Scene& sc, const ChainConfig& cfg, const PredictState& s, int depth, ActionBuffer& out) {
  if (depth > cfg.cross_max_depth) return;
  if (s.ball.x < cfg.cross_min_x || std::fabs(s.ball.y) < cfg.cross_min_abs_y) return;
  const PassContext c{sc, cfg, s, depth == 1, s.ball, min_margin(cfg)};
  const Vec2 goal{52.5, 0.0};
  for (int m = 0; m < sc.mate_count; ++m) {
    const auto um = static_cast<std::size_t>(m);
    if (m == s.holder || !sc.mate_usable[um]) continue;
    const Vec2 mp = s.mates[um];
    if (mp.x < 36.0 || std::fabs(mp.y) > 14.0 || !onside(s, mp)) continue;
    const Vec2 ahead = mp + (goal - mp).with_length(2.0);
    for (const Vec2 t : {mp, ahead}) {
      const double first = skills::first_speed_for_end_speed(fast_dist(c.from, t), cfg.cross_end_speed_max, sc.ball_decay);
      try_pass(c, ActionKind::Cross, m, t, first, cfg.cross_end_speed_max, out);
    }
  }
}

}  // namespace fullback::kick_chain

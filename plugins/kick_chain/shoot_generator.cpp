// Shoot: sample points across the goal mouth; a shot succeeds when the ball reaches the goal
// line before any opponent (the goalie with his catch area) can get to it.
#include <algorithm>
#include <cmath>

#include <fullback/kick_chain/generators.h>
#include <fullback/kick_chain/reach_model.h>
#include <fullback/sdk/skills/physics.h>

namespace fullback::kick_chain {

ChainAction best_shot(const Scene& sc, const ChainConfig& cfg, const PredictState& s, bool root) {
  ChainAction best;
  best.kind = ActionKind::Shoot;
  best.success = 0.0;
  const Vec2 from = s.ball;
  const Vec2 goal{52.5, 0.0};
  if (fast_dist(from, goal) > cfg.shoot_max_dist || from.x > 52.5) return best;
  const double margin = 0.7;  // stay inside the posts (ball size, kick noise)
  const double half = std::max(sc.goal_half_width - margin, 0.0);
  const int n = cfg.shoot_points;
  BallPath path;
  double best_centre = 1e9;
  const int give_up_margin = min_margin(cfg);
  for (int k = 0; k < n; ++k) {
    const double y = n == 1 ? 0.0 : -half + 2.0 * half * k / (n - 1);
    const Vec2 target{52.5, y};
    const double dist = fast_dist(from, target);
    const Vec2 dir = (target - from) / std::max(dist, 1e-6);
    // The full-speed shot (parking the ball first when one kick cannot give it) and, when that
    // takes more kicks and is not sure, the fastest one-kick shot: no delay for a close opponent,
    // and no endless parking when the full speed is just out of one kick's reach.
    const int full_kicks = kicks_needed(sc, cfg, root, dir, cfg.shoot_speed);
    const double one_speed = one_kick_speed(sc, cfg, root, dir);
    for (int variant = 0; variant < 2; ++variant) {
    const int kicks = variant == 0 ? full_kicks : 1;
    const double speed = variant == 0 ? std::min(cfg.shoot_speed, sc.ball_speed_max) : one_speed;
    if (variant == 1 && (full_kicks == 1 || one_speed < cfg.shoot_min_one_kick_speed || best.success >= 0.999)) break;
    const int steps = skills::ball_steps_to_travel(speed, dist, sc.ball_decay);
    if (steps < 1 || steps > kMaxSteps) continue;
    fill_kick_path(sc, from, dir * speed, steps, path);
    const int opp = opponents_reach(sc, cfg, s, path, kicks - 1, false, steps + give_up_margin - 1);
    double success = success_from_margin(opp - steps, cfg.risk_steepness);
    if (success < cfg.min_success) success = 0.0;  // early exits make lower values inexact
    // Ties (e.g. no goalie at all) go to the point nearer the centre.
    if (success > best.success + 1e-9 || (success > 0 && std::fabs(success - best.success) <= 1e-9 && std::fabs(y) < best_centre)) {
      best_centre = std::fabs(y);
      best.from = best.to = static_cast<std::int8_t>(s.holder);
      best.target = target;
      best.first_speed = speed;
      best.first_dir = dir.dir_deg();
      best.kicks = kicks;
      best.steps = kicks - 1 + steps;
      best.success = success;
      best.final = true;
    }
    }
  }
  return best;
}

ChainAction last_resort_shot(const Scene& sc, const ChainConfig& cfg, const PredictState& s, int& margin) {
  ChainAction best;
  best.kind = ActionKind::Shoot;
  best.success = 0.0;
  margin = -kNever;
  const Vec2 from = s.ball;
  if (fast_dist(from, Vec2{52.5, 0.0}) > cfg.shoot_max_dist || from.x > 52.5) return best;
  const double half = std::max(sc.goal_half_width - 0.7, 0.0);
  const int n = cfg.shoot_points;
  BallPath path;
  for (int k = 0; k < n; ++k) {
    const Vec2 target{52.5, n == 1 ? 0.0 : -half + 2.0 * half * k / (n - 1)};
    const double dist = fast_dist(from, target);
    const Vec2 dir = (target - from) / std::max(dist, 1e-6);
    const double speed = one_kick_speed(sc, cfg, true, dir);
    if (speed < 1.0) continue;
    const int steps = skills::ball_steps_to_travel(speed, dist, sc.ball_decay);
    if (steps < 1 || steps > kMaxSteps) continue;
    fill_kick_path(sc, from, dir * speed, steps, path);
    const int m = opponents_reach(sc, cfg, s, path, 0, false) - steps;
    if (m > margin) {
      margin = m;
      best.from = best.to = static_cast<std::int8_t>(s.holder);
      best.target = target;
      best.first_speed = speed;
      best.first_dir = dir.dir_deg();
      best.kicks = 1;
      best.steps = steps;
      best.success = success_from_margin(m, cfg.risk_steepness);
      best.final = true;
    }
  }
  return best;
}

void generate_shoot(const Scene& sc, const ChainConfig& cfg, const PredictState& s, int depth, ActionBuffer& out) {
  if (depth > cfg.shoot_max_depth) return;
  const ChainAction shot = best_shot(sc, cfg, s, depth == 1);
  if (shot.success >= cfg.min_success && shot.success > 0.0) out.push(shot);
}

}  // namespace fullback::kick_chain

#include <fullback/kick_chain/reach_model.h>

#include <algorithm>
#include <cmath>

#include <fullback/sdk/geom/segment.h>
#include <fullback/sdk/skills/physics.h>

namespace fullback::kick_chain {

void fill_kick_path(const Scene& sc, Vec2 start, Vec2 first_vel, int steps, BallPath& out) {
  out.steps = std::clamp(steps, 0, kMaxSteps);
  Vec2 p = start, v = first_vel;
  out.pos[0] = p;
  for (int n = 1; n <= out.steps; ++n) {
    p += v;
    v *= sc.ball_decay;
    out.pos[static_cast<std::size_t>(n)] = p;
  }
}

void fill_carry_path(Vec2 start, Vec2 end, double speed, BallPath& out) {
  const double len = fast_dist(start, end);
  const int steps = std::clamp(static_cast<int>(std::ceil(len / std::max(speed, 1e-3))), 1, kMaxSteps);
  out.steps = steps;
  const Vec2 step = (end - start) / steps;
  for (int n = 0; n <= steps; ++n) out.pos[static_cast<std::size_t>(n)] = start + step * n;
}

int steps_to_cover(const Scene& sc, int type, double dist, int turn_steps) {
  if (dist <= 0.0) return 0;
  const auto& r = sc.reach[static_cast<std::size_t>(type)];
  const int avail = kMaxSteps - turn_steps;
  if (avail < 1 || r[static_cast<std::size_t>(avail)] < dist) return kNever;
  const auto it = std::lower_bound(r.begin() + 1, r.begin() + avail + 1, dist);
  return static_cast<int>(it - r.begin()) + turn_steps;
}

int mate_reach_steps(const Scene& sc, const ChainConfig& cfg, const PredictState& s, int mate, Vec2 p) {
  const int t = sc.mate_type[static_cast<std::size_t>(mate)];
  const double d = fast_dist(s.mates[static_cast<std::size_t>(mate)], p) - (sc.kickable[static_cast<std::size_t>(t)] - 0.2);
  if (d <= 0.0) return 0;
  return steps_to_cover(sc, t, d, d > 1.0 ? cfg.receiver_turn_steps : 0);
}

int min_margin(const ChainConfig& cfg) {
  if (cfg.min_success <= 0.0) return 1;
  if (cfg.min_success >= 1.0) return kNever / 2;
  return std::max(1, static_cast<int>(std::ceil(-std::log(1.0 - cfg.min_success) / cfg.risk_steepness - 1e-9)));
}

int opponents_reach(const Scene& sc, const ChainConfig& cfg, const PredictState& s, const BallPath& path, int delay,
                    bool include_end, int give_up) {
  int best = kNever;
  const Vec2 start = path.pos[0];
  const Vec2 end = path.pos[static_cast<std::size_t>(path.steps)];
  const Segment2 seg{start, end};
  const bool end_in_area = in_their_penalty_area(end) || in_their_penalty_area(start);
  const int turn = cfg.opponent_turn_steps;
  for (int i = 0; i < sc.opp_count; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const int t = sc.opp_type[ui];
    const auto& reach = sc.reach[static_cast<std::size_t>(t)];
    const Vec2 q = s.opps[ui];
    double control = sc.kickable[static_cast<std::size_t>(t)] + cfg.opponent_dist_bonus + sc.opp_stale_bonus[ui];
    const bool catcher = sc.opp_goalie[ui] && end_in_area;
    const double catch_control = catcher ? std::max(control, sc.catch_dist[static_cast<std::size_t>(t)] + cfg.opponent_dist_bonus) : control;
    // Too far from the whole path even at the last cycle of interest: skip the per-cycle test.
    const int horizon = std::min(std::max(best - 1, 0), path.steps);
    const int last_budget = std::clamp(horizon + delay - turn, 0, kMaxSteps);
    const double seg_reach = reach[static_cast<std::size_t>(last_budget)] + catch_control + cfg.opponent_reach_per_step * horizon;
    if (q.dist2(seg.closest_point(q)) <= seg_reach * seg_reach) {
      // Squared distances in the per-cycle test: no square root (hypot) per ball position.
      const double r0 = reach[static_cast<std::size_t>(std::clamp(delay - turn, 0, kMaxSteps))] + control;
      if (delay > 0 && q.dist2(start) <= r0 * r0) return 0;
      for (int n = 1; n <= horizon; ++n) {
        const Vec2 b = path.pos[static_cast<std::size_t>(n)];
        const double c = (catcher && in_their_penalty_area(b)) ? catch_control : control;
        const int budget = std::clamp(n + delay - turn, 0, kMaxSteps);
        const double r = reach[static_cast<std::size_t>(budget)] + c + cfg.opponent_reach_per_step * n;
        if (q.dist2(b) <= r * r) {
          best = n;
          break;
        }
      }
    }
    if (include_end && best > path.steps) {
      // Only an opponent that beats the current best matters: skip the square root otherwise.
      const int useful = std::clamp(std::min(best, kNever / 2) + delay - 1 - turn, 0, kMaxSteps - turn);
      const double grown = control + cfg.opponent_reach_per_step * path.steps;
      const double end_reach = reach[static_cast<std::size_t>(std::max(useful, 0))] + grown;
      if (q.dist2(end) <= end_reach * end_reach) {
        const int k = steps_to_cover(sc, t, fast_dist(q, end) - grown, turn);
        if (k < kNever) best = std::min(best, std::max(k - delay, path.steps));
      }
    }
    if (best <= give_up) return best;
  }
  return best;
}

double success_from_margin(int margin, double steepness) {
  if (margin <= 0) return 0.0;
  if (margin >= kNever / 2) return 1.0;
  return 1.0 - std::exp(-steepness * margin);
}

double one_kick_speed(const Scene& sc, const ChainConfig& cfg, bool root, Vec2 dir_unit) {
  if (!root) return std::min(cfg.predicted_kick_speed, sc.ball_speed_max);
  return skills::max_speed_along(sc.root_ball_vel, dir_unit, sc.root_max_accel, sc.ball_speed_max);
}

int kicks_needed(const Scene& sc, const ChainConfig& cfg, bool root, Vec2 dir_unit, double first_speed) {
  const double one = one_kick_speed(sc, cfg, root, dir_unit);
  if (first_speed <= one + 1e-6) return 1;
  return one < 0.5 * first_speed ? 3 : 2;
}

}  // namespace fullback::kick_chain

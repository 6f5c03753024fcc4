#pragma once
// Small geometric rules of the formation move plugin, kept apart so tests can check them.
#include <algorithm>
#include <array>
#include <cmath>

#include <fullback/sdk/geom/vector2.h>

namespace fullback::formation {

/// Where a defender stands to block a threat: on the threat-goal line, `dist` metres from the
/// threat towards our goal.
inline Vec2 block_point(Vec2 threat, Vec2 our_goal, double dist) {
  const Vec2 to_goal = our_goal - threat;
  if (to_goal.length() <= dist) return threat + to_goal * 0.5;
  return threat + to_goal.with_length(dist);
}

/// Goalie spot: on the line from the goal centre towards the ball, `dist` metres out, kept
/// inside the goal area and between the posts.
inline Vec2 goalie_point(Vec2 ball, Vec2 goal_centre, double dist, double goal_half_width, double area_depth = 5.5) {
  Vec2 dir = ball - goal_centre;
  if (dir.x < 0.1) dir.x = 0.1;  // ball behind the goal line: still face the field
  Vec2 p = goal_centre + dir.with_length(std::min(dist, dir.length() * 0.5));
  p.x = std::clamp(p.x, goal_centre.x + 0.5, goal_centre.x + area_depth);
  p.y = std::clamp(p.y, -goal_half_width, goal_half_width);
  return p;
}

/// Outfield teammates' positions, in a fixed buffer.
struct Spots {
  static constexpr int kMax = 11;
  std::array<Vec2, kMax> pos{};
  int count = 0;
};

enum class DefendRole : unsigned char { None, Blocker, Chaser };

/// Who stands up to an opponent with the ball at `threat`. The blocker is whoever of us gets to
/// the block point `spot` first among those goal-side of the threat (nearer our goal than it: a
/// nearer player behind the dribbler cannot get in front of it); with no one goal-side, the
/// nearest. The nearest player to the threat, when he is not the blocker and within
/// `chase_dist`, chases it from behind. `self` against his outfield `mates`.
inline DefendRole defend_role(Vec2 self, const Spots& mates, Vec2 threat, Vec2 spot, Vec2 our_goal, double chase_dist) {
  const double threat_goal = threat.dist(our_goal);
  auto goal_side = [&](Vec2 p) { return p.dist(our_goal) < threat_goal; };
  bool self_blocks = false;
  bool any_goal_side = goal_side(self);
  for (int i = 0; i < mates.count; ++i) any_goal_side = any_goal_side || goal_side(mates.pos[static_cast<std::size_t>(i)]);
  if (any_goal_side) {
    self_blocks = goal_side(self);
    for (int i = 0; i < mates.count && self_blocks; ++i) {
      const Vec2 m = mates.pos[static_cast<std::size_t>(i)];
      if (goal_side(m) && m.dist(spot) < self.dist(spot)) self_blocks = false;
    }
  } else {
    self_blocks = true;
    for (int i = 0; i < mates.count && self_blocks; ++i)
      if (mates.pos[static_cast<std::size_t>(i)].dist(threat) < self.dist(threat)) self_blocks = false;
  }
  if (self_blocks) return DefendRole::Blocker;
  if (chase_dist <= 0 || self.dist(threat) > chase_dist) return DefendRole::None;
  for (int i = 0; i < mates.count; ++i)
    if (mates.pos[static_cast<std::size_t>(i)].dist(threat) < self.dist(threat)) return DefendRole::None;
  return DefendRole::Chaser;
}

/// A ball on its way into our goal and where the goalie meets it.
struct SaveTarget {
  bool on_goal = false;  ///< the free ball crosses our goal line between the posts (+ margin)
  bool in_time = false;  ///< the goalie gets within reach of it before it crosses
  Vec2 point;            ///< where to run: the first reachable point of its path, else where it crosses
  int ball_steps = 0;    ///< cycles until the ball is there
};

/// Follows the free ball (velocity times `decay` each cycle) for up to `max_steps` cycles. When it
/// crosses our goal line (x = goal_x, we defend -x) with |y| <= goal_half_width + margin, the
/// goalie meets it at the first point of its path he can get within `reach` of (his catch
/// reach), allowing one cycle to turn and `speed` metres a cycle after; when no point is in
/// time, at the crossing itself (a last stretch for it).
inline SaveTarget save_target(Vec2 ball, Vec2 vel, double decay, Vec2 goalie, double speed, double reach, double goal_x,
                              double goal_half_width, double margin = 0.5, int max_steps = 30) {
  SaveTarget t;
  Vec2 p = ball, v = vel;
  for (int n = 1; n <= max_steps; ++n) {
    const Vec2 next = p + v;
    if (next.x <= goal_x) {
      const double share = (p.x - goal_x) / std::max(1e-9, p.x - next.x);
      const double y = p.y + (next.y - p.y) * share;
      if (std::abs(y) > goal_half_width + margin) return t;
      t.on_goal = true;
      if (!t.in_time) {
        t.point = {goal_x + 0.3, std::clamp(y, -goal_half_width, goal_half_width)};
        t.ball_steps = n;
      }
      return t;
    }
    p = next;
    v = v * decay;
    if (!t.in_time) {
      const double need = goalie.dist(p) - reach;
      const double cycles = need <= 0 ? 0.0 : 1.0 + need / std::max(0.1, speed);
      if (cycles <= n) {
        t.in_time = true;
        t.point = p;
        t.ball_steps = n;
      }
    }
  }
  return t;  // still rolling after max_steps: not a shot
}

/// Dash power for positioning: the full power when urgent or rested; `low_power` when the
/// stamina is below `low_stamina` (absolute).
inline double positioning_dash_power(double full_power, double low_power, double stamina, double low_stamina,
                                     bool urgent) {
  if (urgent || stamina >= low_stamina) return full_power;
  return std::min(full_power, low_power);
}

/// Share (0..1] of the normal positioning power the stamina capacity still affords: the capacity
/// refills the stamina by at most `inc_max` a cycle until it runs dry, and it must last the
/// `cycles_left` of the half (it is refilled at half time). 1 while it covers full recovery.
inline double capacity_share(double capacity, double inc_max, int cycles_left) {
  if (cycles_left <= 0 || inc_max <= 0) return 1.0;
  return std::clamp(capacity / (inc_max * cycles_left), 0.0, 1.0);
}

/// Cycles left in the current half (normal halves only; extra time counts as one long half).
inline int cycles_left_in_half(int time, int half_time_s, int simulator_step_ms, int normal_halves) {
  const int half = simulator_step_ms > 0 ? half_time_s * 1000 / simulator_step_ms : 0;
  if (half <= 0) return 0;
  if (time >= half * normal_halves) return 0;
  return half - time % half;
}

/// How near its home a player must be, growing with the ball's distance: no jogging after small
/// shifts of the formation while the ball is far away.
inline double home_tolerance(double base, double rate, double max_tolerance, double ball_dist) {
  return std::clamp(ball_dist * rate, base, std::max(base, max_tolerance));
}

}  // namespace fullback::formation

#pragma once
// Small geometric rules of the formation move plugin, kept apart so tests can check them.
#include <algorithm>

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

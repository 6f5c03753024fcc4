#include "motion.h"

#include <cmath>

#include <fullback/sim/field.h>

namespace fullback::sim::detail {
namespace {

struct Circle {
  Vec2 center;
  double radius;
  bool operator==(const Circle&) const = default;
};

// The goal post of the quadrant containing pos, grown by the object's size.
Circle post_for(Vec2 pos, double size, double goal_width) {
  const double x = field::kHalfLength - field::kGoalPostRadius;
  const double y = goal_width * 0.5 + field::kGoalPostRadius;
  return {{pos.x > 0 ? x : -x, pos.y > 0 ? y : -y}, field::kGoalPostRadius + size};
}

// First contact of the segment begin→end with the circle; false for a tangent start moving away.
bool intersect(Vec2 begin, Vec2 end, const Circle& c, Vec2& hit) {
  const Vec2 d = end - begin;
  const Vec2 f = begin - c.center;
  const double a = d.dot(d);
  if (a <= 0.0) return false;
  const double b = 2.0 * f.dot(d);
  const double cc = f.dot(f) - c.radius * c.radius;
  const double disc = b * b - 4.0 * a * cc;
  if (disc < 0.0) return false;
  const double sq = std::sqrt(disc);
  const double t1 = (-b - sq) / (2.0 * a);
  const double t2 = (-b + sq) / (2.0 * a);
  const bool in1 = t1 >= 0.0 && t1 <= 1.0;
  const bool in2 = t2 >= 0.0 && t2 <= 1.0;
  if (!in1 && !in2) return false;
  double t = in1 ? t1 : t2;
  const bool other_in = in1 ? in2 : false;
  if (t <= 0.0 && !other_in) return false;  // touching at the start and moving away
  hit = begin + d * t;
  return true;
}

}  // namespace

MotionModel ball_model(const SimContext& ctx) {
  const auto& sp = ctx.sp();
  return {sp.ball_accel_max, sp.ball_speed_max, sp.ball_rand, sp.ball_decay, sp.ball_weight, sp.ball_size};
}

double player_rand(const SimContext& ctx, const Player& p) {
  const auto& sp = ctx.sp();
  double r = sp.player_rand;
  if (sp.team_actuator_noise) r *= (p.side == Side::Left ? sp.prand_factor_l : sp.prand_factor_r);
  return r;
}

double kick_rand(const SimContext& ctx, const Player& p) {
  const auto& sp = ctx.sp();
  double r = ctx.type_of(p).kick_rand;
  if (sp.team_actuator_noise) r *= (p.side == Side::Left ? sp.kick_rand_factor_l : sp.kick_rand_factor_r);
  return r;
}

MotionModel player_model(const SimContext& ctx, const Player& p) {
  const auto& sp = ctx.sp();
  const auto& t = ctx.type_of(p);
  MotionModel m{sp.player_accel_max, t.player_speed_max, player_rand(ctx, p), t.player_decay, sp.player_weight,
                t.player_size};
  if (p.pos.y < 0.0) {
    const double slow = p.side == Side::Left ? sp.slowness_on_top_for_left_team : sp.slowness_on_top_for_right_team;
    m.accel_max *= slow;
    m.speed_max *= slow;
  }
  return m;
}

bool move_object(SimContext& ctx, Vec2& pos, Vec2& vel, Vec2& accel, const MotionModel& m) {
  if (accel.x != 0.0 || accel.y != 0.0) {
    const double a = len(accel);
    if (a > m.accel_max) accel *= m.accel_max / a;
    vel += accel;
    const double v = len(vel);
    if (v > m.speed_max) vel *= m.speed_max / v;
  }

  // Movement noise (the draws are made even when rand = 0, as the server does).
  const double max_rnd = m.rand * len(vel);
  const double nr = ctx.rng.uniform(0.0, max_rnd);
  const double na = ctx.rng.uniform(-M_PI, M_PI);
  vel += polar_rad(nr, na);

  if (ctx.state.wind_rand >= field::kEps) {
    const double speed = len(vel);
    const double k = speed / (m.weight * field::kWindWeight);
    const double wx = ctx.state.wind.x + ctx.rng.uniform(-ctx.state.wind_rand, ctx.state.wind_rand);
    const double wy = ctx.state.wind.y + ctx.rng.uniform(-ctx.state.wind_rand, ctx.state.wind_rand);
    vel += Vec2{k * wx, k * wy};
  }

  bool post_hit = false;
  const double gw = ctx.sp().goal_width;
  Circle post = post_for(pos, m.size, gw);
  while (len((pos - post.center)) < post.radius) {
    Vec2 diff = pos - post.center;
    if (diff.x == 0.0 && diff.y == 0.0) {
      diff = polar_rad(post.radius, ctx.rng.uniform(-M_PI, M_PI));
    } else {
      diff = with_len(diff, post.radius);
    }
    pos = post.center + diff;
    while (len((pos - post.center)) < post.radius) {
      diff = with_len(diff, len(diff) * 1.01);
      pos = post.center + diff;
    }
    if (vel.x != 0.0 || vel.y != 0.0) {
      const double th = dir_rad(post.center - pos);
      Vec2 r = rotate_rad(vel, -th);
      r.x = -r.x;
      vel = rotate_rad(r, th);
    }
    post = post_for(pos, m.size, gw);
    post_hit = true;
  }

  Vec2 new_pos = pos + vel;
  Circle second = post_for(new_pos, m.size, gw);
  for (int guard = 0; guard < 16 && !(pos == new_pos); ++guard) {
    Vec2 hit;
    bool use_second = false;
    if (!intersect(pos, new_pos, post, hit)) {
      if (post == second || !intersect(pos, new_pos, second, hit)) break;
      use_second = true;
    }
    pos = hit;
    Vec2 rem = new_pos - pos;
    const Vec2 to_center = (use_second ? second.center : post.center) - pos;
    const double th = dir_rad(to_center);
    pos += polar_rad(field::kEps, th + M_PI);  // step off the circle so the next test is clean
    Vec2 r = rotate_rad(rem, -th);
    r.x = -r.x;
    rem = rotate_rad(r, th);
    new_pos = pos + rem;
    post = post_for(pos, m.size, gw);
    second = post_for(new_pos, m.size, gw);
    vel = polar_rad(len(vel), dir_rad(rem));
    post_hit = true;
  }

  pos = new_pos;
  vel *= m.decay;
  accel = {};
  return post_hit;
}

}  // namespace fullback::sim::detail

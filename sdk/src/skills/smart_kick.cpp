#include <fullback/sdk/skills/smart_kick.h>

#include <algorithm>
#include <cmath>

#include <fullback/sdk/skills/context.h>
#include <fullback/sdk/skills/physics.h>

#include "kick_model.h"

namespace fullback::skills {
namespace {

using detail::KickModel;
using detail::KickPhase;

/// The last kick of a plan: along the line to the target, as fast as allowed up to speed.
struct FinalKick {
  bool ok = false;
  double speed = 0;
  double slack = 0;
  Vec2 vel;
};

FinalKick final_kick(const KickModel& m, const KickPhase& ph, Vec2 target, double speed) {
  FinalKick f;
  if (speed <= 1e-9) {  // stop the ball
    const double a = m.max_accel(ph);
    if (a <= 0.0 || ph.ball_vel.length() > a || m.collides(ph, Vec2{})) return f;
    f.ok = true;
    f.slack = (a - ph.ball_vel.length()) / a;
    return f;
  }
  const Vec2 to = target - ph.ball_pos;
  if (to.length2() < 1e-12) return f;
  const Vec2 u = to.normalized();
  const double a = m.max_accel(ph);
  if (a <= 0.0) return f;
  const double s = std::min(speed, max_speed_along(ph.ball_vel, u, a, m.sp.ball_speed_max));
  if (s <= 0.0) return f;
  const Vec2 vel = u * s;
  if (m.collides(ph, vel)) return f;
  f.ok = true;
  f.speed = s;
  f.vel = vel;
  f.slack = std::max(0.0, (a - (vel - ph.ball_vel).length()) / a);
  return f;
}

struct Candidate {
  int kicks = 0;
  double speed = -1;
  double slack = 0;
  Vec2 first_vel;
  Vec2 final_vel;
  Vec2 final_pos;
};

/// True if c is the better plan: reaching plans beat non-reaching ones; among reaching plans,
/// fewer kicks then more slack; otherwise higher speed (fewer kicks when about as fast).
bool better(const Candidate& c, const Candidate& best, double want, double tol) {
  if (best.kicks == 0) return c.kicks > 0;
  const bool c_ok = c.speed >= want - tol, b_ok = best.speed >= want - tol;
  if (c_ok != b_ok) return c_ok;
  if (c_ok) return c.kicks != best.kicks ? c.kicks < best.kicks : c.slack > best.slack;
  if (std::fabs(c.speed - best.speed) > tol) return c.speed > best.speed;
  return c.kicks != best.kicks ? c.kicks < best.kicks : c.slack > best.slack;
}

}  // namespace

KickPlan plan_smart_kick(const WorldState& ws, Vec2 target, double first_speed, const SmartKickOptions& opt) {
  KickPlan plan;
  if (!usable(ws)) return plan;
  const ServerParams& sp = server_params(ws);
  const PlayerType& type = self_type(ws);
  const KickModel m{sp, type, ws.self.body};
  const KickPhase ph0{ws.self.pos, ws.self.vel, ws.ball.pos, ws.ball.vel};
  if (m.max_accel(ph0) <= 0.0) return plan;  // not kickable
  const double want = std::clamp(first_speed, 0.0, sp.ball_speed_max);
  const double tol = opt.speed_tolerance;
  const int max_kicks = std::clamp(opt.max_kicks, 1, 3);

  Candidate best;
  auto consider = [&](const Candidate& c) {
    if (better(c, best, want, tol)) best = c;
  };

  if (const FinalKick f = final_kick(m, ph0, target, want); f.ok)
    consider({1, f.speed, f.slack, f.vel, f.vel, ph0.ball_pos});

  const bool done = best.kicks == 1 && best.speed >= want - tol;
  if (!done && max_kicks >= 2) {
    const auto grid = detail::safe_ball_grid(sp, type, opt.body_margin);
    // First intermediate positions that one kick can reach and that keep clear of opponents.
    std::array<Vec2, detail::kGridSize> v1s{};
    std::array<double, detail::kGridSize> slack1{};
    int n1 = 0;
    const Vec2 p1 = ph0.self_pos + ph0.self_vel;
    for (const Vec2& q : grid) {
      const Vec2 v1 = p1 + q - ph0.ball_pos;
      double s1 = 0;
      if (!m.reachable(ph0, v1, &s1)) continue;
      if (detail::opponent_clearance(ws, p1 + q, opt.opponent_reach) < 0.0) continue;
      v1s[n1] = v1;
      slack1[n1] = s1;
      ++n1;
    }
    for (int i = 0; i < n1; ++i) {
      const KickPhase ph1 = m.after(ph0, v1s[i]);
      if (const FinalKick f = final_kick(m, ph1, target, want); f.ok)
        consider({2, f.speed, std::min(slack1[i], f.slack), v1s[i], f.vel, ph1.ball_pos});
    }
    const bool done2 = best.kicks > 0 && best.speed >= want - tol;
    if (!done2 && max_kicks >= 3) {
      for (int i = 0; i < n1; ++i) {
        const KickPhase ph1 = m.after(ph0, v1s[i]);
        const Vec2 p2 = ph1.self_pos + ph1.self_vel;
        for (const Vec2& q : grid) {
          const Vec2 v2 = p2 + q - ph1.ball_pos;
          double s2 = 0;
          if (!m.reachable(ph1, v2, &s2)) continue;
          const KickPhase ph2 = m.after(ph1, v2);
          const FinalKick f = final_kick(m, ph2, target, want);
          if (!f.ok) continue;
          const Candidate c{3, f.speed, std::min({slack1[i], s2, f.slack}), v1s[i], f.vel, ph2.ball_pos};
          if (better(c, best, want, tol)) {
            if (detail::opponent_clearance(ws, p2 + q, opt.opponent_reach) < 0.0) continue;
            best = c;
          }
        }
      }
    }
  }

  if (best.kicks == 0) return plan;
  plan.reaches_speed = best.speed >= want - tol;
  if (!plan.reaches_speed && !opt.allow_reduced_speed) return plan;
  plan.ok = true;
  plan.kicks = best.kicks;
  plan.next_ball_vel = best.first_vel;
  plan.final_ball_vel = best.final_vel;
  plan.final_ball_pos = best.final_pos;
  plan.min_slack = best.slack;
  plan.kick = m.kick_for(ph0, best.first_vel - ph0.ball_vel);
  return plan;
}

KickPlan smart_kick(const WorldState& ws, Vec2 target, double first_speed, const SmartKickOptions& opt,
                    CommandSet& cmd) {
  KickPlan plan = plan_smart_kick(ws, target, first_speed, opt);
  if (plan.ok) cmd.body = plan.kick;
  return plan;
}

}  // namespace fullback::skills

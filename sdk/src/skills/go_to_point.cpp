#include <fullback/sdk/skills/go_to_point.h>

#include <algorithm>
#include <cmath>

#include <fullback/sdk/geom/angle.h>
#include <fullback/sdk/skills/context.h>
#include <fullback/sdk/skills/physics.h>
#include <fullback/sdk/skills/turn_to.h>

namespace fullback::skills {

double dash_power_to_reach(const WorldState& ws, Vec2 target, double dash_dir, double max_power) {
  const ServerParams& sp = server_params(ws);
  const PlayerType& type = self_type(ws);
  const double dir = round_dash_dir(sp, dash_dir);
  const Vec2 u = Vec2::polar(1.0, ws.self.body + dir);
  const double along = (target - (ws.self.pos + ws.self.vel)).dot(u);
  const double per_power = ws.self.effort * dash_dir_rate(sp, dir) * type.dash_power_rate;
  if (along <= 0.0 || per_power <= 0.0) return 0.0;
  return std::clamp(along / per_power, 0.0, std::min(max_power, sp.max_dash_power));
}

GoToResult go_to_point(const WorldState& ws, Vec2 target, const GoToPointOptions& opt, CommandSet& cmd) {
  if (!usable(ws)) return GoToResult::Arrived;
  const ServerParams& sp = server_params(ws);
  const PlayerType& type = self_type(ws);
  const SelfInfo& me = ws.self;

  const Vec2 stop = inertia_final_point(me.pos, me.vel, type.player_decay);
  if (stop.dist(target) <= opt.dist_tolerance) return GoToResult::Arrived;

  const Vec2 next = me.pos + me.vel;
  const Vec2 d = target - next;
  const double dist = d.length();
  const double err = normalize_deg(d.dir_deg() - me.body);
  // A body error is harmless while the lateral miss stays inside the distance tolerance.
  const double tol_angle =
      std::max(opt.min_angle_tolerance, dist > opt.dist_tolerance ? std::asin(opt.dist_tolerance / dist) * kRad2Deg : 90.0);

  double dash_dir;
  if (std::fabs(err) <= tol_angle) {
    dash_dir = 0.0;
  } else if (dist <= opt.back_dash_dist && std::fabs(err) >= 180.0 - tol_angle) {
    dash_dir = 180.0;
  } else if (dist <= opt.omni_dash_dist) {
    dash_dir = err;
  } else {
    turn_to_angle(ws, d.dir_deg(), cmd);
    return GoToResult::Turn;
  }

  double power = dash_power_to_reach(ws, target, dash_dir, opt.max_dash_power);
  if (opt.save_stamina) power = stamina_safe_dash_power(sp, type, power, me.stamina, me.recovery);
  if (power <= 0.0) {  // the inertia alone carries us there; keep facing the target
    turn_to_angle(ws, d.dir_deg(), cmd);
    return GoToResult::Turn;
  }
  cmd.body = Dash{power, round_dash_dir(sp, dash_dir)};
  return GoToResult::Dash;
}

}  // namespace fullback::skills

#include <fullback/sdk/skills/turn_to.h>

#include <fullback/sdk/geom/angle.h>
#include <fullback/sdk/skills/context.h>
#include <fullback/sdk/skills/physics.h>

namespace fullback::skills {

double turn_to_angle(const WorldState& ws, double angle_deg, CommandSet& cmd) {
  if (!usable(ws)) return 0.0;
  const ServerParams& sp = server_params(ws);
  const PlayerType& type = self_type(ws);
  const double speed = ws.self.vel.length();
  const double moment = turn_moment_for_angle(sp, type, normalize_deg(angle_deg - ws.self.body), speed);
  cmd.body = Turn{moment};
  return turn_angle_for_moment(sp, type, moment, speed);
}

double turn_to_point(const WorldState& ws, Vec2 point, CommandSet& cmd) {
  if (!usable(ws)) return 0.0;
  const Vec2 next = ws.self.pos + ws.self.vel;
  return turn_to_angle(ws, (point - next).dir_deg(), cmd);
}

}  // namespace fullback::skills

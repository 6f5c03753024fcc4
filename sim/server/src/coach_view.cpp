#include <fullback/sim/server/coach_view.h>

#include <cmath>

namespace fullback::sim::server {

void write_global_view(TextBuffer& out, std::string_view head, const MatchState& st, const GameParams& gp,
                       const TeamNames& names, bool look) {
  const auto& sp = gp.server;
  out.put('(').put(head).put(' ').put_int(st.time).put(" ((g r) 52.5 0) ((g l) -52.5 0) ((b) ");
  out.put_num(st.ball.pos.x).put(' ').put_num(st.ball.pos.y).put(' ');
  out.put_num(st.ball.vel.x).put(' ').put_num(st.ball.vel.y).put(')');
  for (const Player& p : st.players) {
    if (!p.enabled) continue;
    out.put(" ((p \"").put(names.of(p.side)).put("\" ").put_int(p.unum);
    if (p.goalie) out.put(" goalie");
    out.put(") ").put_num(p.pos.x).put(' ').put_num(p.pos.y).put(' ').put_num(p.vel.x).put(' ').put_num(p.vel.y);
    out.put(' ').put_int(std::lrint(p.body)).put(' ').put_int(std::lrint(p.neck));
    if (!look && p.arm_pointing(sp.point_to_duration)) {
      const Vec2 rel = p.arm_target - p.pos;
      out.put(' ').put_int(std::lrint(rel.dir_deg()));
    }
    if (p.tackling()) out.put(" t");
    else if (!look && p.kick_cycles > 0) out.put(" k");
    else if (!look && p.foul_cycles > 0) out.put(" f");
    if (!look) {
      if (p.card == Card::Red) out.put(" r");
      else if (p.card == Card::Yellow) out.put(" y");
    }
    out.put(')');
  }
  out.put(')');
}

std::string_view ball_position_name(const MatchState& st, const GameParams& gp) {
  const auto& sp = gp.server;
  const Vec2 b = st.ball.pos;
  const double half_goal = sp.goal_width / 2.0 + 0.06;
  if (std::fabs(b.y) < half_goal && std::fabs(b.x) > 52.5 + sp.ball_size && std::fabs(b.x) < 52.5 + 2.44 + sp.ball_size)
    return b.x > 0 ? "goal_l" : "goal_r";
  if (std::fabs(b.x) > 52.5 + sp.ball_size || std::fabs(b.y) > 34.0 + sp.ball_size) return "out_of_field";
  return "in_field";
}

}  // namespace fullback::sim::server

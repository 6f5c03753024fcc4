#include "scripted_match.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <fullback/sdk/geom/angle.h>
#include <fullback/sim/player_commands.h>

namespace fullback::sim::test {
namespace {
// Own-half shape in the team's own frame (x < 0).
constexpr double kShape[11][2] = {{-50, 0},  {-35, -20}, {-37, -7}, {-37, 7}, {-35, 20}, {-20, -20},
                                  {-22, -7}, {-22, 7},   {-20, 20}, {-5, -10}, {-8, 10}};
}  // namespace

Simulator make_scripted_match(std::uint64_t seed, bool with_types, int half_time_s) {
  GameParams gp;
  gp.server.penalty_shoot_outs = false;
  gp.server.half_time = half_time_s;
  if (with_types) generate_player_types(gp, seed);
  Simulator sim(gp, SimulatorOptions{seed, true});
  for (const Side side : {Side::Left, Side::Right}) {
    for (int unum = 1; unum <= 11; ++unum) {
      sim.add_player(side, unum, unum == 1);
      const double s = side_sign(side);
      sim.apply_body(side, unum, Move{kShape[unum - 1][0], kShape[unum - 1][1] * s});
    }
  }
  sim.step();  // before_kick_off: the moves are committed
  sim.kick_off();
  return sim;
}

void command_scripted_players(Simulator& sim, bool everyone_chases) {
  const MatchState& s = sim.state();
  const GameParams& gp = sim.params();
  std::array<int, 2> chaser{-1, -1};
  for (int i = 0; i < kPlayerSlots; ++i) {
    const Player& p = s.players[i];
    if (!p.enabled || p.goalie) continue;
    int& c = chaser[p.side == Side::Left ? 0 : 1];
    if (c < 0 || p.pos.dist2(s.ball.pos) < s.players[c].pos.dist2(s.ball.pos)) c = i;
  }
  for (int i = 0; i < kPlayerSlots; ++i) {
    const Player& p = s.players[i];
    if (!p.enabled) continue;
    const double sign = side_sign(p.side);
    const Vec2 to_ball = s.ball.pos - p.pos;
    const double kickable = gp.type(p.type).kickable_area(gp.server.ball_size);
    CommandSet c;
    if (to_ball.length() <= kickable) {
      const Vec2 goal{52.5 * sign, 0.0};
      const double dir = normalize_deg((goal - s.ball.pos).dir_deg() - p.body + ((s.time + i) % 7 - 3) * 5.0);
      c.body = Kick{60.0 + (i % 4) * 10.0, dir};
    } else {
      Vec2 target = s.ball.pos;
      if (p.goalie) {
        target = {-48.0 * sign, std::clamp(s.ball.pos.y * 0.2, -6.0, 6.0)};
      } else if (!everyone_chases && i != chaser[0] && i != chaser[1]) {
        const double* home = kShape[p.unum - 1];
        target = {home[0] * sign + s.ball.pos.x * 0.5, home[1] * sign * 0.8 + s.ball.pos.y * 0.3};
      }
      const Vec2 d = target - p.pos;
      const double diff = normalize_deg(d.dir_deg() - p.body);
      if (d.length() < 0.5) {
        c.body = Turn{diff};
      } else if (std::fabs(diff) > 25.0) {
        c.body = Turn{diff};
      } else {
        c.body = Dash{p.stamina > 3000 ? 100.0 : 40.0, 0.0};
      }
    }
    if ((s.time + i) % 3 == 0) c.turn_neck = TurnNeck{((s.time * 7 + i * 13) % 120) - 60.0 - p.neck};
    sim.apply(p.side, p.unum, c);
  }
}

void keep_playing(Simulator& sim) {
  if (sim.state().play_mode == PlayMode::BeforeKickOff) sim.kick_off();
}

}  // namespace fullback::sim::test

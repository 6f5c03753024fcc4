#include <fullback/kick_chain/scene.h>

#include <algorithm>
#include <cmath>

#include <fullback/kick_chain/reach_model.h>
#include <fullback/sdk/skills/physics.h>

namespace fullback::kick_chain {
namespace {

int type_index(const GameParams& gp, int type_id) { return (type_id >= 0 && type_id < gp.type_count) ? type_id : 0; }

void fill_type(const GameParams& gp, int t, Scene& sc) {
  const ServerParams& sp = gp.server;
  const PlayerType& type = gp.types[static_cast<std::size_t>(t)];
  const Vec2 accel = skills::dash_accel(sp, type, 0.0, sp.max_dash_power, 0.0, type.effort_max);
  auto& r = sc.reach[static_cast<std::size_t>(t)];
  Vec2 pos, vel;
  r[0] = 0.0;
  for (int k = 1; k <= kMaxSteps; ++k) {
    vel = skills::player_velocity_after_accel(sp, type, vel, accel);
    pos += vel;
    vel *= type.player_decay;
    r[static_cast<std::size_t>(k)] = pos.x;
  }
  sc.kickable[static_cast<std::size_t>(t)] = type.kickable_area(sp.ball_size);
  sc.catch_dist[static_cast<std::size_t>(t)] = skills::reliable_catch_dist(sp, type);
  sc.dash_speed[static_cast<std::size_t>(t)] = type.real_speed_max(sp.max_dash_power, sp.player_accel_max);
}

}  // namespace

double offside_line(const Scene& sc, const PredictState& s) {
  double first = -100.0, second = -100.0;
  for (int i = 0; i < sc.opp_count; ++i) {
    const double x = s.opps[static_cast<std::size_t>(i)].x;
    if (x > first) { second = first; first = x; }
    else if (x > second) second = x;
  }
  return std::max({second, s.ball.x, 0.0});
}

bool build_scene(const WorldView& w, const ChainConfig& cfg, Scene& sc, PredictState& root) {
  const WorldState& ws = w.state();
  if (!ws.valid || ws.params == nullptr) return false;
  const GameParams& gp = *ws.params;
  const ServerParams& sp = gp.server;
  sc = Scene{};
  root = PredictState{};
  sc.world = &ws;
  sc.ball_decay = sp.ball_decay;
  sc.ball_speed_max = sp.ball_speed_max;
  sc.goal_half_width = sp.goal_width * 0.5;
  sc.type_count = std::clamp(gp.type_count, 1, kMaxSceneTypes);
  std::array<bool, kMaxSceneTypes> used{};

  const auto add_mate = [&](int unum, int type, Vec2 pos, bool usable) {
    const auto i = static_cast<std::size_t>(sc.mate_count++);
    sc.mate_unum[i] = unum;
    sc.mate_type[i] = type;
    sc.mate_usable[i] = usable;
    root.mates[i] = pos;
    used[static_cast<std::size_t>(type)] = true;
  };
  add_mate(ws.self.unum, type_index(gp, ws.self.type_id), ws.self.pos, true);
  for (const PlayerInfo& p : w.teammates()) {
    if (sc.mate_count >= kMaxMates) break;
    if (p.pos_count >= kNeverSeen || p.unum <= 0) continue;
    const bool passable = p.pos_count <= cfg.mate_max_pos_count && (cfg.pass_to_goalie || !p.goalie);
    add_mate(p.unum, type_index(gp, p.type_id), p.pos, passable);
  }
  const auto add_opp = [&](const PlayerInfo& p) {
    if (sc.opp_count >= kMaxOpps || p.pos_count >= kNeverSeen) return;
    const auto i = static_cast<std::size_t>(sc.opp_count++);
    const int t = type_index(gp, p.type_id);
    sc.opp_type[i] = t;
    sc.opp_goalie[i] = p.goalie;
    sc.opp_pos_count[i] = p.pos_count;
    sc.opp_stale_bonus[i] = std::min(p.pos_count, cfg.opponent_stale_cap) * cfg.opponent_reach_per_count;
    root.opps[i] = p.pos;
    used[static_cast<std::size_t>(t)] = true;
  };
  for (const PlayerInfo& p : w.opponents()) add_opp(p);
  for (const PlayerInfo& p : w.unknown_players()) add_opp(p);  // unknown: assume the worse
  for (int t = 0; t < sc.type_count; ++t)
    if (used[static_cast<std::size_t>(t)]) fill_type(gp, t, sc);

  const PlayerType& self_type = gp.type(ws.self.type_id);
  sc.root_ball = ws.ball.pos;
  sc.root_ball_vel = ws.ball.vel_count < kNeverSeen ? ws.ball.vel : Vec2{};
  const Vec2 rel = skills::to_body_frame(ws.ball.pos, ws.self.pos, ws.self.body);
  sc.root_max_accel = skills::max_kick_accel(sp, skills::kick_power_rate(sp, self_type, rel));

  root.ball = ws.ball.pos;
  root.holder = 0;
  root.time = 0;
  root.offside_x = offside_line(sc, root);
  return true;
}

void apply_action(const Scene& sc, const ChainConfig& cfg, const PredictState& s, const ChainAction& a, PredictState& out) {
  out = s;
  out.time = s.time + a.steps;
  out.holder = a.to;
  out.ball = a.target;
  if (a.kind != ActionKind::Shoot) out.mates[static_cast<std::size_t>(a.to)] = a.target;
  // The opponents nearest the ball's new place run at it for the elapsed cycles, the others
  // shift towards it; all stop at their reach: the action was judged to beat them, so they
  // arrive as pressure, not with the ball.
  std::array<double, kMaxOpps> dist{};
  for (int i = 0; i < sc.opp_count; ++i) dist[static_cast<std::size_t>(i)] = fast_dist(s.opps[static_cast<std::size_t>(i)], out.ball);
  const int budget = std::clamp(a.steps - cfg.opponent_turn_steps, 0, kMaxSteps);
  for (int i = 0; i < sc.opp_count; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const int t = sc.opp_type[ui];
    const double d = dist[ui];
    const double stop = sc.kickable[static_cast<std::size_t>(t)] + cfg.opponent_dist_bonus + 0.1;
    if (d <= stop) continue;
    int nearer = 0;
    for (int j = 0; j < sc.opp_count && nearer < cfg.opponent_chasers; ++j)
      if (dist[static_cast<std::size_t>(j)] < d || (dist[static_cast<std::size_t>(j)] == d && j < i)) ++nearer;
    const double share = nearer < cfg.opponent_chasers ? cfg.opponent_chase : cfg.opponent_shift;
    const double run = sc.reach[static_cast<std::size_t>(t)][static_cast<std::size_t>(budget)] * share;
    const Vec2 q = s.opps[ui];
    out.opps[ui] = q + (out.ball - q) * (std::min(run, d - stop) / d);
  }
  out.offside_x = offside_line(sc, out);
}

}  // namespace fullback::kick_chain

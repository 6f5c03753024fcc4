#include <fullback/sim/kick_prediction.h>

#include <algorithm>
#include <cmath>

#include <fullback/sdk/geom/angle.h>

namespace fullback::sim {

int earliest_reach(const Simulator& sim, const Player& p, const Vec2* target, int cycles) {
  const GameParams& gp = sim.params();
  const auto& sp = gp.server;
  const PlayerType& t = gp.type(p.type);
  const double kickable = t.kickable_area(sp.ball_size);
  const double accel = std::min(sp.max_dash_power * t.dash_power_rate * p.effort, sp.player_accel_max);
  for (int c = 1; c <= cycles; ++c) {
    // Where the player drifts with no command, and what is left to cover from there.
    Vec2 pos = p.pos;
    Vec2 vel = p.vel;
    const Vec2 goal = target[c];
    const double dist0 = goal.dist(pos);
    if (dist0 <= kickable) return c;  // already there (the ball comes to the player)
    // Turns needed to face the target (tolerance: the kickable radius seen from the target).
    double diff = std::fabs(normalize_deg((goal - pos).dir_deg() - p.body));
    const double tolerance = std::asin(std::min(1.0, kickable / std::max(dist0, kickable))) * kRad2Deg;
    int step = 0;
    while (diff > tolerance && step < c) {
      diff -= sp.maxmoment / (1.0 + t.inertia_moment * vel.length());
      pos += vel;
      vel *= t.player_decay;
      ++step;
    }
    if (diff > tolerance) continue;
    // Full-power dashes along the line to the target.
    const Vec2 dir = (goal - pos).normalized();
    double speed = vel.dot(dir);
    double covered = 0.0;
    for (; step < c; ++step) {
      speed = std::min(speed + accel, t.player_speed_max);
      covered += speed;
      speed *= t.player_decay;
    }
    if (goal.dist(pos) - covered <= kickable) return c;
  }
  return -1;
}

KickPrediction predict_kick(const Simulator& sim, Side side, int unum, const Kick& kick, int cycles,
                            bool exclude_kicker) {
  KickPrediction out;
  out.reach_cycle.fill(-1);
  cycles = std::clamp(cycles, 0, kMaxPredictionCycles);
  Simulator copy = sim;  // cheap: plain state + shared parameters
  copy.clear_messages();
  out.ball[0] = copy.state().ball.pos;
  out.kick = copy.apply_body(side, unum, kick);
  for (int c = 1; c <= cycles; ++c) {
    copy.step();
    copy.clear_messages();
    out.ball[c] = copy.state().ball.pos;
  }
  out.cycles = cycles;
  out.final_ball = out.ball[cycles];
  out.final_mode = copy.state().play_mode;
  const int kicker = player_index(side, unum);
  for (int i = 0; i < kPlayerSlots; ++i) {
    const Player& p = sim.state().players[i];
    if (!p.enabled || (exclude_kicker && i == kicker)) continue;
    const int c = earliest_reach(sim, p, out.ball.data(), cycles);
    out.reach_cycle[i] = c;
    if (c >= 0 && (out.first_cycle < 0 || c < out.first_cycle)) {
      out.first_cycle = c;
      out.first_player = i;
    }
  }
  return out;
}

}  // namespace fullback::sim

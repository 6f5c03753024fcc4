#pragma once
// Private helpers shared by the kicking skills (smart_kick, hold_ball, dribble): one-step
// kick feasibility and the grid of safe ball positions around the kicker.
#include <array>
#include <cmath>

#include <fullback/sdk/commands.h>
#include <fullback/sdk/geom/angle.h>
#include <fullback/sdk/params.h>
#include <fullback/sdk/skills/context.h>
#include <fullback/sdk/skills/physics.h>
#include <fullback/sdk/world_state.h>

namespace fullback::skills::detail {

/// Kicker and ball at one cycle of a kick sequence (the kicker only drifts while kicking).
struct KickPhase {
  Vec2 self_pos, self_vel, ball_pos, ball_vel;
};

struct KickModel {
  const ServerParams& sp;
  const PlayerType& type;
  double body;

  /// Centre distance below which ball and kicker collide at the end of a step.
  double collide_dist() const { return type.player_size + sp.ball_size; }

  double max_accel(const KickPhase& ph) const {
    return max_kick_accel(sp, kick_power_rate(sp, type, to_body_frame(ph.ball_pos, ph.self_pos, body)));
  }
  /// The phase one step after the ball got velocity vel.
  KickPhase after(const KickPhase& ph, Vec2 vel) const {
    return {ph.self_pos + ph.self_vel, ph.self_vel * type.player_decay, ph.ball_pos + vel, vel * sp.ball_decay};
  }
  bool collides(const KickPhase& ph, Vec2 vel, double margin = 0.02) const {
    return (ph.ball_pos + vel).dist(ph.self_pos + ph.self_vel) < collide_dist() + margin;
  }
  /// Can one kick give the ball velocity vel? slack: unused share of the kick's reach (0..1).
  bool reachable(const KickPhase& ph, Vec2 vel, double* slack = nullptr) const {
    if (vel.length() > sp.ball_speed_max + 1e-9) return false;
    const double a = max_accel(ph);
    if (a <= 0.0) return false;
    const double need = (vel - ph.ball_vel).length();
    if (need > a + 1e-9) return false;
    if (slack) *slack = (a - need) / a;
    return true;
  }
  /// The kick command that adds accel (global) to the ball in phase ph.
  Kick kick_for(const KickPhase& ph, Vec2 accel) const {
    const double rate = kick_power_rate(sp, type, to_body_frame(ph.ball_pos, ph.self_pos, body));
    const double power = rate > 0.0 ? std::fmin(accel.length() / rate, sp.maxpower) : 0.0;
    return Kick{power, accel.length() > 0.0 ? normalize_deg(accel.dir_deg() - body) : 0.0};
  }
};

inline constexpr int kRingCount = 4;
inline constexpr int kRingAngles = 24;
inline constexpr int kGridSize = kRingCount * kRingAngles;

/// Ball positions relative to the kicker (global frame offsets) that are clear of its body and
/// well inside its kickable area: kRingCount rings of kRingAngles points.
inline std::array<Vec2, kGridSize> safe_ball_grid(const ServerParams& sp, const PlayerType& type, double margin) {
  std::array<Vec2, kGridSize> g{};
  const double r_min = type.player_size + sp.ball_size + margin;
  const double r_max = std::fmax(r_min, type.kickable_area(sp.ball_size) - margin);
  for (int r = 0; r < kRingCount; ++r) {
    const double radius = r_min + (r_max - r_min) * r / (kRingCount - 1);
    for (int a = 0; a < kRingAngles; ++a)
      g[r * kRingAngles + a] = Vec2::polar(radius, -180.0 + 360.0 * a / kRingAngles);
  }
  return g;
}

/// Smallest clearance (centre distance minus the opponent's reach) from point to the opponents
/// (and players of unknown side) seen recently, each advanced by one step of its velocity;
/// 1e9 when there are none.
inline double opponent_clearance(const WorldState& ws, Vec2 point, double extra_reach, int max_pos_count = 5) {
  double best = 1e9;
  for (int i = 0, n = known_players(ws); i < n; ++i) {
    const PlayerInfo& p = ws.players[i];
    if (p.side == ws.self.side || p.pos_count > max_pos_count) continue;  // unknown side: a threat
    const PlayerType& t = ws.params->type(p.type_id);
    const Vec2 next = p.pos + (p.vel_count < kNeverSeen ? p.vel : Vec2{});
    best = std::fmin(best, point.dist(next) - t.kickable_area(ws.params->server.ball_size) - extra_reach);
  }
  return best;
}

}  // namespace fullback::skills::detail

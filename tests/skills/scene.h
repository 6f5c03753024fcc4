#pragma once
// Test-side helpers: a WorldState with default parameters, and a noise-free one-player stepper
// written from docs/physics.md (§3, §4, §5.1, §7, §10) independently of the skills' own helpers.
#include <cmath>
#include <variant>

#include <fullback/sdk/world_state.h>

namespace fullback::skills::test {

/// Owns the parameters its WorldState points to (so it is neither copyable nor movable).
struct Scene {
  GameParams gp;
  WorldState ws;

  Scene() {
    ws.valid = true;
    ws.params = &gp;
    ws.play_mode = PlayMode::PlayOn;
    ws.self.side = Side::Left;
    ws.self.unum = 7;
    ws.self.pos_count = ws.self.vel_count = ws.self.body_count = 0;
    ws.ball.pos_count = ws.ball.vel_count = 0;
  }
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  Scene& self(Vec2 pos, double body = 0.0, Vec2 vel = {}) {
    ws.self.pos = pos;
    ws.self.body = body;
    ws.self.vel = vel;
    return *this;
  }
  Scene& ball(Vec2 pos, Vec2 vel = {}) {
    ws.ball.pos = pos;
    ws.ball.vel = vel;
    return *this;
  }
  /// Adds a player seen this cycle; returns its index in ws.players.
  int add(Side side, Vec2 pos, double body = 0.0, Vec2 vel = {}, int unum = 0) {
    PlayerInfo& p = ws.players[ws.player_count];
    p = PlayerInfo{};
    p.side = side;
    p.unum = unum;
    p.type_id = 0;
    p.pos = pos;
    p.vel = vel;
    p.body = body;
    p.pos_count = p.vel_count = p.body_count = 0;
    return ws.player_count++;
  }
  int teammate(Vec2 pos, double body = 0.0, Vec2 vel = {}) { return add(ws.self.side, pos, body, vel); }
  int opponent(Vec2 pos, double body = 0.0, Vec2 vel = {}) { return add(opposite(ws.self.side), pos, body, vel); }
};

// ---- reference stepper ---------------------------------------------------------------------

struct RefPlayer {
  Vec2 pos, vel;
  double body = 0;
  double effort = 1;
};
struct RefBall {
  Vec2 pos, vel;
};
struct RefResult {
  bool kicked = false;      ///< a kick touched the ball
  bool collided = false;    ///< ball and player overlapped at the end of the step
};

inline Vec2 ref_clip(Vec2 v, double m) {
  const double l = std::hypot(v.x, v.y);
  return l > m ? v * (m / l) : v;
}

inline double ref_norm_deg(double d) {
  while (d >= 180.0) d -= 360.0;
  while (d < -180.0) d += 360.0;
  return d;
}

/// Executes one body command at the current positions and then one simulation step.
inline RefResult ref_step(const ServerParams& sp, const PlayerType& t, RefPlayer& p, RefBall& b,
                          const BodyCommand& cmd) {
  RefResult res;
  Vec2 pacc, bacc;
  if (const Kick* k = std::get_if<Kick>(&cmd)) {
    const Vec2 rel = b.pos - p.pos;
    const double dist = std::hypot(rel.x, rel.y);
    if (dist <= t.player_size + sp.ball_size + t.kickable_margin) {
      const double power = std::fmax(sp.minpower, std::fmin(sp.maxpower, k->power));
      const double dir = std::fmax(sp.minmoment, std::fmin(sp.maxmoment, k->dir));
      const double dir_diff = std::fabs(ref_norm_deg(std::atan2(rel.y, rel.x) * 180.0 / M_PI - p.body));
      const double dist_ball = dist - t.player_size - sp.ball_size;
      const double eff = power * t.kick_power_rate *
                         (1.0 - 0.25 * dir_diff / 180.0 - 0.25 * dist_ball / t.kickable_margin);
      bacc = Vec2::polar(eff, p.body + dir);
      res.kicked = true;
    }
  } else if (const Dash* d = std::get_if<Dash>(&cmd)) {
    const double power = std::fmax(sp.min_dash_power, std::fmin(sp.max_dash_power, d->power));
    const double dir = std::rint(std::fmax(sp.min_dash_angle, std::fmin(sp.max_dash_angle, d->dir)));
    const double a = std::fabs(dir);
    const double r = a > 90.0 ? sp.back_dash_rate - (sp.back_dash_rate - sp.side_dash_rate) * (1.0 - (a - 90.0) / 90.0)
                              : sp.side_dash_rate + (1.0 - sp.side_dash_rate) * (1.0 - a / 90.0);
    pacc = Vec2::polar(std::fabs(p.effort * power * r * t.dash_power_rate), p.body + dir);
  } else if (const Turn* tu = std::get_if<Turn>(&cmd)) {
    const double m = std::fmax(sp.minmoment, std::fmin(sp.maxmoment, tu->moment));
    p.body = ref_norm_deg(p.body + m / (1.0 + t.inertia_moment * std::hypot(p.vel.x, p.vel.y)));
  }
  // ball
  if (bacc.x != 0.0 || bacc.y != 0.0) b.vel = ref_clip(b.vel + ref_clip(bacc, sp.ball_accel_max), sp.ball_speed_max);
  b.pos += b.vel;
  b.vel *= sp.ball_decay;
  // player
  if (pacc.x != 0.0 || pacc.y != 0.0) p.vel = ref_clip(p.vel + ref_clip(pacc, sp.player_accel_max), t.player_speed_max);
  p.pos += p.vel;
  p.vel *= t.player_decay;
  res.collided = std::hypot(b.pos.x - p.pos.x, b.pos.y - p.pos.y) < t.player_size + sp.ball_size;
  return res;
}

/// Copies the reference state back into the scene's self and ball.
inline void sync(Scene& s, const RefPlayer& p, const RefBall& b) {
  s.ws.self.pos = p.pos;
  s.ws.self.vel = p.vel;
  s.ws.self.body = p.body;
  s.ws.ball.pos = b.pos;
  s.ws.ball.vel = b.vel;
  s.ws.time += 1;
}

inline RefPlayer ref_self(const Scene& s) { return {s.ws.self.pos, s.ws.self.vel, s.ws.self.body, s.ws.self.effort}; }
inline RefBall ref_ball(const Scene& s) { return {s.ws.ball.pos, s.ws.ball.vel}; }

}  // namespace fullback::skills::test

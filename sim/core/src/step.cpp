#include <fullback/sim/step.h>

#include <algorithm>
#include <array>
#include <cmath>

#include <fullback/sim/field.h>
#include <fullback/sim/referee.h>

#include "motion.h"
#include "play_mode_rules.h"

namespace fullback::sim {
namespace {

using detail::polar_rad;

// Per-leg dash effect at the start of the step (docs/physics.md §4, incl. the v19 quirks).
void apply_dash_effect(SimContext& ctx, Player& p) {
  if (!p.leg_l.dash && !p.leg_r.dash) return;
  ++p.counts.dash;
  const auto& sp = ctx.sp();
  const auto& t = ctx.type_of(p);
  const double lp = p.leg_l.dash ? p.leg_l.power : 0.0;
  const double rp = p.leg_r.dash ? p.leg_r.power : 0.0;
  double lc = lp < 0.0 ? -lp : lp * 0.5;
  double rc = rp < 0.0 ? -rp : rp * 0.5;
  double consumed = lc + rc;
  if (consumed < 1.0e-5) return;
  consumed = std::min(consumed, p.stamina + t.extra_stamina);
  lc = consumed * lc / (lc + rc);
  rc = consumed * rc / (lc + rc);  // the server divides by the already scaled left share

  const double body = p.body * kDeg2Rad;
  auto leg_accel = [&](const PendingLeg& leg, double share) {
    const double power = std::clamp(leg.power < 0.0 ? -share : share * 2.0, sp.min_dash_power, sp.max_dash_power);
    const double ad = std::fabs(leg.dir);
    double rate = ad > 90.0 ? sp.back_dash_rate - (sp.back_dash_rate - sp.side_dash_rate) * (1.0 - (ad - 90.0) / 90.0)
                            : sp.side_dash_rate + (1.0 - sp.side_dash_rate) * (1.0 - ad / 90.0);
    rate = std::clamp(rate, 0.0, 1.0);
    double mag = std::fabs(p.effort * power * rate * t.dash_power_rate);
    if (p.pos.y < 0.0) {
      mag /= (p.side == Side::Left ? sp.slowness_on_top_for_left_team : sp.slowness_on_top_for_right_team);
    }
    Vec2 a = polar_rad(mag, normalize_rad(body + leg.dir * kDeg2Rad));
    if (power < 0.0) a = -a;
    return a;
  };
  // A leg without a queued dash has power 0 and direction 0.
  const PendingLeg idle{};
  const Vec2 al = leg_accel(p.leg_l.dash ? p.leg_l : idle, lc);
  const Vec2 ar = leg_accel(p.leg_r.dash ? p.leg_r : idle, rc);
  const Vec2 unit = polar_rad(1.0, body);
  const Vec2 vl = p.vel + al;
  const Vec2 vr = p.vel + ar;
  const Vec2 nv = (vl + vr) / 2.0;
  p.accel += nv - p.vel;
  if (p.leg_l.dash) {  // the server tests the left leg twice (docs/physics.md §4 quirk)
    const double omega = (unit.dot(vl) - unit.dot(vr)) / (t.player_size * 2.0);
    const double r = detail::player_rand(ctx, p);
    p.body_next = normalize_rad(body + (1.0 + ctx.rng.uniform(-r, r)) * omega) * kRad2Deg;
  }
  p.stamina = std::max(0.0, p.stamina - consumed);
}

void reset_command_flags(Player& p) {
  if (p.kick_cycles >= 0) --p.kick_cycles;
  if (p.dash_cycles >= 0) --p.dash_cycles;
  if (p.tackle_cycles > 0) --p.tackle_cycles;
  if (p.foul_cycles > 0) --p.foul_cycles;
  if (p.kick_cycles <= 0 && p.tackle_cycles == 0 && p.foul_cycles == 0) p.body_done = false;
  p.neck_done = false;
  p.leg_l = {};
  p.leg_r = {};
}

void update_stamina(SimContext& ctx, Player& p) {
  const auto& sp = ctx.sp();
  const auto& t = ctx.type_of(p);
  if (p.stamina <= sp.recover_dec_thr * sp.stamina_max) {
    if (p.recovery > sp.recover_min) p.recovery -= sp.recover_dec;
    if (p.recovery < sp.recover_min) p.recovery = sp.recover_min;
  }
  if (p.stamina <= sp.effort_dec_thr * sp.stamina_max) {
    if (p.effort > t.effort_min) p.effort -= sp.effort_dec;
    if (p.effort < t.effort_min) p.effort = t.effort_min;
  }
  if (p.stamina >= sp.effort_inc_thr * sp.stamina_max) {
    if (p.effort < t.effort_max) {
      p.effort += sp.effort_inc;
      if (p.effort > t.effort_max) p.effort = t.effort_max;
    }
  }
  double inc = std::min(p.recovery * t.stamina_inc_max, sp.stamina_max - p.stamina);
  if (sp.stamina_capacity >= 0.0 && inc > p.capacity) inc = p.capacity;
  p.stamina += inc;
  if (p.stamina > sp.stamina_max) p.stamina = sp.stamina_max;
  if (sp.stamina_capacity >= 0.0) {
    p.capacity -= inc;
    if (p.capacity < 0.0) p.capacity = 0.0;
  }
}

void update_capacity(SimContext& ctx, Player& p) {
  const int hear_max = ctx.sp().hear_max;
  p.hear_capacity_our = std::min(p.hear_capacity_our + ctx.sp().hear_inc, hear_max);
  p.hear_capacity_opp = std::min(p.hear_capacity_opp + ctx.sp().hear_inc, hear_max);
  if (p.catch_ban > 0) --p.catch_ban;
}

// Object update order: a fresh random permutation per step (index kPlayerSlots = the ball).
using Order = std::array<int, kPlayerSlots + 1>;
void shuffle_order(SimContext& ctx, Order& order) {
  for (int i = 0; i <= kPlayerSlots; ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), ctx.rng.engine());
}

void turn_objects(SimContext& ctx) {
  // Only players turn: commit angles, stop. The ball keeps its velocity and acceleration.
  for (Player& p : ctx.state.players) {
    p.body = p.body_next;
    p.neck = p.neck_next;
    p.vel = {};
    p.accel = {};
  }
}

void move_objects(SimContext& ctx) {
  Order order;
  shuffle_order(ctx, order);
  auto& s = ctx.state;
  const detail::MotionModel bm = detail::ball_model(ctx);
  for (int idx : order) {
    if (idx == kPlayerSlots) {
      detail::move_object(ctx, s.ball.pos, s.ball.vel, s.ball.accel, bm);
      continue;
    }
    Player& p = s.players[idx];
    if (!p.enabled) continue;
    const detail::MotionModel pm = detail::player_model(ctx, p);
    p.body = p.body_next;
    p.neck = p.neck_next;
    if (detail::move_object(ctx, p.pos, p.vel, p.accel, pm)) p.collided_post = true;
  }
  resolve_collisions(ctx);
  if (s.ball_holder != kNoPlayer) {
    const Player& g = s.players[s.ball_holder];
    s.ball.pos = g.pos + Vec2::polar(ctx.type_of(g).player_size + ctx.sp().ball_size, g.body);
  }
}

}  // namespace

namespace {

// One pass of rcssserver's collision handling: every overlap found moves both objects apart;
// each object ends at the mean of the places its overlaps moved it to.
class CollisionPass {
 public:
  static constexpr int kBall = kPlayerSlots;

  explicit CollisionPass(SimContext& ctx) : ctx_(ctx), s_(ctx.state), ball_size_(ctx.sp().ball_size) {
    for (int i = 0; i < kPlayerSlots; ++i) size_[i] = ctx.type_of(s_.players[i]).player_size;
  }

  /// One round over the ball and all player pairs; true when anything overlapped.
  bool round() {
    sum_.fill({});
    count_.fill(0);
    const bool ball = ball_contacts();
    const bool players = player_contacts();
    for (int o = 0; o <= kBall; ++o) {
      if (count_[o] > 0) pos_of(o) = sum_[o] / static_cast<double>(count_[o]);
    }
    return ball || players;
  }

  /// Objects that collided bounce back at a tenth of their speed.
  void bounce() {
    if (collided_[kBall]) s_.ball.vel *= -0.1;
    for (int i = 0; i < kPlayerSlots; ++i) {
      if (collided_[i]) s_.players[i].vel *= -0.1;
    }
  }

 private:
  void collide(int obj, Vec2 at) {
    sum_[obj] += at;
    ++count_[obj];
    collided_[obj] = true;
  }
  Vec2& pos_of(int obj) { return obj == kBall ? s_.ball.pos : s_.players[obj].pos; }

  void separate(int a, int b, double sa, double sb) {
    const Vec2 pa = pos_of(a), pb = pos_of(b);
    const Vec2 mid = (pa + pb) / 2.0;
    Vec2 ma = pa - mid, mb = pb - mid;
    const double half = (sa + sb) / 2.0 + field::kEps;
    if (pa == pb || (detail::len(ma) < field::kEps && detail::len(mb) < field::kEps)) {
      const double ang = ctx_.rng.uniform(-M_PI, M_PI);
      ma = polar_rad(half, ang);
      mb = polar_rad(half, normalize_rad(ang + M_PI));
    } else {
      ma = detail::with_len(ma, half);
      mb = detail::with_len(mb, half);
    }
    Vec2 na = mid + ma, nb = mid + mb;
    const double d2 = (sa + sb) * (sa + sb);
    for (int k = 0; k < 10 && na.dist2(nb) < d2; ++k) {
      ma = detail::with_len(ma, detail::len(ma) * 1.0001);
      mb = detail::with_len(mb, detail::len(mb) * 1.0001);
      na = mid + ma;
      nb = mid + mb;
    }
    collide(a, na);
    collide(b, nb);
  }

  bool ball_contacts() {
    bool any = false;
    for (int i = 0; i < kPlayerSlots; ++i) {
      Player& p = s_.players[i];
      if (!p.enabled || i == s_.ball_holder) continue;
      const double r = ball_size_ + size_[i];
      if (s_.ball.pos.dist2(p.pos) >= r * r) continue;
      any = true;
      p.collided_ball = true;
      p.pending_collisions |= 1;
      if (ctx_.referee) referee::on_ball_touched(ctx_, i);
      if (s_.play_mode == PlayMode::PlayOn) {
        separate(kBall, i, ball_size_, size_[i]);
      } else {
        Vec2 b2p;
        if (s_.ball.pos == p.pos) {
          b2p = polar_rad(r + field::kEps, ctx_.rng.uniform(-M_PI, M_PI));
        } else {
          b2p = detail::with_len((p.pos - s_.ball.pos), r + field::kEps);
        }
        collide(kBall, s_.ball.pos);
        collide(i, s_.ball.pos + b2p);
      }
    }
    return any;
  }

  bool player_contacts() {
    bool any = false;
    for (int i = 0; i < kPlayerSlots - 1; ++i) {
      if (!s_.players[i].enabled) continue;
      for (int j = i + 1; j < kPlayerSlots; ++j) {
        if (!s_.players[j].enabled) continue;
        const double r = size_[i] + size_[j];
        if (s_.players[i].pos.dist2(s_.players[j].pos) < r * r) {
          any = true;
          s_.players[i].collided_player = s_.players[j].collided_player = true;
          s_.players[i].pending_collisions |= 2;
          s_.players[j].pending_collisions |= 2;
          separate(i, j, size_[i], size_[j]);
        }
      }
    }
    return any;
  }

  SimContext& ctx_;
  MatchState& s_;
  double ball_size_;
  std::array<Vec2, kPlayerSlots + 1> sum_{};
  std::array<int, kPlayerSlots + 1> count_{};
  std::array<bool, kPlayerSlots + 1> collided_{};
  std::array<double, kPlayerSlots> size_{};
};

}  // namespace

void resolve_collisions(SimContext& ctx) {
  CollisionPass pass(ctx);
  for (int loops = 10; loops > 0; --loops) {
    if (!pass.round()) break;
  }
  pass.bounce();
}

void recover_all(SimContext& ctx) {
  const auto& sp = ctx.sp();
  for (Player& p : ctx.state.players) {
    if (!p.enabled) continue;
    p.stamina = sp.stamina_max;
    p.recovery = 1.0;
    p.effort = ctx.type_of(p).effort_max;
    p.capacity = sp.stamina_capacity;
    p.hear_capacity_our = sp.hear_max;
    p.hear_capacity_opp = sp.hear_max;
  }
}

void step(SimContext& ctx) {
  auto& s = ctx.state;
  for (Player& p : s.players) {
    // Collision flags shown after this step: those caused since the last step, plus this step's.
    p.collided_ball = (p.pending_collisions & 1) != 0;
    p.collided_player = (p.pending_collisions & 2) != 0;
    p.collided_post = false;
    p.pending_collisions = 0;
  }
  for (Player& p : s.players) {
    apply_dash_effect(ctx, p);
    reset_command_flags(p);
    ++p.arm_timer;
  }

  const PlayMode mode = s.play_mode;
  if (mode == PlayMode::BeforeKickOff) {
    turn_objects(ctx);
    ++s.stoppage_time;
    if (ctx.referee) referee::analyse(ctx);
  } else if (detail::is_stoppage_mode(mode)) {
    s.ball_holder = kNoPlayer;
    move_objects(ctx);
    ++s.stoppage_time;
    if (ctx.referee) referee::analyse(ctx);
    if (mode != s.play_mode) {
      ++s.time;
      s.stoppage_time = 0;
    }
  } else if (mode != PlayMode::TimeOver) {
    move_objects(ctx);
    ++s.time;
    s.stoppage_time = 0;
    if (ctx.referee) referee::analyse(ctx);
  } else {
    ++s.stoppage_time;
  }

  for (Player& p : s.players) {
    if (!p.enabled) continue;
    update_stamina(ctx, p);
    update_capacity(ctx, p);
  }
  for (Player& p : s.players) {
    // Per-step sensor state (server resetState): faults last one cycle unless still counting.
    if (p.kick_cycles <= 0) p.kick_fault = false;
    if (p.tackle_cycles <= 0) p.tackle_fault = false;
    p.pending_collisions = 0;
  }
}

}  // namespace fullback::sim

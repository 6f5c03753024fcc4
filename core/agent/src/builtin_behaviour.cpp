#include <fullback/agent/builtin_behaviour.h>

#include <algorithm>
#include <cmath>
#include <variant>

#include <fullback/agent/home_formation.h>
#include <fullback/sdk/geom/angle.h>

namespace fullback::agent {
namespace {

constexpr Vec2 kTheirGoal{52.5, 0.0};
constexpr Vec2 kOurGoal{-52.5, 0.0};

/// Play modes seen from our side.
enum class Situation { BeforeKickOff, OurSetPlay, TheirSetPlay, PlayOn, Stopped, Over };

/// The set-play family of a mode, ignoring its side; false for everything else.
bool is_set_play(PlayMode m) {
  switch (m) {
    case PlayMode::KickOff_l: case PlayMode::KickOff_r: case PlayMode::KickIn_l: case PlayMode::KickIn_r:
    case PlayMode::FreeKick_l: case PlayMode::FreeKick_r: case PlayMode::CornerKick_l: case PlayMode::CornerKick_r:
    case PlayMode::GoalKick_l: case PlayMode::GoalKick_r: case PlayMode::IndFreeKick_l: case PlayMode::IndFreeKick_r:
    case PlayMode::GoalieCatchBall_l: case PlayMode::GoalieCatchBall_r:
    case PlayMode::PenaltyKick_l: case PlayMode::PenaltyKick_r:
      return true;
    default:
      return false;
  }
}

Situation situation_of(const WorldState& wm) {
  const PlayMode m = wm.play_mode;
  if (m == PlayMode::TimeOver) return Situation::Over;
  if (m == PlayMode::BeforeKickOff || m == PlayMode::Goal_l || m == PlayMode::Goal_r) return Situation::BeforeKickOff;
  if (m == PlayMode::PlayOn || m == PlayMode::DropBall) return Situation::PlayOn;
  if (is_set_play(m)) return play_mode_side(m) == wm.self.side ? Situation::OurSetPlay : Situation::TheirSetPlay;
  return Situation::Stopped;
}

bool is_teammate(const WorldState& wm, const PlayerInfo& p) { return p.side != Side::Neutral && p.side == wm.self.side; }

// Read-only fallbacks for a WorldState without parameters (tests, a model not yet filled).
const PlayerType kDefaultType{};
const ServerParams kDefaultServer{};

const PlayerType& self_type(const WorldState& wm) { return wm.params ? wm.params->type(wm.self.type_id) : kDefaultType; }
const ServerParams& server(const WorldState& wm) { return wm.params ? wm.params->server : kDefaultServer; }

double ball_distance(const WorldState& wm) { return wm.ball.pos.dist(wm.self.pos); }

/// Kickable per the model, or by distance when the ball was just seen.
bool can_kick(const WorldState& wm) {
  if (wm.self.kickable) return true;
  return wm.ball.pos_count <= 1 && ball_distance(wm) < self_type(wm).kickable_area(server(wm).ball_size) - 0.05;
}

/// Where the ball will be after n steps with no one touching it.
Vec2 ball_after(const WorldState& wm, int n) {
  const double decay = server(wm).ball_decay;
  const double f = (1.0 - std::pow(decay, n)) / (1.0 - decay);
  return wm.ball.pos + wm.ball.vel * f;
}

/// A cheap intercept point: the first future ball position we can reach in time.
Vec2 intercept_point(const WorldState& wm) {
  const PlayerType& t = self_type(wm);
  const double speed = std::max(0.5, t.real_speed_max(server(wm).max_dash_power, server(wm).player_accel_max));
  const double reach = t.kickable_area(server(wm).ball_size) * 0.8;
  for (int n = 0; n <= 40; ++n) {
    const Vec2 b = ball_after(wm, n);
    const double d = wm.self.pos.dist(b);
    const double turn_steps = angle_diff_deg((b - wm.self.pos).dir_deg(), wm.self.body) > 20.0 ? 1.0 : 0.0;
    if ((d - reach) / speed + turn_steps <= n) return b;
  }
  return ball_after(wm, 40);
}

/// A turn that points the body at `target` (undoing the speed-dependent inertia).
Turn turn_to(const WorldState& wm, Vec2 target) {
  const double rel = normalize_deg((target - wm.self.pos).dir_deg() - wm.self.body);
  const double speed = wm.self.vel.length();
  return Turn{std::clamp(rel * (1.0 + self_type(wm).inertia_moment * speed), -180.0, 180.0)};
}

/// Dash power that keeps a little stamina in reserve; `urgent` spends more of it.
double dash_power(const WorldState& wm, bool urgent) {
  const double st = wm.self.stamina;
  const double inc = self_type(wm).stamina_inc_max;
  if (st > 5000.0) return 100.0;
  if (st > 3000.0) return urgent ? 100.0 : 70.0;
  if (st > 1500.0) return urgent ? 70.0 : inc;
  return inc * 0.8;  // recover: below stamina_inc_max the stamina grows back
}

/// Turn or dash towards `target`; false when already within `tolerance`.
bool go_to(const WorldState& wm, Vec2 target, double tolerance, double power, CommandSet& out) {
  const double dist = wm.self.pos.dist(target);
  if (dist <= tolerance) return false;
  const double rel = normalize_deg((target - wm.self.pos).dir_deg() - wm.self.body);
  const double allowed = std::max(12.0, std::atan2(tolerance, dist) * kRad2Deg);
  if (std::fabs(rel) > allowed) out.body = turn_to(wm, target);
  else out.body = Dash{power, 0.0};
  return true;
}

/// Turns towards `target` unless already facing it within a few degrees (no idle turning).
void face(const WorldState& wm, Vec2 target, CommandSet& out) {
  if (angle_diff_deg((target - wm.self.pos).dir_deg(), wm.self.body) > 15.0) out.body = turn_to(wm, target);
}

/// A kick that sends the ball towards `target` at `speed` m/cycle (as far as the kick allows).
Kick kick_to(const WorldState& wm, Vec2 target, double speed) {
  const PlayerType& t = self_type(wm);
  const ServerParams& sp = server(wm);
  const Vec2 rel = wm.ball.pos - wm.self.pos;
  const double dir_diff = angle_diff_deg(rel.dir_deg(), wm.self.body);
  const double gap = std::max(0.0, rel.length() - t.player_size - sp.ball_size);
  const double eff = std::max(0.1, 1.0 - 0.25 * dir_diff / 180.0 - 0.25 * gap / std::max(0.1, t.kickable_margin));
  const Vec2 wanted = (target - wm.ball.pos).with_length(std::min(speed, sp.ball_speed_max));
  Vec2 accel = wanted - wm.ball.vel;
  if (accel.length() > sp.ball_accel_max) accel = accel.with_length(sp.ball_accel_max);
  const double power = std::min(sp.maxpower, accel.length() / (t.kick_power_rate * eff));
  return Kick{power, normalize_deg(accel.dir_deg() - wm.self.body)};
}

/// Distance of the nearest known teammate (not goalie when `field_only`) to `p`, and its unum.
double nearest_teammate_dist(const WorldState& wm, Vec2 p, bool field_only, int& unum) {
  double best = 1e9;
  unum = 0;
  for (int i = 0; i < wm.player_count; ++i) {
    const PlayerInfo& pl = wm.players[i];
    if (!is_teammate(wm, pl) || pl.pos_count > 10 || (field_only && pl.goalie)) continue;
    const double d = pl.pos.dist(p);
    if (d < best) { best = d; unum = pl.unum; }
  }
  return best;
}

/// True when we are the (field) player who should go for the ball.
bool i_am_nearest(const WorldState& wm, Vec2 p, bool field_only) {
  int other = 0;
  const double mine = wm.self.pos.dist(p);
  const double theirs = nearest_teammate_dist(wm, p, field_only, other);
  if (mine < theirs - 0.5) return true;
  if (mine > theirs + 0.5) return false;
  return other == 0 || wm.self.unum < other;  // a tie: the lower number goes
}

/// Distance from `p` to the segment a-b.
double segment_dist(Vec2 a, Vec2 b, Vec2 p) {
  const Vec2 ab = b - a;
  const double len2 = ab.length2();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return p.dist(a + ab * t);
}

/// Nearest recently seen opponent distance to `p`.
double nearest_opponent_dist(const WorldState& wm, Vec2 p) {
  double best = 1e9;
  for (int i = 0; i < wm.player_count; ++i) {
    const PlayerInfo& o = wm.players[i];
    if (o.side == Side::Neutral || is_teammate(wm, o) || o.pos_count > 5) continue;
    best = std::min(best, o.pos.dist(p));
  }
  return best;
}

/// A teammate further forward with an open lane (only when pressed, if `when_pressed`).
bool pass_target(const WorldState& wm, bool when_pressed, Vec2& target, double& speed) {
  const Vec2 me = wm.self.pos;
  if (when_pressed && nearest_opponent_dist(wm, me) > 4.0) return false;  // not pressed: keep the ball
  double best_x = -1e9;
  for (int i = 0; i < wm.player_count; ++i) {
    const PlayerInfo& t = wm.players[i];
    // At a set play teammates stand still, so an older sighting is good enough.
    if (!is_teammate(wm, t) || t.goalie || t.pos_count > (when_pressed ? 3 : 20)) continue;
    const double d = me.dist(t.pos);
    if (d < 5.0 || d > 30.0 || t.pos.x < me.x - 5.0 || t.pos.x <= best_x) continue;
    bool open = nearest_opponent_dist(wm, t.pos) > 3.0;
    for (int j = 0; open && j < wm.player_count; ++j) {
      const PlayerInfo& o = wm.players[j];
      if (o.side == Side::Neutral || is_teammate(wm, o) || o.pos_count > 5) continue;
      if (segment_dist(me, t.pos, o.pos) < 2.0 + 0.1 * me.dist(o.pos)) open = false;
    }
    if (!open) continue;
    best_x = t.pos.x;
    target = t.pos;
    speed = std::min(3.0, 0.9 + 0.06 * d);  // about 1 m/cycle left when it arrives
  }
  return best_x > -1e9;
}

/// Where to send the ball from here: a shot when close, a pass when pressed, otherwise a
/// dribble forward, away from crowds.
Vec2 attack_target(const WorldState& wm, double& speed) {
  const Vec2 me = wm.self.pos;
  if (me.dist(kTheirGoal) < 26.0) {
    // Aim inside a post, on the side away from their goalie when we know where it is.
    double y = me.y > 0 ? -5.0 : 5.0;
    for (int i = 0; i < wm.player_count; ++i) {
      const PlayerInfo& p = wm.players[i];
      if (!is_teammate(wm, p) && p.goalie && p.pos_count < 10) y = p.pos.y > 0 ? -5.5 : 5.5;
    }
    speed = 3.0;
    return {52.5, y};
  }
  if (Vec2 mate; pass_target(wm, true, mate, speed)) return mate;
  // Dribble: a short kick towards the goal, turned aside when an opponent blocks the way.
  Vec2 dir = (kTheirGoal - me).normalized();
  for (int i = 0; i < wm.player_count; ++i) {
    const PlayerInfo& p = wm.players[i];
    if (is_teammate(wm, p) || p.side == Side::Neutral || p.pos_count > 3) continue;
    const Vec2 rel = p.pos - me;
    if (rel.length() < 4.0 && rel.dot(dir) > 0) {
      dir = dir.rotated_deg(dir.cross(rel) > 0 ? -40.0 : 40.0);
      break;
    }
  }
  speed = 1.1;
  Vec2 t = me + dir * 8.0;
  t.y = std::clamp(t.y, -32.0, 32.0);
  return t;
}

}  // namespace

void BuiltinBehaviour::decide(const DecisionInput& in, CommandSet& out) {
  ++step_;
  const WorldState& wm = in.wm;
  if (!wm.valid || wm.self.unum <= 0) {
    out.turn_neck = TurnNeck{wm.self.neck > 0 ? -90.0 : 90.0};  // look around until localised
    return;
  }
  if (wm.self.goalie) decide_goalie(wm, out);
  else decide_body(wm, out);
  decide_neck_and_view(wm, out);
}

bool BuiltinBehaviour::needs_move(const WorldState& wm, Vec2 target) const {
  if (step_ - last_move_step_ <= 5) return false;  // let the server and our model catch up
  if (wm.self.pos_count >= kNeverSeen) return step_ - last_move_step_ > 30;
  return wm.self.pos.dist(target) > 1.0;
}

void BuiltinBehaviour::decide_body(const WorldState& wm, CommandSet& out) {
  const Situation s = situation_of(wm);
  const PlayerType& t = self_type(wm);
  const bool kickable = can_kick(wm);
  switch (s) {
    case Situation::Over:
      return;
    case Situation::BeforeKickOff: {
      // Kick-off goes to the side that did not score (and to the left side at the start).
      Side kicker = Side::Left;
      if (wm.play_mode == PlayMode::Goal_l) kicker = Side::Right;
      else if (wm.play_mode == PlayMode::Goal_r) kicker = Side::Left;
      else if (wm.time > 0) kicker = Side::Right;  // second half: the right side kicks off
      const Vec2 target = kick_off_position(wm.self.unum, kicker == wm.self.side);
      if (needs_move(wm, target)) {
        out.body = Move{target.x, target.y};
        last_move_step_ = step_;
      } else {
        face(wm, wm.ball.pos_valid() ? wm.ball.pos : Vec2{0, 0}, out);
      }
      return;
    }
    case Situation::OurSetPlay: {
      if (i_am_nearest(wm, wm.ball.pos, false)) {
        if (kickable) {
          // A set play is one kick (no second touch): a pass to a free teammate, else long.
          double speed = 0;
          Vec2 target;
          if (!pass_target(wm, false, target, speed)) {
            target = attack_target(wm, speed);
            if (speed < 2.0) target = wm.self.pos + (kTheirGoal - wm.self.pos).with_length(25.0);
            speed = 2.6;
          }
          out.body = kick_to(wm, target, speed);
          set_play_kick_time_ = wm.time;
        } else {
          go_to(wm, wm.ball.pos, t.kickable_area(server(wm).ball_size) * 0.7, dash_power(wm, true), out);
        }
        return;
      }
      go_to(wm, play_position(wm.self.unum, wm.ball.pos), 2.0, dash_power(wm, false), out);
      return;
    }
    case Situation::TheirSetPlay:
    case Situation::Stopped: {
      Vec2 target = play_position(wm.self.unum, wm.ball.pos);
      if (target.dist(wm.ball.pos) < 10.0) target = wm.ball.pos + (target - wm.ball.pos).with_length(10.0);
      // Too close to their kick: first step straight back out of the 9.15 m circle.
      if (s == Situation::TheirSetPlay && wm.self.pos.dist(wm.ball.pos) < 9.5)
        target = wm.ball.pos + (wm.self.pos - wm.ball.pos).with_length(10.0);
      target.x = std::clamp(target.x, -51.0, 51.0);
      target.y = std::clamp(target.y, -33.0, 33.0);
      if (!go_to(wm, target, 1.5, dash_power(wm, false), out)) face(wm, wm.ball.pos, out);
      return;
    }
    case Situation::PlayOn:
      break;
  }

  // Just took a set play: let someone else touch the ball first (free kick fault rule).
  const bool hands_off = wm.time - set_play_kick_time_ < 30;
  if (kickable && !hands_off) {
    double speed = 0;
    const Vec2 target = attack_target(wm, speed);
    out.body = kick_to(wm, target, speed);
    return;
  }
  if (!hands_off && wm.ball.pos_count < 10 && i_am_nearest(wm, wm.ball.pos, true)) {
    const Vec2 p = intercept_point(wm);
    if (!go_to(wm, p, t.kickable_area(server(wm).ball_size) * 0.6, dash_power(wm, true), out))
      out.body = turn_to(wm, wm.ball.pos);
    return;
  }
  Vec2 home = play_position(wm.self.unum, wm.ball.pos);
  if (wm.offside_line_count < 20) home.x = std::min(home.x, wm.offside_line_x - 1.0);
  // Small corrections at a power the stamina recovers from; hurry only when far out of place.
  const double power = wm.self.pos.dist(home) > 8.0 ? dash_power(wm, false)
                                                    : std::min(dash_power(wm, false), t.stamina_inc_max);
  if (!go_to(wm, home, 2.0, power, out)) face(wm, wm.ball.pos, out);
}

void BuiltinBehaviour::decide_goalie(const WorldState& wm, CommandSet& out) {
  const Situation s = situation_of(wm);
  const ServerParams& sp = server(wm);
  const Vec2 ball = wm.ball.pos;
  const bool in_our_area = ball.x < -36.0 + sp.ball_size && std::fabs(ball.y) < 20.16 + sp.ball_size;
  switch (s) {
    case Situation::Over:
      return;
    case Situation::BeforeKickOff: {
      const Vec2 target = kick_off_position(1, false);
      if (needs_move(wm, target)) {
        out.body = Move{target.x, target.y};
        last_move_step_ = step_;
      } else {
        face(wm, {0, 0}, out);
      }
      return;
    }
    case Situation::OurSetPlay:
      // Goal kicks and our free kick after a catch are the goalie's; others are the field's.
      if (wm.play_mode == PlayMode::GoalKick_l || wm.play_mode == PlayMode::GoalKick_r ||
          wm.play_mode == PlayMode::GoalieCatchBall_l || wm.play_mode == PlayMode::GoalieCatchBall_r ||
          ((wm.play_mode == PlayMode::FreeKick_l || wm.play_mode == PlayMode::FreeKick_r) && can_kick(wm))) {
        if (can_kick(wm)) {
          const Vec2 target{-20.0, ball.y >= 0 ? 25.0 : -25.0};
          out.body = kick_to(wm, target, 2.8);
          set_play_kick_time_ = wm.time;
        } else {
          go_to(wm, ball, self_type(wm).kickable_area(sp.ball_size) * 0.7, 100.0, out);
        }
        return;
      }
      break;
    case Situation::TheirSetPlay:
    case Situation::Stopped:
    case Situation::PlayOn:
      break;
  }

  if (s == Situation::PlayOn && in_our_area && wm.ball.pos_count < 3) {
    const bool catchable = wm.self.catch_probability > 0.0 ||
                           ball_distance(wm) < sp.catchable_area_l * 0.95;
    if (catchable && wm.time - last_catch_time_ > sp.catch_ban_cycle) {
      out.body = Catch{normalize_deg((ball - wm.self.pos).dir_deg() - wm.self.body)};
      last_catch_time_ = wm.time;
      return;
    }
  }
  const bool hands_off = wm.time - set_play_kick_time_ < 30;
  if (s == Situation::PlayOn && can_kick(wm) && !hands_off) {
    out.body = kick_to(wm, {-10.0, ball.y >= 0 ? 28.0 : -28.0}, 3.0);  // clear to the wing
    return;
  }
  if (s == Situation::PlayOn && in_our_area && wm.ball.pos_count < 5 && !hands_off &&
      (i_am_nearest(wm, ball, false) || ball.dist(kOurGoal) < 14.0)) {
    const Vec2 p = intercept_point(wm);
    if (go_to(wm, p, 0.6, 100.0, out)) return;
  }
  // Guard the goal: on the line from the goal centre to the ball, a few metres out.
  Vec2 target = kOurGoal + (ball - kOurGoal).with_length(std::clamp(ball.dist(kOurGoal) * 0.12, 1.5, 5.0));
  target.x = std::max(target.x, -51.5);
  target.y = std::clamp(target.y, -6.0, 6.0);
  if (!go_to(wm, target, 1.0, dash_power(wm, false), out)) face(wm, ball, out);
}

void BuiltinBehaviour::decide_neck_and_view(const WorldState& wm, CommandSet& out) const {
  const ServerParams& sp = server(wm);
  // Body direction after this cycle's turn, so the neck is set for where the body will be.
  double body_next = wm.self.body;
  if (const auto* t = std::get_if<Turn>(&out.body))
    body_next = normalize_deg(body_next + t->moment / (1.0 + self_type(wm).inertia_moment * wm.self.vel.length()));

  const bool ball_known = wm.ball.pos_count < 6;
  double neck_target;
  if (ball_known) {
    Vec2 me_next = wm.self.pos + wm.self.vel;
    const Vec2 ball_next = wm.ball.pos + wm.ball.vel;
    neck_target = normalize_deg((ball_next - me_next).dir_deg() - body_next);
  } else {
    // Ball lost: sweep the neck from side to side, one view per see.
    neck_target = ((step_ / 3) % 2 == 0) ? sp.maxneckang : sp.minneckang;
  }
  neck_target = std::clamp(neck_target, sp.minneckang, sp.maxneckang);
  const double moment = neck_target - wm.self.neck;
  if (std::fabs(moment) > 0.5) out.turn_neck = TurnNeck{std::clamp(moment, sp.minneckmoment, sp.maxneckmoment)};

  // Wide when we need to find the ball or see the whole field, normal otherwise.
  const Situation s = situation_of(wm);
  ViewWidth want = ViewWidth::Normal;
  if (!ball_known || s == Situation::BeforeKickOff || (wm.ball.pos_valid() && ball_distance(wm) > 40.0)) want = ViewWidth::Wide;
  if (want != wm.self.view_width) out.change_view = ChangeView{want, std::nullopt};
}

}  // namespace fullback::agent

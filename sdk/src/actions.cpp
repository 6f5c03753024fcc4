#include <fullback/sdk/actions.h>

#include <algorithm>
#include <cmath>

#include <fullback/sdk/geom/angle.h>

namespace fullback {

namespace {
template <class C>
bool set_body(CommandSet& out, C cmd) {
  if (out.has_body()) return false;
  out.body = cmd;
  return true;
}
}  // namespace

bool Actions::dash(double power, double dir) { return set_body(*out_, Dash{power, dir}); }
bool Actions::turn(double moment) { return set_body(*out_, Turn{moment}); }
bool Actions::kick(double power, double dir) { return set_body(*out_, Kick{power, dir}); }
bool Actions::tackle(double dir, bool foul) { return set_body(*out_, Tackle{dir, foul ? std::optional<bool>(true) : std::nullopt}); }
bool Actions::catch_ball(double dir) { return set_body(*out_, Catch{dir}); }
bool Actions::move(Vec2 pos) { return set_body(*out_, Move{pos.x, pos.y}); }

void Actions::turn_neck(double moment) { out_->turn_neck = TurnNeck{moment}; }
void Actions::change_view(ViewWidth width) { out_->change_view = ChangeView{width, std::nullopt}; }
void Actions::say(std::string_view message) { out_->say = Say{FixedText<128>(message)}; }
void Actions::point_to(double dist, double dir) { out_->arm = PointTo{dist, dir}; }
void Actions::attention_to(int teammate_unum) { out_->attention = AttentionTo{true, teammate_unum}; }

bool Actions::turn_to(Vec2 target) {
  const SelfInfo& me = world_->self();
  const ServerParams& sp = world_->server_params();
  const double angle = normalize_deg((target - me.pos).dir_deg() - me.body);
  // The server divides the moment by (1 + inertia_moment * speed).
  const double moment = angle * (1.0 + world_->self_type().inertia_moment * me.vel.length());
  return turn(std::clamp(moment, sp.minmoment, sp.maxmoment));
}

bool Actions::go_to(Vec2 target, double dist_tolerance, double power, double angle_tolerance) {
  const SelfInfo& me = world_->self();
  if (me.pos.dist(target) <= dist_tolerance || has_body()) return false;
  const double angle = normalize_deg((target - me.pos).dir_deg() - me.body);
  if (std::fabs(angle) > angle_tolerance) return turn_to(target);
  return dash(power, 0.0);
}

bool Actions::kick_to_velocity(Vec2 vel) {
  if (has_body()) return false;
  const SelfInfo& me = world_->self();
  const BallInfo& ball = world_->ball();
  const ServerParams& sp = world_->server_params();
  const PlayerType& type = world_->self_type();
  const Vec2 rel = ball.pos - me.pos;
  const double dir_diff = angle_diff_deg(rel.dir_deg(), me.body);
  const double gap = std::max(0.0, rel.length() - type.player_size - sp.ball_size);
  // Effective kick power rate falls with the ball's angle and distance (rcssserver's formula).
  const double rate = type.kick_power_rate * (1.0 - 0.25 * dir_diff / 180.0 - 0.25 * gap / type.kickable_margin);
  if (rate <= 0.0) return false;
  Vec2 accel = vel - ball.vel;
  const double accel_max = std::min(sp.ball_accel_max, sp.maxpower * rate);
  if (accel.length() > accel_max) accel = accel.with_length(accel_max);
  const double power = std::min(sp.maxpower, accel.length() / rate);
  return kick(power, normalize_deg(accel.dir_deg() - me.body));
}

bool Actions::kick_to(Vec2 target, double first_speed) {
  return kick_to_velocity((target - world_->ball().pos).with_length(first_speed));
}

void Actions::look_at_dir(double global_dir) {
  const SelfInfo& me = world_->self();
  const ServerParams& sp = world_->server_params();
  const double neck = std::clamp(normalize_deg(global_dir - me.body), sp.minneckang, sp.maxneckang);
  turn_neck(std::clamp(neck - me.neck, sp.minneckmoment, sp.maxneckmoment));
}

}  // namespace fullback

#include <fullback/sdk/behaviours.h>

namespace fullback {

void apply_kick_decision(const KickDecision& d, Actions& act) {
  if (act.has_body() || d.first_kick_speed <= 0.0) return;
  act.kick_to_velocity(Vec2::polar(d.first_kick_speed, d.first_kick_dir));
}

void apply_view_decision(const ViewDecision& d, Actions& act) {
  const WorldView& w = act.world();
  const SelfInfo& me = w.self();
  if (d.width != me.view_width) act.change_view(d.width);
  if (!d.turn_neck) return;
  // The neck is relative to the body, so a turn this cycle moves the face with it.
  double body_after = me.body;
  if (const auto* t = std::get_if<Turn>(&act.commands().body))
    body_after += t->moment / (1.0 + w.self_type().inertia_moment * me.vel.length());
  const ServerParams& sp = w.server_params();
  const double neck = std::clamp(normalize_deg(d.face_dir - body_after), sp.minneckang, sp.maxneckang);
  act.turn_neck(std::clamp(neck - me.neck, sp.minneckmoment, sp.maxneckmoment));
}

}  // namespace fullback

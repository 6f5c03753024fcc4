#include <fullback/world/world_model.h>

#include <algorithm>
#include <cmath>
#include <variant>

#include <fullback/sdk/geom/angle.h>
#include <fullback/world/derived_state.h>
#include <fullback/world/distance_interval.h>
#include <fullback/world/kick_model.h>
#include <fullback/world/self_motion.h>

namespace fullback::world {
namespace {

constexpr double kSqrt3 = 1.7320508075688772;

// sense_body angles are truncated towards zero: the true value lies on the far side.
double untruncate(double v) { return v > 0 ? v + 0.5 : v < 0 ? v - 0.5 : 0.0; }

bool is_set_play_with_ball_at_rest(PlayMode m) {
  switch (m) {
    case PlayMode::KickOff_l: case PlayMode::KickOff_r: case PlayMode::KickIn_l: case PlayMode::KickIn_r:
    case PlayMode::FreeKick_l: case PlayMode::FreeKick_r: case PlayMode::CornerKick_l: case PlayMode::CornerKick_r:
    case PlayMode::GoalKick_l: case PlayMode::GoalKick_r: case PlayMode::IndFreeKick_l: case PlayMode::IndFreeKick_r:
    case PlayMode::GoalieCatchBall_l: case PlayMode::GoalieCatchBall_r:
      return true;
    default:
      return false;
  }
}

}  // namespace

WorldModel::WorldModel(const GameParams& params) : params_(&params) {
  state_.source = WorldSource::Noisy;
  state_.params = params_;
  our_types_.fill(0);
  their_types_.fill(-1);
}

void WorldModel::set_identity(Side side, int unum, bool goalie, std::string_view our_team_name) {
  state_.self.side = side;
  state_.self.unum = unum;
  state_.self.goalie = goalie;
  state_.our_team_name.assign(our_team_name);
  sign_ = side_sign(side);
  if (unum >= 1 && unum <= 11) state_.self.type_id = our_types_[static_cast<std::size_t>(unum)];
}

double WorldModel::self_decay() const { return params_->type(state_.self.type_id).player_decay; }

PlayerMotion WorldModel::player_motion() const {
  PlayerMotion m;
  m.decay = params_->server.player_decay;
  m.rand = params_->server.player_rand;
  m.max_speed = params_->server.player_speed_max * 1.15 * m.decay;
  return m;
}

void WorldModel::predict_ball(const protocol::SenseBodyMessage& sb, bool kicked, const CommandSet& last_sent) {
  const ServerParams& sp = params_->server;
  if (!ball_.initialized()) return;
  double accel_sigma = 0.01;
  if (kicked) {
    // Our own kick acted on the ball state of last cycle (docs/physics.md §7).
    if (const Kick* k = std::get_if<Kick>(&last_sent.body)) {
      const PlayerType& type = params_->type(state_.self.type_id);
      if (const std::optional<Vec2> v = kicked_ball_velocity(ball_.pos(), ball_.vel(), pos_before_step_, body_, *k, type, sp)) {
        ball_.set_vel(*v);  // the step below moves the ball by it, then decays it
        ball_.inflate(0.02, 0.02);
      } else {
        accel_sigma = 0.3;
      }
    }
  }
  // Somebody else near the ball may kick it.
  for (const TrackedPlayer& t : players_.tracks()) {
    if (t.active && t.pos_count < 5 && t.filter.pos().dist(ball_.pos()) < 1.6) {
      accel_sigma = std::max(accel_sigma, 0.6);
      break;
    }
  }
  ball_.predict(sp.ball_decay, sp.ball_rand, accel_sigma);
  if (sb.collision_ball) {
    ball_.set_vel(ball_.vel() * -0.1);
    ball_.inflate(0.05, 0.05);
  }
  ball_.clamp_speed(sp.ball_speed_max * sp.ball_decay);
}

void WorldModel::update_sense_body(const protocol::SenseBodyMessage& sb, const CommandSet& last_sent) {
  const bool first = !have_sense_body_;
  state_.stoppage_steps = (!first && sb.time == last_sb_time_) ? state_.stoppage_steps + 1 : 0;
  state_.time = sb.time;
  consume_heard();
  const ExecutedCommands ran = executed_commands(sb, first);
  pos_before_step_ = pos_;
  // Every sense_body follows exactly one server step: dead-reckon self, then ball and players.
  update_self_angles(sb, last_sent, ran, first);
  update_self_motion(sb, last_sent, ran);
  apply_kick_off_placement();
  if (pos_count_ < kNeverSeen) ++pos_count_;
  if (body_count_ < kNeverSeen) ++body_count_;
  predict_ball_and_players(sb, last_sent, ran.kicked);
  kicked_last_step_ = ran.kicked;
  update_stamina(sb, first);
  copy_body_sensor(sb);
  have_sense_body_ = true;
  last_sb_time_ = sb.time;
  export_state();
}

// Which of last cycle's commands the server executed: its counters grew.
WorldModel::ExecutedCommands WorldModel::executed_commands(const protocol::SenseBodyMessage& sb, bool first) {
  ExecutedCommands ran;
  if (!first) {
    ran.kicked = sb.kick_count > counts_.kick;
    ran.dashed = sb.dash_count > counts_.dash;
    ran.turned = sb.turn_count > counts_.turn;
    ran.necked = sb.turn_neck_count > counts_.turn_neck;
    ran.moved = sb.move_count > counts_.move;
  }
  counts_ = CommandCounts{sb.kick_count, sb.dash_count, sb.turn_count, sb.turn_neck_count, sb.move_count, sb.tackle_count};
  return ran;
}

void WorldModel::update_self_angles(const protocol::SenseBodyMessage& sb, const CommandSet& last_sent,
                                    const ExecutedCommands& ran, bool first) {
  const ServerParams& sp = params_->server;
  const PlayerType& type = params_->type(state_.self.type_id);
  // Turn: the speed that divides the moment is last cycle's post-step speed.
  if (ran.turned) {
    if (const Turn* t = std::get_if<Turn>(&last_sent.body)) {
      const double amount = turn_amount(t->moment, speed_, type, sp);
      body_ = normalize_deg(body_ + amount);
      const double noise = sp.player_rand * std::fabs(amount);
      face_var_ += noise * noise / 3.0 + 0.01;
    } else {
      face_var_ += 100.0;  // a turn we do not know about
    }
  }
  // Neck: dead-reckon exactly, keep it only while consistent with the truncated report.
  double neck_pred = neck_;
  if (ran.necked && last_sent.turn_neck) neck_pred = neck_after_turn(neck_, last_sent.turn_neck->moment, sp);
  const double n = std::isfinite(sb.neck) ? std::clamp(sb.neck, sp.minneckang, sp.maxneckang) : neck_;
  const double lo = n > 0 ? n : n < 0 ? n - 1.0 : -1.0;
  const double hi = n > 0 ? n + 1.0 : n < 0 ? n : 1.0;
  neck_ = (neck_pred >= lo - 0.01 && neck_pred <= hi + 0.01) ? neck_pred : untruncate(n);
  if (sb.time == 0 && first) body_ = sign_ < 0 ? 180.0 : 0.0;  // every player faces global 0 at connection
  if (first) { have_face_ = true; face_var_ = 400.0; }
  // In before_kick_off the server zeroes every velocity, and the direction of a zero
  // velocity is reported as trunc(norm(0 - face)): a face measurement without a see.
  const double sb_speed = std::isfinite(sb.speed) ? std::max(sb.speed, 0.0) : speed_;
  const double sb_speed_dir = std::isfinite(sb.speed_dir) ? sb.speed_dir : 0.0;
  if (state_.play_mode == PlayMode::BeforeKickOff && sb_speed == 0.0) {
    const double meas_face = normalize_deg(-untruncate(sb_speed_dir));
    const double meas_var = sb_speed_dir == 0.0 ? 0.34 : 0.09;
    const double w = face_var_ / (face_var_ + meas_var);
    const double face_now = normalize_deg(body_ + neck_);
    body_ = normalize_deg(face_now + w * normalize_deg(meas_face - face_now) - neck_);
    face_var_ = face_var_ * meas_var / (face_var_ + meas_var);
  }
}

// Velocity from sense_body (speed and truncated direction relative to the head), position from
// our move or from last velocity.
void WorldModel::update_self_motion(const protocol::SenseBodyMessage& sb, const CommandSet& last_sent,
                                    const ExecutedCommands& ran) {
  const ServerParams& sp = params_->server;
  const PlayerType& type = params_->type(state_.self.type_id);
  const double face = body_ + neck_;
  const Vec2 prev_vel = vel_;
  speed_ = std::isfinite(sb.speed) ? std::max(sb.speed, 0.0) : speed_;
  speed_dir_ = std::isfinite(sb.speed_dir) ? sb.speed_dir : 0.0;
  vel_ = speed_ > 0 ? Vec2::polar(speed_, face + untruncate(speed_dir_)) : Vec2{};

  if (ran.moved) {
    if (const Move* m = std::get_if<Move>(&last_sent.body)) {
      pos_ = {m->x, m->y};
      pos_var_ = 0.01;
      have_pos_ = true;
    }
    return;
  }
  if (!have_pos_) return;
  const double decay = self_decay();
  if (sb.collision_player || sb.collision_post || sb.collision_ball) {
    // The reported velocity was multiplied by -0.1 after the move: the move itself is
    // last velocity + our dash (docs/physics.md §3, §10), plus an unknown separation push.
    const BodyCommand none;
    const Vec2 v_post = predict_self_velocity(prev_vel, ran.dashed ? last_sent.body : none, body_, state_.self.effort, type, sp);
    pos_ += v_post / decay;
    pos_var_ += 0.05;
  } else {
    pos_ += vel_ / decay;  // moved by the pre-decay velocity
    const double sq = 0.01 / kSqrt3 / 2.0 / decay;
    const double sd = speed_ * (0.5 / kSqrt3) * kDeg2Rad / decay;
    pos_var_ += sq * sq + sd * sd + 1e-5;
  }
}

void WorldModel::predict_ball_and_players(const protocol::SenseBodyMessage& sb, const CommandSet& last_sent, bool kicked) {
  const ServerParams& sp = params_->server;
  predict_ball(sb, kicked, last_sent);
  if (holding_ball_ && (kicked || state_.play_mode == PlayMode::PlayOn)) holding_ball_ = false;
  if (holding_ball_) {
    // A caught ball sits in front of the goalie (docs/physics.md §9), also after its moves.
    const PlayerType& t = params_->type(state_.self.type_id);
    ball_.reset(pos_ + Vec2::polar(t.player_size + sp.ball_size, body_), pos_var_ + 0.01, {}, 1e-6);
    ball_pos_count_ = std::min(ball_pos_count_, 1);
    ball_vel_count_ = std::min(ball_vel_count_, 1);
  }
  if (ball_pos_count_ < kNeverSeen) ++ball_pos_count_;
  if (ball_vel_count_ < kNeverSeen) ++ball_vel_count_;
  if (is_set_play_with_ball_at_rest(state_.play_mode) && ball_.initialized()) ball_.stop();
  players_.age(player_motion());
}

// Recovery is not sent. It only falls, by recover_dec per step at low stamina (docs/physics.md
// §6); and the capacity drops by exactly the stamina recovered in the step, so
// inc / stamina_inc_max measures it (capacity is printed with 6 digits: +-0.5 above 1e5).
void WorldModel::update_stamina(const protocol::SenseBodyMessage& sb, bool first) {
  const ServerParams& sp = params_->server;
  const PlayerType& type = params_->type(state_.self.type_id);
  SelfInfo& s = state_.self;
  if (!first && std::isfinite(sb.capacity) && std::isfinite(sb.stamina)) {
    if (sb.stamina <= sp.recover_dec_thr * sp.stamina_max) s.recovery = std::max(sp.recover_min, s.recovery - sp.recover_dec);
    const double inc = prev_capacity_ - sb.capacity;
    const double print_step = sb.capacity >= 1e5 ? 1.0 : sb.capacity >= 1e4 ? 0.1 : 0.01;
    if (inc > 1e-9 && sb.capacity > 0.0 && sb.stamina < sp.stamina_max - 1e-6 && type.stamina_inc_max > 0.0) {
      const double measured = inc / type.stamina_inc_max;
      if (std::fabs(measured - s.recovery) > 1.01 * print_step / type.stamina_inc_max)
        s.recovery = std::clamp(measured, sp.recover_min, 1.0);
    } else if (sb.capacity > prev_capacity_ + 1e-9) {
      s.recovery = sp.recover_init;  // capacity refilled: the referee recovered everyone
    }
  }
  prev_capacity_ = sb.capacity;
  s.stamina = sb.stamina;
  s.effort = sb.effort;
  s.stamina_capacity = sb.capacity;
}

void WorldModel::copy_body_sensor(const protocol::SenseBodyMessage& sb) {
  SelfInfo& s = state_.self;
  s.view_width = sb.view_width;
  s.view_quality = sb.view_quality;
  s.focus_dist = sb.focus_dist;
  s.focus_dir = sb.focus_dir;
  s.arm_movable = sb.arm_movable;
  s.arm_expires = sb.arm_expires;
  s.tackle_expires = sb.tackle_expires;
  s.foul_charged = sb.foul_charged;
  s.card = sb.card;
  s.collided_ball = sb.collision_ball;
  s.collided_player = sb.collision_player;
  s.collided_post = sb.collision_post;
}

// The referee's placement of players standing in the wrong half (docs/physics.md §12.1, §12.2),
// applied by the server at every step of before_kick_off and kick_off modes.
void WorldModel::apply_kick_off_placement() {
  const ServerParams& sp = params_->server;
  if (!have_pos_ || !sp.forbid_kick_off_offside) return;
  const PlayMode m = state_.play_mode;
  const PlayerType& type = params_->type(state_.self.type_id);
  if (m == PlayMode::BeforeKickOff) {
    if (pos_.x > 0) {  // moved to a random point of our half: only the half is known
      pos_ = {-26.25, 0.0};
      pos_var_ = 300.0;
    }
    return;
  }
  if (m != PlayMode::KickOff_l && m != PlayMode::KickOff_r) return;
  if (pos_.x > 0) pos_.x = -type.player_size;
  if (play_mode_side(m) != state_.self.side) {
    const double r = 9.15 + type.player_size;
    const double d = pos_.length();
    if (d < r && d > 1e-6) pos_ = pos_ * (r / d);
  }
}

void WorldModel::update_see(const protocol::SeeMessage& see) {
  last_see_time_ = see.time;
  localize_from_see(see);
  const double face = normalize_deg(body_ + neck_);
  vel_ = speed_ > 0 ? Vec2::polar(speed_, face + untruncate(speed_dir_)) : Vec2{};
  if (!have_pos_) return;
  update_ball_from_see(see, face);
  update_players_from_see(see, face);
  export_state();
}

void WorldModel::localize_from_see(const protocol::SeeMessage& see) {
  SelfPrior prior;
  prior.has_pos = have_pos_;
  prior.pos = pos_;
  prior.pos_var = pos_var_;
  prior.has_face = have_face_;
  prior.face = normalize_deg(body_ + neck_);
  prior.face_var = face_var_;
  last_loc_ = localize_self(see, sign_, params_->server.quantize_step_l, prior);
  if (!last_loc_.ok) return;
  pos_ = last_loc_.pos;
  pos_var_ = std::max(last_loc_.pos_var, 1e-6);
  body_ = normalize_deg(last_loc_.face - neck_);
  face_var_ = std::max(last_loc_.face_var, 1e-4);
  have_pos_ = have_face_ = true;
  pos_count_ = 0;
  body_count_ = 0;
  state_.valid = true;
}

PolarSighting WorldModel::polar_sighting(double face, double dist, double dir, bool has_change, double dist_change,
                                         double dir_change, double& dist_halfwidth) const {
  PolarSighting ps;
  ps.observer = pos_;
  ps.observer_vel = vel_;
  ps.observer_pos_var = pos_var_;
  ps.observer_face_var = face_var_;
  ps.dir_global = normalize_deg(face + dir);
  const DistanceInterval iv = seen_distance_interval(dist, params_->server.quantize_step);
  ps.dist = iv.mid();
  ps.dist_sigma = std::max(iv.half_width() / kSqrt3, 0.01);
  ps.reported_dist = dist;
  ps.has_change = has_change;
  ps.dist_change = dist_change;
  ps.dir_change = dir_change;
  dist_halfwidth = iv.half_width();
  return ps;
}

void WorldModel::update_ball_from_see(const protocol::SeeMessage& see, double face) {
  const ServerParams& sp = params_->server;
  if (see.has_ball && std::isfinite(see.ball.dist) && std::isfinite(see.ball.dir)) {
    const protocol::SeenBall& b = see.ball;
    double hw = 0;
    const PolarSighting ps = polar_sighting(face, b.dist, b.dir, b.has_change, b.dist_change, b.dir_change, hw);
    ball_.update(ps, 9.0);  // tight gate: a kick we did not see restarts the filter
    ball_pos_count_ = 0;
    if (b.has_change) ball_vel_count_ = 0;
    else if (ball_.vel_var() < 0.01) ball_vel_count_ = std::min(ball_vel_count_, 1);
    return;
  }
  if (!ball_.initialized()) return;
  // Not seen although the estimate lies in the view cone: the ball is outside it. Move the
  // estimate just outside the nearest cone edge (or the close-view circle) and widen it.
  const Vec2 rel = ball_.pos() - pos_;
  const double half = 0.5 * visible_angle_deg(state_.self.view_width, sp.visible_angle);
  const double d = rel.length();
  const double off = normalize_deg(rel.dir_deg() - face);
  if (d < sp.visible_distance) {
    ball_.shift(rel.with_length(sp.visible_distance + 0.3 - d));
    ball_.inflate(1.0, 0.25);
    ball_pos_count_ = std::max(ball_pos_count_, 5);
  } else if (std::fabs(off) < half - 1.0) {
    const double edge = off >= 0 ? half + 3.0 : -(half + 3.0);
    ball_.shift(Vec2::polar(d, face + edge) - rel);
    ball_.inflate(4.0, 1.0);
    ball_pos_count_ = std::max(ball_pos_count_, 10);
  }
}

void WorldModel::update_players_from_see(const protocol::SeeMessage& see, double face) {
  const ServerParams& sp = params_->server;
  int n = 0;
  const int seen_players = std::min(see.player_count, static_cast<int>(see.players.size()));
  for (int i = 0; i < seen_players && n < static_cast<int>(sightings_.size()); ++i) {
    const protocol::SeenPlayer& p = see.players[static_cast<std::size_t>(i)];
    if (!std::isfinite(p.dist) || !std::isfinite(p.dir)) continue;
    PlayerSighting& s = sightings_[static_cast<std::size_t>(n++)];
    s = PlayerSighting{};
    if (p.team.empty()) s.team = TeamTag::Unknown;
    else if (p.team == state_.our_team_name.view()) s.team = TeamTag::Ours;
    else {
      s.team = TeamTag::Theirs;
      if (state_.their_team_name.empty()) state_.their_team_name.assign(p.team);
    }
    s.unum = p.unum;
    s.goalie = p.goalie;
    s.polar = polar_sighting(face, p.dist, p.dir, p.has_change, p.dist_change, p.dir_change, s.dist_halfwidth);
    if (p.has_body) {
      s.has_body = true;
      s.body = normalize_deg(face + p.body);
      s.face = normalize_deg(face + p.head);
    }
    s.pointing = p.pointing;
    s.point_dir = normalize_deg(face + p.point_dir);
    s.tackling = p.tackling;
    s.kicking = p.kicking;
  }
  players_.observe(sightings_.data(), n, player_motion());
  // Someone seen kicking or tackling where our unseen ball is: its velocity is no longer the one
  // we predict with. Widen the estimate and age it, so a sighting or a teammate's report
  // replaces it rather than being averaged with it.
  if (!see.has_ball && ball_.initialized()) {
    for (int i = 0; i < n; ++i) {
      const PlayerSighting& s = sightings_[static_cast<std::size_t>(i)];
      if (!(s.kicking || s.tackling) || sighting_position(s.polar).dist(ball_.pos()) > 2.5) continue;
      ball_.inflate(1.0, 2.0);
      ball_pos_count_ = std::max(ball_pos_count_, 5);
      ball_vel_count_ = std::max(ball_vel_count_, 5);
      break;
    }
  }
  players_.remove_ghosts(pos_, face, visible_angle_deg(state_.self.view_width, sp.visible_angle), sp.visible_distance);
}

void WorldModel::consume_heard() {
  // The heard list holds what arrived since the last decision (referee messages come
  // mid-cycle, after that cycle's decision, and must not be lost at the next sense_body).
  if (decision_done_) {
    state_.heard_count = 0;
    decision_done_ = false;
  }
}

void WorldModel::update_hear(const protocol::HearMessage& hear) {
  consume_heard();
  if (hear.sender == protocol::HearMessage::Sender::Teammate && !hear.partial && hear.unum >= 1 && hear.unum <= 11 &&
      hear.unum != state_.self.unum && have_pos_) {
    if (const std::optional<protocol::TeamMessage> m = protocol::decode_team_message(hear.text)) merge_team_message(hear.unum, *m);
  }
  const PlayMode before = state_.play_mode;
  apply_hear(state_, cards_, hear, state_.self.side == Side::Neutral ? Side::Left : state_.self.side);
  if (hear.sender == protocol::HearMessage::Sender::Referee && state_.self.goalie) {
    const std::string_view ours = state_.self.side == Side::Right ? "goalie_catch_ball_r" : "goalie_catch_ball_l";
    if (hear.text == ours) holding_ball_ = true;
  }
  if (state_.play_mode != before) {
    const PlayMode m = state_.play_mode;
    if (m == PlayMode::KickOff_l || m == PlayMode::KickOff_r || m == PlayMode::BeforeKickOff) {
      ball_.reset({0, 0}, 1e-4, {}, 1e-6);  // the referee puts the ball on the centre spot
      ball_pos_count_ = std::min(ball_pos_count_, 1);
    } else if (is_set_play_with_ball_at_rest(m) && ball_.initialized()) {
      ball_.stop();
    }
  }
}

// A teammate's message was said in the previous cycle (docs/physics.md §11): its contents are
// one step older here than at the speaker, except in stoppages, where time stands still.
void WorldModel::merge_team_message(int speaker, const protocol::TeamMessage& m) {
  const int steps = state_.play_mode == PlayMode::PlayOn ? 1 : 0;
  const double motion = params_->server.player_speed_max * static_cast<double>(steps);
  if (m.kind == protocol::TeamMessage::Kind::Ball) {
    // The speaker's own position: his localisation is good, he may have moved a step since.
    players_.hear(TeamTag::Ours, speaker, m.ball.speaker_pos, 0.25 * 0.25 / 3.0 + 0.25 * motion * motion, steps);
    merge_heard_ball(m.ball);
    return;
  }
  for (const protocol::HeardPlayer& p : m.players) {
    if (p.ours && p.unum == state_.self.unum) continue;
    const int count = p.age + steps;
    const double move = params_->server.player_speed_max * 0.6 * static_cast<double>(count);
    players_.hear(p.ours ? TeamTag::Ours : TeamTag::Theirs, p.unum, p.pos, 0.125 * 0.125 / 3.0 + 0.3 * 0.3 + move * move, count);
  }
}

void WorldModel::merge_heard_ball(const protocol::HeardBall& b) {
  const ServerParams& sp = params_->server;
  const bool moving = state_.play_mode == PlayMode::PlayOn;
  const int age = b.age + (moving ? 1 : 0);
  // Fresher than ours only; and after our own kick the report predates the kick.
  if (ball_.initialized() && age >= ball_pos_count_) return;
  if (kicked_last_step_ || holding_ball_) return;
  Vec2 pos = b.pos, vel = b.vel;
  if (moving) {
    pos += vel;
    vel = vel * sp.ball_decay;
  }
  // The speaker's sighting error grows with his distance to the ball (distance quantisation,
  // his localisation); each cycle he predicted instead of seeing adds an unknown kick's worth.
  const double d = b.speaker_pos.dist(b.pos);
  const double pos_sd = 0.05 + 0.02 * d + 0.4 * b.age;
  const double vel_sd = 0.04 + 0.006 * d + 0.3 * b.age;
  ball_.update_cartesian(pos, pos_sd * pos_sd, vel, vel_sd * vel_sd, 9.0);
  ball_.clamp_speed(sp.ball_speed_max * sp.ball_decay);
  ball_pos_count_ = age;
  ball_vel_count_ = std::min(ball_vel_count_, age);
  ++heard_balls_used_;
}

void WorldModel::update_change_player_type(const protocol::ChangePlayerTypeMessage& m) {
  if (m.unum < 1 || m.unum > 11) return;
  const auto u = static_cast<std::size_t>(m.unum);
  if (m.goalie_form) return;  // a goalie assignment, not a type change
  if (m.has_type) {
    our_types_[u] = m.type_id;
    if (m.unum == state_.self.unum) state_.self.type_id = m.type_id;
  } else {
    their_types_[u] = -1;
  }
}

void WorldModel::export_state() {
  SelfInfo& s = state_.self;
  s.pos = pos_;
  s.vel = vel_;
  s.body = normalize_deg(body_);
  s.neck = neck_;
  s.face = normalize_deg(body_ + neck_);
  s.pos_count = pos_count_;
  s.vel_count = have_sense_body_ ? 0 : kNeverSeen;
  s.body_count = body_count_;
  s.pos_error = std::sqrt(std::max(pos_var_, 0.0));
  state_.ball.pos = ball_.pos();
  state_.ball.vel = ball_.vel();
  state_.ball.pos_count = ball_.initialized() ? ball_pos_count_ : kNeverSeen;
  state_.ball.vel_count = ball_.initialized() ? ball_vel_count_ : kNeverSeen;
  players_.export_to(state_, s.side == Side::Neutral ? Side::Left : s.side, our_types_, their_types_);
  for (int i = 0; i < state_.player_count; ++i) {
    PlayerInfo& p = state_.players[static_cast<std::size_t>(i)];
    if (p.unum >= 1 && p.unum <= 11) {
      const auto u = static_cast<std::size_t>(p.unum);
      p.card = p.side == s.side ? cards_.ours[u] : p.side == opposite(s.side) ? cards_.theirs[u] : Card::None;
    }
  }
  s.card = state_.self.card;
}

void WorldModel::prepare_decision() {
  export_state();
  fill_derived(state_, *params_);
  decision_done_ = true;
}

}  // namespace fullback::world

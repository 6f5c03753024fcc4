#include <fullback/sim/server/sensors.h>

#include <cmath>

#include <fullback/sim/server/landmarks.h>

namespace fullback::sim::server {
namespace {

constexpr double kEps = 1e-10;
constexpr double kPitchHalfLength = 52.5;
constexpr double kPitchHalfWidth = 34.0;

// The server keeps angles in radians; going through radians reproduces its truncation
// quirks (a 30 degree neck reads back as 29.999... and truncates to 29).
double rad(double deg) { return deg * (M_PI / 180.0); }
double deg(double r) { return r * (180.0 / M_PI); }
double norm_rad(double r) {
  while (r > M_PI) r -= 2.0 * M_PI;
  while (r < -M_PI) r += 2.0 * M_PI;
  return r;
}
double dir_rad(Vec2 v) { return (v.x == 0.0 && v.y == 0.0) ? 0.0 : std::atan2(v.y, v.x); }
long trunc_deg(double r) { return static_cast<long>(deg(r)); }
long rint_deg(double r) { return std::lrint(deg(r)); }

bool draw(std::mt19937& rng, double p) {
  if (!(p > 0.0)) return false;  // also NaN
  if (p >= 1.0) return true;
  return std::uniform_real_distribution<double>(0.0, 1.0)(rng) < p;
}
double hide_probability(double dist, double far, double too_far) {
  const double p = (dist - far) / (too_far - far);
  return std::isnan(p) ? 0.0 : p;
}

std::string_view card_name(Card c) { return c == Card::Yellow ? "yellow" : c == Card::Red ? "red" : "none"; }

void put_view_mode(TextBuffer& out, const Player& p) {
  out.put(p.view_quality == ViewQuality::Low ? "low " : "high ").put(view_width_name(p.view_width));
}

/// Everything a see message needs about the observer, computed once per message.
struct Observer {
  Vec2 pos, vel;
  double head = 0;      // radians, global
  double half_angle = 0;  // radians
  Vec2 focus;
  const PlayerType* type = nullptr;
  bool gaussian = false;
  bool use_focus = true;
};

double noisy_dist(const Observer& o, double d, Vec2 obj, double qstep, double rate, double focus_rate,
                  std::mt19937& rng) {
  const double f = obj.dist(o.focus);
  if (o.gaussian) {
    const double sd = d * rate + f * focus_rate;
    if (!(sd > 0.0)) return d;
    return std::max(0.0, std::normal_distribution<double>(d, sd)(rng));
  }
  if (!o.use_focus) return quantize_dist(d, qstep);
  auto q = [qstep](double x) { return std::exp(quantize(std::log(x + kEps), qstep)); };
  return quantize(std::max(0.0, d - ((f - q(f)) + (d - q(d))) / 2.0), 0.1);
}

void put_changes(TextBuffer& out, const Observer& o, Vec2 obj_pos, Vec2 obj_vel, double d, double reported) {
  const Vec2 vrel = obj_vel - o.vel;
  const Vec2 e = d > 0 ? (obj_pos - o.pos) / d : Vec2{};
  const double raw_distchg = vrel.dot(e);
  double dirchg = d > 0 ? deg((vrel.y * e.x - vrel.x * e.y) / d) : 0.0;
  dirchg = dirchg == 0.0 ? 0.0 : quantize(dirchg, 0.1);
  const double distchg = o.gaussian ? quantize(d > 0 ? raw_distchg * reported / d : 0.0, 0.01)
                                    : reported * quantize(d > 0 ? raw_distchg / d : 0.0, 0.02);
  out.put(' ').put_num(distchg).put(' ').put_num(dirchg);
}

void put_lines(TextBuffer& out, const Observer& o, double qstep_l) {
  const bool inside = std::fabs(o.pos.x) < kPitchHalfLength && std::fabs(o.pos.y) < kPitchHalfWidth;
  int sent = 0;
  const int max_lines = inside ? 1 : 2;
  struct LineDef { std::string_view name; bool vertical; double at; };
  static constexpr LineDef kLines[4] = {{"(l l)", true, -kPitchHalfLength}, {"(l r)", true, kPitchHalfLength},
                                         {"(l t)", false, -kPitchHalfWidth}, {"(l b)", false, kPitchHalfWidth}};
  for (const auto& l : kLines) {
    if (sent >= max_lines) break;
    const double offset = l.vertical ? l.at - o.pos.x : l.at - o.pos.y;
    const double perp = std::fabs(offset);
    const double normal = l.vertical ? (offset >= 0 ? 0.0 : M_PI) : (offset >= 0 ? M_PI / 2 : -M_PI / 2);
    const double a = norm_rad(normal - o.head);
    if (std::fabs(a) >= M_PI / 2) continue;
    const double along = perp / std::cos(a);
    const Vec2 hit = o.pos + Vec2{std::cos(o.head), std::sin(o.head)} * along;
    const double extent = l.vertical ? hit.y : hit.x;
    const double limit = l.vertical ? kPitchHalfWidth : kPitchHalfLength;
    if (extent < -limit || extent > limit) continue;
    const double dist = quantize_dist(along, qstep_l);
    const double dir = a > 0 ? a - M_PI / 2 : a + M_PI / 2;
    out.put(" (").put(l.name).put(' ').put_num(dist).put(' ').put_int(rint_deg(dir)).put(')');
    ++sent;
  }
}

}  // namespace

double quantize(double v, double q) { return std::rint(v / q) * q; }
double quantize_dist(double d, double qstep) { return quantize(std::exp(quantize(std::log(d + kEps), qstep)), 0.1); }

void write_sense_body(TextBuffer& out, const MatchState& st, const GameParams& gp, int self_index,
                      const SensorExtras& extras) {
  const Player& p = st.players[self_index];
  const auto& sp = gp.server;
  const double head = rad(p.body) + rad(p.neck);
  out.put("(sense_body ").put_int(st.time).put(" (view_mode ");
  put_view_mode(out, p);
  out.put(") (stamina ").put_num(p.stamina).put(' ').put_num(p.effort).put(' ').put_num(p.capacity);
  out.put(") (speed ").put_num(quantize(p.vel.length(), 0.01)).put(' ').put_int(trunc_deg(norm_rad(dir_rad(p.vel) - head)));
  out.put(") (head_angle ").put_int(trunc_deg(rad(p.neck)));
  const auto& c = p.counts;
  out.put(") (kick ").put_int(c.kick).put(") (dash ").put_int(c.dash).put(") (turn ").put_int(c.turn);
  out.put(") (say ").put_int(c.say).put(") (turn_neck ").put_int(c.turn_neck).put(") (catch ").put_int(c.catch_);
  out.put(") (move ").put_int(c.move).put(") (change_view ").put_int(c.change_view);
  out.put(") (change_focus ").put_int(c.change_focus);
  const bool pointing = p.arm_pointing(sp.point_to_duration);
  out.put(") (arm (movable ").put_int(std::max(0, sp.point_to_ban - p.arm_timer));
  out.put(") (expires ").put_int(pointing ? sp.point_to_duration - p.arm_timer : 0).put(") (target ");
  if (pointing) {
    const Vec2 rel = p.arm_target - p.pos;
    out.put_num(quantize(rel.length(), 0.1)).put(' ');
    out.put_int(static_cast<long>(quantize(deg(norm_rad(dir_rad(rel) - head)), 0.1)));
  } else {
    out.put("0 0");
  }
  out.put(") (count ").put_int(c.point_to).put(")) (focus (target ");
  if (extras.attention_side == Side::Neutral) out.put("none");
  else out.put(side_char(extras.attention_side)).put(' ').put_int(extras.attention_unum);
  out.put(") (count ").put_int(extras.attention_count).put(")) (tackle (expires ").put_int(p.tackle_cycles);
  out.put(") (count ").put_int(c.tackle).put(")) (collision");
  if (!p.collided_ball && !p.collided_player && !p.collided_post) out.put(" none");
  if (p.collided_ball) out.put(" (ball)");
  if (p.collided_player) out.put(" (player)");
  if (p.collided_post) out.put(" (post)");
  out.put(") (foul (charged ").put_int(p.foul_cycles).put(") (card ").put(card_name(p.card));
  out.put(")) (focus_point ").put_num(p.focus_dist).put(' ').put_num(p.focus_dir).put("))");
}

void write_fullstate(TextBuffer& out, const MatchState& st, const GameParams& gp, int self_index) {
  const Player& self = st.players[self_index];
  const auto& sp = gp.server;
  PlayMode mode = st.play_mode;
  if (st.ball_holder != kNoPlayer && (mode == PlayMode::FreeKick_l || mode == PlayMode::FreeKick_r))
    mode = mode == PlayMode::FreeKick_l ? PlayMode::GoalieCatchBall_l : PlayMode::GoalieCatchBall_r;
  out.put("(fullstate ").put_int(st.time).put(" (pmode ").put(play_mode_name(mode)).put(") (vmode ");
  put_view_mode(out, self);
  const auto& c = self.counts;
  out.put(") (count ").put_int(c.kick).put(' ').put_int(c.dash).put(' ').put_int(c.turn).put(' ');
  out.put_int(c.catch_).put(' ').put_int(c.move).put(' ').put_int(c.turn_neck).put(' ');
  out.put_int(c.change_view).put(' ').put_int(c.say).put(' ').put_int(c.change_focus);
  const bool pointing = self.arm_pointing(sp.point_to_duration);
  const double self_head = rad(self.body) + rad(self.neck);
  out.put(") (arm (movable ").put_int(std::max(0, sp.point_to_ban - self.arm_timer));
  out.put(") (expires ").put_int(pointing ? sp.point_to_duration - self.arm_timer : 0).put(") (target ");
  if (pointing) {
    const Vec2 rel = self.arm_target - self.pos;
    out.put_num(rel.length()).put(' ').put_int(rint_deg(norm_rad(dir_rad(rel) - self_head)));
  } else {
    out.put("0 0");
  }
  const int own = self.side == Side::Right ? 1 : 0;
  out.put(") (count ").put_int(c.point_to).put(")) (score ").put_int(st.score[own]).put(' ').put_int(st.score[1 - own]);
  out.put(") ((b) ").put_num(st.ball.pos.x).put(' ').put_num(st.ball.pos.y).put(' ');
  out.put_num(st.ball.vel.x).put(' ').put_num(st.ball.vel.y).put(')');
  for (const Player& p : st.players) {
    if (!p.enabled) continue;
    out.put(" ((p ").put(side_char(p.side)).put(' ').put_int(p.unum).put(' ');
    if (p.goalie) out.put("g ");
    out.put_int(p.type).put(") ").put_num(p.pos.x).put(' ').put_num(p.pos.y).put(' ');
    out.put_num(p.vel.x).put(' ').put_num(p.vel.y).put(' ').put_num(p.body).put(' ').put_num(p.neck);
    if (p.arm_pointing(sp.point_to_duration)) {
      const Vec2 rel = p.arm_target - p.pos;
      out.put(' ').put_num(rel.length()).put(' ').put_num(norm_rad(dir_rad(rel) - rad(p.body) - rad(p.neck)));
    }
    out.put(" (focus_point ").put_num(p.focus_dist).put(' ').put_num(p.focus_dir).put(") (stamina ");
    out.put_num(p.stamina).put(' ').put_num(p.effort).put(' ').put_num(p.recovery).put(' ').put_num(p.capacity).put(')');
    if (p.tackling()) out.put(" t");
    else if (p.kick_cycles > 0) out.put(" k");
    else if (p.foul_cycles > 0) out.put(" f");
    if (p.card == Card::Red) out.put(" r");
    else if (p.card == Card::Yellow) out.put(" y");
    out.put(')');
  }
  out.put(')');
}

namespace {

void put_seen_landmarks(TextBuffer& out, const Observer& o, const ServerParams& sp, std::mt19937& rng) {
  const PlayerType& t = *o.type;
  for (const Landmark& lm : landmarks()) {
    const Vec2 rel = lm.pos - o.pos;
    const double d = rel.length();
    const double dir = norm_rad(dir_rad(rel) - o.head);
    if (std::fabs(dir) < o.half_angle && d < t.flag_max_observation_length) {
      const double r = noisy_dist(o, d, lm.pos, sp.quantize_step_l, t.land_dist_noise_rate,
                                  t.land_focus_dist_noise_rate, rng);
      out.put(" (").put(lm.name).put(' ').put_num(r).put(' ').put_int(rint_deg(dir));
      if (!draw(rng, hide_probability(r, t.flag_chg_far_length, t.flag_chg_too_far_length)))
        put_changes(out, o, lm.pos, Vec2{}, d, r);
      out.put(')');
    } else if (d <= sp.visible_distance) {
      const double r = noisy_dist(o, d, lm.pos, sp.quantize_step_l, t.land_dist_noise_rate,
                                  t.land_focus_dist_noise_rate, rng);
      out.put(lm.goal ? " ((G) " : " ((F) ").put_num(r).put(' ').put_int(rint_deg(dir)).put(')');
    }
  }
}

void put_seen_ball(TextBuffer& out, const Observer& o, const MatchState& st, const ServerParams& sp, std::mt19937& rng) {
  const PlayerType& t = *o.type;
  const Vec2 rel = st.ball.pos - o.pos;
  const double d = rel.length();
  const double dir = norm_rad(dir_rad(rel) - o.head);
  if (std::fabs(dir) < o.half_angle && d < t.ball_max_observation_length) {
    const double r = noisy_dist(o, d, st.ball.pos, sp.quantize_step, t.dist_noise_rate, t.focus_dist_noise_rate, rng);
    out.put(" ((b) ").put_num(r).put(' ').put_int(rint_deg(dir));
    if (!draw(rng, hide_probability(r, t.ball_vel_far_length, t.ball_vel_too_far_length)))
      put_changes(out, o, st.ball.pos, st.ball.vel, d, r);
    out.put(')');
  } else if (d <= sp.visible_distance) {
    const double r = noisy_dist(o, d, st.ball.pos, sp.quantize_step, t.dist_noise_rate, t.focus_dist_noise_rate, rng);
    out.put(" ((B) ").put_num(r).put(' ').put_int(rint_deg(dir)).put(')');
  }
}

// What follows the distance and direction of a player in the view cone: changes, body and
// head when the number is shown, then the arm and the t / k flag when the team is.
void put_seen_player_details(TextBuffer& out, const Observer& o, const Player& p, const ServerParams& sp, double d,
                             double r, bool team_hidden, bool unum_hidden, std::mt19937& rng) {
  const PlayerType& t = *o.type;
  if (!unum_hidden) {
    put_changes(out, o, p.pos, p.vel, d, r);
    out.put(' ').put_int(rint_deg(norm_rad(rad(p.body) - o.head)));
    out.put(' ').put_int(rint_deg(norm_rad(rad(p.body) + rad(p.neck) - o.head)));
  }
  if (team_hidden) return;
  if (p.arm_pointing(sp.point_to_duration)) {
    const double to_target = dir_rad(p.arm_target - p.pos);
    const double sigma = std::pow(d / t.team_too_far_length, 4.0) * (M_PI - rad(1.25)) + rad(1.25);
    const double noisy = std::normal_distribution<double>(to_target - o.head, sigma)(rng);
    out.put(' ').put_int(rint_deg(norm_rad(noisy)));
  }
  if (p.tackling()) out.put(" t");
  else if (p.kick_cycles > 0) out.put(" k");
}

void put_seen_player(TextBuffer& out, const Observer& o, const Player& p, const ServerParams& sp,
                     const TeamNames& names, std::mt19937& rng) {
  const PlayerType& t = *o.type;
  const Vec2 rel = p.pos - o.pos;
  const double d = rel.length();
  const double dir = norm_rad(dir_rad(rel) - o.head);
  if (std::fabs(dir) < o.half_angle && d < t.player_max_observation_length) {
    const double r = noisy_dist(o, d, p.pos, sp.quantize_step, t.dist_noise_rate, t.focus_dist_noise_rate, rng);
    const bool team_hidden = draw(rng, hide_probability(r, t.team_far_length, t.team_too_far_length));
    const bool unum_hidden = team_hidden || draw(rng, hide_probability(r, t.unum_far_length, t.unum_too_far_length));
    if (team_hidden) {
      out.put(" ((p) ");
    } else {
      out.put(" ((p \"").put(names.of(p.side)).put('"');
      if (!unum_hidden) {
        out.put(' ').put_int(p.unum);
        if (p.goalie) out.put(" goalie");
      }
      out.put(") ");
    }
    out.put_num(r).put(' ').put_int(rint_deg(dir));
    put_seen_player_details(out, o, p, sp, d, r, team_hidden, unum_hidden, rng);
    out.put(')');
  } else if (d <= sp.visible_distance) {
    const double r = noisy_dist(o, d, p.pos, sp.quantize_step, t.dist_noise_rate, t.focus_dist_noise_rate, rng);
    out.put(" ((P) ").put_num(r).put(' ').put_int(rint_deg(dir)).put(')');
  }
}

}  // namespace

void write_see(TextBuffer& out, const MatchState& st, const GameParams& gp, int self_index,
               const SensorExtras& extras, const TeamNames& names, std::mt19937& rng) {
  const Player& self = st.players[self_index];
  const auto& sp = gp.server;
  Observer o;
  o.pos = self.pos;
  o.vel = self.vel;
  o.head = rad(self.body) + rad(self.neck);
  o.half_angle = rad(visible_angle_deg(self.view_width, sp.visible_angle)) / 2.0;
  o.type = &gp.type(self.type);
  o.gaussian = extras.gaussian_see;
  o.use_focus = extras.version >= 18;
  o.focus = o.use_focus ? self.pos + Vec2::polar(self.focus_dist, deg(o.head) + self.focus_dir) : self.pos;

  out.put("(see ").put_int(st.time);
  put_seen_landmarks(out, o, sp, rng);
  put_seen_ball(out, o, st, sp, rng);
  for (int i = 0; i < kPlayerSlots; ++i) {  // left 1..11, then right 1..11
    const Player& p = st.players[i];
    if (i != self_index && p.enabled) put_seen_player(out, o, p, sp, names, rng);
  }
  put_lines(out, o, sp.quantize_step_l);
  out.put(')');
}

}  // namespace fullback::sim::server

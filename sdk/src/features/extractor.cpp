#include <fullback/sdk/features/extractor.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <fullback/sdk/features/schema.h>
#include <fullback/sdk/geom/angle.h>

namespace fullback::features {

namespace {

constexpr float kMissing = std::numeric_limits<float>::quiet_NaN();
constexpr double kDribbleCap = 30.0;          // metres: a sector farther than this is "free"
constexpr double kNoOpponentDist = 125.0;     // metres: no opponent known at all
constexpr double kFreePassCap = 90.0;         // degrees

// Direction of a vector in degrees, (-180, 180]; 0 for the zero vector.
double dir_of(Vec2 v) { return (v.x == 0.0 && v.y == 0.0) ? 0.0 : std::atan2(v.y, v.x) * kRad2Deg; }
bool known(int count) { return count < kNeverSeen; }

// What the extractor needs of one player, from a PlayerInfo or from self.
struct Obs {
  int side = 0;
  int unum = 0;                       // 0: unknown
  bool body_known = false, face_known = false;
  double body = 0, face = 0;
  bool tackling = false, kicking = false;
  int card = 0;
  const PlayerType* type = nullptr;   // nullptr: unknown
  Vec2 pos;
  int pos_count = 0;
  bool vel_known = false;
  Vec2 vel;
  int vel_count = 0;
  bool stamina_known = false;
  double stamina = 0;
  int stamina_count = 0;
  bool is_kicker = false;
};

const PlayerType* type_of(const WorldView& w, int id) {
  const GameParams& gp = w.game_params();
  return (id >= 0 && id < gp.type_count) ? &gp.types[static_cast<std::size_t>(id)] : nullptr;
}

Obs from_player(const WorldView& w, const PlayerInfo& p) {
  Obs o;
  o.side = static_cast<int>(p.side);
  o.unum = (p.unum >= 1 && p.unum <= 11) ? p.unum : 0;
  o.body_known = known(p.body_count);
  o.body = p.body;
  o.face_known = known(p.face_count);
  o.face = p.face;
  o.tackling = p.tackling;
  o.kicking = p.kicking;
  o.card = static_cast<int>(p.card);
  o.type = type_of(w, p.type_id);
  o.pos = p.pos;
  o.pos_count = p.pos_count;
  o.vel_known = known(p.vel_count);
  o.vel = p.vel;
  o.vel_count = p.vel_count;
  o.stamina_known = p.stamina >= 0;
  o.stamina = p.stamina;
  o.stamina_count = p.stamina_count;
  return o;
}

Obs from_self(const WorldView& w) {
  const SelfInfo& s = w.self();
  Obs o;
  o.side = static_cast<int>(s.side);
  o.unum = (s.unum >= 1 && s.unum <= 11) ? s.unum : 0;
  o.body_known = known(s.body_count);
  o.body = s.body;
  o.face_known = o.body_known;
  o.face = s.face;
  o.tackling = s.tackle_expires > 0;
  o.kicking = false;
  o.card = static_cast<int>(s.card);
  o.type = type_of(w, s.type_id);
  o.pos = s.pos;
  o.pos_count = s.pos_count;
  o.vel_known = known(s.vel_count);
  o.vel = s.vel;
  o.vel_count = s.vel_count;
  o.stamina_known = true;  // a player always knows its own stamina (sense_body)
  o.stamina = s.stamina;
  o.stamina_count = 0;
  o.is_kicker = true;
  return o;
}


// Known opponents, gathered once per row: position, and distance / direction from the ball.
struct Opponents {
  std::array<Vec2, kMaxPlayers> pos{};
  std::array<double, kMaxPlayers> ball_dist{}, ball_dir{};
  int n = 0;
};

// Point p strictly inside or on the triangle (a, b, c).
bool in_triangle(Vec2 p, Vec2 a, Vec2 b, Vec2 c) {
  const auto cross = [](Vec2 o, Vec2 u, Vec2 v) { return (u.x - o.x) * (v.y - o.y) - (u.y - o.y) * (v.x - o.x); };
  const double d1 = cross(a, b, p), d2 = cross(b, c, p), d3 = cross(c, a, p);
  const bool neg = d1 < 0 || d2 < 0 || d3 < 0;
  const bool pos = d1 > 0 || d2 > 0 || d3 > 0;
  return !(neg && pos);
}

double free_shoot_angle(const WorldView& w, const Opponents& opp, Vec2 p) {
  const double goal_x = 52.5;
  if (p.x >= goal_x) return 0.0;
  const double half = w.server_params().goal_width / 2.0;
  const Vec2 lo_post{goal_x, -half}, hi_post{goal_x, half};
  const double lo = dir_of(lo_post - p), hi = dir_of(hi_post - p);  // both in (-90, 90): no wrap
  std::array<double, kMaxPlayers> blocked{};
  int n = 0;
  for (int i = 0; i < opp.n; ++i) {
    const Vec2 o = opp.pos[static_cast<std::size_t>(i)];
    if (!in_triangle(o, p, lo_post, hi_post)) continue;
    blocked[static_cast<std::size_t>(n++)] = std::clamp(dir_of(o - p), lo, hi);
  }
  std::sort(blocked.begin(), blocked.begin() + n);
  double best = 0.0, prev = lo;
  for (int i = 0; i < n; ++i) {
    best = std::max(best, blocked[static_cast<std::size_t>(i)] - prev);
    prev = blocked[static_cast<std::size_t>(i)];
  }
  return std::max(best, hi - prev);
}

struct Context {
  const WorldView* w;
  Vec2 holder;
  Vec2 ball;          // the ball, or the holder's position when the ball is unknown
  double offside_x;
  const Opponents* opp;
};

void write_player(const Context& cx, Team team, int slot, const Obs& o, std::span<float> out) {
  const WorldView& w = *cx.w;
  auto put = [&](PlayerFeature f, double v) {
    const int c = column(team, slot, f);
    if (c >= 0) out[static_cast<std::size_t>(c)] = static_cast<float>(v);
  };
  put(kMaskPresent, 1);
  put(kSide, o.side);
  put(kMaskUnum, o.unum > 0);
  if (o.unum > 0) put(kUnum, o.unum);
  put(kMaskBody, o.body_known);
  if (o.body_known) put(kBody, o.body);
  put(kMaskFace, o.face_known);
  if (o.face_known) put(kFace, o.face);
  put(kTackling, o.tackling);
  put(kKicking, o.kicking);
  put(kCard, o.card);
  put(kMaskType, o.type != nullptr);
  if (o.type) {
    const PlayerType& t = *o.type;
    put(kTypeDashRate, t.dash_power_rate);
    put(kTypeEffortMax, t.effort_max);
    put(kTypeEffortMin, t.effort_min);
    put(kTypeKickableDist, t.kickable_area(w.server_params().ball_size));
    put(kTypeMarginDist, t.kickable_margin);
    put(kTypeKickPowerRate, t.kick_power_rate);
    put(kTypeDecay, t.player_decay);
    put(kTypeSize, t.player_size);
    put(kTypeSpeedMax, t.player_speed_max);
  }
  const Vec2 rel = o.pos - cx.holder;
  put(kX, o.pos.x);
  put(kY, o.pos.y);
  put(kRX, rel.x);
  put(kRY, rel.y);
  put(kR, rel.length());
  put(kTeta, dir_of(rel));
  put(kMaskVel, o.vel_known);
  if (o.vel_known) {
    put(kVX, o.vel.x);
    put(kVY, o.vel.y);
    put(kVR, o.vel.length());
    put(kVTeta, dir_of(o.vel));
    put(kVelCount, o.vel_count);
  }
  put(kPosCount, o.pos_count);
  const Vec2 goal = team == Team::Ours ? Vec2{52.5, 0.0} : Vec2{-52.5, 0.0};
  put(kGCA, dir_of(goal - o.pos));
  put(kGCD, o.pos.dist(goal));
  put(kMaskStamina, o.stamina_known);
  if (o.stamina_known) {
    put(kStamina, o.stamina);
    put(kStaminaCount, o.stamina_count);
  }
  if (team != Team::Ours) return;
  // ---- teammates only ----
  put(kOffside, o.pos.x > 0.0 && o.pos.x > cx.ball.x && o.pos.x > cx.offside_x);
  put(kIsKicker, o.is_kicker);
  const double pass_dist = cx.ball.dist(o.pos);
  const double pass_dir = dir_of(o.pos - cx.ball);
  double free_angle = kFreePassCap, nearest = kNoOpponentDist;
  const Opponents& opp = *cx.opp;
  for (int i = 0; i < opp.n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    nearest = std::min(nearest, opp.pos[k].dist(o.pos));
    if (opp.ball_dist[k] <= pass_dist) free_angle = std::min(free_angle, angle_diff_deg(opp.ball_dir[k], pass_dir));
  }
  put(kFreePassAngle, free_angle);
  put(kDirectPassDist, pass_dist);
  put(kNearestOppDist, nearest);
  put(kFreeShootAngle, free_shoot_angle(w, opp, o.pos));
}

void clear_slot(Team team, int slot, std::span<float> out) {
  const int b = slot_begin(team, slot);
  for (int i = 0; i < slot_width(team); ++i) out[static_cast<std::size_t>(b + i)] = kMissing;
  for (PlayerFeature m : {kMaskPresent, kMaskUnum, kMaskType, kMaskBody, kMaskFace, kMaskVel, kMaskStamina})
    out[static_cast<std::size_t>(column(team, slot, m))] = 0.0f;
}

}  // namespace

ExtractInfo extract_features(const WorldView& w, std::span<float> out) {
  ExtractInfo info;
  const WorldState& s = w.state();
  const Vec2 holder = s.self.pos;
  const bool ball_known = s.ball.pos_valid();
  Opponents opp;
  const Vec2 ball = ball_known ? s.ball.pos : holder;
  for (const PlayerInfo& o : w.opponents()) {
    const auto k = static_cast<std::size_t>(opp.n++);
    opp.pos[k] = o.pos;
    opp.ball_dist[k] = ball.dist(o.pos);
    opp.ball_dir[k] = dir_of(o.pos - ball);
  }
  const Context cx{&w, holder, ball, s.offside_line_x, &opp};

  // ---- global block ----
  auto g = [&](int i, double v) { out[static_cast<std::size_t>(i)] = static_cast<float>(v); };
  g(kMaskBallPos, ball_known);
  if (ball_known) {
    const Vec2 rel = s.ball.pos - holder;
    g(kBallX, s.ball.pos.x); g(kBallY, s.ball.pos.y);
    g(kBallRX, rel.x); g(kBallRY, rel.y); g(kBallR, rel.length()); g(kBallTeta, dir_of(rel));
  } else {
    for (int i = kBallX; i <= kBallTeta; ++i) out[static_cast<std::size_t>(i)] = kMissing;
  }
  const bool vel_known = ball_known && known(s.ball.vel_count);
  g(kMaskBallVel, vel_known);
  if (vel_known) {
    g(kBallVX, s.ball.vel.x); g(kBallVY, s.ball.vel.y); g(kBallVR, s.ball.vel.length()); g(kBallVTeta, dir_of(s.ball.vel));
  } else {
    for (int i = kBallVX; i <= kBallVTeta; ++i) out[static_cast<std::size_t>(i)] = kMissing;
  }
  std::array<double, kDribbleSectors> free{};
  free.fill(kDribbleCap);
  for (int i = 0; i < opp.n; ++i) {
    const Vec2 op = opp.pos[static_cast<std::size_t>(i)];
    double a = dir_of(op - holder);
    if (a < 0) a += 360.0;
    const int k = std::clamp(static_cast<int>(a / 30.0), 0, kDribbleSectors - 1);
    free[static_cast<std::size_t>(k)] = std::min(free[static_cast<std::size_t>(k)], holder.dist(op));
  }
  for (int k = 0; k < kDribbleSectors; ++k) g(kDribbleFree0 + k, free[static_cast<std::size_t>(k)]);
  g(kCycle, s.time);
  const bool line_known = known(s.offside_line_count);
  g(kMaskOffsideLine, line_known);
  g(kOffsideCount, line_known ? static_cast<double>(s.offside_line_count) : std::nan(""));

  // ---- slots: by shirt number, then unnumbered players in the free slots ----
  std::array<const PlayerInfo*, kSlotsPerTeam> ours{}, theirs{};
  int self_slot = (s.self.unum >= 1 && s.self.unum <= 11) ? s.self.unum - 1 : -1;
  std::array<bool, kSlotsPerTeam> ours_taken{}, theirs_taken{};
  if (self_slot >= 0) ours_taken[static_cast<std::size_t>(self_slot)] = true;
  const int n = std::min(s.player_count, kMaxPlayers);
  std::array<signed char, kMaxPlayers> pending{};  // 1: ours without number, 2: theirs without number
  for (int i = 0; i < n; ++i) {
    const PlayerInfo& p = s.players[static_cast<std::size_t>(i)];
    if (p.side == Side::Neutral) { ++info.unplaced; continue; }
    const bool mate = p.side == w.our_side();
    auto& taken = mate ? ours_taken : theirs_taken;
    auto& slots = mate ? ours : theirs;
    if (p.unum >= 1 && p.unum <= 11 && !taken[static_cast<std::size_t>(p.unum - 1)]) {
      taken[static_cast<std::size_t>(p.unum - 1)] = true;
      slots[static_cast<std::size_t>(p.unum - 1)] = &p;
    } else {
      pending[static_cast<std::size_t>(i)] = mate ? 1 : 2;
    }
  }
  for (int i = 0; i < n; ++i) {
    const int kind = pending[static_cast<std::size_t>(i)];
    if (kind == 0) continue;
    auto& taken = kind == 1 ? ours_taken : theirs_taken;
    auto& slots = kind == 1 ? ours : theirs;
    const auto free_slot = std::find(taken.begin(), taken.end(), false);
    if (free_slot == taken.end()) { ++info.unplaced; continue; }
    *free_slot = true;
    slots[static_cast<std::size_t>(free_slot - taken.begin())] = &s.players[static_cast<std::size_t>(i)];
  }
  if (self_slot < 0) {  // own number unknown (never while playing): first free slot
    const auto f = std::find(ours_taken.begin(), ours_taken.end(), false);
    self_slot = f == ours_taken.end() ? kSlotsPerTeam - 1 : static_cast<int>(f - ours_taken.begin());
    ours[static_cast<std::size_t>(self_slot)] = nullptr;
  }
  for (int slot = 0; slot < kSlotsPerTeam; ++slot) {
    clear_slot(Team::Ours, slot, out);
    if (slot == self_slot) write_player(cx, Team::Ours, slot, from_self(w), out);
    else if (const PlayerInfo* p = ours[static_cast<std::size_t>(slot)]) write_player(cx, Team::Ours, slot, from_player(w, *p), out);
    clear_slot(Team::Theirs, slot, out);
    if (const PlayerInfo* p = theirs[static_cast<std::size_t>(slot)]) write_player(cx, Team::Theirs, slot, from_player(w, *p), out);
  }
  return info;
}

void extract_labels(const KickDecision& d, int holder_unum, std::span<float> out) {
  int target = 0;
  switch (d.category) {
    case KickCategory::Pass: target = d.target_unum; break;
    case KickCategory::Hold:
    case KickCategory::Dribble:
    case KickCategory::Shoot: target = holder_unum; break;
    case KickCategory::None:
    case KickCategory::Clear: target = 0; break;
  }
  out[kLabelCategory] = static_cast<float>(d.category);
  out[kLabelTargetUnum] = static_cast<float>(target);
  out[kLabelDescription] = static_cast<float>(d.description);
  out[kLabelTargetX] = static_cast<float>(d.target.x);
  out[kLabelTargetY] = static_cast<float>(d.target.y);
  out[kLabelFirstKickAngle] = static_cast<float>(d.first_kick_dir);
  out[kLabelFirstKickSpeed] = static_cast<float>(d.first_kick_speed);
}

}  // namespace fullback::features

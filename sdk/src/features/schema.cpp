#include <fullback/sdk/features/schema.h>

#include <algorithm>

#include <array>
#include <cmath>
#include <cstdio>

#include <fullback/sdk/features/sorting.h>
#include <fullback/sdk/json_text.h>
#include <fullback/sdk/kick_decision.h>
#include <fullback/sdk/types.h>

namespace fullback::features {

namespace {

struct Spec {
  std::string_view name;
  std::string_view group;
  std::string_view unit;
  double shift;
  double scale;
  std::string_view description;
};

// ---- meta (row bookkeeping; not inputs of a model) ----
constexpr std::array<Spec, kMetaCount> kMeta{{
    {"match", "meta", "id", 0, 1, "match number given to the players (--dataset-match)"},
    {"side", "meta", "code", 0, 1, "side of the holder's team on the server: 1 left, -1 right"},
    {"unum", "meta", "unum", 0, 1, "holder's shirt number"},
    {"cycle", "meta", "cycles", 0, 1, "server cycle of the decision"},
    {"play_mode", "meta", "code", 0, 1, "play mode (index into schema.json play_modes)"},
    {"kick_world", "meta", "code", 0, 1, "world the kick slot decided on: 0 noisy (WM), 1 fullstate (FWM)"},
    {"our_score", "meta", "goals", 0, 1, "holder's team goals so far"},
    {"their_score", "meta", "goals", 0, 1, "opponents' goals so far"},
    {"unplaced_players", "meta", "count", 0, 1,
     "players the world model sees but could not put in a slot (team unknown, or more than 11 of a team)"},
}};

// ---- global block (Table 2) ----
constexpr double kPitchHalfX = 52.5, kPitchHalfY = 34.0;
std::array<Spec, kGlobalWidth> global_specs() {
  std::array<Spec, kGlobalWidth> g{};
  g[kBallX] = {"ball_x", "ball", "m", 0, 1 / kPitchHalfX, "ball position x (own-team frame: we attack +x)"};
  g[kBallY] = {"ball_y", "ball", "m", 0, 1 / kPitchHalfY, "ball position y"};
  g[kBallRX] = {"ball_rx", "ball", "m", 0, 1.0, "ball x minus holder x"};
  g[kBallRY] = {"ball_ry", "ball", "m", 0, 1.0, "ball y minus holder y"};
  g[kBallR] = {"ball_r", "ball", "m", 0, 1.0, "distance holder -> ball"};
  g[kBallTeta] = {"ball_teta", "ball", "deg", 0, 1 / 180.0, "direction holder -> ball, (-180, 180]"};
  g[kBallVX] = {"ball_vx", "ball", "m/cycle", 0, 1 / 3.0, "ball velocity x"};
  g[kBallVY] = {"ball_vy", "ball", "m/cycle", 0, 1 / 3.0, "ball velocity y"};
  g[kBallVR] = {"ball_vr", "ball", "m/cycle", 0, 1 / 3.0, "ball speed"};
  g[kBallVTeta] = {"ball_vteta", "ball", "deg", 0, 1 / 180.0, "ball velocity direction, (-180, 180] (0 when at rest)"};
  static constexpr std::array<std::string_view, kDribbleSectors> kSectorNames{
      "dribble_free_0", "dribble_free_1", "dribble_free_2", "dribble_free_3", "dribble_free_4",  "dribble_free_5",
      "dribble_free_6", "dribble_free_7", "dribble_free_8", "dribble_free_9", "dribble_free_10", "dribble_free_11"};
  for (int k = 0; k < kDribbleSectors; ++k)
    g[static_cast<std::size_t>(kDribbleFree0 + k)] = {
        kSectorNames[static_cast<std::size_t>(k)], "dribble", "m", 0, 1 / 30.0,
        "distance holder -> nearest opponent whose direction from the holder is in [30k, 30k + 30) deg, capped at 30"};
  g[kCycle] = {"cycle", "other", "cycles", 0, 1 / 6000.0, "server cycle"};
  g[kOffsideCount] = {"offside_count", "other", "cycles", 0, 1 / 20.0,
                      "cycles since the offside line (second-last opponent) was last seen"};
  g[kMaskBallPos] = {"m_ball_pos", "mask", "bool", 0, 1, "1: the ball position is known"};
  g[kMaskBallVel] = {"m_ball_vel", "mask", "bool", 0, 1, "1: the ball velocity is known"};
  g[kMaskOffsideLine] = {"m_offside_line", "mask", "bool", 0, 1, "1: the offside line was ever seen"};
  return g;
}

// ---- one player slot (Table 3) ----
std::array<Spec, kPlayerFeatureCount> player_specs() {
  std::array<Spec, kPlayerFeatureCount> p{};
  p[kSide] = {"side", "player", "code", 0, 1, "server side of the player: 1 left, -1 right"};
  p[kUnum] = {"unum", "player", "unum", 0, 1 / 11.0, "shirt number"};
  p[kBody] = {"body", "player", "deg", 0, 1 / 180.0, "body direction"};
  p[kFace] = {"face", "player", "deg", 0, 1 / 180.0, "face (head) direction"};
  p[kTackling] = {"tackling", "player", "bool", 0, 1, "1: frozen after a tackle"};
  p[kKicking] = {"kicking", "player", "bool", 0, 1, "1: seen kicking"};
  p[kCard] = {"card", "player", "code", 0, 0.5, "0 none, 1 yellow, 2 red"};
  p[kTypeDashRate] = {"type_dash_rate", "type", "", 0.006, 1 / 0.002, "dash_power_rate"};
  p[kTypeEffortMax] = {"type_effort_max", "type", "", 0.9, 10, "effort_max"};
  p[kTypeEffortMin] = {"type_effort_min", "type", "", 0.6, 1 / 0.2, "effort_min"};
  p[kTypeKickableDist] = {"type_kickable_dist", "type", "m", 1.0, 5, "player_size + kickable_margin + ball_size"};
  p[kTypeMarginDist] = {"type_margin_dist", "type", "m", 0.7, 1 / 0.2, "kickable_margin"};
  p[kTypeKickPowerRate] = {"type_kick_power_rate", "type", "", 0.027, 1 / 0.005, "kick_power_rate"};
  p[kTypeDecay] = {"type_decay", "type", "", 0.4, 1 / 0.1, "player_decay"};
  p[kTypeSize] = {"type_size", "type", "m", 0.3, 10, "player_size"};
  p[kTypeSpeedMax] = {"type_speed_max", "type", "m/cycle", 1.05, 1 / 0.1, "player_speed_max"};
  p[kX] = {"x", "position", "m", 0, 1 / kPitchHalfX, "position x"};
  p[kY] = {"y", "position", "m", 0, 1 / kPitchHalfY, "position y"};
  p[kRX] = {"rx", "position", "m", 0, 1 / kPitchHalfX, "x minus holder x"};
  p[kRY] = {"ry", "position", "m", 0, 1 / kPitchHalfY, "y minus holder y"};
  p[kR] = {"r", "position", "m", 0, 1 / 60.0, "distance holder -> player"};
  p[kTeta] = {"teta", "position", "deg", 0, 1 / 180.0, "direction holder -> player, (-180, 180] (0 for the holder)"};
  p[kOffside] = {"offside", "position", "bool", 0, 1, "1: x > 0, x > ball x and x > the offside line"};
  p[kVX] = {"vx", "velocity", "m/cycle", 0, 1 / 1.2, "velocity x"};
  p[kVY] = {"vy", "velocity", "m/cycle", 0, 1 / 1.2, "velocity y"};
  p[kVR] = {"vr", "velocity", "m/cycle", 0, 1 / 1.2, "speed"};
  p[kVTeta] = {"vteta", "velocity", "deg", 0, 1 / 180.0, "velocity direction (0 at rest)"};
  p[kPosCount] = {"pos_count", "position", "cycles", 0, 1 / 20.0, "cycles since the position was seen"};
  p[kVelCount] = {"vel_count", "velocity", "cycles", 0, 1 / 20.0, "cycles since the velocity was seen"};
  p[kIsKicker] = {"is_kicker", "other", "bool", 0, 1, "1: the ball holder"};
  p[kFreePassAngle] = {"free_pass_angle", "pass", "deg", 0, 1 / 90.0,
                       "smallest angle at the ball between ball->player and ball->opponent, over opponents no farther "
                       "from the ball than the player; 90 when none is within 90"};
  p[kDirectPassDist] = {"direct_pass_dist", "pass", "m", 0, 1 / 40.0, "distance ball -> player"};
  p[kNearestOppDist] = {"nearest_opp_dist", "opponent", "m", 0, 1 / 20.0,
                        "distance player -> nearest known opponent; 125 when no opponent is known"};
  p[kGCA] = {"gca", "position", "deg", 0, 1 / 180.0,
             "direction player -> centre of the goal the player's team attacks (ours (52.5, 0), theirs (-52.5, 0))"};
  p[kGCD] = {"gcd", "position", "m", 0, 1 / 60.0, "distance player -> that goal centre"};
  p[kFreeShootAngle] = {"free_shoot_angle", "shoot", "deg", 0, 1 / 30.0,
                        "widest gap (deg) of the goal mouth seen from the player between opponents inside the "
                        "triangle player - posts; 0 on or behind the goal line"};
  p[kStamina] = {"stamina", "stamina", "stamina", 0, 1 / 8000.0, "stamina"};
  p[kStaminaCount] = {"stamina_count", "stamina", "cycles", 0, 1 / 20.0, "cycles since the stamina was known"};
  p[kMaskPresent] = {"m_present", "mask", "bool", 0, 1, "1: the slot holds a player"};
  p[kMaskUnum] = {"m_unum", "mask", "bool", 0, 1, "1: the shirt number is known"};
  p[kMaskType] = {"m_type", "mask", "bool", 0, 1, "1: the heterogeneous type is known"};
  p[kMaskBody] = {"m_body", "mask", "bool", 0, 1, "1: the body direction is known"};
  p[kMaskFace] = {"m_face", "mask", "bool", 0, 1, "1: the face direction is known"};
  p[kMaskVel] = {"m_vel", "mask", "bool", 0, 1, "1: the velocity is known"};
  p[kMaskStamina] = {"m_stamina", "mask", "bool", 0, 1, "1: the stamina is known"};
  return p;
}

// Which mask a player value column is covered by (besides m_present, which covers all).
PlayerFeature player_mask_of(PlayerFeature f) {
  switch (f) {
    case kUnum: return kMaskUnum;
    case kBody: return kMaskBody;
    case kFace: return kMaskFace;
    case kTypeDashRate: case kTypeEffortMax: case kTypeEffortMin: case kTypeKickableDist: case kTypeMarginDist:
    case kTypeKickPowerRate: case kTypeDecay: case kTypeSize: case kTypeSpeedMax: return kMaskType;
    case kVX: case kVY: case kVR: case kVTeta: case kVelCount: return kMaskVel;
    case kStamina: case kStaminaCount: return kMaskStamina;
    default: return kMaskPresent;
  }
}

constexpr std::array<Spec, kLabelCount> kLabels{{
    {"category", "label", "code", 0, 1, "index into schema.json labels.category"},
    {"target_unum", "label", "unum", 0, 1,
     "pass receiver; the holder for hold, dribble and shoot; 0 for clear"},
    {"description", "label", "code", 0, 1, "index into schema.json labels.description"},
    {"target_x", "label", "m", 0, 1 / kPitchHalfX, "where the ball should go, x"},
    {"target_y", "label", "m", 0, 1 / kPitchHalfY, "where the ball should go, y"},
    {"first_kick_angle", "label", "deg", 0, 1 / 180.0, "direction of the ball's velocity after the first kick"},
    {"first_kick_speed", "label", "m/cycle", 0, 1 / 3.0, "ball speed after the first kick"},
}};

void append_number(std::string& out, double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  out += b;
}

std::string hex16(std::uint64_t h) {
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}


}  // namespace

Schema::Schema() {
  columns_.reserve(kRowWidth);
  auto add = [&](const Spec& s, Section sec, std::string name, int team, int slot, ColumnKind kind, int mask) {
    Column c;
    c.name = std::move(name);
    c.feature = std::string(s.name);
    c.section = sec;
    c.group = std::string(s.group);
    c.team = team;
    c.slot = slot;
    c.unit = std::string(s.unit);
    c.kind = kind;
    c.mask = mask;
    c.shift = s.shift;
    c.scale = s.scale;
    c.description = std::string(s.description);
    columns_.push_back(std::move(c));
  };
  for (const Spec& s : kMeta) add(s, Section::Meta, "meta." + std::string(s.name), -1, -1, ColumnKind::Value, -1);
  const auto g = global_specs();
  for (int i = 0; i < kGlobalWidth; ++i) {
    const Spec& s = g[static_cast<std::size_t>(i)];
    const bool is_mask = i >= kMaskBallPos;
    int mask = -1;
    if (i <= kBallTeta) mask = kRowFeatureBegin + kMaskBallPos;
    else if (i <= kBallVTeta) mask = kRowFeatureBegin + kMaskBallVel;
    else if (i == kOffsideCount) mask = kRowFeatureBegin + kMaskOffsideLine;
    add(s, Section::Feature, std::string(s.name), -1, -1, is_mask ? ColumnKind::Mask : ColumnKind::Value, mask);
  }
  const auto p = player_specs();
  for (Team t : {Team::Ours, Team::Theirs}) {
    for (int slot = 0; slot < kSlotsPerTeam; ++slot) {
      const std::string prefix = (t == Team::Ours ? "tm" : "op") + std::to_string(slot + 1) + ".";
      for (int f = 0; f < kPlayerFeatureCount; ++f) {
        const auto pf = static_cast<PlayerFeature>(f);
        if (column(t, slot, pf) < 0) continue;
        const bool is_mask = f >= kMaskPresent;
        const int mask = pf == kMaskPresent ? -1 : kRowFeatureBegin + column(t, slot, player_mask_of(pf));
        add(p[static_cast<std::size_t>(f)], Section::Feature, prefix + std::string(p[static_cast<std::size_t>(f)].name),
            t == Team::Ours ? 0 : 1, slot, is_mask ? ColumnKind::Mask : ColumnKind::Value, mask);
      }
    }
  }
  for (const Spec& s : kLabels) add(s, Section::Label, "label." + std::string(s.name), -1, -1, ColumnKind::Value, -1);

  // FNV-1a over everything that defines the layout.
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](std::string_view s) {
    for (unsigned char c : s) { h ^= c; h *= 1099511628211ull; }
    h ^= 0xff;
    h *= 1099511628211ull;
  };
  for (const Column& c : columns_) {
    std::string num;
    append_number(num, c.shift);
    num += ' ';
    append_number(num, c.scale);
    mix(c.name); mix(c.unit); mix(num);
    mix(std::to_string(static_cast<int>(c.section)) + " " + std::to_string(static_cast<int>(c.kind)) + " " +
        std::to_string(c.mask));
  }
  mix("missing=nan;mask=1 known");
  hash_ = h;
}

int Schema::index(std::string_view name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i].name == name) return static_cast<int>(i);
  return -1;
}

std::string Schema::hash_hex() const { return hex16(hash_); }

std::string Schema::to_json() const {
  std::string o;
  o.reserve(1 << 18);
  o += "{\n  \"format\": \"fullback-dataset\",\n  \"version\": 1,\n  \"hash\": \"" + hash_hex() + "\",\n";
  o += "  \"dtype\": \"<f4\",\n  \"row_width\": " + std::to_string(width()) + ",\n";
  o += "  \"sections\": {\"meta\": [" + std::to_string(kRowMetaBegin) + ", " + std::to_string(kMetaCount) +
       "], \"features\": [" + std::to_string(kRowFeatureBegin) + ", " + std::to_string(kFeatureCount) +
       "], \"labels\": [" + std::to_string(kRowLabelBegin) + ", " + std::to_string(kLabelCount) + "]},\n";
  o += "  \"slots\": {\"per_team\": " + std::to_string(kSlotsPerTeam) + ", \"teammates\": {\"begin\": " +
       std::to_string(kRowFeatureBegin + kTeammateBegin) + ", \"width\": " + std::to_string(kTeammateSlotWidth) +
       "}, \"opponents\": {\"begin\": " + std::to_string(kRowFeatureBegin + kOpponentBegin) +
       ", \"width\": " + std::to_string(kOpponentSlotWidth) + "}},\n";
  o += "  \"missing\": {\"value\": \"nan\", \"mask_known\": 1, \"mask_missing\": 0, \"after_normalisation\": 0},\n";
  o += "  \"normalisation\": \"x' = (x - shift) * scale, then missing -> 0\",\n";
  o += "  \"truth_file_columns\": \"features\",\n";
  o += "  \"sortings\": [";
  for (int i = 0; i < kSortingCount; ++i) {
    if (i) o += ", ";
    append_json_string(o, sorting_name(static_cast<Sorting>(i)));
  }
  o += "],\n  \"labels\": {\"category\": [";
  for (int i = 0; i <= static_cast<int>(KickCategory::Clear); ++i) {
    if (i) o += ", ";
    append_json_string(o, kick_category_name(static_cast<KickCategory>(i)));
  }
  // Short names (the contract's): the code is the KickDescription value.
  static constexpr std::array<std::string_view, 9> kDescription{"none",    "direct", "lead",  "through", "cross",
                                                                "dribble", "hold",   "shoot", "clear"};
  static_assert(kDescription.size() == static_cast<std::size_t>(KickDescription::Clear) + 1);
  o += "], \"description\": [";
  for (std::size_t i = 0; i < kDescription.size(); ++i) {
    if (i) o += ", ";
    append_json_string(o, kDescription[i]);
  }
  o += "]},\n  \"play_modes\": [";
  for (int i = 0; i < static_cast<int>(PlayMode::Count_); ++i) {
    if (i) o += ", ";
    append_json_string(o, play_mode_name(static_cast<PlayMode>(i)));
  }
  o += "],\n  \"columns\": [\n";
  static constexpr std::array<std::string_view, 3> kSection{"meta", "feature", "label"};
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    const Column& c = columns_[i];
    o += "    {\"index\": " + std::to_string(i) + ", \"name\": ";
    append_json_string(o, c.name);
    o += ", \"feature\": ";
    append_json_string(o, c.feature);
    o += ", \"section\": ";
    append_json_string(o, kSection[static_cast<std::size_t>(c.section)]);
    o += ", \"group\": ";
    append_json_string(o, c.group);
    o += ", \"team\": " + std::string(c.team < 0 ? "null" : c.team == 0 ? "\"ours\"" : "\"theirs\"");
    o += ", \"slot\": " + (c.slot < 0 ? std::string("null") : std::to_string(c.slot));
    o += ", \"unit\": ";
    append_json_string(o, c.unit);
    o += ", \"kind\": ";
    append_json_string(o, c.kind == ColumnKind::Mask ? "mask" : "value");
    o += ", \"mask\": " + (c.mask < 0 ? std::string("null") : std::to_string(c.mask));
    o += ", \"shift\": ";
    append_number(o, c.shift);
    o += ", \"scale\": ";
    append_number(o, c.scale);
    o += ", \"description\": ";
    append_json_string(o, c.description);
    o += i + 1 < columns_.size() ? "},\n" : "}\n";
  }
  o += "  ]\n}\n";
  return o;
}

const Schema& dataset_schema() {
  static const Schema s;  // immutable once built; C++ guarantees one thread-safe construction
  return s;
}

void normalise_features(std::span<float> features) {
  const Schema& s = dataset_schema();
  const auto& cols = s.columns();
  const std::size_t n = std::min<std::size_t>(features.size(), kFeatureCount);
  for (std::size_t i = 0; i < n; ++i) {
    const Column& c = cols[kRowFeatureBegin + i];
    const float v = features[i];
    features[i] = std::isnan(v) ? 0.0f : static_cast<float>((v - c.shift) * c.scale);
  }
}

}  // namespace fullback::features

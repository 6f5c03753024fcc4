#include "formation.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fullback/sdk/plugin_params.h>

namespace fullback::formation {

Formation::Formation(std::vector<Sample> samples) : samples_(std::move(samples)) {
  std::vector<Vec2> balls;
  balls.reserve(samples_.size());
  for (const Sample& s : samples_) balls.push_back(s.ball);
  tri_ = Triangulation(balls);
}

Vec2 Formation::position(int unum, Vec2 focus) const {
  if (samples_.empty()) return {};
  const auto k = static_cast<std::size_t>(std::clamp(unum, 1, kPlayers) - 1);
  std::array<double, 3> w{};
  if (const int t = tri_.locate(focus, &w); t >= 0) {
    const auto& v = tri_.triangles()[static_cast<std::size_t>(t)].v;
    Vec2 p;
    for (int i = 0; i < 3; ++i) p += samples_[static_cast<std::size_t>(v[i])].players[k] * w[i];
    return p;
  }
  return samples_[static_cast<std::size_t>(tri_.nearest(focus))].players[k];
}

namespace {

constexpr std::array<std::string_view, kSituations> kNames{
    "play_on", "before_kick_off", "our_kick_off", "their_kick_off", "our_set_play", "their_set_play",
    "our_kick_in", "their_kick_in", "our_corner_kick", "their_corner_kick", "our_goal_kick", "their_goal_kick",
    "our_free_kick", "their_free_kick", "our_goalie_free_kick", "their_goalie_free_kick"};

std::optional<Situation> parse_situation(std::string_view s) {
  for (int i = 0; i < kSituations; ++i)
    if (kNames[static_cast<std::size_t>(i)] == s) return static_cast<Situation>(i);
  return std::nullopt;
}

}  // namespace

std::string_view situation_name(Situation s) { return kNames[static_cast<std::size_t>(s)]; }

Situation fallback_of(Situation s) {
  switch (s) {
    case Situation::BeforeKickOff: return Situation::TheirKickOff;
    case Situation::OurKickIn: case Situation::OurCornerKick: case Situation::OurGoalKick:
    case Situation::OurFreeKick: case Situation::OurGoalieFreeKick:
      return Situation::OurSetPlay;
    case Situation::TheirKickIn: case Situation::TheirCornerKick: case Situation::TheirGoalKick:
    case Situation::TheirFreeKick: case Situation::TheirGoalieFreeKick:
      return Situation::TheirSetPlay;
    default: return Situation::PlayOn;
  }
}

Situation situation_of(PlayMode m, Side ours) {
  const bool us = play_mode_side(m) == ours;
  switch (m) {
    case PlayMode::BeforeKickOff: return Situation::BeforeKickOff;
    // After a goal the side that conceded kicks off.
    case PlayMode::Goal_l: return ours == Side::Left ? Situation::TheirKickOff : Situation::OurKickOff;
    case PlayMode::Goal_r: return ours == Side::Right ? Situation::TheirKickOff : Situation::OurKickOff;
    case PlayMode::KickOff_l: case PlayMode::KickOff_r:
      return us ? Situation::OurKickOff : Situation::TheirKickOff;
    case PlayMode::KickIn_l: case PlayMode::KickIn_r:
      return us ? Situation::OurKickIn : Situation::TheirKickIn;
    case PlayMode::CornerKick_l: case PlayMode::CornerKick_r:
      return us ? Situation::OurCornerKick : Situation::TheirCornerKick;
    case PlayMode::GoalKick_l: case PlayMode::GoalKick_r:
      return us ? Situation::OurGoalKick : Situation::TheirGoalKick;
    case PlayMode::GoalieCatchBall_l: case PlayMode::GoalieCatchBall_r:
      return us ? Situation::OurGoalieFreeKick : Situation::TheirGoalieFreeKick;
    case PlayMode::FreeKick_l: case PlayMode::FreeKick_r: case PlayMode::IndFreeKick_l: case PlayMode::IndFreeKick_r:
      return us ? Situation::OurFreeKick : Situation::TheirFreeKick;
    default: break;
  }
  // Fouls, offside, back pass, ...: a free kick for the other side of the offender.
  const Side s = play_mode_side(m);
  if (s == Side::Neutral || m == PlayMode::PlayOn || m == PlayMode::DropBall) return Situation::PlayOn;
  return s == ours ? Situation::TheirFreeKick : Situation::OurFreeKick;
}

FormationSet FormationSet::load_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParamError(path + ": formation file cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

FormationSet FormationSet::parse(std::string_view text, const std::string& source_name) {
  const Params table = Params::from_toml(text, source_name, "formation file");
  std::array<std::vector<Sample>, kSituations> samples;
  for (const std::string& key : table.keys()) {
    const ParamValue* v = table.find(key);
    const std::string where = v->key_where.str() + ": key '" + key + "' for formation file";
    const auto cut = key.find_last_of('_');
    const bool numbered = cut != std::string::npos && cut + 1 < key.size() &&
                          std::all_of(key.begin() + static_cast<long>(cut) + 1, key.end(), [](char c) { return c >= '0' && c <= '9'; });
    const auto sit = numbered ? parse_situation(std::string_view(key).substr(0, cut)) : std::nullopt;
    if (!sit) throw ParamError(where + ": expected <situation>_<n> with a situation of play_on, our_kick_off, "
                                       "their_kick_off, our_set_play, their_set_play, our_/their_ kick_in, corner_kick, "
                                       "goal_kick, free_kick, goalie_free_kick, before_kick_off");
    const auto xs = table.get<std::vector<double>>(key, {.min = -60, .max = 60});
    if (xs.size() != 2 + 2 * kPlayers)
      throw ParamError(v->where.str() + ": key '" + key + "' for formation file needs 24 numbers (ball x, y, then x, y of players 1..11), got " +
                       std::to_string(xs.size()));
    Sample s;
    s.ball = {xs[0], xs[1]};
    for (int i = 0; i < kPlayers; ++i) s.players[static_cast<std::size_t>(i)] = {xs[2 + 2 * static_cast<std::size_t>(i)], xs[3 + 2 * static_cast<std::size_t>(i)]};
    auto& list = samples[static_cast<std::size_t>(*sit)];
    for (const Sample& o : list)
      if (o.ball.dist2(s.ball) < 1e-6)
        throw ParamError(v->where.str() + ": key '" + key + "' for formation file repeats ball position (" +
                         std::to_string(s.ball.x) + ", " + std::to_string(s.ball.y) + ") of another " +
                         std::string(situation_name(*sit)) + " sample");
    list.push_back(s);
  }
  if (samples[static_cast<std::size_t>(Situation::PlayOn)].empty())
    throw ParamError(source_name + ": formation file has no play_on samples (play_on_1 = [...]); every situation falls back to play_on");
  FormationSet set;
  for (int i = 0; i < kSituations; ++i)
    set.sets_[static_cast<std::size_t>(i)] = Formation(std::move(samples[static_cast<std::size_t>(i)]));
  return set;
}

const Formation& FormationSet::of(Situation s) const {
  for (int guard = 0; guard < 4; ++guard) {
    const Formation& f = sets_[static_cast<std::size_t>(s)];
    if (!f.empty()) return f;
    s = fallback_of(s);
  }
  return sets_[static_cast<std::size_t>(Situation::PlayOn)];
}

}  // namespace fullback::formation

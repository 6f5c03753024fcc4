#pragma once
// A formation: samples "ball at B -> players 1..11 at P1..P11", and the home positions for any
// ball position by barycentric interpolation inside the samples' Delaunay triangulation (the
// nearest sample outside it). A FormationSet holds one formation per situation (play on,
// kick-offs, set plays), read from a flat TOML file:
//
//   # <situation>_<n> = [ball_x, ball_y, x1, y1, x2, y2, ..., x11, y11]   (24 numbers)
//   play_on_1 = [0, 0, -50, 0, -35, -20, ...]
//
// Situations missing from the file fall back to a more general one, finally to play_on.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fullback/sdk/geom/vector2.h>
#include <fullback/sdk/types.h>

#include "delaunay.h"

namespace fullback::formation {

inline constexpr int kPlayers = 11;
using Positions = std::array<Vec2, kPlayers>;

struct Sample {
  Vec2 ball;
  Positions players;
};

class Formation {
 public:
  Formation() = default;
  /// Samples with distinct ball positions (the caller checks).
  explicit Formation(std::vector<Sample> samples);
  bool empty() const { return samples_.empty(); }
  const std::vector<Sample>& samples() const { return samples_; }
  const Triangulation& triangulation() const { return tri_; }
  /// Home of player unum (1..11) for ball position `focus`.
  Vec2 position(int unum, Vec2 focus) const;

 private:
  std::vector<Sample> samples_;
  Triangulation tri_;
};

enum class Situation : int {
  PlayOn, BeforeKickOff, OurKickOff, TheirKickOff, OurSetPlay, TheirSetPlay,
  OurKickIn, TheirKickIn, OurCornerKick, TheirCornerKick, OurGoalKick, TheirGoalKick,
  OurFreeKick, TheirFreeKick, OurGoalieFreeKick, TheirGoalieFreeKick, Count_
};
inline constexpr int kSituations = static_cast<int>(Situation::Count_);
/// Key prefix in the file: "play_on", "our_kick_off", "their_corner_kick", ...
std::string_view situation_name(Situation s);
/// The more general situation used when `s` has no samples (play_on falls back to itself).
Situation fallback_of(Situation s);
/// The situation of a play mode, for the team playing on side `ours`.
Situation situation_of(PlayMode m, Side ours);

class FormationSet {
 public:
  /// Reads a formation file. Throws ParamError naming the file (and line:column) on a missing
  /// file, a bad key, a sample of the wrong size or out of the pitch, a duplicate ball position,
  /// or no play_on samples.
  static FormationSet load_file(const std::string& path);
  static FormationSet parse(std::string_view text, const std::string& source_name);

  /// The formation used in situation s (after fallbacks; never empty once loaded).
  const Formation& of(Situation s) const;
  bool has_own(Situation s) const { return !sets_[static_cast<int>(s)].empty(); }

 private:
  std::array<Formation, kSituations> sets_;
};

}  // namespace fullback::formation

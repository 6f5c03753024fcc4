#pragma once
// A compact description of one situation ("self at (10, 0) facing the goal, ball at its feet,
// their goalie at (50, 0)") that becomes the WorldState a plugin decides on. Built in C++:
//
//   auto s = fullback::testkit::Scenario{}.self(9, {10, 0}).ball({10.5, 0}).opponent(1, {50, 0}, true);
//
// or read from a TOML file (see docs/plugins.md). Derived fields (kickable, distances) are
// filled the way the world model fills them.
#include <filesystem>
#include <string_view>

#include <fullback/sdk/export.h>
#include <fullback/sdk/world_state.h>
#include <fullback/sdk/world_view.h>

namespace fullback::testkit {

class FULLBACK_SDK_API Scenario {
 public:
  /// Self number 1 of the left team at the centre, ball at the centre, play on, cycle 1.
  Scenario();
  Scenario(const Scenario&);
  Scenario& operator=(const Scenario&);

  static Scenario from_toml(std::string_view text, std::string_view source_name = "<scenario>");
  static Scenario from_file(const std::filesystem::path& file);

  Scenario& time(int cycle);
  Scenario& play_mode(PlayMode m);
  Scenario& source(WorldSource s);
  Scenario& side(Side s);
  Scenario& self(int unum, Vec2 pos, double body = 0.0, Vec2 vel = {});
  Scenario& goalie(bool is_goalie = true);
  Scenario& neck(double neck_deg);
  Scenario& view_width(ViewWidth w);
  Scenario& stamina(double s);
  Scenario& ball(Vec2 pos, Vec2 vel = {}, int pos_count = 0);
  Scenario& teammate(int unum, Vec2 pos, Vec2 vel = {}, int pos_count = 0);
  /// Our goalie, seen as a teammate (self's goalie flag is goalie()).
  Scenario& goalie_teammate(int unum, Vec2 pos, int pos_count = 0);
  Scenario& opponent(int unum, Vec2 pos, bool is_goalie = false, Vec2 vel = {}, int pos_count = 0);
  /// A player seen without team or number.
  Scenario& unknown_player(Vec2 pos, int pos_count = 0);

  SelfInfo& self_info() { return state_.self; }
  BallInfo& ball_info() { return state_.ball; }
  WorldState& raw_state() { return state_; }
  GameParams& game_params() { return params_; }

  /// The state with derived fields filled and params pointing into this scenario (which must
  /// outlive it).
  const WorldState& state() const;
  WorldView view() const { return WorldView(state()); }

 private:
  enum class Relation : std::int8_t { Unknown = 0, Teammate = 1, Opponent = -1 };
  PlayerInfo& add_player(Relation rel, int unum, Vec2 pos, Vec2 vel, int pos_count);
  GameParams params_;
  mutable WorldState state_;
  std::array<Relation, kMaxPlayers> relation_{};  ///< to self, whatever side self plays on
};

}  // namespace fullback::testkit

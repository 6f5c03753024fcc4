#pragma once
// The whole simulated match as plain values: copying a MatchState copies the match.
#include <array>
#include <cstdint>

#include <fullback/sdk/geom/vector2.h>
#include <fullback/sdk/types.h>
#include <fullback/sim/ball_state.h>
#include <fullback/sim/player_state.h>
#include <fullback/sim/referee_state.h>

namespace fullback::sim {

inline constexpr int kTeamSize = 11;
inline constexpr int kPlayerSlots = 2 * kTeamSize;

/// Slot of a player in MatchState::players: left 0..10, right 11..21 (unum 1..11).
constexpr int player_index(Side side, int unum) {
  return (side == Side::Right ? kTeamSize : 0) + (unum - 1);
}

struct MatchState {
  int time = 0;                 ///< server cycle
  int stoppage_time = 0;        ///< steps since the cycle counter last advanced
  PlayMode play_mode = PlayMode::BeforeKickOff;
  std::array<int, 2> score{0, 0};     ///< [left, right]
  Ball ball;
  std::array<Player, kPlayerSlots> players{};

  int ball_holder = kNoPlayer;  ///< goalie holding the ball (free kick after a catch)
  Side kick_off_side = Side::Left;  ///< side entitled to the current/next restart (Neutral: drop ball)
  Vec2 wind;                    ///< wind vector (docs/physics.md §3.1), reversed at half time
  double wind_rand = 0;
  RefereeState referee;

  Player& player(Side side, int unum) { return players[player_index(side, unum)]; }
  const Player& player(Side side, int unum) const { return players[player_index(side, unum)]; }
};

}  // namespace fullback::sim

#pragma once
// Fullback's teammate messages: what one player tells his team with `say`, packed into
// say_msg_size (10) characters of the say alphabet (docs/protocol.md §6.3, docs/physics.md §11).
// Coordinates are in the own-team frame, which speaker and listener share. A message is one
// tag character and nine mixed-radix digits in base 74 (the say alphabet):
//   'b' ball:    ball position (0.1 m), velocity (0.01 m/cycle), the ball's age at the speaker
//                (cycles since he saw it, 0..3) and the speaker's own position (0.5 m).
//   'p' players: two players (team, number, position at 0.25 m, age 0..3).
// Anything else (another team's format, a truncated or altered text) decodes to nothing.
// No allocation: the text is a FixedText.
#include <array>
#include <optional>
#include <string_view>

#include <fullback/sdk/commands.h>
#include <fullback/sdk/geom/vector2.h>

namespace fullback::protocol {

inline constexpr int kTeamMessageLength = 10;
inline constexpr int kTeamMessageMaxAge = 3;

struct HeardBall {
  Vec2 pos;
  Vec2 vel;
  int age = 0;        ///< cycles since the speaker saw the ball (0..3)
  Vec2 speaker_pos;   ///< the speaker's own position
};

struct HeardPlayer {
  bool ours = true;   ///< the speaker's (and listener's) team
  int unum = 1;       ///< 1..11
  Vec2 pos;
  int age = 0;        ///< 0..3
};

struct TeamMessage {
  enum class Kind : unsigned char { Ball, Players } kind = Kind::Ball;
  HeardBall ball;                     ///< Kind::Ball
  std::array<HeardPlayer, 2> players; ///< Kind::Players
};

using TeamMessageText = FixedText<kTeamMessageLength>;

/// Encodes a message; values outside the ranges are clamped (positions to x in [-57.5, 57.5],
/// y in [-39, 39], velocities to [-3, 3], ages to [0, 3], numbers to [1, 11]).
TeamMessageText encode_team_message(const TeamMessage& m);

/// Decodes a teammate's text; nothing when it is not a Fullback team message.
std::optional<TeamMessage> decode_team_message(std::string_view text);

}  // namespace fullback::protocol

#pragma once
// The world as a decision sees it: plain values, no allocation, the same layout for the noisy
// world model (WM) and the fullstate world model (FWM). Coordinates are in the OWN-TEAM frame:
// our team always attacks towards +x (the server's global frame mirrored for the right side),
// angles are degrees in that frame. Counts are cycles since last observed (0 = this cycle).
#include <array>
#include <cstdint>

#include <fullback/sdk/commands.h>
#include <fullback/sdk/geom/vector2.h>
#include <fullback/sdk/params.h>
#include <fullback/sdk/types.h>

namespace fullback {

/// Which model a WorldState came from. Always explicit: decisions log the source they used.
enum class WorldSource : std::uint8_t { Noisy, Fullstate };

/// Count value for "never observed".
inline constexpr int kNeverSeen = 1000;

/// Everything the server tells about the game rules: fixed after connection.
struct GameParams {
  ServerParams server;
  PlayerParams player;
  std::array<PlayerType, kMaxPlayerTypes> types{};
  int type_count = 1;
  const PlayerType& type(int id) const { return types[(id >= 0 && id < type_count) ? id : 0]; }
};

struct BallInfo {
  Vec2 pos;
  Vec2 vel;
  int pos_count = kNeverSeen;
  int vel_count = kNeverSeen;
  bool pos_valid() const { return pos_count < kNeverSeen; }
};

struct PlayerInfo {
  Side side = Side::Neutral;  ///< Neutral: team unknown
  int unum = 0;               ///< 0: number unknown
  bool goalie = false;
  int type_id = -1;           ///< -1: unknown type
  Vec2 pos;
  Vec2 vel;
  double body = 0;            ///< global (own-team frame) body direction, degrees
  double face = 0;            ///< global head direction, degrees
  int pos_count = kNeverSeen;
  int vel_count = kNeverSeen;
  int body_count = kNeverSeen;
  int face_count = kNeverSeen;
  bool tackling = false;
  bool kicking = false;
  bool charged = false;       ///< foul-charged (fullstate only)
  Card card = Card::None;
  bool pointing = false;
  double point_dir = 0;       ///< global pointing direction, degrees
  int point_count = kNeverSeen;
  double stamina = -1;        ///< -1: unknown
  int stamina_count = kNeverSeen;
  double dist_from_self = 0;  ///< filled by the world model
  double dist_from_ball = 0;
};

struct SelfInfo {
  Side side = Side::Neutral;
  int unum = 0;
  bool goalie = false;
  int type_id = 0;
  Vec2 pos;
  Vec2 vel;
  double body = 0;            ///< global body direction, degrees
  double neck = 0;            ///< relative to body, degrees
  double face = 0;            ///< body + neck
  int pos_count = kNeverSeen;
  int vel_count = kNeverSeen;
  int body_count = kNeverSeen;
  double pos_error = 0;       ///< estimated localization error radius, metres
  double stamina = 8000;
  double effort = 1;
  double recovery = 1;
  double stamina_capacity = 130600;
  ViewWidth view_width = ViewWidth::Normal;
  ViewQuality view_quality = ViewQuality::High;
  double focus_dist = 0;
  double focus_dir = 0;       ///< relative to head, degrees
  int arm_movable = 0;
  int arm_expires = 0;
  int tackle_expires = 0;     ///< > 0: frozen after a tackle
  int foul_charged = 0;
  Card card = Card::None;
  bool collided_ball = false;
  bool collided_player = false;
  bool collided_post = false;
  // Derived each cycle by the world model:
  bool kickable = false;
  double ball_dist = 0;
  double tackle_probability = 0;
  double foul_probability = 0;
  double catch_probability = 0;  ///< goalie: 0 outside the catchable area
};

struct HeardMessage {
  enum class From : std::uint8_t { Referee, Self, Teammate, Opponent, Coach, OnlineCoachOurs, OnlineCoachTheirs };
  From from = From::Referee;
  int time = 0;
  int unum = 0;               ///< teammate's number when known
  double dir = 0;             ///< relative to body, degrees
  FixedText<128> text;
};

inline constexpr int kMaxPlayers = 22;   ///< players other than self, known + unknown
inline constexpr int kMaxHeard = 8;

struct WorldState {
  WorldSource source = WorldSource::Noisy;
  bool valid = false;          ///< false until the model has a usable estimate
  int time = 0;                ///< server cycle
  int stoppage_steps = 0;      ///< steps since the cycle counter last advanced (stoppages)
  PlayMode play_mode = PlayMode::BeforeKickOff;
  int our_score = 0;
  int their_score = 0;
  FixedText<16> our_team_name;
  FixedText<16> their_team_name;

  SelfInfo self;
  BallInfo ball;
  std::array<PlayerInfo, kMaxPlayers> players{};  ///< everyone but self, [0, player_count)
  int player_count = 0;

  double offside_line_x = 0;   ///< own-team frame: opponents' second-last defender (or ball)
  int offside_line_count = kNeverSeen;

  std::array<HeardMessage, kMaxHeard> heard{};    ///< messages heard this cycle
  int heard_count = 0;
  PlayMode last_referee_mode = PlayMode::BeforeKickOff;

  const GameParams* params = nullptr;             ///< owned by the runtime, never null when valid
};

}  // namespace fullback

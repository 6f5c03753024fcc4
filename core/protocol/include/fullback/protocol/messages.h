#pragma once
// Decoded server messages. Decoding is zero-copy: every std::string_view points into the
// datagram buffer, which must outlive the message. Fixed-capacity arrays, so decoding
// allocates nothing.
#include <array>
#include <cstdint>
#include <string_view>

#include <fullback/sdk/types.h>

namespace fullback::protocol {

enum class MessageType : std::uint8_t {
  Unknown,          ///< parsed as an S-expression, but not a message we know
  Malformed,        ///< not a well-formed S-expression
  Init,             ///< (init l 1 before_kick_off) / coach (init l ok) / trainer (init ok)
  Reconnect,        ///< (reconnect l before_kick_off)
  Error,            ///< (error <token ...>)
  Warning,          ///< (warning <token ...>)
  Ok,               ///< (ok <what> ...)
  ServerParam,
  PlayerParam,
  PlayerTypeMsg,
  See,
  SenseBody,
  Hear,
  Fullstate,
  ChangePlayerType,
  Think,
  Score,
  SeeGlobal,        ///< online coach / trainer visual message
  Count_
};

// ---- init / reconnect / error --------------------------------------------------------
struct InitReply {
  Side side = Side::Neutral;
  int unum = 0;               ///< 0 for coach/trainer replies
  PlayMode play_mode = PlayMode::BeforeKickOff;
  bool ok_form = false;       ///< coach "(init l ok)" / trainer "(init ok)"
};

/// (error ...), (warning ...) and (ok ...): the first token and the raw remainder.
struct Reply {
  std::string_view what;      ///< e.g. "illegal_command_form", "synch_see", "compression"
  std::string_view rest;      ///< the rest of the message body, trimmed, possibly empty
};

// ---- see -----------------------------------------------------------------------------
/// Landmark ids follow the server's order (docs/protocol.md §6.1.2): 0 = (f c) ... 54 = (f l b 30);
/// goals are 8 = (g r) and 11 = (g l). kLandmarkUnknown for the close forms (F) and (G).
inline constexpr std::int8_t kLandmarkUnknown = -1;
inline constexpr int kLandmarkCount = 55;

enum class LineId : std::uint8_t { Left, Right, Top, Bottom };

struct SeenLandmark {
  std::int8_t id = kLandmarkUnknown;
  bool close = false;         ///< (F)/(G): within visible_distance, outside the view cone
  bool goal = false;
  double dist = 0;
  double dir = 0;
  bool has_change = false;
  double dist_change = 0;
  double dir_change = 0;
};

struct SeenLine {
  LineId id = LineId::Left;
  double dist = 0;
  double dir = 0;
};

struct SeenBall {
  bool close = false;         ///< (B)
  double dist = 0;
  double dir = 0;
  bool has_change = false;
  double dist_change = 0;
  double dir_change = 0;
};

struct SeenPlayer {
  std::string_view team;      ///< empty when the team is unknown: (p) or (P)
  int unum = 0;               ///< 0 when unknown
  bool goalie = false;
  bool close = false;         ///< (P)
  double dist = 0;
  double dir = 0;
  bool has_change = false;
  double dist_change = 0;
  double dir_change = 0;
  bool has_body = false;      ///< body and head directions present (full form)
  double body = 0;            ///< relative to the observer's head
  double head = 0;
  bool pointing = false;
  double point_dir = 0;
  bool tackling = false;      ///< "t"
  bool kicking = false;       ///< "k"
};

struct SeeMessage {
  int time = 0;
  std::array<SeenLandmark, 64> landmarks{};
  int landmark_count = 0;
  std::array<SeenLine, 4> lines{};
  int line_count = 0;
  bool has_ball = false;
  SeenBall ball;
  std::array<SeenPlayer, 32> players{};
  int player_count = 0;
};

// ---- sense_body ----------------------------------------------------------------------
struct SenseBodyMessage {
  int time = 0;
  ViewQuality view_quality = ViewQuality::High;
  ViewWidth view_width = ViewWidth::Normal;
  double stamina = 0;
  double effort = 0;
  double capacity = 0;
  double speed = 0;           ///< Q(|v|, 0.01)
  double speed_dir = 0;       ///< relative to head, truncated degrees
  double neck = 0;            ///< head_angle, relative to body, truncated degrees
  int kick_count = 0, dash_count = 0, turn_count = 0, say_count = 0, turn_neck_count = 0;
  int catch_count = 0, move_count = 0, change_view_count = 0, change_focus_count = 0;
  int arm_movable = 0, arm_expires = 0, arm_count = 0;
  double arm_target_dist = 0, arm_target_dir = 0;
  Side focus_side = Side::Neutral;  ///< attentionto target; Neutral = none
  int focus_unum = 0;
  int focus_count = 0;
  int tackle_expires = 0, tackle_count = 0;
  bool collision_ball = false, collision_player = false, collision_post = false;
  int foul_charged = 0;
  Card card = Card::None;
  double focus_dist = 0;      ///< focus_point distance
  double focus_dir = 0;       ///< focus_point direction, relative to head
};

// ---- hear ----------------------------------------------------------------------------
struct HearMessage {
  enum class Sender : std::uint8_t { Referee, Self, Teammate, Opponent, Coach, OnlineCoachLeft, OnlineCoachRight, Unknown };
  int time = 0;
  Sender sender = Sender::Unknown;
  bool has_dir = false;
  double dir = 0;             ///< relative to the listener's body, truncated degrees
  int unum = 0;               ///< teammate number; 0 when not given
  bool partial = false;       ///< (hear T our 5) / (hear T opp): text withheld
  std::string_view text;      ///< unquoted text, referee token, or the clang S-expression
  bool has_play_mode = false; ///< referee message that names a play mode
  PlayMode play_mode = PlayMode::BeforeKickOff;
  /// Coach/trainer form (hear T (p "TEAM" UNUM [goalie]) "MSG"): the speaker's team name
  /// (sender Unknown, since the decoder does not know which team is ours) and goalie mark.
  std::string_view team;
  bool goalie = false;
};

// ---- fullstate -----------------------------------------------------------------------
struct FullstatePlayer {
  Side side = Side::Neutral;
  int unum = 0;
  bool goalie = false;
  int type_id = 0;
  double x = 0, y = 0, vx = 0, vy = 0;
  double body = 0;            ///< global, degrees
  double neck = 0;            ///< relative to body, degrees
  bool pointing = false;
  double arm_dist = 0;
  double arm_dir_rad = 0;     ///< radians, as the server sends it
  double focus_dist = 0, focus_dir = 0;
  double stamina = 0, effort = 0, recovery = 0, capacity = 0;
  bool tackling = false, kicking = false, charged = false;
  Card card = Card::None;
};

struct FullstateMessage {
  int time = 0;
  PlayMode play_mode = PlayMode::BeforeKickOff;
  ViewQuality view_quality = ViewQuality::High;
  ViewWidth view_width = ViewWidth::Normal;
  int kick_count = 0, dash_count = 0, turn_count = 0, catch_count = 0, move_count = 0;
  int turn_neck_count = 0, change_view_count = 0, say_count = 0, change_focus_count = 0;
  int arm_movable = 0, arm_expires = 0, arm_count = 0;
  double arm_target_dist = 0, arm_target_dir = 0;
  int our_score = 0, their_score = 0;
  double ball_x = 0, ball_y = 0, ball_vx = 0, ball_vy = 0;
  std::array<FullstatePlayer, 22> players{};
  int player_count = 0;
};

// ---- small ones ----------------------------------------------------------------------
struct ChangePlayerTypeMessage {
  int unum = 0;
  bool has_type = false;      ///< teammates carry the type, opponents do not
  int type_id = 0;
  bool goalie_form = false;   ///< (change_player_type l 1 goalie), v >= 16
  Side side = Side::Neutral;
};

struct ScoreMessage { int time = 0; int our = 0; int their = 0; };

// ---- coach / trainer global view -------------------------------------------------------
/// One player of (see_global ...): global, unmirrored coordinates (docs/protocol.md §11).
struct GlobalPlayer {
  std::string_view team;      ///< team name as sent (without quotes)
  int unum = 0;
  bool goalie = false;
  double x = 0, y = 0, vx = 0, vy = 0;
  double body = 0;            ///< global body direction, degrees
  double neck = 0;            ///< relative to body, degrees
  bool pointing = false;
  double point_dir = 0;       ///< global pointing direction, degrees
  bool tackling = false, kicking = false, charged = false;
  Card card = Card::None;
};

struct SeeGlobalMessage {
  int time = 0;
  bool has_ball = false;
  double ball_x = 0, ball_y = 0, ball_vx = 0, ball_vy = 0;
  std::array<GlobalPlayer, 22> players{};
  int player_count = 0;
};

}  // namespace fullback::protocol

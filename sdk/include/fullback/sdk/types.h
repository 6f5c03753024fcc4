#pragma once
// Small enumerations shared by every layer: sides, play modes, view widths, cards.
#include <cstdint>
#include <optional>
#include <string_view>

#include <fullback/sdk/export.h>

namespace fullback {

enum class Side : std::int8_t { Neutral = 0, Left = 1, Right = -1 };

/// +1 for left, -1 for right: multiplies own-team-frame coordinates into the global frame.
constexpr int side_sign(Side s) { return s == Side::Right ? -1 : 1; }
constexpr Side opposite(Side s) { return s == Side::Left ? Side::Right : s == Side::Right ? Side::Left : Side::Neutral; }
constexpr char side_char(Side s) { return s == Side::Left ? 'l' : s == Side::Right ? 'r' : 'n'; }

/// Play modes in the server's table order (docs/protocol.md §10).
enum class PlayMode : std::uint8_t {
  BeforeKickOff, TimeOver, PlayOn, KickOff_l, KickOff_r, KickIn_l, KickIn_r,
  FreeKick_l, FreeKick_r, CornerKick_l, CornerKick_r, GoalKick_l, GoalKick_r,
  Goal_l, Goal_r, DropBall, Offside_l, Offside_r, PenaltyKick_l, PenaltyKick_r,
  FirstHalfOver, Pause, HumanJudge, FoulCharge_l, FoulCharge_r, FoulPush_l,
  FoulPush_r, FoulMultipleAttack_l, FoulMultipleAttack_r, FoulBallout_l,
  FoulBallout_r, BackPass_l, BackPass_r, FreeKickFault_l, FreeKickFault_r,
  CatchFault_l, CatchFault_r, IndFreeKick_l, IndFreeKick_r, PenaltySetup_l,
  PenaltySetup_r, PenaltyReady_l, PenaltyReady_r, PenaltyTaken_l, PenaltyTaken_r,
  PenaltyMiss_l, PenaltyMiss_r, PenaltyScore_l, PenaltyScore_r, IllegalDefense_l,
  IllegalDefense_r,
  // Not a server mode: fullstate's name for a free kick after a goalie catch.
  GoalieCatchBall_l, GoalieCatchBall_r,
  Count_
};

/// Server name of a play mode ("play_on", "kick_off_l", ...).
FULLBACK_SDK_API std::string_view play_mode_name(PlayMode m);
/// Parses a server play-mode name; nullopt for unknown names.
FULLBACK_SDK_API std::optional<PlayMode> parse_play_mode(std::string_view name);
/// The side a set play belongs to (kicking side; offending side for faults); Neutral otherwise.
FULLBACK_SDK_API Side play_mode_side(PlayMode m);

enum class ViewWidth : std::uint8_t { Narrow, Normal, Wide };
enum class ViewQuality : std::uint8_t { High, Low };
FULLBACK_SDK_API std::string_view view_width_name(ViewWidth w);
FULLBACK_SDK_API std::optional<ViewWidth> parse_view_width(std::string_view name);
/// Visible angle in degrees for protocol >= 18 (synch see): 60 / 120 / 180.
constexpr double visible_angle_deg(ViewWidth w, double visible_angle = 90.0) {
  return w == ViewWidth::Narrow ? visible_angle * 2.0 / 3.0 : w == ViewWidth::Normal ? visible_angle * 4.0 / 3.0 : visible_angle * 2.0;
}
/// Cycles between see messages in synch-see mode (protocol >= 18).
constexpr int see_period_cycles(ViewWidth w) { return w == ViewWidth::Narrow ? 1 : w == ViewWidth::Normal ? 2 : 3; }

enum class Card : std::uint8_t { None, Yellow, Red };

}  // namespace fullback

#pragma once
// The feature row's layout (the Cyrus 2021 paper's Tables 2 and 3), as compile-time indices:
// a global block (ball and other), then 11 teammate slots and 11 opponent slots, each slot a
// block of values followed by its masks. Slots are canonical: teammate slot i holds shirt
// number i + 1 (the holder included), opponent slot i shirt number i + 1; players whose number
// the world model does not know fill the free slots in the world model's order. A sorting
// (sorting.h) only permutes whole slot blocks within a team. Names, units and normalisation of
// every column are in schema.h; docs/dataset.md gives each definition.
#include <cstddef>

namespace fullback::features {

/// Missing values are NaN in the value column and 0 in its mask column (1: known).
inline constexpr int kSlotsPerTeam = 11;

/// Global block: ball (Table 2), dribble free distances, cycle, offside count, then masks.
enum GlobalFeature : int {
  kBallX, kBallY, kBallRX, kBallRY, kBallR, kBallTeta,
  kBallVX, kBallVY, kBallVR, kBallVTeta,
  kDribbleFree0,                              // 12 sectors: kDribbleFree0 + k, k = 0..11
  kCycle = kDribbleFree0 + 12,
  kOffsideCount,
  kMaskBallPos,                               // ball_x .. ball_teta
  kMaskBallVel,                               // ball_vx .. ball_vteta
  kMaskOffsideLine,                           // offside_count
  kGlobalWidth
};
inline constexpr int kDribbleSectors = 12;

/// One player slot (Table 3). Teammate slots have every entry; opponent slots skip the entries
/// marked "teammates only" (their block is the same list without them, in the same order).
enum PlayerFeature : int {
  kSide, kUnum, kBody, kFace, kTackling, kKicking, kCard,
  kTypeDashRate, kTypeEffortMax, kTypeEffortMin, kTypeKickableDist, kTypeMarginDist,
  kTypeKickPowerRate, kTypeDecay, kTypeSize, kTypeSpeedMax,
  kX, kY, kRX, kRY, kR, kTeta,
  kOffside,                                   // teammates only
  kVX, kVY, kVR, kVTeta,
  kPosCount, kVelCount,
  kIsKicker,                                  // teammates only
  kFreePassAngle, kDirectPassDist, kNearestOppDist,  // teammates only
  kGCA, kGCD,
  kFreeShootAngle,                            // teammates only
  kStamina, kStaminaCount,
  kMaskPresent,   // the slot holds a player (0: every column of the slot NaN / 0)
  kMaskUnum,      // unum
  kMaskType,      // the 9 type parameters
  kMaskBody,      // body
  kMaskFace,      // face
  kMaskVel,       // vx .. vteta, vel_count
  kMaskStamina,   // stamina, stamina_count
  kPlayerFeatureCount
};
inline constexpr int kTypeParamCount = 9;

constexpr bool teammate_only(PlayerFeature f) {
  return f == kOffside || f == kIsKicker || f == kFreePassAngle || f == kDirectPassDist || f == kNearestOppDist ||
         f == kFreeShootAngle;
}
inline constexpr int kTeammateSlotWidth = kPlayerFeatureCount;
inline constexpr int kOpponentSlotWidth = kPlayerFeatureCount - 6;

namespace detail {
struct OpponentOffsets {
  int at[kPlayerFeatureCount];
};
constexpr OpponentOffsets make_opponent_offsets() {
  OpponentOffsets o{};
  int n = 0;
  for (int i = 0; i < kPlayerFeatureCount; ++i) o.at[i] = teammate_only(static_cast<PlayerFeature>(i)) ? -1 : n++;
  return o;
}
inline constexpr OpponentOffsets kOpponentOffsets = make_opponent_offsets();
}  // namespace detail

/// Column of a player feature inside an opponent slot; -1 for teammate-only features.
constexpr int opponent_offset(PlayerFeature f) { return detail::kOpponentOffsets.at[f]; }

inline constexpr int kTeammateBegin = kGlobalWidth;
inline constexpr int kOpponentBegin = kTeammateBegin + kSlotsPerTeam * kTeammateSlotWidth;
inline constexpr int kFeatureCount = kOpponentBegin + kSlotsPerTeam * kOpponentSlotWidth;

enum class Team : unsigned char { Ours, Theirs };

/// First feature column of a slot (0..10) of a team.
constexpr int slot_begin(Team t, int slot) {
  return t == Team::Ours ? kTeammateBegin + slot * kTeammateSlotWidth : kOpponentBegin + slot * kOpponentSlotWidth;
}
constexpr int slot_width(Team t) { return t == Team::Ours ? kTeammateSlotWidth : kOpponentSlotWidth; }
/// Feature column of `f` in a slot; -1 when the team's slots have no such column.
constexpr int column(Team t, int slot, PlayerFeature f) {
  const int off = t == Team::Ours ? static_cast<int>(f) : opponent_offset(f);
  return off < 0 ? -1 : slot_begin(t, slot) + off;
}

}  // namespace fullback::features

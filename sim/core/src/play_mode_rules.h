#pragma once
// Classification of play modes used by the step order, the commands and the referees.
#include <fullback/sdk/types.h>

namespace fullback::sim::detail {

using PM = PlayMode;

/// Modes in which objects move but the clock stops (docs/physics.md §2): goals and infringements.
constexpr bool is_stoppage_mode(PM m) {
  switch (m) {
    case PM::Goal_l: case PM::Goal_r: case PM::Offside_l: case PM::Offside_r:
    case PM::IllegalDefense_l: case PM::IllegalDefense_r: case PM::FoulCharge_l: case PM::FoulCharge_r:
    case PM::FoulPush_l: case PM::FoulPush_r: case PM::BackPass_l: case PM::BackPass_r:
    case PM::FreeKickFault_l: case PM::FreeKickFault_r: case PM::CatchFault_l: case PM::CatchFault_r:
      return true;
    default:
      return false;
  }
}

/// Modes in which a kick is a fault (docs/physics.md §7).
constexpr bool kick_forbidden(PM m) {
  return m == PM::BeforeKickOff || m == PM::TimeOver || is_stoppage_mode(m);
}

/// Modes in which a successful tackle does nothing (§8.1: the kick list minus catch_fault).
constexpr bool tackle_forbidden(PM m) {
  return kick_forbidden(m) && m != PM::CatchFault_l && m != PM::CatchFault_r;
}

constexpr bool is_penalty_mode(PM m) {
  return m >= PM::PenaltySetup_l && m <= PM::PenaltyScore_r;
}

constexpr bool is_penalty_over_mode(PM m) {
  return m == PM::PenaltyMiss_l || m == PM::PenaltyMiss_r || m == PM::PenaltyScore_l || m == PM::PenaltyScore_r;
}

constexpr bool is_goal_kick(PM m) { return m == PM::GoalKick_l || m == PM::GoalKick_r; }

/// Set plays with a drop-ball timer (kick-off, kick-in, free kicks, corner kicks).
constexpr bool is_free_kick(PM m) {
  switch (m) {
    case PM::KickOff_l: case PM::KickOff_r: case PM::KickIn_l: case PM::KickIn_r:
    case PM::FreeKick_l: case PM::FreeKick_r: case PM::CornerKick_l: case PM::CornerKick_r:
    case PM::IndFreeKick_l: case PM::IndFreeKick_r:
      return true;
    default:
      return false;
  }
}

}  // namespace fullback::sim::detail

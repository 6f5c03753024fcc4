#pragma once
// Compiled-in pitch geometry of rcssserver (docs/physics.md §1); not server parameters.
namespace fullback::sim::field {

inline constexpr double kPitchLength = 105.0;
inline constexpr double kPitchWidth = 68.0;
inline constexpr double kHalfLength = kPitchLength / 2;
inline constexpr double kHalfWidth = kPitchWidth / 2;
inline constexpr double kPitchMargin = 5.0;
inline constexpr double kKickOffClearDistance = 9.15;
inline constexpr double kPenaltyAreaLength = 16.5;
inline constexpr double kPenaltyAreaWidth = 40.32;
inline constexpr double kGoalAreaLength = 5.5;
inline constexpr double kGoalAreaWidth = 18.32;
inline constexpr double kGoalDepth = 2.44;
inline constexpr double kGoalPostRadius = 0.06;
inline constexpr double kWindWeight = 10000.0;
inline constexpr double kEps = 1.0e-10;
/// Parking position of a player that has not moved yet: (-3·unum·s, -37).
inline constexpr double kParkingY = -37.0;

}  // namespace fullback::sim::field

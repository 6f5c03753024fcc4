#pragma once
// The server's effect of our own last body commands (docs/physics.md §4, §5): the dash
// acceleration with effort and the direction rate, the turn divided by the inertia term, and
// the neck turn. Noise-free expectations, used to dead-reckon between sightings.
#include <fullback/sdk/commands.h>
#include <fullback/sdk/geom/vector2.h>
#include <fullback/sdk/params.h>

namespace fullback::world {

/// Dash direction rate r(D) (1 forward, side_dash_rate at 90, back_dash_rate at 180).
double dash_direction_rate(double dir_deg, const ServerParams& sp);

/// Acceleration of a (dash P D) in the global (own-team) frame, both legs alike, ignoring the
/// stamina cap. `body` is the body direction when the dash is applied.
Vec2 dash_acceleration(const Dash& dash, double body, double effort, const PlayerType& type, const ServerParams& sp);

/// Body rotation of a (turn M) at speed `speed` (the post-step speed of the cycle it was sent).
double turn_amount(double moment, double speed, const PlayerType& type, const ServerParams& sp);

/// Neck after a (turn_neck M).
double neck_after_turn(double neck, double moment, const ServerParams& sp);

/// Velocity of the next step from the current one and the last body command (no noise):
/// v' = (v + a) clipped to speed_max, then decayed.
Vec2 predict_self_velocity(Vec2 vel, const BodyCommand& cmd, double body, double effort, const PlayerType& type,
                           const ServerParams& sp);

}  // namespace fullback::world

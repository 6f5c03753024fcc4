#pragma once
// The server's effect of our own (kick P D) on the ball (docs/physics.md §7, §3), noise-free:
// the kick's acceleration is added to the ball's velocity at the next step, which then moves
// the ball by that velocity and decays it.
#include <optional>

#include <fullback/sdk/commands.h>
#include <fullback/sdk/geom/vector2.h>
#include <fullback/sdk/params.h>

namespace fullback::world {

/// The velocity the next step moves the ball by after the kick: the ball's current velocity
/// (as reported, i.e. already decayed) plus the kick's acceleration (at most ball_accel_max),
/// limited to ball_speed_max. Nothing when the ball is out of the kicker's reach (with `margin`
/// metres of tolerance for the estimate's error).
std::optional<Vec2> kicked_ball_velocity(Vec2 ball_pos, Vec2 ball_vel, Vec2 self_pos, double body, const Kick& kick,
                                         const PlayerType& type, const ServerParams& sp, double margin = 0.05);

}  // namespace fullback::world

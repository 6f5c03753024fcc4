#pragma once
// The automatic referees (docs/physics.md §12). They run in rcssserver's registration order:
// time, ball stuck, offside, free kick, touch (goal / ball out), catch, foul. The hooks are
// called by the commands and the collision pass; analyse() runs once per step.
#include <fullback/sim/sim_context.h>

namespace fullback::sim::referee {

void on_kick(SimContext& ctx, int kicker, double accel);
void on_failed_kick(SimContext& ctx, int kicker);
void on_tackle(SimContext& ctx, int tackler, double accel, bool foul);
void on_failed_tackle(SimContext& ctx, int tackler, bool foul);
void on_ball_touched(SimContext& ctx, int player);
void on_ball_caught(SimContext& ctx, int goalie);
void on_ball_punched(SimContext& ctx, int goalie);
void analyse(SimContext& ctx);

/// Changes the play mode, tells every referee and announces the mode (not goal_l/goal_r).
void change_play_mode(SimContext& ctx, PlayMode mode);
/// Performs the kick-off of the current half (trainer `start`, auto mode).
void kick_off(SimContext& ctx);

}  // namespace fullback::sim::referee

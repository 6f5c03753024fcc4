#include <fullback/sim/referee.h>

#include <fullback/sim/step.h>

#include "play_mode_rules.h"
#include "referee_actions.h"

namespace fullback::sim::referee {

using namespace detail;

void on_kick(SimContext& ctx, int kicker, double accel) {
  offside_referee::on_kick(ctx, kicker, accel);
  free_kick_referee::on_kick(ctx, kicker);
  touch_referee::on_kick(ctx, kicker, accel);
  catch_referee::on_kick(ctx, kicker);
  illegal_defense_referee::on_kick(ctx, kicker);
  penalty_referee::on_kick(ctx, kicker);
}

void on_failed_kick(SimContext& ctx, int kicker) { offside_referee::on_failed_action(ctx, kicker); }

void on_tackle(SimContext& ctx, int tackler, double accel, bool foul) {
  offside_referee::on_kick(ctx, tackler, accel);
  free_kick_referee::on_kick(ctx, tackler);
  touch_referee::on_kick(ctx, tackler, accel);
  catch_referee::on_kick(ctx, tackler);
  foul_referee::on_tackle(ctx, tackler, foul);
  illegal_defense_referee::on_kick(ctx, tackler);
  if (is_penalty_mode(ctx.state.play_mode)) {
    // The shoot-out referee checks fouls itself (the foul referee is idle in penalty modes).
    const bool detected = !is_penalty_over_mode(ctx.state.play_mode) && foul_referee::check_foul(ctx, tackler, foul).any();
    penalty_referee::on_tackle(ctx, tackler, detected);
  }
}

void on_failed_tackle(SimContext& ctx, int tackler, bool) { offside_referee::on_failed_action(ctx, tackler); }

void on_ball_touched(SimContext& ctx, int player) {
  offside_referee::on_kick(ctx, player, 0.0);
  free_kick_referee::on_ball_touched(ctx, player);
  touch_referee::on_kick(ctx, player, 0.0);
  catch_referee::on_ball_touched(ctx, player);
}

void on_ball_caught(SimContext& ctx, int goalie) {
  catch_referee::on_ball_caught(ctx, goalie);
  penalty_referee::on_ball_caught(ctx, goalie);
}

void on_ball_punched(SimContext& ctx, int goalie) {
  catch_referee::on_ball_punched(ctx, goalie);
  penalty_referee::on_ball_caught(ctx, goalie);  // rcssserver treats a punch like a catch here
}

void analyse(SimContext& ctx) {
  time_referee::analyse(ctx);
  ball_stuck_referee::analyse(ctx);
  offside_referee::analyse(ctx);
  free_kick_referee::analyse(ctx);
  touch_referee::analyse(ctx);
  catch_referee::analyse(ctx);
  foul_referee::analyse(ctx);
  illegal_defense_referee::analyse(ctx);
  penalty_referee::analyse(ctx);
}

void change_play_mode(SimContext& ctx, PlayMode mode) {
  auto& s = ctx.state;
  s.play_mode = mode;
  if (ctx.referee) {
    offside_referee::on_play_mode_change(ctx, mode);
    free_kick_referee::on_play_mode_change(ctx, mode);
    touch_referee::on_play_mode_change(ctx, mode);
    catch_referee::on_play_mode_change(ctx, mode);
    foul_referee::on_play_mode_change(ctx, mode);
    illegal_defense_referee::on_play_mode_change(ctx, mode);
    penalty_referee::on_play_mode_change(ctx, mode);
  }
  switch (mode) {
    case PlayMode::KickOff_l: case PlayMode::KickIn_l: case PlayMode::FreeKick_l: case PlayMode::IndFreeKick_l:
    case PlayMode::CornerKick_l: case PlayMode::GoalKick_l: case PlayMode::IllegalDefense_r:
      s.kick_off_side = Side::Left;
      break;
    case PlayMode::KickOff_r: case PlayMode::KickIn_r: case PlayMode::FreeKick_r: case PlayMode::IndFreeKick_r:
    case PlayMode::CornerKick_r: case PlayMode::GoalKick_r: case PlayMode::IllegalDefense_l:
      s.kick_off_side = Side::Right;
      break;
    case PlayMode::DropBall:
      s.kick_off_side = Side::Neutral;
      break;
    default:
      break;
  }
  announce_play_mode(ctx, mode);
}

void kick_off(SimContext& ctx) {
  auto& s = ctx.state;
  const auto& sp = ctx.sp();
  const int half = sp.half_time * 1000 / sp.simulator_step;
  const int extra = sp.extra_half_time * 1000 / sp.simulator_step;
  const int normal_time = half * sp.nr_normal_halfs;
  const bool at_boundary = half <= 0 || (s.time <= normal_time && s.time % half == 0) ||
                           (s.time > normal_time && extra > 0 && (s.time - normal_time) % extra == 0);
  if (!at_boundary) return;
  int current = s.time;
  int length = half;
  if (current > normal_time) {
    current -= normal_time;
    length = extra;
  }
  const bool left = length <= 0 || (current / length) % 2 == 0;
  if (sp.nr_normal_halfs >= 0 && s.time < normal_time) recover_all(ctx);
  place_ball(ctx, left ? Side::Left : Side::Right, {0.0, 0.0});
  change_play_mode(ctx, left ? PlayMode::KickOff_l : PlayMode::KickOff_r);
}

}  // namespace fullback::sim::referee

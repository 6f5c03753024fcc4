// Half time, extra time and the end of the game (docs/physics.md §12.1).
#include <fullback/sim/field.h>
#include <fullback/sim/referee.h>

#include "play_mode_rules.h"
#include "referee_actions.h"

namespace fullback::sim::detail::time_referee {
namespace {

bool team_enabled(const MatchState& s, Side side) {
  for (const Player& p : s.players) {
    if (p.enabled && p.side == side) return true;
  }
  return false;
}

void call_half_time(SimContext& ctx, Side kick_off_side, int half_count, int half, int extra) {
  auto& s = ctx.state;
  const auto& sp = ctx.sp();
  s.ball_holder = kNoPlayer;
  place_ball(ctx, kick_off_side, {0.0, 0.0});
  referee::change_play_mode(ctx, PlayMode::BeforeKickOff);
  if (half_count < sp.nr_normal_halfs) {
    s.time = half * half_count;
  } else {
    s.time = half * sp.nr_normal_halfs + extra * (half_count - sp.nr_normal_halfs);
  }
  if (half_count == sp.nr_normal_halfs) {
    for (Player& p : s.players) {
      if (p.enabled) p.capacity = sp.stamina_capacity;
    }
  }
  s.wind = -s.wind;
}

}  // namespace

void analyse(SimContext& ctx) {
  auto& s = ctx.state;
  const auto& sp = ctx.sp();
  const PlayMode pm = s.play_mode;
  if (pm == PlayMode::BeforeKickOff || pm == PlayMode::TimeOver || is_stoppage_mode(pm)) return;
  if (sp.half_time <= 0) return;
  const int half = sp.half_time * 1000 / sp.simulator_step;
  const int extra = sp.extra_half_time * 1000 / sp.simulator_step;
  const int normal_time = half * sp.nr_normal_halfs;
  const int max_time = normal_time + extra * sp.nr_extra_halfs;
  int& count = s.referee.time.half_time_count;
  const bool level = s.score[0] == s.score[1];

  if (s.time >= max_time) {
    if (sp.penalty_shoot_outs && level) return;  // the penalty referee takes over
    ctx.announce("time_up");
    referee::change_play_mode(ctx, PlayMode::TimeOver);
    return;
  }
  if (s.time >= normal_time) {
    const int extra_count = (count + 1) - sp.nr_normal_halfs;
    if (!team_enabled(s, Side::Left) || !team_enabled(s, Side::Right)) {
      ctx.announce("time_up_without_a_team");
      referee::change_play_mode(ctx, PlayMode::TimeOver);
      return;
    }
    if (sp.golden_goal && !level) {
      ctx.announce("time_up");
      referee::change_play_mode(ctx, PlayMode::TimeOver);
      return;
    }
    if (s.time >= normal_time + extra * extra_count) {
      if (extra_count == 0 && !level) {
        ctx.announce("time_up");
        referee::change_play_mode(ctx, PlayMode::TimeOver);
      } else {
        ++count;
        ctx.announce("time_extended");
        call_half_time(ctx, count % 2 == 0 ? Side::Left : Side::Right, count, half, extra);
        place_players_in_their_field(ctx);
      }
    }
    return;
  }
  if (s.time >= half * (count + 1)) {
    ++count;
    ctx.announce("half_time");
    call_half_time(ctx, count % 2 == 0 ? Side::Left : Side::Right, count, half, extra);
    place_players_in_their_field(ctx);
  }
}

}  // namespace fullback::sim::detail::time_referee

#pragma once
// What referees do to the match (rcssserver's Referee helpers and the stadium's placement
// functions). Private to the library; the decisions live in the *_referee.cpp files.
#include <fullback/sim/sim_context.h>

namespace fullback::sim::detail {

// Positions.
Vec2 truncate_to_pitch(Vec2 p);
/// Moves a point inside `side`'s penalty area (Neutral: both) to that area's front corner.
Vec2 move_out_of_penalty(Side side, Vec2 p);
Vec2 move_out_of_goal_area(Side side, Vec2 p);
/// Inside `side`'s penalty area grown by the ball size (Neutral: either).
bool in_penalty_area(const SimContext& ctx, Side side, Vec2 p);

// Placements (all zero the ball's velocity and acceleration).
void place_ball(SimContext& ctx, Side kick_off_side, Vec2 pos);
void place_ball(SimContext& ctx, PlayMode mode, Side kick_off_side, Vec2 pos);
void award_free_kick(SimContext& ctx, Side side, Vec2 pos);
void award_goal_kick(SimContext& ctx, Side side, Vec2 pos);
void award_drop_ball(SimContext& ctx, Vec2 pos);
void award_kick_in(SimContext& ctx, Side side, Vec2 pos);
void award_corner_kick(SimContext& ctx, Side side, Vec2 pos);

// Players.
void clear_players_from_ball(SimContext& ctx, Side side);
void place_players_in_their_field(SimContext& ctx);
void place_players_in_field(SimContext& ctx);
/// Moves a player keeping its velocity (rcssserver moveTo) / stopping it (place).
void move_player_to(Player& p, Vec2 pos);
void place_player(Player& p, Vec2 pos);

/// The referee messages of a play mode change (every mode but goal_l/goal_r).
void announce_play_mode(SimContext& ctx, PlayMode mode);

// The referees, in registration order. Hooks a referee does not react to are absent.
namespace time_referee { void analyse(SimContext& ctx); }
namespace ball_stuck_referee { void analyse(SimContext& ctx); }
namespace offside_referee {
void on_kick(SimContext& ctx, int kicker, double accel);
void on_failed_action(SimContext& ctx, int kicker);
void analyse(SimContext& ctx);
void on_play_mode_change(SimContext& ctx, PlayMode mode);
}
namespace free_kick_referee {
void on_kick(SimContext& ctx, int kicker);
void on_ball_touched(SimContext& ctx, int player);
void analyse(SimContext& ctx);
void on_play_mode_change(SimContext& ctx, PlayMode mode);
}
namespace touch_referee {
void on_kick(SimContext& ctx, int kicker, double accel);
void analyse(SimContext& ctx);
void on_play_mode_change(SimContext& ctx, PlayMode mode);
}
namespace catch_referee {
void on_kick(SimContext& ctx, int kicker);
void on_ball_touched(SimContext& ctx, int player);
void on_ball_caught(SimContext& ctx, int goalie);
void on_ball_punched(SimContext& ctx, int goalie);
void analyse(SimContext& ctx);
void on_play_mode_change(SimContext& ctx, PlayMode mode);
}
struct FoulCall {
  bool charge = false;
  bool yellow = false;
  bool red = false;
  bool any() const { return charge || yellow || red; }
};
namespace foul_referee {
/// The foul checks of a successful tackle (docs/physics.md §8.3), incl. charging the opponents.
FoulCall check_foul(SimContext& ctx, int tackler, bool foul);
void on_tackle(SimContext& ctx, int tackler, bool foul);
void analyse(SimContext& ctx);
void on_play_mode_change(SimContext& ctx, PlayMode mode);
}

namespace illegal_defense_referee {
void on_kick(SimContext& ctx, int kicker);
void analyse(SimContext& ctx);
void on_play_mode_change(SimContext& ctx, PlayMode mode);
}
namespace penalty_referee {
void on_kick(SimContext& ctx, int kicker);
void on_tackle(SimContext& ctx, int tackler, bool foul_detected);
void on_ball_caught(SimContext& ctx, int goalie);
void analyse(SimContext& ctx);
void on_play_mode_change(SimContext& ctx, PlayMode mode);
}

}  // namespace fullback::sim::detail

// Penalty shoot-out after a drawn game (docs/physics.md §12.11): setup / ready / taken / miss /
// score per kick, the placement of both teams, fouls, and the winner.
#include <cmath>
#include <limits>

#include <fullback/sim/field.h>
#include <fullback/sim/referee.h>

#include "motion.h"
#include "play_mode_rules.h"
#include "referee_actions.h"

namespace fullback::sim::detail::penalty_referee {
namespace {

using namespace field;

PenaltyState& pen(SimContext& ctx) { return ctx.state.referee.penalty; }
int team(Side s) { return s == Side::Left ? 0 : 1; }
bool taken_before(const PenaltyState& st, Side side, int unum) { return (st.taken_mask[team(side)] >> unum) & 1u; }

bool is_setup(PlayMode m) { return m == PlayMode::PenaltySetup_l || m == PlayMode::PenaltySetup_r; }
bool is_ready(PlayMode m) { return m == PlayMode::PenaltyReady_l || m == PlayMode::PenaltyReady_r; }
bool is_taken(PlayMode m) { return m == PlayMode::PenaltyTaken_l || m == PlayMode::PenaltyTaken_r; }
bool is_over(PlayMode m) {
  return m == PlayMode::PenaltyMiss_l || m == PlayMode::PenaltyMiss_r || m == PlayMode::PenaltyScore_l ||
         m == PlayMode::PenaltyScore_r;
}

void init_kick(SimContext& ctx) {
  auto& st = pen(ctx);
  st.taker_side = st.taker_side == Side::Left ? Side::Right : Side::Left;
  const double x = -side_sign(st.pen_side) * (kHalfLength - ctx.sp().pen_dist_x);
  place_ball(ctx, st.taker_side == Side::Left ? PlayMode::PenaltySetup_l : PlayMode::PenaltySetup_r, Side::Neutral,
             {x, 0.0});
}

void check_score(SimContext& ctx) {
  auto& st = pen(ctx);
  const auto& sp = ctx.sp();
  const int l = st.scored[0], r = st.scored[1];
  if (st.kicks_taken > 2 * (sp.pen_max_extra_kicks + sp.pen_nr_kicks)) {
    if (sp.pen_random_winner) {
      ctx.announce(ctx.rng.uniform(0.0, 1.0) < 0.5 ? "penalty_winner_l" : "penalty_winner_r");
    } else {
      ctx.announce("penalty_draw");
    }
    st.time_over = true;
  } else if (st.kicks_taken > 2 * sp.pen_nr_kicks) {
    if (st.kicks_taken % 2 == 0 && l != r) {
      ctx.announce(l > r ? "penalty_winner_l" : "penalty_winner_r");
      st.time_over = true;
    }
  } else {
    const int left_kicks = sp.pen_nr_kicks - st.kicks_taken / 2;
    int max_l = l + left_kicks, max_r = r + left_kicks;
    if (st.kicks_taken % 2 == 1) {
      if (st.taker_side == Side::Left) --max_l;
      else --max_r;
    }
    if (max_l < r) {
      ctx.announce("penalty_winner_r");
      referee::change_play_mode(ctx, PlayMode::TimeOver);  // rcssserver ends at once here
    } else if (max_r < l) {
      ctx.announce("penalty_winner_l");
      st.time_over = true;
    }
  }
}

void score(SimContext& ctx, Side side) {
  referee::change_play_mode(ctx, side == Side::Right ? PlayMode::PenaltyScore_r : PlayMode::PenaltyScore_l);
  ++pen(ctx).scored[team(side)];
  ++pen(ctx).kicks_taken;
  check_score(ctx);
}

void miss(SimContext& ctx, Side side) {
  referee::change_play_mode(ctx, side == Side::Left ? PlayMode::PenaltyMiss_l : PlayMode::PenaltyMiss_r);
  ++pen(ctx).kicks_taken;
  ++pen(ctx).missed[team(side)];
  check_score(ctx);
}

// A foul by `side`: the kick is missed (taker's team) or scored (defending team's foul).
void foul(SimContext& ctx, Side side) {
  ctx.announce(side == Side::Left ? "penalty_foul_l" : "penalty_foul_r");
  const Side taker = pen(ctx).taker_side;
  if (side == taker) miss(ctx, side);
  else score(ctx, opposite(side));
}

bool in_circle(const SimContext& ctx, const Player& p, Vec2& edge) {
  const double r = kKickOffClearDistance - ctx.type_of(p).player_size;
  if (len(p.pos) <= r) return true;
  edge = with_len(p.pos, r);
  return false;
}

bool check_players(SimContext& ctx, Side side) {
  const auto& s = ctx.state;
  const auto& st = s.referee.penalty;
  const PlayMode pm = s.play_mode;
  if (is_over(pm)) return true;
  int outside = 0;
  const Player* outside_player = nullptr;
  const Player* goalie = nullptr;
  for (const Player& p : s.players) {
    if (!p.enabled || p.side != side) continue;
    if (p.goalie) {
      goalie = &p;
      continue;
    }
    if (len(p.pos) > kKickOffClearDistance - ctx.type_of(p).player_size) {
      ++outside;
      outside_player = &p;
    }
  }
  if (goalie == nullptr) return false;
  bool ok = true;
  if (side == st.taker_side) {
    if (outside == 0) {
      if (is_setup(pm) && dist(goalie->pos, s.ball.pos) <= 2.0) outside_player = goalie;
    } else if (std::fabs(goalie->pos.x) < kHalfLength - 1.5 || std::fabs(goalie->pos.y) < kPenaltyAreaWidth / 2 - 1.5) {
      ok = false;
    } else if (outside > 1) {
      ok = false;
    } else if (is_setup(pm) && outside == 1 && dist(outside_player->pos, s.ball.pos) > 2.0) {
      ok = false;
    }
  } else {
    if (!is_taken(pm) && (std::fabs(goalie->pos.x) < kHalfLength - ctx.sp().pen_max_goalie_dist_x ||
                          std::fabs(goalie->pos.y) > ctx.sp().goal_width * 0.5)) {
      ok = false;
    }
    if (outside != 0) ok = false;
  }
  if (ok && outside_player != nullptr && is_setup(pm) && outside_player->side == st.taker_side &&
      taken_before(st, side, outside_player->unum)) {
    ok = false;
  }
  return ok;
}

int candidate_taker(SimContext& ctx) {
  const auto& s = ctx.state;
  const auto& st = s.referee.penalty;
  int candidate = kNoPlayer, goalie = kNoPlayer;
  double best = std::numeric_limits<double>::max();
  for (int i = 0; i < kPlayerSlots; ++i) {
    const Player& p = s.players[i];
    if (!p.enabled || p.side != st.taker_side || taken_before(st, p.side, p.unum)) continue;
    if (p.goalie) {
      goalie = i;
      continue;
    }
    const double d2 = p.pos.dist2(s.ball.pos);
    if (d2 < best) {
      best = d2;
      candidate = i;
    }
  }
  return candidate == kNoPlayer ? goalie : candidate;
}

void place_taker_team(SimContext& ctx) {
  auto& s = ctx.state;
  const auto& st = s.referee.penalty;
  const bool taken = is_taken(s.play_mode);
  const int taker = st.last_taker != kNoPlayer ? st.last_taker : candidate_taker(ctx);
  const double gx = -side_sign(st.pen_side) * (kHalfLength + 2.0);
  for (int i = 0; i < kPlayerSlots; ++i) {
    Player& p = s.players[i];
    if (!p.enabled || p.side != st.taker_side) continue;
    if (i == taker) {
      if (!taken && dist(p.pos, s.ball.pos) > 2.0) {
        Vec2 d = p.pos - s.ball.pos;
        if (d.x == 0.0 && d.y == 0.0) d = {kEps, kEps};
        move_player_to(p, s.ball.pos + with_len(d, 2.0));
      }
    } else if (p.goalie) {
      const Vec2 wait{gx, p.pos.y > 0.0 ? 25.0 : -25.0};
      if (dist(p.pos, wait) > 2.0) move_player_to(p, wait + with_len((p.pos - wait), 2.0));
    } else {
      Vec2 edge;
      if (!in_circle(ctx, p, edge)) move_player_to(p, edge);
    }
  }
}

void place_other_team(SimContext& ctx) {
  auto& s = ctx.state;
  const auto& st = s.referee.penalty;
  const bool taken = is_taken(s.play_mode);
  const double line = st.pen_side == Side::Left ? -kHalfLength + ctx.sp().pen_max_goalie_dist_x
                                                : kHalfLength - ctx.sp().pen_max_goalie_dist_x;
  for (Player& p : s.players) {
    if (!p.enabled || p.side == st.taker_side) continue;
    if (p.goalie) {
      if (taken) continue;
      if (st.pen_side == Side::Left && p.pos.x - line > 0.0) move_player_to(p, {line - 1.5, 0.0});
      if (st.pen_side == Side::Right && p.pos.x - line < 0.0) move_player_to(p, {line + 1.5, 0.0});
    } else {
      Vec2 edge;
      if (!in_circle(ctx, p, edge)) move_player_to(p, edge);
    }
  }
}

void place_all(SimContext& ctx, Side side) {
  if (side == pen(ctx).taker_side) place_taker_team(ctx);
  else place_other_team(ctx);
}

void start_if_due(SimContext& ctx) {
  auto& s = ctx.state;
  auto& st = s.referee.penalty;
  const auto& sp = ctx.sp();
  if (st.started || !sp.penalty_shoot_outs || s.play_mode == PlayMode::BeforeKickOff || s.score[0] != s.score[1]) {
    return;
  }
  const int half = sp.half_time * 1000 / sp.simulator_step;
  const int extra = sp.extra_half_time * 1000 / sp.simulator_step;
  const bool due = (sp.half_time < 0 && sp.nr_normal_halfs + sp.nr_extra_halfs == 0) ||
                   (sp.half_time >= 0 && s.time >= half * sp.nr_normal_halfs + extra * sp.nr_extra_halfs);
  if (!due) return;
  st.pen_side = ctx.rng.uniform(0.0, 1.0) < 0.5 ? Side::Left : Side::Right;
  s.ball_holder = kNoPlayer;
  ctx.announce(st.pen_side == Side::Left ? "penalty_onfield_l" : "penalty_onfield_r");
  st.taker_side = ctx.rng.uniform(0.0, 1.0) < 0.5 ? Side::Left : Side::Right;
  const Side keeper_side = opposite(st.pen_side);
  for (Player& p : s.players) {
    if (p.enabled && p.side == keeper_side && p.goalie) {
      move_player_to(p, {-side_sign(st.pen_side) * (kHalfLength - 10.0), 10.0});
    }
  }
  st.started = true;
  init_kick(ctx);
}

void handle_timeout(SimContext& ctx, bool left_ok, bool right_ok) {
  const PlayMode pm = ctx.state.play_mode;
  const Side taker = pen(ctx).taker_side;
  if (ctx.sp().pen_coach_moves_players && is_setup(pm)) {
    if (!left_ok) place_all(ctx, Side::Left);
    if (!right_ok) place_all(ctx, Side::Right);
    left_ok = right_ok = true;
  }
  if (is_over(pm)) {
    init_kick(ctx);
  } else if (left_ok && right_ok) {
    if (pm == PlayMode::PenaltySetup_l) referee::change_play_mode(ctx, PlayMode::PenaltyReady_l);
    else if (pm == PlayMode::PenaltySetup_r) referee::change_play_mode(ctx, PlayMode::PenaltyReady_r);
    else if (pm == PlayMode::PenaltyTaken_l || pm == PlayMode::PenaltyReady_l) miss(ctx, Side::Left);
    else if (pm == PlayMode::PenaltyTaken_r || pm == PlayMode::PenaltyReady_r) miss(ctx, Side::Right);
  } else if (taker == Side::Left) {
    foul(ctx, !left_ok ? Side::Left : Side::Right);
  } else if (taker == Side::Right) {
    foul(ctx, !right_ok ? Side::Right : Side::Left);
  }
}

void handle_timer(SimContext& ctx, bool left_ok, bool right_ok) {
  auto& s = ctx.state;
  auto& st = s.referee.penalty;
  const PlayMode pm = s.play_mode;
  --st.timer;
  if (is_over(pm)) {
    place_ball(ctx, st.taker_side, s.ball.pos);
    return;
  }
  if (left_ok && right_ok) {
    // The goal line of the penalty goal, as for a normal goal (docs/physics.md §12.3).
    const Vec2 prev = st.prev_ball_pos, now = s.ball.pos;
    const double line = kHalfLength + ctx.sp().ball_size;
    const double half_goal = ctx.sp().goal_width * 0.5 + kGoalPostRadius;
    const double sign = side_sign(st.pen_side);
    bool crossed = prev.x != now.x && std::fabs(now.x) > line && std::fabs(prev.x) <= line && sign * now.x < 0 &&
                   !(std::fabs(prev.y) > half_goal && std::fabs(prev.x) > kHalfLength);
    if (crossed) {
      const double g = (now.y - prev.y) / (now.x - prev.x);
      crossed = std::fabs(g * (line * -sign) + prev.y - g * prev.x) <= half_goal;
    }
    if (crossed) {
      if (pm == PlayMode::PenaltyTaken_l) score(ctx, Side::Left);
      else if (pm == PlayMode::PenaltyTaken_r) score(ctx, Side::Right);
      place_ball(ctx, st.pen_side, s.ball.pos);
    } else if (std::fabs(now.x) > line || std::fabs(now.y) > kHalfWidth + ctx.sp().ball_size) {
      place_ball(ctx, st.pen_side, s.ball.pos);
      if (pm == PlayMode::PenaltyTaken_l) miss(ctx, Side::Left);
      else if (pm == PlayMode::PenaltyTaken_r) miss(ctx, Side::Right);
    }
  } else if (is_ready(pm) || is_taken(pm)) {
    if (ctx.sp().pen_coach_moves_players) {
      if (!left_ok) place_all(ctx, Side::Left);
      if (!right_ok) place_all(ctx, Side::Right);
    } else if (st.taker_side == Side::Left) {
      foul(ctx, !left_ok ? Side::Left : Side::Right);
    } else if (st.taker_side == Side::Right) {
      foul(ctx, !right_ok ? Side::Right : Side::Left);
    }
  }
}

}  // namespace

void analyse(SimContext& ctx) {
  start_if_due(ctx);
  auto& s = ctx.state;
  auto& st = s.referee.penalty;
  if (is_penalty_mode(s.play_mode)) {
    if (st.time_over) {
      referee::change_play_mode(ctx, PlayMode::TimeOver);
    } else {
      const PlayMode pm = s.play_mode;
      bool left_ok = check_players(ctx, Side::Left);
      bool right_ok = check_players(ctx, Side::Right);
      if (ctx.sp().pen_coach_moves_players && (is_ready(pm) || is_taken(pm))) {
        if (!left_ok) place_all(ctx, Side::Left);
        if (!right_ok) place_all(ctx, Side::Right);
        left_ok = right_ok = true;
      }
      if (st.timer == 0) handle_timeout(ctx, left_ok, right_ok);
      else if (st.timer > 0) handle_timer(ctx, left_ok, right_ok);
    }
  }
  st.prev_ball_pos = s.ball.pos;
}

void on_kick(SimContext& ctx, int kicker) {
  auto& s = ctx.state;
  auto& st = s.referee.penalty;
  const PlayMode pm = s.play_mode;
  if (!is_penalty_mode(pm)) return;
  const Player& k = s.players[kicker];
  if (s.ball_holder != kNoPlayer) {
    // kicked while the goalie holds the ball: ignored by the referee
  } else if (is_setup(pm)) {
    foul(ctx, k.side);
  } else if (!ctx.sp().pen_allow_mult_kicks && is_taken(pm) && k.side == st.taker_side) {
    foul(ctx, st.taker_side);
  } else if (is_ready(pm) || is_taken(pm)) {
    if (is_ready(pm) && k.side == st.taker_side && taken_before(st, k.side, k.unum)) {
      foul(ctx, st.taker_side);
    } else if (st.last_taker != kNoPlayer && s.players[st.last_taker].side == st.taker_side &&
               st.last_taker != kicker) {
      foul(ctx, st.taker_side);
    } else if (k.side != st.taker_side && !k.goalie) {
      foul(ctx, opposite(st.taker_side));
    } else {
      st.last_taker = kicker;
    }
  }
  const PlayMode now = s.play_mode;
  if (now == PlayMode::PenaltyReady_l || now == PlayMode::PenaltyReady_r) {
    auto& mask = st.taken_mask[team(now == PlayMode::PenaltyReady_l ? Side::Left : Side::Right)];
    mask |= static_cast<std::uint16_t>(1u << k.unum);
    if (mask == 0x0ffe) mask = 0;  // all eleven took one: start again
    referee::change_play_mode(ctx, now == PlayMode::PenaltyReady_l ? PlayMode::PenaltyTaken_l : PlayMode::PenaltyTaken_r);
  } else if (!is_taken(now)) {
    place_ball(ctx, st.pen_side, s.ball.pos);
  }
}

void on_tackle(SimContext& ctx, int tackler, bool foul_detected) {
  auto& s = ctx.state;
  if (!is_penalty_mode(s.play_mode) || is_over(s.play_mode)) return;
  if (foul_detected) {
    const Side taker = pen(ctx).taker_side;
    foul(ctx, s.players[tackler].side == taker ? taker : opposite(taker));
  } else {
    on_kick(ctx, tackler);
  }
}

void on_ball_caught(SimContext& ctx, int goalie) {
  auto& s = ctx.state;
  auto& st = s.referee.penalty;
  if (!is_penalty_mode(s.play_mode)) return;
  const Side side = s.players[goalie].side;
  if (is_taken(s.play_mode)) {
    if (side == st.taker_side) foul(ctx, st.taker_side);
    else if (!in_penalty_area(ctx, st.pen_side, s.ball.pos)) foul(ctx, opposite(st.taker_side));
    else miss(ctx, st.taker_side);
  } else if (is_ready(s.play_mode)) {
    foul(ctx, side);
  }
  place_ball(ctx, Side::Neutral, s.ball.pos);
}

void on_play_mode_change(SimContext& ctx, PlayMode mode) {
  auto& st = pen(ctx);
  if (!is_penalty_mode(mode)) return;
  const auto& sp = ctx.sp();
  if (is_setup(mode)) {
    st.last_taker = kNoPlayer;
    st.timer = sp.pen_setup_wait;
  } else if (is_ready(mode)) {
    st.last_taker = kNoPlayer;
    st.timer = sp.pen_ready_wait;
  } else if (is_taken(mode)) {
    st.timer = sp.pen_taken_wait;
  } else if (is_over(mode)) {
    st.last_taker = kNoPlayer;
    st.timer = sp.pen_before_setup_wait;
  } else {
    st.last_taker = kNoPlayer;
  }
}

}  // namespace fullback::sim::detail::penalty_referee

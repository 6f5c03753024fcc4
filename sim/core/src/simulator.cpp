#include <fullback/sim/simulator.h>

#include <algorithm>
#include <cmath>

#include <fullback/sim/field.h>
#include <fullback/sim/player_commands.h>
#include <fullback/sim/referee.h>
#include <fullback/sim/step.h>

namespace fullback::sim {
namespace {

GameParams normalized(GameParams p) {
  if (p.type_count < 1) p.type_count = 1;
  if (p.type_count > kMaxPlayerTypes) p.type_count = kMaxPlayerTypes;
  return p;
}

void reset_player(Player& p, const GameParams& gp) {
  const Side side = p.side;
  const int unum = p.unum;
  p = Player{};
  p.side = side;
  p.unum = unum;
  p.pos = {-3.0 * unum * side_sign(side), field::kParkingY};
  const auto& sp = gp.server;
  p.stamina = sp.stamina_max;
  p.effort = gp.type(0).effort_max;
  p.recovery = sp.recover_init;
  p.capacity = sp.stamina_capacity;
  p.arm_timer = sp.point_to_duration;
  p.hear_capacity_our = p.hear_capacity_opp = sp.hear_max;
}

}  // namespace

Simulator::Simulator(GameParams params, SimulatorOptions options)
    : params_(std::make_shared<const GameParams>(normalized(std::move(params)))), options_(options), rng_(options.seed) {
  messages_.reserve(32);
  for (int i = 0; i < kPlayerSlots; ++i) {
    Player& p = state_.players[i];
    p.side = i < kTeamSize ? Side::Left : Side::Right;
    p.unum = i % kTeamSize + 1;
    reset_player(p, *params_);
  }
  const auto& sp = params_->server;
  if (sp.wind_none) {
    state_.wind = {};
    state_.wind_rand = 0.0;
  } else if (sp.wind_random) {
    const double force = rng_.uniform(0.0, 100.0);
    const double dir = rng_.uniform(-M_PI, M_PI);
    state_.wind = {force * std::cos(dir), force * std::sin(dir)};
    state_.wind_rand = rng_.uniform(0.0, 0.5);
  } else {
    state_.wind = Vec2::polar(sp.wind_force, sp.wind_dir);
    state_.wind_rand = sp.wind_rand;
  }
  state_.referee.touch.prev_ball_pos = state_.ball.pos;
}

bool Simulator::add_player(Side side, int unum, bool goalie) {
  if (side == Side::Neutral || unum < 1 || unum > kTeamSize) return false;
  Player& p = state_.player(side, unum);
  if (p.enabled) return false;
  if (goalie) {
    for (const Player& o : state_.players) {
      if (o.enabled && o.side == side && o.goalie) return false;
    }
  }
  reset_player(p, *params_);
  p.enabled = true;
  p.goalie = goalie;
  return true;
}

void Simulator::remove_player(Side side, int unum) {
  if (side == Side::Neutral || unum < 1 || unum > kTeamSize) return;
  const int idx = player_index(side, unum);
  if (state_.ball_holder == idx) state_.ball_holder = kNoPlayer;
  reset_player(state_.players[idx], *params_);
}

namespace {
int slot(const MatchState& s, Side side, int unum) {
  if (side == Side::Neutral || unum < 1 || unum > kTeamSize) return -1;
  const int i = player_index(side, unum);
  return s.players[i].enabled ? i : -1;
}
}  // namespace

#define FULLBACK_SIM_CONTEXT SimContext ctx{state_, *params_, rng_, messages_, options_.referee}

CommandResult Simulator::apply(Side side, int unum, const CommandSet& commands) {
  const int i = slot(state_, side, unum);
  if (i < 0) return CommandResult::NoSuchPlayer;
  FULLBACK_SIM_CONTEXT;
  return apply_commands(ctx, i, commands);
}

CommandResult Simulator::apply_body(Side side, int unum, const BodyCommand& command) {
  const int i = slot(state_, side, unum);
  if (i < 0) return CommandResult::NoSuchPlayer;
  FULLBACK_SIM_CONTEXT;
  return apply_command(ctx, i, command);
}

CommandResult Simulator::turn_neck(Side side, int unum, const TurnNeck& command) {
  const int i = slot(state_, side, unum);
  if (i < 0) return CommandResult::NoSuchPlayer;
  FULLBACK_SIM_CONTEXT;
  return apply_command(ctx, i, command);
}

CommandResult Simulator::change_view(Side side, int unum, const ChangeView& command) {
  const int i = slot(state_, side, unum);
  if (i < 0) return CommandResult::NoSuchPlayer;
  FULLBACK_SIM_CONTEXT;
  return apply_command(ctx, i, command);
}

CommandResult Simulator::change_focus(Side side, int unum, const ChangeFocus& command) {
  const int i = slot(state_, side, unum);
  if (i < 0) return CommandResult::NoSuchPlayer;
  FULLBACK_SIM_CONTEXT;
  return apply_command(ctx, i, command);
}

CommandResult Simulator::point_to(Side side, int unum, const ArmCommand& command) {
  const int i = slot(state_, side, unum);
  if (i < 0) return CommandResult::NoSuchPlayer;
  FULLBACK_SIM_CONTEXT;
  if (const auto* pt = std::get_if<PointTo>(&command)) return apply_command(ctx, i, *pt);
  if (const auto* off = std::get_if<PointToOff>(&command)) return apply_command(ctx, i, *off);
  return CommandResult::Ignored;
}

CommandResult Simulator::count_say(Side side, int unum) {
  const int i = slot(state_, side, unum);
  if (i < 0) return CommandResult::NoSuchPlayer;
  ++state_.players[i].counts.say;
  return CommandResult::Done;
}

void Simulator::step() {
  FULLBACK_SIM_CONTEXT;
  sim::step(ctx);
}

void Simulator::kick_off() {
  FULLBACK_SIM_CONTEXT;
  const auto& gp = *params_;
  if (state_.time == 0 && gp.type_count > 1 && !gp.player.allow_mult_default_type &&
      (gp.server.nr_normal_halfs > 0 || gp.server.nr_extra_halfs > 0)) {
    // Distinct types per team: the goalie first, then by uniform number (docs/physics.md §14.2).
    for (const Side side : {Side::Left, Side::Right}) {
      std::array<bool, kMaxPlayerTypes> used{};
      auto assign = [&](Player& p) {
        for (int t = 0; t < gp.type_count; ++t) {
          if (!used[t]) {
            used[t] = true;
            p.type = t;
            return;
          }
        }
      };
      for (const Player& p : state_.players) {
        if (p.enabled && p.side == side && p.substituted && p.type < kMaxPlayerTypes) used[p.type] = true;
      }
      for (Player& p : state_.players) {
        if (p.enabled && p.side == side && p.goalie && !p.substituted) assign(p);
      }
      for (Player& p : state_.players) {
        if (p.enabled && p.side == side && !p.goalie && !p.substituted) assign(p);
      }
    }
  }
  referee::kick_off(ctx);
}

void Simulator::change_mode(PlayMode mode) {
  FULLBACK_SIM_CONTEXT;
  referee::change_play_mode(ctx, mode);
}

void Simulator::move_ball(Vec2 pos, Vec2 vel) {
  if (!std::isfinite(pos.x) || !std::isfinite(pos.y) || !std::isfinite(vel.x) || !std::isfinite(vel.y)) return;
  state_.ball_holder = kNoPlayer;
  state_.ball.pos = pos;
  state_.ball.vel = vel;
  state_.ball.accel = {};
}

void Simulator::move_player(Side side, int unum, Vec2 pos, std::optional<double> body, std::optional<Vec2> vel) {
  if (side == Side::Neutral || unum < 1 || unum > kTeamSize) return;
  if (!std::isfinite(pos.x) || !std::isfinite(pos.y) || (body && !std::isfinite(*body)) ||
      (vel && (!std::isfinite(vel->x) || !std::isfinite(vel->y)))) {
    return;
  }
  Player& p = state_.player(side, unum);
  p.pos = pos;
  // rcssserver places the player with the given or the committed body: a pending turn is dropped.
  const double b = body ? std::clamp(*body, params_->server.minmoment, params_->server.maxmoment) : p.body;
  p.body = p.body_next = b;
  if (vel) p.vel = *vel;
  FULLBACK_SIM_CONTEXT;
  resolve_collisions(ctx);
}

void Simulator::recover() {
  FULLBACK_SIM_CONTEXT;
  recover_all(ctx);
}

bool Simulator::change_player_type(Side side, int unum, int type) {
  if (side == Side::Neutral || unum < 1 || unum > kTeamSize || type < 0 || type >= params_->type_count) return false;
  // A substitution: the new type with fresh stamina and hearing, cards cleared.
  Player& p = state_.player(side, unum);
  p.type = type;
  p.substituted = true;
  const auto& sp = params_->server;
  p.stamina = sp.stamina_max;
  p.recovery = 1.0;
  p.effort = params_->type(type).effort_max;
  p.capacity = sp.stamina_capacity;
  p.hear_capacity_our = p.hear_capacity_opp = sp.hear_max;
  p.card = Card::None;
  p.yellow_cards = 0;
  return true;
}

#undef FULLBACK_SIM_CONTEXT

}  // namespace fullback::sim

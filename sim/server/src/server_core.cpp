#include "server_core.h"

#include <algorithm>
#include <cstdio>
#include <ctime>

#include <fullback/sim/server/param_messages.h>

namespace fullback::sim::server {
namespace {

GameParams make_params(const ServerConfig& c, std::uint64_t seed) {
  GameParams gp = c.params;
  generate_player_types(gp, seed);
  // The core may leave the table at the default type only; the server still announces
  // player_types types, so fill the rest with numbered copies of type 0.
  const int want = std::clamp(gp.player.player_types, 1, kMaxPlayerTypes);
  for (int i = gp.type_count; i < want; ++i) { gp.types[i] = gp.types[0]; }
  for (int i = 0; i < want; ++i) gp.types[i].id = i;
  gp.type_count = std::max(gp.type_count, want);
  gp.player.player_types = want;
  return gp;
}

bool referees_on(const ServerConfig& c) { return !(c.params.server.coach && !c.params.server.coach_w_referee); }

}  // namespace

ServerCore::ServerCore(ServerConfig config, std::atomic<bool>& stop_flag)
    : cfg(std::move(config)),
      stop(stop_flag),
      seed(cfg.seed ? *cfg.seed : static_cast<std::uint64_t>(std::time(nullptr))),
      sim(make_params(cfg, seed), SimulatorOptions{seed, referees_on(cfg)}) {}

int ServerCore::seed_used() const {
  return cfg.params.player.random_seed >= 0 ? cfg.params.player.random_seed : static_cast<int>(seed & 0x7fffffff);
}

void ServerCore::console(const std::string& line) const {
  if (cfg.quiet) return;
  std::fputs(line.c_str(), stdout);
  std::fputc('\n', stdout);
  std::fflush(stdout);
}

void ServerCore::send_text(Client& c, std::string_view text) {
  out.clear();
  out.put(text);
  send(c, out);
}

void ServerCore::enable_compression(Client& c, int level) {
  if (level < 0 || level > 9) { send_text(c, "(error illegal_command_form)"); return; }
  out.clear();
  out.put("(ok compression ").put_int(level).put(')');
  send(c, out);
  transport.start_compression(c, level);
}

int ServerCore::team_index(std::string_view name) const {
  for (int i = 0; i < 2; ++i)
    if (!team_name[i].empty() && team_name[i] == name) return i;
  return -1;
}

TeamNames ServerCore::names_for(Side observer) const {
  TeamNames n{team_name[0], team_name[1]};
  if (observer == Side::Right && !server_params().fixed_teamname_l.empty()) n.left = server_params().fixed_teamname_l;
  if (observer == Side::Left && !server_params().fixed_teamname_r.empty()) n.right = server_params().fixed_teamname_r;
  return n;
}

int ServerCore::connected_players() const {
  return static_cast<int>(std::count_if(state().players.begin(), state().players.end(),
                                        [](const Player& p) { return p.enabled; }));
}

void ServerCore::send_params(Client& c) {
  out.clear();
  write_server_param(out, server_params(), c.version);
  send(c, out);
  out.clear();
  write_player_param(out, params().player, seed_used());
  send(c, out);
  for (int i = 0; i < params().player.player_types; ++i) {
    out.clear();
    write_player_type(out, params().type(i), c.version);
    send(c, out);
  }
}

void ServerCore::send_changed_types(Client& c) {
  for (const Player& p : state().players) {
    if (!p.enabled || p.type == 0) continue;
    out.clear();
    out.put("(change_player_type ").put_int(p.unum);
    if (c.kind == ClientKind::Trainer || p.side == c.side) out.put(' ').put_int(p.type);
    out.put(')');
    send(c, out);
  }
}

void ServerCore::broadcast_type_changes() {
  for (int i = 0; i < kPlayerSlots; ++i) {
    const Player& p = state().players[i];
    if (!p.enabled || p.type == last_type[i]) continue;
    last_type[i] = p.type;
    for (const auto& c : transport.clients()) {
      if (!c->alive) continue;
      out.clear();
      out.put("(change_player_type ").put_int(p.unum);
      if (c->kind == ClientKind::Trainer || c->side == p.side) out.put(' ').put_int(p.type);
      out.put(')');
      send(*c, out);
    }
  }
}

void ServerCore::flush_referee() {
  if (sim.messages().empty()) return;
  for (const RefereeMessage& m : sim.messages()) {
    const std::string_view text = m.text.view();
    for (const auto& c : transport.clients()) {
      if (!c->alive) continue;
      out.clear();
      if (c->kind == ClientKind::Trainer) {
        if (!c->ear) continue;
        out.put("(hear referee ").put_int(m.time).put(' ').put(text).put(')');
      } else {
        out.put("(hear ").put_int(m.time).put(" referee ").put(text).put(')');
      }
      send(*c, out);
    }
    if (text == "kick_off_l") console("Kick_off_left");
    else if (text == "kick_off_r") console("Kick_off_right");
    else if (text.starts_with("goal_l_") || text.starts_with("goal_r_")) console("Goal: " + std::string(text));
    game_log.write_msg(m.time, 1, std::string("(referee ") + std::string(text) + ")");
  }
  sim.clear_messages();
}

void ServerCore::do_kick_off() {
  const PlayMode before = state().play_mode;
  sim.kick_off();
  if (state().play_mode == before && before == PlayMode::BeforeKickOff) {
    // Adapter for a core without a referee yet: the kick-off itself.
    sim.mutable_state().play_mode = kick_off_side_next == Side::Left ? PlayMode::KickOff_l : PlayMode::KickOff_r;
    for (const auto& c : transport.clients()) {
      if (!c->alive || c->kind == ClientKind::Trainer) continue;
      send_text(*c, kick_off_side_next == Side::Left ? "(hear 0 referee kick_off_l)" : "(hear 0 referee kick_off_r)");
    }
    console(kick_off_side_next == Side::Left ? "Kick_off_left" : "Kick_off_right");
  }
  kick_off_side_next = opposite(kick_off_side_next);
  if (!kicked_off) {  // the types on the field at the first kick-off count as used
    for (const Player& p : state().players)
      if (p.enabled && p.type >= 0 && p.type < kMaxPlayerTypes) ++type_uses[team_of(p.side)][p.type];
  }
  kicked_off = true;
  flush_referee();
  broadcast_type_changes();
}

void ServerCore::finish(std::string reason) {
  if (finished) return;
  finished = true;
  result.end_reason = std::move(reason);
}

}  // namespace fullback::sim::server

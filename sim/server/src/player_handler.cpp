#include "player_handler.h"

#include <fullback/sim/server/sensors.h>

#include "server_core.h"

namespace fullback::sim::server {

void PlayerHandler::on_init_port(std::string_view d, const udp::endpoint& from) {
  if (core_.transport.registered(from)) {
    core_.transport.reply_shared(SharedPort::Player, from, "(error only_init_allowed_on_init_port)");
    return;
  }
  const auto parsed = parse_player_init(d);
  if (!parsed.request) {
    core_.transport.reply_shared(SharedPort::Player, from, std::string("(error ") + std::string(parsed.error) + ")");
    return;
  }
  if (parsed.request->reconnect) reconnect(*parsed.request, from);
  else connect(*parsed.request, from);
}

void PlayerHandler::connect(const PlayerInitRequest& req, const udp::endpoint& from) {
  auto refuse = [&](std::string_view why) { core_.transport.reply_shared(SharedPort::Player, from, why); };
  const ServerParams& sp = core_.server_params();
  if ((!sp.fixed_teamname_l.empty() && req.team == sp.fixed_teamname_l) ||
      (!sp.fixed_teamname_r.empty() && req.team == sp.fixed_teamname_r)) {
    refuse("(error conflict_with_fixed_teamname)");
    return;
  }
  int t = core_.team_index(req.team);
  if (t < 0) {
    t = core_.team_name[0].empty() ? 0 : core_.team_name[1].empty() ? 1 : -1;
    if (t < 0) { refuse("(error no_more_team)"); return; }
  }
  const Side side = ServerCore::side_of_team(t);
  bool has_goalie = false;
  for (int u = 1; u <= kTeamSize; ++u) {
    const Player& p = core_.state().player(side, u);
    if (p.enabled && p.goalie) has_goalie = true;
  }
  const int version = static_cast<int>(req.version);
  if (core_.next_unum[t] > kTeamSize || (req.goalie && has_goalie) || version < 18 || version > 19) {
    refuse("(error no_more_player_or_goalie_or_illegal_client_version)");
    return;
  }
  Client* c = core_.transport.add_client(ClientKind::Player, from);
  if (!c) { refuse("(error connection_failed)"); return; }
  if (core_.team_name[t].empty()) {
    core_.team_name[t] = req.team;
    // The right team's command starts after the left team connected, as in rcssserver.
    if (t == 0 && !sp.team_r_start.empty() && !core_.launcher.start(sp.team_r_start))
      core_.console("cannot start team command: " + sp.team_r_start);
  }
  const int unum = core_.next_unum[t]++;
  c->version = version;
  c->side = side;
  c->unum = unum;
  c->index = player_index(side, unum);
  c->extras.version = version;
  core_.slot_version[c->index] = version;
  enable_player(side, unum, req.goalie);
  core_.slot_client[c->index] = c;
  TextBuffer& out = core_.out;
  out.clear();
  out.put("(init ").put(side_char(side)).put(' ').put_int(unum).put(' ').put(play_mode_name(core_.state().play_mode));
  out.put(')');
  core_.send(*c, out);
  core_.send_params(*c);
  core_.send_changed_types(*c);
  core_.send_text(*c, "(ok synch_see)");
  core_.console("A new (v" + std::to_string(version) + ") player (" + req.team + " " + std::to_string(unum) +
                ") connected.");
}

void PlayerHandler::reconnect(const PlayerInitRequest& req, const udp::endpoint& from) {
  auto refuse = [&](std::string_view why) { core_.transport.reply_shared(SharedPort::Player, from, why); };
  if (core_.state().play_mode == PlayMode::PlayOn) { refuse("(error cannot_reconnect_while_playon)"); return; }
  const int t = core_.team_index(req.team);
  if (t < 0 || req.unum < 1 || req.unum > kTeamSize) { refuse("(error no_such_team_or_player)"); return; }
  const Side side = ServerCore::side_of_team(t);
  const int idx = player_index(side, req.unum);
  if (core_.state().players[idx].card == Card::Red) { refuse("(error red_carded_player)"); return; }
  if (Client* old = core_.slot_client[idx]) old->alive = false;
  Client* c = core_.transport.add_client(ClientKind::Player, from);
  if (!c) { refuse("(error socket_open_failed)"); return; }
  c->version = core_.slot_version[idx] > 0 ? core_.slot_version[idx] : 19;
  c->side = side;
  c->unum = req.unum;
  c->index = idx;
  c->extras.version = c->version;
  if (!core_.state().players[idx].enabled) enable_player(side, req.unum, false);
  core_.slot_client[idx] = c;
  if (req.unum >= core_.next_unum[t]) core_.next_unum[t] = req.unum + 1;
  core_.out.clear();
  core_.out.put("(reconnect ").put(side_char(side)).put(' ').put(play_mode_name(core_.state().play_mode)).put(')');
  core_.send(*c, core_.out);
  core_.console("A player (" + req.team + " " + std::to_string(req.unum) + ") reconnected.");
}

void PlayerHandler::enable_player(Side side, int unum, bool goalie) {
  if (!core_.sim.add_player(side, unum, goalie)) {
    // Adapter while the core has no add_player: put the player on its parking spot.
    Player& p = core_.sim.mutable_state().player(side, unum);
    p = Player{};
    p.side = side;
    p.unum = unum;
    p.goalie = goalie;
    p.enabled = true;
    p.pos = Vec2{-3.0 * unum * side_sign(side), -37.0};
    p.stamina = core_.server_params().stamina_max;
    p.capacity = core_.server_params().stamina_capacity;
  }
  const int idx = player_index(side, unum);
  core_.hearing.reset_capacity(idx, core_.server_params().hear_max);
  core_.last_type[idx] = core_.state().players[idx].type;
}

void PlayerHandler::disable_player(Client& c, std::string reason) {
  c.alive = false;
  if (c.index < 0) return;
  if (core_.slot_client[c.index] == &c) core_.slot_client[c.index] = nullptr;
  core_.sim.remove_player(c.side, c.unum);
  Player& p = core_.sim.mutable_state().players[c.index];
  if (p.enabled) {  // adapter while the core's remove_player is a stub
    p.enabled = false;
    p.pos = Vec2{-3.0 * c.unum * side_sign(c.side), -37.0};
    p.vel = Vec2{};
  }
  core_.result.disconnects.push_back(
      {c.side, c.unum, core_.state().time, std::move(reason), core_.state().play_mode != PlayMode::TimeOver});
  core_.console("A player (" + core_.team_name_of(c.side) + " " + std::to_string(c.unum) + ") disconnected.");
}

void PlayerHandler::on_message(Client& c, std::string_view d) {
  parse_player_datagram(d, CommandParserOptions{core_.server_params().say_msg_size}, parsed_);
  if (parsed_.not_null_terminated) core_.send_text(c, "(warning message_not_null_terminated)");
  for (std::size_t i = 0; i < parsed_.count && c.alive; ++i) execute(c, parsed_.commands[i]);
  if (parsed_.illegal && c.alive) core_.send_text(c, "(error illegal_command_form)");
  core_.flush_referee();
}

template <class Body>
void PlayerHandler::body_command(Client& c, const Body& cmd) {
  if constexpr (std::is_same_v<Body, Move>) {
    const ServerParams& sp = core_.server_params();
    if (core_.state().play_mode == PlayMode::BeforeKickOff && sp.forbid_kick_off_offside && cmd.x >= -sp.player_size)
      core_.send_text(c, "(warning moving_to_opponent_field)");
  }
  if (core_.sim.apply_body(c.side, c.unum, BodyCommand{cmd}) == CommandResult::TooManyMoves)
    core_.send_text(c, "(error too_many_moves)");
}

void PlayerHandler::execute(Client& c, const ClientCommand& cmd) {
  std::visit([&](const auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, Dash> || std::is_same_v<T, BipedalDash> || std::is_same_v<T, Turn> ||
                  std::is_same_v<T, Kick> || std::is_same_v<T, Tackle> || std::is_same_v<T, Catch> ||
                  std::is_same_v<T, Move>) {
      body_command(c, v);
    } else if constexpr (std::is_same_v<T, LongKick>) {
      // parsed but disabled in rcssserver 19
    } else if constexpr (std::is_same_v<T, TurnNeck>) {
      core_.sim.turn_neck(c.side, c.unum, v);
    } else if constexpr (std::is_same_v<T, ChangeView>) {
      core_.sim.change_view(c.side, c.unum, v);
    } else if constexpr (std::is_same_v<T, ChangeFocus>) {
      core_.sim.change_focus(c.side, c.unum, v);
    } else if constexpr (std::is_same_v<T, PointTo> || std::is_same_v<T, PointToOff>) {
      core_.sim.point_to(c.side, c.unum, ArmCommand{v});
    } else if constexpr (std::is_same_v<T, Say>) {
      core_.sim.count_say(c.side, c.unum);
      core_.hearing.add_say(c.index, v.message.view());
    } else if constexpr (std::is_same_v<T, AttentionToCmd>) {
      attention_to(c, v);
    } else if constexpr (std::is_same_v<T, AttentionToOff>) {
      c.extras.attention_side = Side::Neutral;
      c.extras.attention_unum = 0;
      ++c.extras.attention_count;
    } else if constexpr (std::is_same_v<T, EarCmd>) {
      ear(c, v);
    } else if constexpr (std::is_same_v<T, ClangVer>) {
      clang_version(c, v);
    } else if constexpr (std::is_same_v<T, SenseBodyReq>) {
      core_.out.clear();
      write_sense_body(core_.out, core_.state(), core_.params(), c.index, c.extras);
      core_.send(c, core_.out);
    } else if constexpr (std::is_same_v<T, ScoreReq>) {
      score(c);
    } else if constexpr (std::is_same_v<T, SynchSeeReq>) {
      core_.send_text(c, "(ok synch_see)");
    } else if constexpr (std::is_same_v<T, GaussianSeeReq>) {
      c.extras.gaussian_see = true;
      core_.send_text(c, "(ok gaussian_see)");
    } else if constexpr (std::is_same_v<T, CompressionReq>) {
      core_.enable_compression(c, v.level);
    } else if constexpr (std::is_same_v<T, DoneCmd>) {
      c.waiting_done = false;
    } else if constexpr (std::is_same_v<T, ByeCmd>) {
      disable_player(c, "bye");
    }
  }, cmd);
}

bool PlayerHandler::resolve_team(const TeamRef& t, Side self, Side& side) const {
  switch (t.kind) {
    case TeamRef::Kind::Our: side = self; return true;
    case TeamRef::Kind::Opp: side = opposite(self); return true;
    case TeamRef::Kind::Left: side = Side::Left; return true;
    case TeamRef::Kind::Right: side = Side::Right; return true;
    case TeamRef::Kind::Name: {
      const int i = core_.team_index(t.name.view());
      if (i < 0) return false;
      side = ServerCore::side_of_team(i);
      return true;
    }
    case TeamRef::Kind::Any: return false;
  }
  return false;
}

void PlayerHandler::attention_to(Client& c, const AttentionToCmd& cmd) {
  Side target;
  if (!resolve_team(cmd.team, c.side, target) || cmd.unum < 1 || cmd.unum > kTeamSize) return;
  if (target == c.side && cmd.unum == c.unum) return;
  if (!core_.state().player(target, cmd.unum).enabled) return;
  c.extras.attention_side = target;
  c.extras.attention_unum = cmd.unum;
  ++c.extras.attention_count;
}

void PlayerHandler::ear(Client& c, const EarCmd& cmd) {
  int which[2] = {0, 1};  // [our, opp]
  int count = 2;
  if (cmd.team.kind != TeamRef::Kind::Any) {
    Side team;
    if (!resolve_team(cmd.team, c.side, team)) {
      core_.send_text(c, std::string("(error no team with name ") + std::string(cmd.team.name.view()) + ")");
      return;
    }
    which[0] = team == c.side ? 0 : 1;
    count = 1;
  }
  for (int k = 0; k < count; ++k) {
    if (cmd.complete) c.ear_complete[which[k]] = cmd.on;
    if (cmd.partial) c.ear_partial[which[k]] = cmd.on;
  }
}

// Acknowledged, and passed on to the team's online coach.
void PlayerHandler::clang_version(Client& c, const ClangVer& cmd) {
  c.clang_min = cmd.min;
  c.clang_max = cmd.max;
  TextBuffer& out = core_.out;
  out.clear();
  out.put("(ok clang (ver ").put_int(cmd.min).put(' ').put_int(cmd.max).put("))");
  core_.send(c, out);
  for (const auto& k : core_.transport.clients()) {
    if (!k->alive || k->kind != ClientKind::Coach || k->side != c.side) continue;
    out.clear();
    out.put("(clang (ver (p \"").put(core_.team_name_of(c.side)).put("\" ").put_int(c.unum);
    out.put(") ").put_int(cmd.min).put(' ').put_int(cmd.max).put("))");
    core_.send(*k, out);
  }
}

void PlayerHandler::score(Client& c) {
  const int own = ServerCore::team_of(c.side);
  const MatchState& st = core_.state();
  core_.out.clear();
  core_.out.put("(score ").put_int(st.time).put(' ').put_int(st.score[own]).put(' ').put_int(st.score[1 - own]).put(')');
  core_.send(c, core_.out);
}

}  // namespace fullback::sim::server

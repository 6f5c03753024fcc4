#include "trainer_handler.h"

#include <algorithm>
#include <optional>
#include <string>

#include <fullback/sim/server/init_parser.h>

#include "server_core.h"

namespace fullback::sim::server {

void TrainerHandler::on_init_port(std::string_view d, const udp::endpoint& from) {
  auto refuse = [&](std::string_view why) { core_.transport.reply_shared(SharedPort::Trainer, from, why); };
  if (!core_.server_params().coach && !core_.server_params().coach_w_referee) {
    refuse("(error connected_offline_coach_without_coach_mode)");
    return;
  }
  if (core_.transport.registered(from)) { refuse("(error only_init_allowed_on_init_port)"); return; }
  const auto parsed_init = parse_trainer_init(d);
  if (!parsed_init.request) {
    // rcssserver kicks off and runs a first command other than init; we only reply.
    refuse(std::string("(error ") + std::string(parsed_init.error) + ")");
    return;
  }
  if (core_.trainer_connected) { refuse("(error already_have_offline_coach)"); return; }
  Client* c = core_.transport.add_client(ClientKind::Trainer, from);
  if (!c) { refuse("(error connection_failed)"); return; }
  c->version = static_cast<int>(parsed_init.request->version);
  core_.trainer_connected = true;
  core_.send_text(*c, "(init ok)");
  core_.send_params(*c);
  core_.console("A new (v" + std::to_string(c->version) + ") offline coach connected.");
}

void TrainerHandler::on_message(Client& c, std::string_view d) {
  std::string_view t[64];
  std::size_t n = 0;
  if (!tokenize_observer_command(d, t, 64, n)) { core_.send_text(c, "(error illegal_command_form)"); return; }
  const ObserverCommand cmd{t, n};
  if (run_shared_observer_command(core_, c, cmd, core_.real_names())) return;
  const std::string_view kw = cmd.keyword();
  if (kw == "ear" && n == 4) {
    c.ear = t[2] == "on";
    core_.send_text(c, c.ear ? "(ok ear on)" : "(ok ear off)");
  } else if (kw == "start") {
    core_.do_kick_off();
    core_.send_text(c, "(ok start)");
  } else if (kw == "change_mode" && n == 4) {
    change_mode(c, cmd);
  } else if (kw == "move") {
    move(c, cmd);
  } else if (kw == "recover") {
    core_.sim.recover();
    core_.send_text(c, "(ok recover)\n");
  } else if (kw == "say" && n >= 4) {
    say(c, cmd);
  } else if (kw == "change_player_type" && n >= 6) {
    change_player_type(c, cmd);
  } else {
    core_.send_text(c, "(error unknown_command)");
  }
}

void TrainerHandler::change_mode(Client& c, const ObserverCommand& cmd) {
  const auto m = parse_play_mode(cmd.tokens[2]);
  if (!m) { core_.send_text(c, "(error illegal_mode)"); return; }
  core_.sim.change_mode(*m);
  if (core_.state().play_mode != *m) core_.sim.mutable_state().play_mode = *m;  // adapter for a stub core
  core_.flush_referee();
  core_.send_text(c, "(ok change_mode)");
}

// (move (ball) X Y [ANG [VX VY]]) / (move (player TEAM UNUM) X Y [BODY [VX VY]])
void TrainerHandler::move(Client& c, const ObserverCommand& cmd) {
  const std::string_view* t = cmd.tokens;
  const std::size_t n = cmd.count;
  if (n < 7 || t[2] != "(") { core_.send_text(c, "(error illegal_object_form)"); return; }
  std::size_t i = 3;
  bool ball = false;
  Side side = Side::Neutral;
  int unum = 0;
  bool known = true;
  if (t[i] == "ball" && t[i + 1] == ")") {
    ball = true;
    i += 2;
  } else if (t[i] == "player" && i + 3 < n && t[i + 3] == ")") {
    const int team = core_.team_index(t[i + 1]);
    double u = 0;
    if (!parse_number(t[i + 2], u)) { core_.send_text(c, "(error illegal_object_form)"); return; }
    known = team >= 0 && u >= 1 && u <= kTeamSize;
    side = team == 1 ? Side::Right : Side::Left;
    unum = static_cast<int>(u);
    i += 4;
  } else {
    core_.send_text(c, "(error illegal_object_form)");
    return;
  }
  double v[5];
  int k = 0;
  for (; i < n - 1 && k < 5; ++i, ++k)
    if (!parse_number(t[i], v[k])) { core_.send_text(c, "(error illegal_command_form)"); return; }
  if (i != n - 1 || (k != 2 && k != 3 && k != 5)) { core_.send_text(c, "(error illegal_command_form)"); return; }
  if (ball) {
    core_.sim.move_ball(Vec2{v[0], v[1]}, k == 5 ? Vec2{v[3], v[4]} : Vec2{});
  } else if (known && core_.state().player(side, unum).enabled) {
    std::optional<double> body;
    std::optional<Vec2> vel;
    if (k >= 3) body = std::clamp(v[2], -180.0, 180.0);
    if (k == 5) vel = Vec2{v[3], v[4]};
    core_.sim.move_player(side, unum, Vec2{v[0], v[1]}, body, vel);
  }
  core_.send_text(c, "(ok move)");
}

void TrainerHandler::say(Client& c, const ObserverCommand& cmd) {
  std::string_view msg = cmd.tokens[2];
  if (!msg.empty() && msg.front() == '"' && msg.size() >= 2) msg = msg.substr(1, msg.size() - 2);
  core_.hearing.add_trainer_say(msg);
  core_.out.clear();
  core_.out.put("(hear ").put_int(core_.state().time).put(" referee \"").put(msg).put("\")");
  core_.send(c, core_.out);
  core_.send_text(c, "(ok say)");
}

void TrainerHandler::change_player_type(Client& c, const ObserverCommand& cmd) {
  const std::string_view* t = cmd.tokens;
  const int team = core_.team_index(t[2]);
  double u = 0, ty = 0;
  if (team < 0) { core_.send_text(c, "(warning no_team_found)"); return; }
  if (!parse_number(t[3], u) || !parse_number(t[4], ty)) { core_.send_text(c, "(error illegal_command_form)"); return; }
  const Side s = ServerCore::side_of_team(team);
  const int unum = static_cast<int>(u);
  const int type = static_cast<int>(ty);
  if (u < 1 || u > kTeamSize || !core_.state().player(s, unum).enabled) {
    core_.send_text(c, "(warning no_such_player)");
    return;
  }
  if (ty < 0 || ty >= core_.params().player.player_types) { core_.send_text(c, "(error out_of_range_player_type)"); return; }
  if (!core_.sim.change_player_type(s, unum, type)) core_.sim.mutable_state().player(s, unum).type = type;
  core_.out.clear();
  core_.out.put("(ok change_player_type ").put(t[2]).put(' ').put_int(unum).put(' ').put_int(type).put(')');
  core_.send(c, core_.out);
  core_.broadcast_type_changes();
}

}  // namespace fullback::sim::server

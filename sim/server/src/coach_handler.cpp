#include "coach_handler.h"

#include <cstdio>
#include <string>
#include <vector>

#include <fullback/sim/server/init_parser.h>

#include "observer_commands.h"
#include "server_core.h"

namespace fullback::sim::server {
namespace {

// As std::stoi reads it: leading blanks, a sign, digits; the rest is ignored.
bool parse_leading_int(std::string_view text, int& value) {
  try {
    value = std::stoi(std::string(text));
    return true;
  } catch (...) {
    return false;
  }
}

}  // namespace

void CoachHandler::on_init_port(std::string_view d, const udp::endpoint& from) {
  auto refuse = [&](std::string_view why) { core_.transport.reply_shared(SharedPort::Coach, from, why); };
  if (core_.transport.registered(from)) { refuse("(error only_init_allowed_on_init_port)"); return; }
  const auto parsed_init = parse_coach_init(d);
  if (!parsed_init.request) { refuse(std::string("(error ") + std::string(parsed_init.error) + ")"); return; }
  const auto& req = *parsed_init.request;
  const int t = core_.team_index(req.team);
  if (t < 0) { refuse("(error no_such_team)"); return; }
  if (core_.coach_connected[t]) { refuse("(error already_have_coach)"); return; }
  if (core_.coach_gone[t]) { refuse("(error connection_failed)"); return; }
  const int version = static_cast<int>(req.version);
  if (version < 5 || version > 19) { refuse("(error illegal_client_version)"); return; }
  Client* c = core_.transport.add_client(ClientKind::Coach, from);
  if (!c) { refuse("(error connection_failed)"); return; }
  c->version = version;
  c->side = ServerCore::side_of_team(t);
  core_.coach_connected[t] = true;
  core_.out.clear();
  core_.out.put("(init ").put(side_char(c->side)).put(" ok)");
  core_.send(*c, core_.out);
  core_.send_params(*c);
  core_.send_changed_types(*c);
  core_.console("A new (v" + std::to_string(version) + ") online coach (" + req.team + ") connected.");
}

void CoachHandler::on_message(Client& c, std::string_view d) {
  const auto nul = d.find('\0');
  if (nul != std::string_view::npos) d = d.substr(0, nul);
  // say and team_graphic carry long payloads: only their keyword is read here.
  std::size_t b = 0;
  while (b < d.size() && d[b] == ' ') ++b;
  if (d.substr(b).starts_with("(say ")) { say(c, d); return; }
  if (d.substr(b).starts_with("(team_graphic ")) { team_graphic(c, d); return; }
  std::string_view t[64];
  std::size_t n = 0;
  if (!tokenize_observer_command(d, t, 64, n)) { core_.send_text(c, "(error illegal_command_form)"); return; }
  const ObserverCommand cmd{t, n};
  if (run_shared_observer_command(core_, c, cmd, core_.names_for(c.side))) return;
  const std::string_view kw = cmd.keyword();
  if (kw == "change_player_type" && n >= 5) {
    change_player_type(c, t[2], t[3]);
  } else if (kw == "bye") {
    const int own = ServerCore::team_of(c.side);
    c.alive = false;
    core_.coach_connected[own] = false;
    core_.coach_gone[own] = true;
  } else {
    core_.send_text(c, "(error unknown_command)");
  }
}

// The clang payload is everything between "(say " and the final ')'.
void CoachHandler::say(Client& c, std::string_view d) {
  const ServerParams& sp = core_.server_params();
  const int own = ServerCore::team_of(c.side);
  const auto b = d.find("say") + 3;
  const auto e = d.rfind(')');
  std::string_view payload = e > b ? d.substr(b, e - b) : std::string_view{};
  while (!payload.empty() && payload.front() == ' ') payload.remove_prefix(1);
  if (payload.empty() || payload.front() != '(') { core_.send_text(c, "(error could_not_parse_say)"); return; }
  const bool freeform = payload.starts_with("(freeform");
  int deliver = core_.result.steps + 1;  // counted in steps: time stands still outside play_on
  if (core_.state().play_mode == PlayMode::PlayOn) {
    // In play_on: freeform only inside the periodic window, and every message waits clang_mess_delay.
    const int since = core_.state().time - core_.play_on_since;
    if (freeform && !(since > sp.freeform_wait_period && since % 600 < sp.freeform_send_period)) {
      core_.send_text(c, "(error cannot_say_freeform_while_playon)");
      return;
    }
    deliver = core_.result.steps + sp.clang_mess_delay;
  }
  if (freeform && freeform_count_[own] >= sp.say_coach_cnt_max) {
    core_.send_text(c, "(error said_too_many_freeform_messages)");
    return;
  }
  if (freeform) ++freeform_count_[own];
  const int version = payload.starts_with("(rule") || payload.starts_with("(del") ? 8 : 7;
  core_.hearing.add_coach_message(own, deliver, version, payload);
  core_.send_text(c, "(ok say)");
}

// pt_max as rcssserver counts it: uses in the game after the first kick-off (the kick-off types
// included) and players on the field now; type 0 is free only with allow_mult_default_type.
std::string_view CoachHandler::substitution_refusal(const Client& c, int unum, int type) const {
  const PlayerParams& pp = core_.params().player;
  const int own = ServerCore::team_of(c.side);
  if (core_.state().time > 0 && core_.subs_used[own] >= pp.subs_max) return "(warning no_subs_left)";
  if ((type == 0 && pp.allow_mult_default_type) || type >= kMaxPlayerTypes) return {};
  if (core_.state().time > 0 && core_.type_uses[own][type] >= pp.pt_max) return "(warning no_left_of_that_type)";
  int on_field = 0;
  for (const Player& p : core_.state().players)
    if (p.enabled && p.side == c.side && (p.substituted || core_.kicked_off) && p.type == type) ++on_field;
  const Player& me = core_.state().player(c.side, unum);
  if (on_field >= pp.pt_max && !(me.substituted && me.type == type)) return "(warning max_of_that_type_on_field)";
  return {};
}

void CoachHandler::change_player_type(Client& c, std::string_view unum_text, std::string_view type_text) {
  int unum = 0, type = 0;
  if (!parse_leading_int(unum_text, unum)) { core_.send_text(c, "(error illegal_command_form)"); return; }
  if (unum < 1 || unum > kTeamSize || !core_.state().player(c.side, unum).enabled) {
    core_.send_text(c, "(warning no_such_player)");
    return;
  }
  if (core_.state().play_mode == PlayMode::PlayOn) { core_.send_text(c, "(warning cannot_sub_while_playon)"); return; }
  if (!parse_leading_int(type_text, type)) { core_.send_text(c, "(error illegal_command_form)"); return; }
  if (type < 0 || type >= core_.params().player.player_types) {
    core_.send_text(c, "(error out_of_range_player_type)");
    return;
  }
  if (const std::string_view why = substitution_refusal(c, unum, type); !why.empty()) {
    core_.send_text(c, why);
    return;
  }
  if (!core_.sim.change_player_type(c.side, unum, type)) core_.sim.mutable_state().player(c.side, unum).type = type;
  if (core_.state().time > 0) {
    const int own = ServerCore::team_of(c.side);
    ++core_.subs_used[own];
    if (type < kMaxPlayerTypes) ++core_.type_uses[own][type];
  }
  core_.out.clear();
  core_.out.put("(ok change_player_type ").put_int(unum).put(' ').put_int(type).put(')');
  core_.send(c, core_.out);
  core_.broadcast_type_changes();
}

// (team_graphic (X Y "xpm line" ...)): checks the XPM tile's header against its line count.
void CoachHandler::team_graphic(Client& c, std::string_view d) {
  std::size_t p = d.find('(', d.find("team_graphic"));
  int x = -1, y = -1;
  if (p == std::string_view::npos || std::sscanf(std::string(d.substr(p + 1, 32)).c_str(), "%d %d", &x, &y) != 2) {
    core_.send_text(c, "(error illegal_command_form)");
    return;
  }
  std::vector<std::string_view> lines;
  for (std::size_t q = d.find('"', p); q != std::string_view::npos; q = d.find('"', q + 1)) {
    const std::size_t e = d.find('"', q + 1);
    if (e == std::string_view::npos) break;
    lines.push_back(d.substr(q + 1, e - q - 1));
    q = e;
  }
  int w = 0, h = 0, colors = 0, chars_per_pixel = 0;
  const bool header = !lines.empty() &&
      std::sscanf(std::string(lines[0]).c_str(), "%d %d %d %d", &w, &h, &colors, &chars_per_pixel) == 4;
  if (!header || w <= 0 || h <= 0 || colors <= 0 || static_cast<int>(lines.size()) != 1 + colors + h) {
    core_.send_text(c, "(error invalid_xpm_data)");
    return;
  }
  core_.out.clear();
  core_.out.put("(ok team_graphic ").put_int(x).put(' ').put_int(y).put(')');
  core_.send(c, core_.out);
}

}  // namespace fullback::sim::server

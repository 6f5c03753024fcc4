#include "observer_commands.h"

#include <charconv>

#include <fullback/sim/server/coach_view.h>
#include <fullback/sim/server/init_parser.h>

#include "server_core.h"

namespace fullback::sim::server {

bool tokenize_observer_command(std::string_view d, std::string_view* tokens, std::size_t capacity, std::size_t& count) {
  const auto nul = d.find('\0');
  if (nul != std::string_view::npos) d = d.substr(0, nul);
  return tokenize_sexp(d, tokens, capacity, count) && count >= 3 && tokens[0] == "(";
}

namespace {

void send_team_names(ServerCore& core, Client& c) {
  TextBuffer& out = core.out;
  out.clear();
  out.put("(ok team_names");
  if (!core.team_name[0].empty()) out.put(" (team l ").put(core.team_name[0]).put(')');
  if (!core.team_name[1].empty()) out.put(" (team r ").put(core.team_name[1]).put(')');
  out.put(")\n");
  core.send(c, out);
}

}  // namespace

bool run_shared_observer_command(ServerCore& core, Client& c, const ObserverCommand& cmd, const TeamNames& names) {
  const std::string_view kw = cmd.keyword();
  const std::string_view* t = cmd.tokens;
  TextBuffer& out = core.out;
  if (kw == "eye" && cmd.count == 4) {
    c.eye = t[2] == "on";
    core.send_text(c, c.eye ? "(ok eye on)" : "(ok eye off)");
  } else if (kw == "look") {
    out.clear();
    write_global_view(out, "ok look", core.state(), core.params(), names, true);
    core.send(c, out);
  } else if (kw == "team_names") {
    send_team_names(core, c);
  } else if (kw == "check_ball") {
    out.clear();
    out.put("(ok check_ball ").put_int(core.state().time).put(' ').put(ball_position_name(core.state(), core.params()));
    out.put(')');
    core.send(c, out);
  } else if (kw == "done") {
    c.waiting_done = false;
  } else if (kw == "compression" && cmd.count == 4) {
    int level = -1;
    std::from_chars(t[2].data(), t[2].data() + t[2].size(), level);
    core.enable_compression(c, level);
  } else {
    return false;
  }
  return true;
}

bool parse_number(std::string_view w, double& v) {
  if (w.empty()) return false;
  auto r = std::from_chars(w.data() + (w[0] == '+' ? 1 : 0), w.data() + w.size(), v);
  return r.ec == std::errc{} && r.ptr == w.data() + w.size();
}

}  // namespace fullback::sim::server

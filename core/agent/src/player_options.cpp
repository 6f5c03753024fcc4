#include <fullback/agent/player_options.h>

#include <charconv>
#include <cmath>

namespace fullback::agent {
namespace {

bool to_int(std::string_view s, int& out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc{} && r.ptr == s.data() + s.size();
}

bool to_double(std::string_view s, double& out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc{} && r.ptr == s.data() + s.size() && std::isfinite(out);
}

ParsedOptions fail(std::string msg) {
  ParsedOptions p;
  p.outcome = ParsedOptions::Outcome::Error;
  p.error = std::move(msg);
  return p;
}

}  // namespace

bool valid_team_name(std::string_view team) {
  if (team.empty() || team.size() > 15) return false;
  for (char c : team) {
    const bool ok = (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == '-' || c == '+';
    if (!ok) return false;
  }
  return true;
}

ParsedOptions parse_player_options(std::span<const std::string_view> args) {
  ParsedOptions out;
  PlayerOptions& o = out.options;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string_view a = args[i];
    std::string_view name = a, value;
    bool has_value = false;
    if (a.starts_with("--")) {
      if (const auto eq = a.find('='); eq != std::string_view::npos) {
        name = a.substr(0, eq);
        value = a.substr(eq + 1);
        has_value = true;
      }
    } else if (a == "-h") {
      name = "--host";
    } else if (a == "-p") {
      name = "--port";
    } else if (a == "-t") {
      name = "--team";
    } else if (a == "-g") {
      name = "--goalie";
    } else {
      return fail("unexpected argument '" + std::string(a) + "' (see --help)");
    }
    auto take = [&](std::string_view& v) -> bool {
      if (has_value) { v = value; return true; }
      if (i + 1 >= args.size()) return false;
      v = args[++i];
      return true;
    };
    auto flag = [&]() -> bool { return !has_value; };  // switches take no value
    const std::string n(name);
    std::string_view v;
    if (name == "--help") {
      out.outcome = ParsedOptions::Outcome::Help;
      return out;
    } else if (name == "--goalie") {
      if (!flag()) return fail("--goalie takes no value");
      o.goalie = true;
    } else if (name == "--coach") {
      if (!flag()) return fail("--coach takes no value");
      o.coach = true;
    } else if (name == "--host") {
      if (!take(v) || v.empty()) return fail("--host needs a host name or address");
      o.host = std::string(v);
    } else if (name == "--port") {
      if (!take(v) || !to_int(v, o.port) || o.port < 1 || o.port > 65535) return fail("--port needs a port number 1..65535");
      o.port_given = true;
    } else if (name == "--team") {
      if (!take(v) || !valid_team_name(v)) return fail("--team needs a name of 1..15 letters, digits, '_', '-' or '+'");
      o.team = std::string(v);
    } else if (name == "--reconnect") {
      if (!take(v) || !to_int(v, o.reconnect_unum) || o.reconnect_unum < 1 || o.reconnect_unum > 11)
        return fail("--reconnect needs a uniform number 1..11");
    } else if (name == "--version") {
      if (!take(v) || !to_double(v, o.version) || (std::floor(o.version) != 18 && std::floor(o.version) != 19))
        return fail("--version needs protocol version 18 or 19");
    } else if (name == "--log-level") {
      std::optional<LogLevel> l;
      if (!take(v) || !(l = parse_log_level(v))) return fail("--log-level needs one of error, warn, info, debug");
      o.log_level = *l;
    } else if (name == "--log-dir") {
      if (!take(v) || v.empty()) return fail("--log-dir needs a directory");
      o.log_dir = std::string(v);
    } else if (name == "--wm-accuracy-dir") {
      if (!take(v) || v.empty()) return fail("--wm-accuracy-dir needs a directory");
      o.wm_accuracy_dir = std::string(v);
    } else if (name == "--belief-log") {
      if (!take(v) || v.empty()) return fail("--belief-log needs a directory");
      o.belief_log_dir = std::string(v);
    } else if (name == "--no-team-talk") {
      o.team_talk = false;
    } else if (name == "--team-config") {
      if (!take(v) || v.empty()) return fail("--team-config needs a file");
      o.team_config = std::string(v);
    } else if (name == "--server-wait") {
      if (!take(v) || !to_double(v, o.server_wait_seconds) || o.server_wait_seconds <= 0)
        return fail("--server-wait needs a positive number of seconds");
    } else if (name == "--init-attempts") {
      if (!take(v) || !to_int(v, o.init_attempts) || o.init_attempts < 1) return fail("--init-attempts needs a positive count");
    } else if (name == "--init-timeout") {
      if (!take(v) || !to_double(v, o.init_timeout_seconds) || o.init_timeout_seconds <= 0)
        return fail("--init-timeout needs a positive number of seconds");
    } else if (name == "--dataset-dir") {
      if (!take(v) || v.empty()) return fail("--dataset-dir needs a directory");
      o.dataset_dir = std::string(v);
    } else if (name == "--dataset-match") {
      if (!take(v) || !to_int(v, o.dataset_match) || o.dataset_match < 0 || o.dataset_match > 16000000)
        return fail("--dataset-match needs a match number 0..16000000");
    } else if (name == "--dataset-truth") {
      if (!flag()) return fail("--dataset-truth takes no value");
      o.dataset_truth = true;
    } else {
      return fail("unknown option '" + n + "' (see --help)");
    }
  }
  if (o.coach && o.goalie) return fail("--coach and --goalie exclude each other");
  if (o.coach && o.reconnect_unum > 0) return fail("--coach and --reconnect exclude each other");
  return out;
}

ParsedOptions parse_player_options(int argc, const char* const* argv) {
  std::vector<std::string_view> args;
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  return parse_player_options(std::span<const std::string_view>(args));
}

std::string player_usage(std::string_view program) {
  std::string u = "Usage: " + std::string(program) + " [options]\n";
  u += R"(Fullback RoboCup 2D player (rcssserver protocol 18/19).

  -h, --host HOST         server host (default 127.0.0.1)
  -p, --port PORT         server port (default 6000; the online coach uses 6002)
  -t, --team NAME         team name, 1..15 of [A-Za-z0-9_+-] (default Fullback)
  -g, --goalie            connect as the goalie
      --coach             connect as the online coach (eye on, answers think with done)
      --reconnect N       reconnect to uniform number N instead of a new init
      --version V         protocol version 18 or 19 (default 19)
      --log-level LEVEL   error, warn, info or debug (default warn)
      --log-dir DIR       write a per-player debug log <team>-<unum>.log into DIR
      --team-config FILE  team configuration for a configured decision maker
      --wm-accuracy-dir DIR  with fullstate on, write the world model's per-cycle error
                          against the fullstate truth to DIR/<team>-<unum>.wm.csv
      --belief-log DIR    write what the world model believes each cycle (ball, players,
                          their counts) to DIR/<team>-<unum>.belief for fullback-replay --beliefs
      --no-team-talk      say nothing and set no attentionto unless the decision does (by
                          default a player says the ball he sees, or the players near it,
                          and listens first to the teammate nearest the ball)
      --server-wait SEC   give up when the server is silent this long (default 5)
      --init-attempts N   init datagrams to send before giving up (default 5)
      --init-timeout SEC  wait per init attempt (default 1)
      --dataset-dir DIR   with --team-config: write a row per kick decision of the kick
                          plugin into DIR (docs/dataset.md; overrides [dataset] dir)
      --dataset-match N   the match number written in every dataset row
      --dataset-truth     also write the features on the fullstate world (.truth.npy)
      --help              this text

At exit one summary line is printed:
  fullback-player TEAM UNUM: cycles=.. missed=.. late=.. lost_commands=.. errors=.. parse_failures=..
Exit codes: 0 normal end, 1 bad arguments, 2 cannot open the socket, 3 no reply to init,
4 init refused by the server, 5 server lost during the game, 6 bad team configuration.
)";
  return u;
}

}  // namespace fullback::agent

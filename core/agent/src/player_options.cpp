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

namespace {

// The value of the option at args[i]: after its '=', else the next argument (which it consumes).
struct OptionValue {
  std::span<const std::string_view> args;
  std::size_t& i;
  std::string_view value;
  bool has_value = false;
  bool take(std::string_view& v) {
    if (has_value) { v = value; return true; }
    if (i + 1 >= args.size()) return false;
    v = args[++i];
    return true;
  }
  bool flag() const { return !has_value; }  // switches take no value
};

// Each returns the error message, "" when the option was set, or nullptr when `name` is none
// of its options.
const char* apply_connection_option(std::string_view name, OptionValue& a, PlayerOptions& o) {
  std::string_view v;
  if (name == "--goalie") {
    if (!a.flag()) return "--goalie takes no value";
    o.goalie = true;
  } else if (name == "--coach") {
    if (!a.flag()) return "--coach takes no value";
    o.coach = true;
  } else if (name == "--host") {
    if (!a.take(v) || v.empty()) return "--host needs a host name or address";
    o.host = std::string(v);
  } else if (name == "--port") {
    if (!a.take(v) || !to_int(v, o.port) || o.port < 1 || o.port > 65535) return "--port needs a port number 1..65535";
    o.port_given = true;
  } else if (name == "--team") {
    if (!a.take(v) || !valid_team_name(v)) return "--team needs a name of 1..15 letters, digits, '_', '-' or '+'";
    o.team = std::string(v);
  } else if (name == "--reconnect") {
    if (!a.take(v) || !to_int(v, o.reconnect_unum) || o.reconnect_unum < 1 || o.reconnect_unum > 11)
      return "--reconnect needs a uniform number 1..11";
  } else if (name == "--version") {
    if (!a.take(v) || !to_double(v, o.version) || (std::floor(o.version) != 18 && std::floor(o.version) != 19))
      return "--version needs protocol version 18 or 19";
  } else if (name == "--server-wait") {
    if (!a.take(v) || !to_double(v, o.server_wait_seconds) || o.server_wait_seconds <= 0)
      return "--server-wait needs a positive number of seconds";
  } else if (name == "--init-attempts") {
    if (!a.take(v) || !to_int(v, o.init_attempts) || o.init_attempts < 1) return "--init-attempts needs a positive count";
  } else if (name == "--init-timeout") {
    if (!a.take(v) || !to_double(v, o.init_timeout_seconds) || o.init_timeout_seconds <= 0)
      return "--init-timeout needs a positive number of seconds";
  } else {
    return nullptr;
  }
  return "";
}

const char* apply_output_option(std::string_view name, OptionValue& a, PlayerOptions& o) {
  std::string_view v;
  if (name == "--log-level") {
    std::optional<LogLevel> l;
    if (!a.take(v) || !(l = parse_log_level(v))) return "--log-level needs one of error, warn, info, debug";
    o.log_level = *l;
  } else if (name == "--log-dir") {
    if (!a.take(v) || v.empty()) return "--log-dir needs a directory";
    o.log_dir = std::string(v);
  } else if (name == "--wm-accuracy-dir") {
    if (!a.take(v) || v.empty()) return "--wm-accuracy-dir needs a directory";
    o.wm_accuracy_dir = std::string(v);
  } else if (name == "--belief-log") {
    if (!a.take(v) || v.empty()) return "--belief-log needs a directory";
    o.belief_log_dir = std::string(v);
  } else if (name == "--no-team-talk") {
    if (!a.flag()) return "--no-team-talk takes no value";
    o.team_talk = false;
  } else if (name == "--team-config") {
    if (!a.take(v) || v.empty()) return "--team-config needs a file";
    o.team_config = std::string(v);
  } else if (name == "--dataset-dir") {
    if (!a.take(v) || v.empty()) return "--dataset-dir needs a directory";
    o.dataset_dir = std::string(v);
  } else if (name == "--dataset-match") {
    if (!a.take(v) || !to_int(v, o.dataset_match) || o.dataset_match < 0 || o.dataset_match > 16000000)
      return "--dataset-match needs a match number 0..16000000";
  } else if (name == "--dataset-truth") {
    if (!a.flag()) return "--dataset-truth takes no value";
    o.dataset_truth = true;
  } else {
    return nullptr;
  }
  return "";
}

// The long name of args[i] ("-p" is "--port"), with its "=value" split off; empty when it is no option.
std::string_view option_name(std::string_view a, std::string_view& value, bool& has_value) {
  if (a.starts_with("--")) {
    if (const auto eq = a.find('='); eq != std::string_view::npos) {
      value = a.substr(eq + 1);
      has_value = true;
      return a.substr(0, eq);
    }
    return a;
  }
  if (a == "-h") return "--host";
  if (a == "-p") return "--port";
  if (a == "-t") return "--team";
  if (a == "-g") return "--goalie";
  return {};
}

}  // namespace

ParsedOptions parse_player_options(std::span<const std::string_view> args) {
  ParsedOptions out;
  PlayerOptions& o = out.options;
  for (std::size_t i = 0; i < args.size(); ++i) {
    OptionValue a{args, i, {}, false};
    const std::string_view name = option_name(args[i], a.value, a.has_value);
    if (name.empty()) return fail("unexpected argument '" + std::string(args[i]) + "' (see --help)");
    if (name == "--help") {
      out.outcome = ParsedOptions::Outcome::Help;
      return out;
    }
    const char* error = apply_connection_option(name, a, o);
    if (!error) error = apply_output_option(name, a, o);
    if (!error) return fail("unknown option '" + std::string(name) + "' (see --help)");
    if (*error) return fail(error);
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
      --team-config FILE  the team file whose plugins decide (default: the default
                          team, config/teams/default.toml)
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
      --dataset-dir DIR   write a row per kick decision of the kick plugin into DIR
                          (docs/dataset.md; overrides the team file's [dataset] dir)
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

#include <fullback/sim/server/server_config.h>

#include <charconv>
#include <string_view>

#include <fullback/param_wire/param_table.h>

namespace fullback::sim::server {
namespace {

bool parse_int(std::string_view s, long long& v) {
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc{} && r.ptr == s.data() + s.size();
}

}  // namespace

std::string server_usage() {
  return "Usage: fullback-sim [options] [server::NAME=VALUE ...] [player::NAME=VALUE ...]\n"
         "\n"
         "An rcssserver-19-compatible soccer simulator (protocol 18/19 clients) on UDP:\n"
         "players on server::port (6000), trainer on server::coach_port (6001), online\n"
         "coaches on server::olcoach_port (6002). A port of 0 picks a free one.\n"
         "\n"
         "rcssserver options (any server_param / player_param name, e.g.):\n"
         "  server::synch_mode=true     lock-step mode: (think) / (done) every cycle\n"
         "  server::auto_mode=true      kick off by itself and exit after the game\n"
         "  server::connect_wait=N server::kick_off_wait=N server::game_over_wait=N\n"
         "  server::half_time=S server::nr_normal_halfs=H server::nr_extra_halfs=E\n"
         "  server::fullstate_l=true server::fullstate_r=true\n"
         "  server::game_logging=false  no .rcg game log (ULG6 text; game_log_version=5 for ULG5)\n"
         "  player::random_seed=N       reproducible heterogeneous player types\n"
         "  server::team_l_start=CMD    start the left team with /bin/sh -c CMD (right: team_r_start,\n"
         "                              started once the left team has connected)\n"
         "Booleans accept true/false/on/off/1/0; -server::x=y and --server::x=y work too.\n"
         "\n"
         "Own options:\n"
         "  --seed N          seed of the simulator's random engine (default: time based)\n"
         "  --host ADDR       address to bind (default 127.0.0.1)\n"
         "  --result FILE     write a JSON result (teams, score, cycles, disconnects)\n"
         "  --game-log FILE   game log path (default: rcssserver naming in game_log_dir)\n"
         "  --max-cycles N    stop after N simulation steps\n"
         "  --quiet           no console output\n"
         "  --help            this text\n";
}

std::optional<ServerConfig> parse_server_args(std::span<const char* const> args, std::string& error) {
  ServerConfig cfg;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string_view a = args[i] ? args[i] : "";
    auto need_value = [&](std::string_view name) -> std::optional<std::string_view> {
      if (i + 1 >= args.size()) {
        error = "option " + std::string(name) + " needs a value";
        return std::nullopt;
      }
      return std::string_view(args[++i]);
    };
    if (a == "--help" || a == "-h" || a == "help") { cfg.help = true; continue; }
    if (a == "--quiet") { cfg.quiet = true; continue; }
    if (a == "--seed" || a == "--max-cycles") {
      auto v = need_value(a);
      if (!v) return std::nullopt;
      long long n = 0;
      if (!parse_int(*v, n) || (a == "--seed" && n < 0)) {
        error = "option " + std::string(a) + ": bad number '" + std::string(*v) + "'";
        return std::nullopt;
      }
      if (a == "--seed") cfg.seed = static_cast<std::uint64_t>(n);
      else cfg.max_cycles = static_cast<int>(n);
      continue;
    }
    if (a == "--host" || a == "--result" || a == "--game-log") {
      auto v = need_value(a);
      if (!v) return std::nullopt;
      if (a == "--host") cfg.host = std::string(*v);
      else if (a == "--result") cfg.result_file = std::string(*v);
      else cfg.game_log_file = std::string(*v);
      continue;
    }
    std::string_view opt = a;
    while (!opt.empty() && opt.front() == '-') opt.remove_prefix(1);
    const bool is_server = opt.starts_with("server::");
    const bool is_player = opt.starts_with("player::");
    if (!is_server && !is_player) {
      error = "unknown option '" + std::string(a) + "' (see --help)";
      return std::nullopt;
    }
    opt.remove_prefix(8);
    const auto eq = opt.find('=');
    std::string_view name = opt.substr(0, eq);
    std::string_view value = eq == std::string_view::npos ? std::string_view{} : opt.substr(eq + 1);
    if (eq == std::string_view::npos) {
      if (i + 1 < args.size()) value = args[++i];  // "server::name value" form
      else { error = "option '" + std::string(a) + "' needs a value"; return std::nullopt; }
    }
    using param_wire::ParamSetResult;
    const ParamSetResult r = is_server ? param_wire::set_param(cfg.params.server, name, value)
                                       : param_wire::set_param(cfg.params.player, name, value);
    if (r == ParamSetResult::UnknownName) {
      error = "unknown parameter '" + std::string(is_server ? "server::" : "player::") + std::string(name) + "'";
      return std::nullopt;
    }
    if (r == ParamSetResult::BadValue) {
      error = "bad value '" + std::string(value) + "' for " + std::string(is_server ? "server::" : "player::") +
              std::string(name);
      return std::nullopt;
    }
  }
  return cfg;
}

}  // namespace fullback::sim::server

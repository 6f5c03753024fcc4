// fullback-team: starts a team's players from its team file, goalie first (like helios-base's
// start.sh). Each player gets: --team-config FILE --team T --host H --port P --version V, the
// goalie also --goalie, and --log-dir/--log-level when the team file sets [log] dir. The player
// takes its role from the number the server assigns, which follows this start order.
// After the players it starts the online coach fullback-coach (--team-config FILE --team T
// --host H --port COACH_PORT), unless --no-coach or the team file's [coach] enabled = false.
//
//   fullback-team --team config/teams/starter.toml [--host H] [--port P] [--team-name N] [-n NUM]
//                 [--player PATH] [--coach PATH] [--no-coach] [--interval-ms MS] [--dry-run]
//                 [--belief-log DIR]
//                 [-- extra player args]
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <fullback/team_config/team_config.h>

namespace {

namespace fs = std::filesystem;

struct Options {
  fs::path team_file;
  std::string host, team_name, player, coach;
  std::string belief_log;  ///< non-empty: every player records its beliefs there (--belief-log)
  bool no_coach = false;
  int port = 0;
  int coach_port = 0;  ///< 0: --port + 2, else the team file's [server] coach_port
  int count = 11;
  int interval_ms = 100;
  bool dry_run = false;
  std::vector<std::string> extra;
};

int usage(std::ostream& os, int code) {
  os << "usage: fullback-team --team FILE [--host H] [--port P] [--team-name N] [-n NUM]\n"
        "                     [--player PATH] [--coach PATH] [--coach-port P] [--no-coach]\n"
        "                     [--interval-ms MS] [--belief-log DIR] [--dry-run] [-- player args...]\n"
        "  Starts the first NUM players (default 11) of the team file, goalie first, then the online\n"
        "  coach (fullback-coach; not with --no-coach or [coach] enabled = false). --host, --port\n"
        "  and --team-name override the team file (the coach then uses port + 2 unless --coach-port\n"
        "  says otherwise, e.g. for a server whose ports the system chose). --dry-run prints the\n"
        "  commands only. --belief-log DIR has every player record its world model each cycle\n"
        "  (DIR/<team>-<unum>.belief, for fullback-replay --beliefs DIR).\n";
  return code;
}

// The player program: --player, $FULLBACK_PLAYER, next to this program (the build tree puts
// both in <build>/bin), else fullback-player on PATH.
std::string find_player(const Options& o, const char* argv0) {
  if (!o.player.empty()) return o.player;
  if (const char* env = std::getenv("FULLBACK_PLAYER"); env && *env) return env;
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) self = fs::absolute(argv0);
  for (const fs::path& c : {self.parent_path() / "fullback-player", self.parent_path() / "../bin/fullback-player"})
    if (fs::exists(c, ec)) return fs::weakly_canonical(c).string();
  return "fullback-player";
}

// The coach program: --coach, $FULLBACK_COACH, next to this program, else fullback-coach on
// PATH; empty when there is none (a build without the coach still starts its players).
std::string find_coach(const Options& o, const char* argv0) {
  if (!o.coach.empty()) return o.coach;
  if (const char* env = std::getenv("FULLBACK_COACH"); env && *env) return env;
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) self = fs::absolute(argv0);
  for (const fs::path& c : {self.parent_path() / "fullback-coach", self.parent_path() / "../bin/fullback-coach"})
    if (fs::exists(c, ec)) return fs::weakly_canonical(c).string();
  if (const char* path = std::getenv("PATH")) {
    std::string dirs = path;
    for (std::size_t b = 0, e; b <= dirs.size(); b = e + 1) {
      e = dirs.find(':', b);
      if (e == std::string::npos) e = dirs.size();
      const fs::path c = fs::path(dirs.substr(b, e - b)) / "fullback-coach";
      if (e > b && fs::exists(c, ec)) return c.string();
    }
  }
  return {};
}

bool parse_int(const std::string& s, int& out) {
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end) return false;
  out = static_cast<int>(v);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "fullback-team: " << a << " needs a value\n";
        std::exit(usage(std::cerr, 2));
      }
      return argv[++i];
    };
    if (a == "--team" || a == "-t") o.team_file = value();
    else if (a == "--host" || a == "-h") o.host = value();
    else if (a == "--port" || a == "-p") { if (!parse_int(value(), o.port)) return usage(std::cerr, 2); }
    else if (a == "--team-name") o.team_name = value();
    else if (a == "-n" || a == "--number") { if (!parse_int(value(), o.count)) return usage(std::cerr, 2); }
    else if (a == "--player") o.player = value();
    else if (a == "--coach") o.coach = value();
    else if (a == "--no-coach") o.no_coach = true;
    else if (a == "--coach-port") { if (!parse_int(value(), o.coach_port) || o.coach_port <= 0) return usage(std::cerr, 2); }
    else if (a == "--interval-ms") { if (!parse_int(value(), o.interval_ms)) return usage(std::cerr, 2); }
    else if (a == "--dry-run") o.dry_run = true;
    else if (a == "--belief-log") o.belief_log = value();
    else if (a == "--help") return usage(std::cout, 0);
    else if (a == "--") { o.extra.assign(argv + i + 1, argv + argc); break; }
    else { std::cerr << "fullback-team: unknown argument '" << a << "'\n"; return usage(std::cerr, 2); }
  }
  if (o.team_file.empty()) return usage(std::cerr, 2);
  if (o.count < 1 || o.count > 11) { std::cerr << "fullback-team: -n must be 1..11\n"; return 2; }

  fullback::host::TeamConfig cfg;
  try {
    cfg = fullback::host::load_team_config(o.team_file);
  } catch (const std::exception& e) {
    std::cerr << "fullback-team: " << e.what() << "\n";
    return 1;
  }
  const std::string team_file = fs::absolute(o.team_file).lexically_normal().string();
  const std::string host = o.host.empty() ? cfg.host : o.host;
  const int port = o.port ? o.port : cfg.port;
  const std::string team_name = o.team_name.empty() ? cfg.team_name : o.team_name;
  const std::string player = find_player(o, argv[0]);

  // Block the signals we forward, so they are handled here in order (no handler, no globals).
  sigset_t sigs;
  sigemptyset(&sigs);
  sigaddset(&sigs, SIGINT);
  sigaddset(&sigs, SIGTERM);
  sigaddset(&sigs, SIGCHLD);
  if (!o.dry_run) sigprocmask(SIG_BLOCK, &sigs, nullptr);

  // Starts one program; 0 for a dry run (the command is printed), -1 when fork failed.
  const auto launch = [&](std::vector<std::string>& args) -> pid_t {
    if (o.dry_run) {
      for (std::size_t i = 0; i < args.size(); ++i) std::cout << (i ? " " : "") << args[i];
      std::cout << "\n";
      return 0;
    }
    pid_t pid = fork();
    for (int retry = 0; pid < 0 && errno == EAGAIN && retry < 20; ++retry) {  // busy machine: try again
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      pid = fork();
    }
    if (pid < 0) { std::perror("fullback-team: fork"); return -1; }
    if (pid == 0) {
      sigprocmask(SIG_UNBLOCK, &sigs, nullptr);
      std::vector<char*> cargs;
      for (auto& s : args) cargs.push_back(s.data());
      cargs.push_back(nullptr);
      execvp(cargs[0], cargs.data());
      std::cerr << "fullback-team: cannot start " << args[0] << ": " << std::strerror(errno) << "\n";
      _exit(127);
    }
    return pid;
  };

  std::vector<pid_t> children;
  const auto order = cfg.start_order();
  for (int k = 0; k < o.count; ++k) {
    const int unum = order[static_cast<std::size_t>(k)];
    std::vector<std::string> args{player, "--team-config", team_file, "--team", team_name, "--host", host,
                                  "--port", std::to_string(port), "--version", std::to_string(cfg.protocol_version)};
    if (cfg.roles.at(cfg.player(unum).role).goalie) args.push_back("--goalie");
    if (!cfg.log_dir.empty()) {
      std::error_code ec;
      fs::create_directories(cfg.log_dir, ec);
      args.insert(args.end(), {"--log-dir", cfg.log_dir.string(), "--log-level", cfg.log_level});
    }
    if (!o.belief_log.empty()) {
      std::error_code ec;
      if (!o.dry_run) fs::create_directories(o.belief_log, ec);
      args.insert(args.end(), {"--belief-log", o.belief_log});
    }
    args.insert(args.end(), o.extra.begin(), o.extra.end());
    const pid_t pid = launch(args);
    if (pid == 0) continue;  // dry run
    if (pid < 0) break;
    children.push_back(pid);
    std::cerr << "fullback-team: started player " << unum << " (" << cfg.player(unum).role << "), pid " << pid << "\n";
    if (k + 1 < o.count) std::this_thread::sleep_for(std::chrono::milliseconds(o.interval_ms));
  }
  pid_t coach_pid = -1;
  if (!o.no_coach && cfg.coach.enabled) {
    const int coach_port = o.coach_port ? o.coach_port : o.port ? o.port + 2 : cfg.coach_port;
    std::vector<std::string> args{find_coach(o, argv[0]), "--team-config", team_file, "--team", team_name,
                                  "--host", host, "--port", std::to_string(coach_port)};
    if (args[0].empty()) {
      std::cerr << "fullback-team: fullback-coach not found (build it, or pass --coach PATH / --no-coach); "
                   "the team plays without its online coach\n";
    } else {
      if (!o.dry_run) std::this_thread::sleep_for(std::chrono::milliseconds(o.interval_ms));  // after the last player
      if (const pid_t pid = launch(args); pid > 0) {
        children.push_back(pid);
        coach_pid = pid;
        std::cerr << "fullback-team: started the coach, pid " << pid << "\n";
      }
    }
  }
  if (o.dry_run) return 0;

  int failures = 0;
  std::size_t alive = children.size();
  while (alive > 0) {
    int sig = 0;
    if (sigwait(&sigs, &sig) != 0) break;
    if (sig == SIGINT || sig == SIGTERM) {
      for (pid_t c : children) kill(c, SIGTERM);
      continue;
    }
    int status = 0;
    pid_t done;
    while ((done = waitpid(-1, &status, WNOHANG)) > 0) {
      --alive;
      if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
        ++failures;
        std::cerr << "fullback-team: " << (done == coach_pid ? "coach" : "player") << " pid " << done << " ended with "
                  << (WIFEXITED(status) ? "exit code " + std::to_string(WEXITSTATUS(status))
                                        : "signal " + std::to_string(WTERMSIG(status)))
                  << "\n";
      }
    }
  }
  return failures ? 1 : 0;
}

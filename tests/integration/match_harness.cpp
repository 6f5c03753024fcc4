#include "match_harness.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <fstream>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace fullback::integration {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A program run in its own process group with stdout and stderr in a log file; the group is
/// stopped (TERM, then KILL) when the object goes.
class Process {
 public:
  Process(const std::vector<std::string>& args, const fs::path& log, const std::vector<std::string>& env) {
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&files, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&files, 1, 2);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t none;
    sigemptyset(&none);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setpgroup(&attr, 0);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK);
    std::vector<char*> argv, envp;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    for (const auto& e : env) envp.push_back(const_cast<char*>(e.c_str()));
    envp.push_back(nullptr);
    const int rc = posix_spawn(&pid_, args.at(0).c_str(), &files, &attr, argv.data(), envp.data());
    posix_spawnattr_destroy(&attr);
    posix_spawn_file_actions_destroy(&files);
    if (rc != 0) {
      pid_ = -1;
      throw std::runtime_error("cannot start " + args[0] + ": " + std::strerror(rc));
    }
  }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;
  ~Process() { stop(); }

  /// True once the process has ended (and is reaped).
  bool done() {
    if (pid_ < 0) return true;
    int st = 0;
    if (::waitpid(pid_, &st, WNOHANG) != pid_) return false;
    exit_code_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    pid_ = -1;
    return true;
  }
  bool wait_until(Clock::time_point deadline) {
    while (!done()) {
      if (Clock::now() >= deadline) return false;
      std::this_thread::sleep_for(20ms);
    }
    return true;
  }
  void stop() {
    if (done()) return;
    ::kill(-pid_, SIGTERM);
    if (wait_until(Clock::now() + 3s)) return;
    ::kill(-pid_, SIGKILL);
    wait_until(Clock::now() + 3s);
  }
  /// Exit status, 128 + signal when killed, -1 while running.
  int exit_code() const { return exit_code_; }

 private:
  pid_t pid_ = -1;
  int exit_code_ = -1;
};

/// The environment of this process with FULLBACK_PLUGIN_PATH set.
std::vector<std::string> child_env(const Programs& p) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "FULLBACK_PLUGIN_PATH=", 21) != 0) env.emplace_back(*e);
  env.push_back("FULLBACK_PLUGIN_PATH=" + p.plugin_dir.string());
  return env;
}

/// "fullback-sim: player port P, ..." from the sim's console; nullopt until it is there.
std::optional<int> reported_player_port(const std::string& console) {
  constexpr std::string_view kKey = "fullback-sim: player port ";
  const std::size_t at = console.find(kKey);
  if (at == std::string::npos) return std::nullopt;
  const std::size_t end = console.find(',', at);
  if (end == std::string::npos) return std::nullopt;
  return std::stoi(console.substr(at + kKey.size(), end - at - kKey.size()));
}

/// True when UDP port `port` on loopback can be bound right now.
bool udp_port_free(int port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return false;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool ok = ::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0;
  ::close(fd);
  return ok;
}

/// A base port P with P, P+1, P+2 free (players, trainer, online coach: fullback-team puts its
/// coach on --port + 2). Drawn below the kernel's ephemeral range (32768+), where the clients'
/// own sockets land, and away from fullback-match's defaults (17000+); the sim binding them is
/// the real check, and the caller tries again when it fails.
int free_port_triple(std::mt19937& rng) {
  std::uniform_int_distribution<int> base(2000, 3199);
  for (int attempt = 0; attempt < 200; ++attempt) {
    const int p = base(rng) * 10;
    if (udp_port_free(p) && udp_port_free(p + 1) && udp_port_free(p + 2)) return p;
  }
  throw std::runtime_error("no three free UDP ports found");
}

/// A team: fullback-team with a team file, or eleven fullback-players without one (the default team).
class Team {
 public:
  Team(const Programs& prog, const TeamSpec& spec, int port, const fs::path& dir, const std::string& side,
       const std::vector<std::string>& env) {
    if (!spec.team_file.empty()) {
      logs_.push_back(dir / ("team_" + side + ".log"));
      procs_.push_back(std::make_unique<Process>(
          std::vector<std::string>{prog.team.string(), "--team", spec.team_file.string(), "--port",
                                   std::to_string(port), "--team-name", spec.name, "--interval-ms", "20"},
          logs_.back(), env));
      return;
    }
    for (int k = 1; k <= 11; ++k) {  // goalie first, like fullback-team
      std::vector<std::string> args{prog.player.string(), "--team", spec.name, "--host", "127.0.0.1",
                                    "--port", std::to_string(port), "--version", "19"};
      if (k == 1) args.push_back("--goalie");
      logs_.push_back(dir / ("team_" + side + "_" + std::to_string(k) + ".log"));
      procs_.push_back(std::make_unique<Process>(args, logs_.back(), env));
      std::this_thread::sleep_for(20ms);
    }
  }
  bool wait_until(Clock::time_point deadline) {
    bool all = true;
    for (auto& p : procs_) all = p->wait_until(deadline) && all;
    return all;
  }
  void stop() {
    for (auto& p : procs_) p->stop();
  }
  /// The worst exit code: 0 only when every process exited with 0.
  int exit_code() const {
    int worst = 0;
    for (const auto& p : procs_) worst = p->exit_code() != 0 ? p->exit_code() : worst;
    return worst;
  }
  std::string console() const {
    std::string all;
    for (const auto& l : logs_) all += slurp(l);
    return all;
  }

 private:
  std::vector<std::unique_ptr<Process>> procs_;
  std::vector<fs::path> logs_;
};

/// Polls `path` until `pred(text)` holds, the deadline passes or `alive()` turns false.
template <class Pred, class Alive>
bool wait_for_text(const fs::path& path, Clock::time_point deadline, Pred&& pred, Alive&& alive) {
  for (;;) {
    if (pred(slurp(path))) return true;
    if (Clock::now() >= deadline || !alive()) return pred(slurp(path));
    std::this_thread::sleep_for(20ms);
  }
}

}  // namespace

MatchRun play_match(const Programs& prog, const MatchSpec& spec) {
  MatchRun run;
  run.dir = spec.work_dir;
  fs::remove_all(run.dir);
  fs::create_directories(run.dir);
  const auto start = Clock::now();
  const auto deadline = start + spec.timeout;
  const std::vector<std::string> env = child_env(prog);
  const fs::path sim_log = run.dir / "sim.log", result = run.dir / "result.json", rcg = run.dir / "match.rcg";

  std::mt19937 rng(std::random_device{}() ^ static_cast<unsigned>(::getpid()));
  std::unique_ptr<Process> sim;
  int port = 0;
  for (int attempt = 0; attempt < 5 && port == 0; ++attempt) {
    const int p = free_port_triple(rng);
    std::vector<std::string> sim_args{prog.sim.string(),
                                      "server::port=" + std::to_string(p),
                                      "server::coach_port=" + std::to_string(p + 1),
                                      "server::olcoach_port=" + std::to_string(p + 2),
                                      "server::synch_mode=true",
                                      "server::auto_mode=true",
                                      "server::connect_wait=200",  // steps of 50 ms before kick-off: 10 s
                                      "server::kick_off_wait=5",
                                      "server::game_over_wait=5",
                                      "server::half_time=" + std::to_string(spec.half_seconds),
                                      "server::nr_extra_halfs=0",
                                      "server::penalty_shoot_outs=false",
                                      "server::game_logging=true",
                                      "server::text_logging=false",
                                      "--seed",
                                      "7",
                                      "--game-log",
                                      rcg.string(),
                                      "--result",
                                      result.string()};
    sim_args.insert(sim_args.end(), spec.server_args.begin(), spec.server_args.end());
    sim = std::make_unique<Process>(sim_args, sim_log, env);
    std::optional<int> reported;
    wait_for_text(
        sim_log, Clock::now() + 20s, [&](const std::string& t) { return (reported = reported_player_port(t)).has_value(); },
        [&] { return !sim->done(); });
    if (reported == p) port = p;
    else sim->stop();  // taken in between (or the sim failed): another triple
  }
  const auto sim_alive = [&] { return !sim->done(); };
  if (port == 0) {
    run.sim_exit = sim->exit_code();
    run.sim_console = slurp(sim_log);
    run.failure =
        "fullback-sim did not start on free ports (exit " + std::to_string(run.sim_exit) + "):\n" + run.sim_console;
    return run;
  }

  // The first team to connect gets the left side: start the right one once the left goalie is in.
  Team left(prog, spec.left, port, run.dir, "l", env);
  const std::string left_in = "player (" + spec.left.name + " ";
  const auto left_in_log = [&](const std::string& t) { return t.find(left_in) != std::string::npos; };
  const bool left_connected = wait_for_text(sim_log, Clock::now() + 20s, left_in_log, sim_alive);
  std::optional<Team> right;
  if (left_connected) right.emplace(prog, spec.right, port, run.dir, "r", env);

  const bool sim_ended = left_connected && sim->wait_until(deadline);
  if (!sim_ended) sim->stop();
  run.sim_exit = sim->exit_code();
  // The players leave on time_over, a few steps before the sim ends; give them a moment.
  const auto grace = std::min(deadline, Clock::now() + 15s);
  left.wait_until(grace);
  if (right) right->wait_until(grace);
  left.stop();
  if (right) right->stop();
  run.left_exit = left.exit_code();
  run.right_exit = right ? right->exit_code() : -1;
  run.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();

  run.sim_console = slurp(sim_log);
  run.left = read_console(left.console());
  if (right) run.right = read_console(right->console());
  if (!left_connected) {
    run.failure = "team '" + spec.left.name + "' never connected; its console:\n" + left.console();
    return run;
  }
  if (!sim_ended) {
    run.failure = "the match did not end within " + std::to_string(spec.timeout.count()) + " s";
    return run;
  }
  try {
    run.result = read_sim_result(slurp(result));
  } catch (const std::exception& e) {
    run.failure = std::string("no result from fullback-sim: ") + e.what() + "\n" + run.sim_console;
    return run;
  }
  run.game_log = read_game_log(slurp(rcg));
  return run;
}

}  // namespace fullback::integration

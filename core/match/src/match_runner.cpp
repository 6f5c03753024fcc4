#include <fullback/match/match_runner.h>

#include <fullback/match/series_backend.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fullback::match {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string expand_placeholders(std::string_view cmd, std::string_view host, int port, int olcoach_port, int match,
                                std::string_view logdir) {
  std::string out;
  out.reserve(cmd.size() + 32);
  for (std::size_t i = 0; i < cmd.size();) {
    if (cmd[i] == '{') {
      const std::size_t close = cmd.find('}', i);
      if (close != std::string_view::npos) {
        const std::string_view key = cmd.substr(i + 1, close - i - 1);
        bool known = true;
        if (key == "host") out += host;
        else if (key == "port") out += std::to_string(port);
        else if (key == "olcoach_port") out += std::to_string(olcoach_port);
        else if (key == "match") out += std::to_string(match);
        else if (key == "logdir") out += logdir;
        else known = false;
        if (known) {
          i = close + 1;
          continue;
        }
      }
    }
    out += cmd[i++];
  }
  return out;
}

namespace {

/// Reads "Score: <a> - <b>" from a line (spaces optional around the dash); false if absent.
bool parse_score_line(std::string_view line, int& left, int& right) {
  const std::size_t at = line.find("Score:");
  if (at == std::string_view::npos) return false;
  std::size_t i = at + 6;
  auto skip_spaces = [&] { while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i; };
  auto number = [&](int& v) {
    skip_spaces();
    const std::size_t begin = i;
    v = 0;
    while (i < line.size() && line[i] >= '0' && line[i] <= '9' && i - begin < 6) v = v * 10 + (line[i++] - '0');
    return i > begin;
  };
  if (!number(left)) return false;
  skip_spaces();
  if (i >= line.size() || line[i] != '-') return false;
  ++i;
  return number(right);
}

}  // namespace

// "A new (v19) player (Team 3) connected." (both servers; coaches say "online coach (Team)").
void count_connection(std::string_view line, ServerOutcome& out) {
  constexpr std::string_view kPlayer = ") player (";
  const std::size_t p = line.find(kPlayer);
  if (p == std::string_view::npos || !line.starts_with("A new (") || line.find(") connected") == std::string_view::npos)
    return;
  std::string_view rest = line.substr(p + kPlayer.size());
  const std::size_t sp = rest.rfind(' ', rest.find(')'));
  if (sp == std::string_view::npos || sp == 0) return;
  const std::string_view team = rest.substr(0, sp);
  out.saw_connections = true;
  for (int k = 0; k < 2; ++k) {
    if (out.team[k].empty()) out.team[k] = std::string(team);
    if (out.team[k] == team) { ++out.players[k]; return; }
  }
}

bool parse_server_output(std::string_view text, ServerOutcome& out) {
  bool found = false;
  out.disconnects = 0;
  out.team[0].clear();
  out.team[1].clear();
  out.players[0] = out.players[1] = 0;
  out.saw_connections = false;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    const std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    int l = 0, r = 0;
    if (parse_score_line(line, l, r)) {
      out.left_goals = l;
      out.right_goals = r;
      found = true;
    }
    if (line.find("disconnected") != std::string_view::npos) ++out.disconnects;
    count_connection(line, out);
  }
  return found;
}

std::string team_shortfall(const ServerOutcome& o, int min_players) {
  if (min_players <= 0 || !o.saw_connections) return {};
  if (o.team[1].empty()) return "only one team ('" + o.team[0] + "') connected";
  for (int k = 0; k < 2; ++k)
    if (o.players[k] < min_players)
      return "team '" + o.team[k] + "' connected " + std::to_string(o.players[k]) + " of " +
             std::to_string(min_players) + " players";
  return {};
}

void apply_game_log(const RcgShotReport& log, std::string_view under_test_name, std::string_view opponent_name,
                    MatchResult& r) {
  if (!log.read.ok) {
    r.shots_note = log.read.error;
    return;
  }
  if (log.read.stats.shows == 0) {
    r.shots_note = "game log has no show lines";
    return;
  }
  if (under_test_name != opponent_name) {
    const bool log_left = log.left_team == under_test_name && log.right_team == opponent_name;
    const bool log_right = log.left_team == opponent_name && log.right_team == under_test_name;
    if ((log_left && r.under_test_on_right) || (log_right && !r.under_test_on_right)) {
      r.under_test_on_right = log_right;
      std::swap(r.goals_for, r.goals_against);
    }
  }
  const SideShots& us = log.shots.side[r.under_test_on_right ? 1 : 0];
  const SideShots& them = log.shots.side[r.under_test_on_right ? 0 : 1];
  r.shots_for = us.shots;
  r.shots_against = them.shots;
  r.shots_on_target_for = us.on_target;
  r.shots_on_target_against = them.on_target;
  if (r.cycles == 0) r.cycles = log.last_time;  // the server output does not say
}

namespace {

/// A child process in its own process group, so the whole team can be stopped.
class Child {
 public:
  Child() = default;
  Child(const std::string& cmd, const fs::path& log, const std::vector<std::pair<std::string, std::string>>& env) {
    pid_ = ::fork();
    if (pid_ == 0) {
      ::setpgid(0, 0);
      const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) {
        ::dup2(fd, 1);
        ::dup2(fd, 2);
        ::close(fd);
      }
      const int devnull = ::open("/dev/null", O_RDONLY);
      if (devnull >= 0) ::dup2(devnull, 0);
      for (const auto& [k, v] : env) ::setenv(k.c_str(), v.c_str(), 1);
      ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    if (pid_ > 0) ::setpgid(pid_, pid_);
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  Child(Child&& o) noexcept : pid_(o.pid_), status_(o.status_) { o.pid_ = -1; }
  Child& operator=(Child&& o) noexcept {
    std::swap(pid_, o.pid_);
    std::swap(status_, o.status_);
    return *this;
  }
  ~Child() { stop(); }

  bool started() const { return pid_ > 0; }
  /// True when the process has exited (reaps it).
  bool poll() {
    if (pid_ <= 0) return true;
    int st = 0;
    const pid_t r = ::waitpid(pid_, &st, WNOHANG);
    if (r == pid_) {
      status_ = st;
      pid_ = -1;
      return true;
    }
    return false;
  }
  /// SIGTERM to the group, then SIGKILL after a grace period.
  void stop(double grace_seconds = 3.0) {
    if (pid_ <= 0) return;
    ::kill(-pid_, SIGTERM);
    const auto deadline = Clock::now() + std::chrono::duration<double>(grace_seconds);
    while (Clock::now() < deadline) {
      if (poll()) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (pid_ > 0) {
      ::kill(-pid_, SIGKILL);
      int st = 0;
      ::waitpid(pid_, &st, 0);
      pid_ = -1;
    }
  }
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  int status_ = 0;
};

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

MatchResult play_match(const RunnerConfig& cfg, int index, int port) {
  MatchResult r;
  r.index = index;
  const bool swapped = cfg.alternate_sides && (index % 2 == 1);
  const fs::path dir = fs::path(cfg.out_dir) / ("match_" + std::to_string(index));
  fs::create_directories(dir / "rcssconf");
  const std::string name = "match_" + std::to_string(index);

  std::ostringstream server;
  server << cfg.server << " server::port=" << port << " server::coach_port=" << port + 1
         << " server::olcoach_port=" << port + 2 << " server::synch_mode=" << (cfg.synch_mode ? "true" : "false")
         << " server::auto_mode=true server::connect_wait=300 server::kick_off_wait=10 server::game_over_wait=1"
         << " server::half_time=" << cfg.half_time_seconds
         << " server::nr_extra_halfs=0 server::penalty_shoot_outs=false"
         << " server::game_logging=true server::game_log_dir=" << dir.string() << " server::game_log_fixed=true"
         << " server::game_log_fixed_name=" << name << " server::game_log_dated=false server::text_logging=false";
  for (const std::string& a : cfg.server_args) server << ' ' << a;

  const auto start = Clock::now();
  Child srv(server.str(), dir / "server.log", {{"RCSS_CONF_DIR", (dir / "rcssconf").string()}});
  if (!srv.started()) {
    r.invalid_reason = "cannot start server";
    return r;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const std::string& first_cmd = swapped ? cfg.right_cmd : cfg.left_cmd;
  const std::string& second_cmd = swapped ? cfg.left_cmd : cfg.right_cmd;
  Child first(expand_placeholders(first_cmd, "127.0.0.1", port, port + 2, index, (dir / "l").string()),
              dir / "team_l.log", {});
  std::this_thread::sleep_for(std::chrono::duration<double>(cfg.right_team_delay_seconds));
  Child second(expand_placeholders(second_cmd, "127.0.0.1", port, port + 2, index, (dir / "r").string()),
               dir / "team_r.log", {});

  bool timed_out = false;
  while (!srv.poll()) {
    if (Clock::now() - start > std::chrono::duration<double>(cfg.timeout_seconds)) {
      timed_out = true;
      srv.stop();
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  // Teams get a moment to see the end and print their summaries, then are stopped.
  const auto grace = Clock::now() + std::chrono::duration<double>(cfg.team_exit_grace_seconds);
  while (Clock::now() < grace && !(first.poll() && second.poll()))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  first.stop();
  second.stop();
  r.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();

  ServerOutcome o;
  if (timed_out) {
    r.invalid_reason = "timeout";
    return r;
  }
  if (!parse_server_output(read_file(dir / "server.log"), o)) {
    r.invalid_reason = "no final score in server output";
    return r;
  }
  if (std::string why = team_shortfall(o, cfg.min_players); !why.empty()) {
    r.invalid_reason = why;
    return r;
  }
  r.valid = true;
  r.under_test_on_right = swapped;
  r.goals_for = swapped ? o.right_goals : o.left_goals;
  r.goals_against = swapped ? o.left_goals : o.right_goals;
  r.disconnects = o.disconnects;
  r.cycles = o.cycles;
  // The server options above log every match to <dir>/<name>.rcg (both servers).
  apply_game_log(count_shots((dir / (name + ".rcg")).string(), cfg.shots), cfg.left_name, cfg.right_name, r);
  return r;
}

std::vector<MatchResult> run_series(const RunnerConfig& cfg, const ProgressFn& progress) {
  return make_backend(cfg.backend)->run(cfg, progress);
}

}  // namespace fullback::match

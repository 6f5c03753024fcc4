// Server CPU time per step and cycles/s in synch mode with 22 connected simple players.
// The players run in a forked child process, so getrusage() of this process counts the
// server only. Anchor: rcssserver 19 needs 2.4-2.65 ms CPU per step; target <= 1/3 of that.
//   sim_server_bench [steps=3000]
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <fullback/sim/server/server.h>

namespace {

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/// 22 players in one process: init, then answer every (think) with one command and (done).
int run_clients(std::uint16_t port, int expected_steps) {
  struct C { int fd; sockaddr_in to; int thinks = 0; };
  std::vector<C> cs(22);
  for (int i = 0; i < 22; ++i) {
    C& c = cs[i];
    c.fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    c.to = sockaddr_in{};
    c.to.sin_family = AF_INET;
    c.to.sin_port = htons(port);
    c.to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    std::string init = std::string("(init ") + (i < 11 ? "BenchL" : "BenchR") + " (version 19)" +
                       (i % 11 == 0 ? " (goalie)" : "") + ")";
    ::sendto(c.fd, init.c_str(), init.size() + 1, 0, reinterpret_cast<sockaddr*>(&c.to), sizeof c.to);
    usleep(2000);
  }
  std::vector<pollfd> pf(22);
  char buf[16384];
  const char* cmds[] = {"(dash 60)(turn_neck 10)(done)", "(turn 20)(done)", "(dash 100 30)(done)"};
  auto t_first = std::chrono::steady_clock::now();
  auto t_last = t_first;
  int total = 0;
  for (;;) {
    for (int i = 0; i < 22; ++i) pf[i] = {cs[i].fd, POLLIN, 0};
    if (::poll(pf.data(), 22, 3000) <= 0) break;
    for (int i = 0; i < 22; ++i) {
      if (!pf[i].revents) continue;
      sockaddr_in from{};
      socklen_t len = sizeof from;
      const auto n = ::recvfrom(cs[i].fd, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &len);
      if (n <= 0) continue;
      if (from.sin_port != htons(port)) cs[i].to = from;  // dedicated port
      if (n >= 7 && std::string(buf, 7) == "(think)") {
        ++cs[i].thinks;
        if (i == 0) {
          ++total;
          if (total == 100) t_first = std::chrono::steady_clock::now();
          t_last = std::chrono::steady_clock::now();
        }
        const char* cmd = cmds[(i + cs[i].thinks) % 3];
        ::sendto(cs[i].fd, cmd, std::strlen(cmd) + 1, 0, reinterpret_cast<sockaddr*>(&cs[i].to), sizeof cs[i].to);
      }
    }
  }
  const double secs = std::chrono::duration<double>(t_last - t_first).count();
  if (total > 100 && secs > 0)
    std::printf("clients: %d thinks, %.0f cycles/s (wall, after the first 100 cycles)\n", total, (total - 100) / secs);
  (void)expected_steps;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 3000;
  using namespace fullback::sim::server;
  const std::string max_cycles = std::to_string(steps);
  const char* args[] = {"server::synch_mode=true", "server::auto_mode=true", "server::connect_wait=1000",
                        "server::kick_off_wait=1", "server::half_time=100000", "server::game_logging=false",
                        "server::port=0", "server::coach_port=0", "server::olcoach_port=0", "--seed", "1",
                        "--quiet", "--max-cycles", max_cycles.c_str()};
  std::string error;
  auto cfg = parse_server_args(args, error);
  if (!cfg) { std::fprintf(stderr, "%s\n", error.c_str()); return 1; }
  Server server(std::move(*cfg));
  if (!server.open(error)) { std::fprintf(stderr, "%s\n", error.c_str()); return 1; }
  const pid_t child = fork();
  if (child == 0) {
    const int rc = run_clients(server.player_port(), steps);
    std::fflush(stdout);
    _exit(rc);
  }
  const double cpu0 = cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  server.run();
  const double cpu = cpu_seconds() - cpu0;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  int status = 0;
  waitpid(child, &status, 0);
  const auto& r = server.result();
  std::printf("server: %d steps, final time %d, missed %d, CPU %.3f s = %.3f ms/step, wall %.2f s = %.0f steps/s\n",
              r.steps, r.time, r.missed_cycles, cpu, 1000.0 * cpu / r.steps, wall, r.steps / wall);
  std::printf("anchor rcssserver 2.4-2.65 ms CPU/step; target <= 0.8 ms/step: %s\n",
              1000.0 * cpu / r.steps <= 0.8 ? "met" : "NOT met");
  return 0;
}

// The real-time (normal mode) cycle of fullback-sim as a client sees it: the time between two
// sense_body messages, which rcssserver keeps at simulator_step (100 ms). Manual time per
// iteration = one cycle; the counter "cycle_ms" is the mean.
//   sim_server_realtime_bench [--benchmark_min_time=...]
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include <benchmark/benchmark.h>

#include <fullback/sim/server/server.h>
#include <fullback/sim/server/server_config.h>

namespace {

using namespace fullback::sim::server;
using Clock = std::chrono::steady_clock;

struct Player {
  int fd = -1;
  sockaddr_in server{};
  bool recv(std::string& text, int timeout_ms) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return false;
    char buf[8192];
    sockaddr_in from{};
    socklen_t len = sizeof from;
    const ssize_t n = ::recvfrom(fd, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &len);
    if (n <= 0) return false;
    server = from;  // the dedicated port of the init reply
    text.assign(buf, static_cast<std::size_t>(n));
    return true;
  }
  /// Waits for the next sense_body.
  bool next_sense_body() {
    std::string m;
    while (recv(m, 2000))
      if (m.rfind("(sense_body", 0) == 0) return true;
    return false;
  }
};

void BM_RealTimeCycle(benchmark::State& state) {
  const char* args[] = {"server::port=0", "server::coach_port=0", "server::olcoach_port=0",
                        "server::game_logging=false", "server::text_logging=false", "--quiet"};
  std::string error;
  auto cfg = parse_server_args(args, error);
  if (!cfg) { state.SkipWithError(error.c_str()); return; }
  Server server(*cfg);
  if (!server.open(error)) { state.SkipWithError(error.c_str()); return; }
  std::thread loop([&server] { server.run(); });

  Player p;
  p.fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  p.server.sin_family = AF_INET;
  p.server.sin_port = htons(server.player_port());
  p.server.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const char init[] = "(init Bench (version 19))";
  ::sendto(p.fd, init, sizeof init, 0, reinterpret_cast<const sockaddr*>(&p.server), sizeof p.server);
  bool ok = p.next_sense_body();
  double total_ms = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    ok = ok && p.next_sense_body();
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    state.SetIterationTime(s);
    total_ms += 1e3 * s;
  }
  if (!ok) state.SkipWithError("no sense_body from the server");
  state.counters["cycle_ms"] = total_ms / static_cast<double>(std::max<benchmark::IterationCount>(1, state.iterations()));
  server.request_stop();
  loop.join();
  ::close(p.fd);
}
BENCHMARK(BM_RealTimeCycle)->UseManualTime()->Iterations(30)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

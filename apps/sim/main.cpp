// fullback-sim: rcssserver-19-compatible simulator for protocol 18/19 clients.
#include <csignal>
#include <cstdio>
#include <string>

#include <fullback/sim/server/server.h>

namespace {
fullback::sim::server::Server* g_server = nullptr;  // only for the signal handler
extern "C" void on_signal(int) {
  if (g_server) g_server->request_stop();
}
}  // namespace

int main(int argc, char** argv) {
  using namespace fullback::sim::server;
  std::string error;
  auto cfg = parse_server_args({argv + 1, static_cast<std::size_t>(argc > 0 ? argc - 1 : 0)}, error);
  if (!cfg) {
    std::fprintf(stderr, "fullback-sim: %s\n", error.c_str());
    return 2;
  }
  if (cfg->help) {
    std::fputs(server_usage().c_str(), stdout);
    return 0;
  }
  const std::string result_file = cfg->result_file;
  const bool quiet = cfg->quiet;
  Server server(std::move(*cfg));
  if (!server.open(error)) {
    std::fprintf(stderr, "fullback-sim: %s\n", error.c_str());
    return 1;
  }
  // Port 0 lets the system choose; this line says which, so scripts and tests can connect.
  if (!quiet) {
    std::printf("fullback-sim: player port %u, trainer port %u, online coach port %u\n", unsigned{server.player_port()},
                unsigned{server.trainer_port()}, unsigned{server.coach_port()});
    std::fflush(stdout);
  }
  g_server = &server;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  server.run();
  g_server = nullptr;
  if (!result_file.empty() && !server.write_result(result_file, error)) {
    std::fprintf(stderr, "fullback-sim: %s\n", error.c_str());
    return 1;
  }
  return 0;
}

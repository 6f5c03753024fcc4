#pragma once
// The networked rcssserver-19-compatible server: UDP player / trainer / online
// coach ports, a dedicated socket per client after init, the init/reconnect/bye handshake,
// parameter messages, sensors, synch and real-time modes, auto mode, game log and result.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <fullback/sim/server/server_config.h>
#include <fullback/sim/simulator.h>

namespace fullback::sim::server {

struct Disconnect {
  Side side = Side::Neutral;
  int unum = 0;
  int time = 0;
  std::string reason;   ///< "bye"
  bool during_game = true;  ///< false for a bye after time_over
};

struct MatchResult {
  std::string team_l, team_r;
  int score_l = 0, score_r = 0;
  int time = 0;          ///< final server cycle
  int steps = 0;         ///< simulation steps run
  int missed_cycles = 0; ///< synch cycles that timed out
  std::vector<Disconnect> disconnects;
  std::string end_reason;  ///< game_over, max_cycles, stopped, too_many_timeouts
};

class Server {
 public:
  explicit Server(ServerConfig config);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// Binds the three ports (0 = any free port) and opens the game log.
  bool open(std::string& error);
  std::uint16_t player_port() const;
  std::uint16_t trainer_port() const;
  std::uint16_t coach_port() const;

  /// Runs until the game ends (auto mode), max_cycles, 20 synch timeouts or request_stop().
  void run();
  /// Safe from another thread or a signal handler.
  void request_stop() { stop_.store(true); }

  const MatchResult& result() const;
  std::string result_json() const;
  /// Writes result_json() to `path`; false with `error` on failure.
  bool write_result(const std::string& path, std::string& error) const;

  const Simulator& simulator() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::atomic<bool> stop_{false};
};

}  // namespace fullback::sim::server

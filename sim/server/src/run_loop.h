#pragma once
// The server's clock (docs/protocol.md §8, §9): in synch mode step, send the sensors, (think),
// then wait for every (done) or 1.25 s (20 misses in a row end the game); in real-time mode a
// step every simulator_step while datagrams are handled as they come. Auto mode kicks off and
// ends the game by itself.
#include <array>
#include <chrono>

#include <fullback/sim/server/game_log.h>

#include "transport.h"

namespace fullback::sim::server {

class ServerCore;

class RunLoop {
 public:
  RunLoop(ServerCore& core, DatagramHandler& handler) : core_(core), handler_(handler) {}

  /// Until the game ends, max_cycles, too many synch timeouts or a stop request.
  void run();

 private:
  using Clock = std::chrono::steady_clock;
  void run_synch();
  /// Sends (think) to every client the cycle waits for, then handles datagrams until all
  /// answered or the timeout; false if someone missed the cycle.
  bool wait_for_done();
  void run_normal();
  void step_and_send();
  void send_sensors();
  void auto_mode_tick();
  bool anyone_waiting() const;
  void poll(int timeout_ms);

  ServerCore& core_;
  DatagramHandler& handler_;
  int wait_steps_ = 0;  ///< steps waited in before_kick_off (auto mode)
  int over_steps_ = 0;  ///< steps since time_over (auto mode)
  PlayMode last_mode_ = PlayMode::BeforeKickOff;
  std::array<LogPlayerExtras, kPlayerSlots> log_extras_{};
};

}  // namespace fullback::sim::server

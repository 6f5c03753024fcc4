#pragma once
// The trainer (port 6001, docs/protocol.md §3.2, §12): init, the shared observer commands, and
// the commands that set up situations: start, change_mode, move, recover, say, ear and
// change_player_type without substitution limits.
#include <cstddef>
#include <string_view>

#include "client.h"
#include "observer_commands.h"

namespace fullback::sim::server {

class ServerCore;

class TrainerHandler {
 public:
  explicit TrainerHandler(ServerCore& core) : core_(core) {}

  void on_init_port(std::string_view datagram, const udp::endpoint& from);
  void on_message(Client& c, std::string_view datagram);

 private:
  void change_mode(Client& c, const ObserverCommand& cmd);
  void move(Client& c, const ObserverCommand& cmd);
  void say(Client& c, const ObserverCommand& cmd);
  void change_player_type(Client& c, const ObserverCommand& cmd);

  ServerCore& core_;
};

}  // namespace fullback::sim::server

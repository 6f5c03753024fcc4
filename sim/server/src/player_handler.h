#pragma once
// Players (port 6000, docs/protocol.md §2, §7): init and reconnect with every error reply, the
// datagram's commands in order (body commands to the simulator, the rest answered or noted for
// sensors and hearing), and leaving with bye.
#include <string>
#include <string_view>

#include <fullback/sim/server/client_command.h>
#include <fullback/sim/server/command_parser.h>
#include <fullback/sim/server/init_parser.h>

#include "client.h"

namespace fullback::sim::server {

class ServerCore;

class PlayerHandler {
 public:
  explicit PlayerHandler(ServerCore& core) : core_(core) {}

  void on_init_port(std::string_view datagram, const udp::endpoint& from);
  void on_message(Client& c, std::string_view datagram);

 private:
  void connect(const PlayerInitRequest& req, const udp::endpoint& from);
  void reconnect(const PlayerInitRequest& req, const udp::endpoint& from);
  void enable_player(Side side, int unum, bool goalie);
  void disable_player(Client& c, std::string reason);

  void execute(Client& c, const ClientCommand& cmd);
  /// A body command (turn, dash, kick, tackle, catch, move) to the simulator.
  template <class Body>
  void body_command(Client& c, const Body& cmd);
  void attention_to(Client& c, const AttentionToCmd& cmd);
  void ear(Client& c, const EarCmd& cmd);
  void clang_version(Client& c, const ClangVer& cmd);
  void score(Client& c);
  bool resolve_team(const TeamRef& t, Side self, Side& side) const;

  ServerCore& core_;
  ParsedDatagram parsed_;  ///< reused for every datagram
};

}  // namespace fullback::sim::server

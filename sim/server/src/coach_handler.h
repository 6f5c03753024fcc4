#pragma once
// The online coach (port 6002, docs/protocol.md §3.1, §11): init, the shared observer
// commands, say (clang with its delay and freeform windows), substitutions within pt_max /
// subs_max, team_graphic and bye.
#include <string_view>

#include "client.h"

namespace fullback::sim::server {

class ServerCore;

class CoachHandler {
 public:
  explicit CoachHandler(ServerCore& core) : core_(core) {}

  void on_init_port(std::string_view datagram, const udp::endpoint& from);
  void on_message(Client& c, std::string_view datagram);

 private:
  void say(Client& c, std::string_view datagram);
  void change_player_type(Client& c, std::string_view unum_text, std::string_view type_text);
  /// The reason a substitution is refused, or empty.
  std::string_view substitution_refusal(const Client& c, int unum, int type) const;
  void team_graphic(Client& c, std::string_view datagram);

  ServerCore& core_;
  int freeform_count_[2] = {0, 0};  ///< freeform messages said per team
};

}  // namespace fullback::sim::server

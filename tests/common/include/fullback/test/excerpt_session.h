#pragma once
// Plays a recorded synch-mode server excerpt (one message a line) to a PlayerSession over
// loopback UDP: the init reply and parameters once, then the cycles `rounds` times (the loop
// cannot tell the same cycles again, so the later rounds run warm), answering each (think)
// when the player's commands arrived, then time_over. For tests only (header-only; the test
// links fullback_agent).
#include <poll.h>

#include <fstream>
#include <future>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>

#include <fullback/agent/player_session.h>

namespace fullback::test {

/// The non-empty lines of an excerpt file.
inline std::vector<std::string> read_excerpt(const std::string& path) {
  std::vector<std::string> lines;
  std::ifstream in(path);
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) lines.push_back(l);
  return lines;
}

struct ExcerptRun {
  bool connected = false;      ///< the player's init arrived
  bool every_think_answered = true;
  int exit_code = -1;
};

/// `first_cycle_line`: where the cycles start (after init and parameters), replayed from there.
inline ExcerptRun play_excerpt(const std::vector<std::string>& lines, std::size_t first_cycle_line, int rounds,
                               agent::PlayerOptions options, agent::DecisionMaker& dm) {
  namespace asio = boost::asio;
  using udp = asio::ip::udp;
  asio::io_context io;
  udp::socket init(io, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  udp::socket game(io, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  auto recv = [](udp::socket& s, udp::endpoint& from) -> bool {
    pollfd p{s.native_handle(), POLLIN, 0};
    if (::poll(&p, 1, 3000) <= 0) return false;
    char buf[8192];
    s.receive_from(asio::buffer(buf), from);
    return true;
  };
  auto send = [&game](const std::string& t, const udp::endpoint& to) {
    game.send_to(asio::buffer(t.c_str(), t.size() + 1), to);
  };
  options.port = init.local_endpoint().port();
  ExcerptRun run;
  agent::PlayerSession session(options, dm);
  auto code = std::async(std::launch::async, [&session] { return session.run(); });
  udp::endpoint client;
  run.connected = recv(init, client);
  for (int round = 0; run.connected && round < rounds; ++round) {
    for (std::size_t i = round == 0 ? 0 : first_cycle_line; i < lines.size(); ++i) {
      send(lines[i], client);
      if (lines[i] == "(think)" && !recv(game, client)) run.every_think_answered = false;
    }
  }
  if (run.connected) {
    send("(hear 99 referee time_over)", client);
    if (!recv(game, client)) run.every_think_answered = false;
  }
  run.exit_code = code.get();
  return run;
}

}  // namespace fullback::test

// Once warm, a cycle of the player loop (receive, decode, world update, decide, legalize,
// encode, send) allocates nothing. Counted per thread by the counting operator new of
// fullback_test_counting_new; the decision maker reads the count of the player's own thread at
// every cycle.
#include <fullback/agent/builtin_behaviour.h>
#include <fullback/agent/player_session.h>
#include <fullback/test/counting_new.h>

#include <poll.h>

#include <fstream>
#include <future>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <gtest/gtest.h>

namespace {

namespace asio = boost::asio;
using udp = asio::ip::udp;
using namespace fullback;
using namespace fullback::agent;

/// The built-in behaviour, recording the player thread's allocation count at each decision.
class CountingBehaviour final : public DecisionMaker {
 public:
  void decide(const DecisionInput& in, CommandSet& out) override {
    counts.push_back(fullback::test::thread_new_calls());  // reserved up front: no allocation here
    inner_.decide(in, out);
  }
  std::vector<long> counts;

 private:
  BuiltinBehaviour inner_;
};

}  // namespace

TEST(Allocation, WarmCyclesAllocateNothing) {
  std::vector<std::string> lines;
  {
    std::ifstream in(std::string(FULLBACK_AGENT_TEST_DATA) + "/synch_l10_excerpt.txt");
    for (std::string l; std::getline(in, l);)
      if (!l.empty()) lines.push_back(l);
  }
  ASSERT_GT(lines.size(), 40u);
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
  auto send = [&game](const std::string& t, const udp::endpoint& to) { game.send_to(asio::buffer(t.c_str(), t.size() + 1), to); };

  PlayerOptions o;
  o.port = init.local_endpoint().port();
  o.team = "HeliosL";
  o.log_level = LogLevel::Error;
  CountingBehaviour dm;
  dm.counts.reserve(1000);
  testing::internal::CaptureStdout();
  PlayerSession session(o, dm);
  auto code = std::async(std::launch::async, [&session] { return session.run(); });

  udp::endpoint client;
  ASSERT_TRUE(recv(init, client));
  // Play the excerpt three times (the same cycles again: the loop cannot tell), so the
  // second and third rounds run warm.
  for (int round = 0; round < 3; ++round) {
    std::size_t i = round == 0 ? 0 : 24;  // after the first round skip init and parameters
    for (; i < lines.size(); ++i) {
      send(lines[i], client);
      if (lines[i] == "(think)") {
        ASSERT_TRUE(recv(game, client));
      }
    }
  }
  send("(hear 99 referee time_over)", client);
  ASSERT_TRUE(recv(game, client));
  EXPECT_EQ(code.get(), kExitOk);
  testing::internal::GetCapturedStdout();

  const std::size_t n = dm.counts.size();
  ASSERT_GT(n, 40u);
  // Compare the counts at the start of the last round's cycles: no allocation in between.
  const std::size_t from = n - n / 3 + 1;
  EXPECT_EQ(dm.counts[n - 1] - dm.counts[from], 0) << "allocations in " << (n - 1 - from) << " warm cycles";
}

// The production path allocates nothing once warm: a player session running the default team's
// plugins (formation move, chain kick, tactical view) through the plugin decision maker, fed the
// recorded synch-mode excerpt three times over. Counted per thread by the counting operator new
// of fullback_test_counting_new, read at every decision of the player's own thread.
#include <fullback/agent/player_session.h>
#include <fullback/plugin_host/team_decision_maker.h>
#include <fullback/test/counting_new.h>

#include <poll.h>

#include <filesystem>
#include <fstream>
#include <future>
#include <sstream>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <gtest/gtest.h>

#include "temp_dir.h"

namespace {

namespace asio = boost::asio;
using udp = asio::ip::udp;
using namespace fullback;

/// Records the player thread's allocation count at each decision, then lets the team decide.
class CountingDecisionMaker final : public agent::DecisionMaker {
 public:
  explicit CountingDecisionMaker(agent::DecisionMaker& inner) : inner_(inner) { counts.reserve(1000); }
  void decide(const agent::DecisionInput& in, CommandSet& out) override {
    counts.push_back(fullback::test::thread_new_calls());
    inner_.decide(in, out);
  }
  std::vector<long> counts;

 private:
  agent::DecisionMaker& inner_;
};

/// A copy of the shipped configuration whose default team loads the plugins of this build.
std::filesystem::path default_team_copy(const test::TempDir& dir) {
  std::filesystem::copy(FULLBACK_SOURCE_DIR "/config", dir.path() / "config", std::filesystem::copy_options::recursive);
  const auto team = dir.path() / "config/teams/default.toml";
  std::stringstream s;
  s << std::ifstream(team).rdbuf();
  std::string text = s.str();
  const std::string paths_line = "paths = [\"../../build/plugins\"]";
  const auto at = text.find(paths_line);
  if (at != std::string::npos) text.replace(at, paths_line.size(), "paths = [\"" FULLBACK_PLUGIN_DIR "\"]");
  std::ofstream(team) << text;
  return team;
}

}  // namespace

TEST(ProductionAllocation, DefaultTeamWarmCyclesAllocateNothing) {
  std::vector<std::string> lines;
  {
    std::ifstream in(std::string(FULLBACK_AGENT_TEST_DATA) + "/synch_l10_excerpt.txt");
    for (std::string l; std::getline(in, l);)
      if (!l.empty()) lines.push_back(l);
  }
  ASSERT_GT(lines.size(), 40u);
  test::TempDir dir;
  host::TeamDecisionMaker team(default_team_copy(dir), nullptr);
  CountingDecisionMaker dm(team);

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

  agent::PlayerOptions o;
  o.port = init.local_endpoint().port();
  o.team = "HeliosL";
  o.log_level = agent::LogLevel::Error;
  testing::internal::CaptureStdout();
  agent::PlayerSession session(o, dm);
  auto code = std::async(std::launch::async, [&session] { return session.run(); });

  udp::endpoint client;
  ASSERT_TRUE(recv(init, client));
  // The same cycles three times (the loop cannot tell): the second and third rounds run warm.
  for (int round = 0; round < 3; ++round) {
    for (std::size_t i = round == 0 ? 0 : 24; i < lines.size(); ++i) {  // later rounds skip init and parameters
      send(lines[i], client);
      if (lines[i] == "(think)") {
        ASSERT_TRUE(recv(game, client));
      }
    }
  }
  send("(hear 99 referee time_over)", client);
  ASSERT_TRUE(recv(game, client));
  EXPECT_EQ(code.get(), agent::kExitOk);
  testing::internal::GetCapturedStdout();

  ASSERT_NE(team.active(), nullptr) << "the role of number 10 never ran";
  const std::size_t n = dm.counts.size();
  ASSERT_GT(n, 40u);
  const std::size_t from = n - n / 3 + 1;
  EXPECT_EQ(dm.counts[n - 1] - dm.counts[from], 0) << "allocations in " << (n - 1 - from) << " warm cycles";
}

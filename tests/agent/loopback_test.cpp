// A tiny fake rcssserver on 127.0.0.1: answers init from a new port (the dedicated port) and
// replays recorded server lines, then checks what the real PlayerSession sends back.
#include <fullback/agent/player_session.h>

#include "ball_chaser.h"

#include <poll.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <future>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <gtest/gtest.h>

namespace {

namespace asio = boost::asio;
using udp = asio::ip::udp;
using namespace fullback::agent;

std::vector<std::string> read_lines(const std::string& name) {
  std::ifstream in(std::string(FULLBACK_AGENT_TEST_DATA) + "/" + name);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) lines.push_back(l);
  return lines;
}

class FakeServer {
 public:
  FakeServer() : init_(io_, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0)),
                 game_(io_, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0)) {}

  int init_port() const { return init_.local_endpoint().port(); }

  /// A datagram on the init port (the client's first message), without its NUL.
  std::optional<std::string> recv_init(int timeout_ms) { return recv(init_, timeout_ms); }
  /// A datagram on the dedicated port.
  std::optional<std::string> recv_game(int timeout_ms) { return recv(game_, timeout_ms); }
  void send_game(const std::string& s) { send(game_, s); }
  void send_init(const std::string& s) { send(init_, s); }
  bool last_was_nul_terminated() const { return nul_terminated_; }
  int init_datagrams() const { return init_datagrams_; }

 private:
  std::optional<std::string> recv(udp::socket& s, int timeout_ms) {
    pollfd p{s.native_handle(), POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return std::nullopt;
    char buf[8192];
    udp::endpoint from;
    const std::size_t n = s.receive_from(asio::buffer(buf), from);
    client_ = from;
    if (&s == &init_) ++init_datagrams_;
    nul_terminated_ = n > 0 && buf[n - 1] == '\0';
    return std::string(buf, nul_terminated_ ? n - 1 : n);
  }
  void send(udp::socket& s, const std::string& text) {
    std::string d = text;
    d.push_back('\0');
    s.send_to(asio::buffer(d), client_);
  }

  asio::io_context io_;
  udp::socket init_;
  udp::socket game_;
  udp::endpoint client_;
  bool nul_terminated_ = false;
  int init_datagrams_ = 0;
};

PlayerOptions options_for(const FakeServer& s) {
  PlayerOptions o;
  o.host = "127.0.0.1";
  o.port = s.init_port();
  o.team = "HeliosL";
  o.server_wait_seconds = 5.0;  // generous: a loaded machine must not look like a dead server
  o.init_timeout_seconds = 0.2;
  o.init_attempts = 3;
  o.log_level = LogLevel::Error;
  return o;
}

struct PlayerRun {
  fullback::test::BallChaser dm;
  std::unique_ptr<PlayerSession> session;
  std::future<int> exit_code;
  explicit PlayerRun(const PlayerOptions& o) : session(std::make_unique<PlayerSession>(o, dm)) {
    exit_code = std::async(std::launch::async, [this] { return session->run(); });
  }
  int wait() { return exit_code.get(); }
};

/// Captures stdout for the test's lifetime, also when an assertion leaves the test early.
class StdoutCapture {
 public:
  StdoutCapture() { testing::internal::CaptureStdout(); }  // failures print to stdout: see them at the end
  ~StdoutCapture() {
    take();
    if (testing::Test::HasFailure()) std::fputs(text_.c_str(), stdout);
  }
  std::string take() {
    if (active_) text_ = testing::internal::GetCapturedStdout();
    active_ = false;
    return text_;
  }
 private:
  bool active_ = true;
  std::string text_;
};

class StderrCapture {
 public:
  StderrCapture() { testing::internal::CaptureStderr(); }
  ~StderrCapture() { take(); }
  std::string take() {
    if (!active_) return {};
    active_ = false;
    return testing::internal::GetCapturedStderr();
  }
 private:
  bool active_ = true;
};

int body_commands(const std::string& d) {
  int n = 0;
  for (const char* c : {"(dash ", "(turn ", "(kick ", "(tackle ", "(catch ", "(move "}) {
    for (std::size_t p = d.find(c); p != std::string::npos; p = d.find(c, p + 1)) ++n;
  }
  return n;
}

/// Sends the init reply and the parameter messages (everything up to (ok synch_see)).
std::size_t handshake(FakeServer& server, const std::vector<std::string>& lines) {
  std::size_t i = 0;
  server.send_game(lines[i++]);
  while (i < lines.size()) {
    server.send_game(lines[i]);
    if (lines[i++] == "(ok synch_see)") break;
  }
  return i;
}

}  // namespace

TEST(Loopback, SynchModeAnswersThinkWithCommandsAndDone) {
  const auto lines = read_lines("synch_l10_excerpt.txt");
  ASSERT_GT(lines.size(), 40u);
  FakeServer server;
  StdoutCapture out_capture;
  PlayerRun player(options_for(server));

  const auto init = server.recv_init(3000);
  ASSERT_TRUE(init);
  EXPECT_EQ(*init, "(init HeliosL (version 19))");
  EXPECT_TRUE(server.last_was_nul_terminated());

  std::size_t i = handshake(server, lines);
  int thinks = 0, with_body = 0;
  for (; i < lines.size(); ++i) {
    server.send_game(lines[i]);
    if (lines[i] != "(think)") continue;
    ++thinks;
    const auto reply = server.recv_game(2000);
    ASSERT_TRUE(reply) << "no answer to think " << thinks;
    EXPECT_TRUE(server.last_was_nul_terminated());
    // (done) ends the commands; only a say (the team talk) may follow it, as in helios-base.
    const std::size_t done = reply->find("(done)");
    ASSERT_NE(done, std::string::npos) << *reply;
    const std::string_view after = std::string_view(*reply).substr(done + 6);
    EXPECT_TRUE(after.empty() || (after.starts_with("(say \"") && after.ends_with("\")"))) << *reply;
    EXPECT_LE(body_commands(*reply), 1) << *reply;
    if (body_commands(*reply) == 1) ++with_body;
  }
  EXPECT_EQ(server.init_datagrams(), 1);  // everything after init went to the dedicated port
  server.send_game("(hear 60 referee time_up)");
  server.send_game("(hear 60 referee time_over)");
  const auto bye = server.recv_game(2000);
  ASSERT_TRUE(bye);
  EXPECT_EQ(*bye, "(bye)");
  EXPECT_EQ(player.wait(), kExitOk);
  const std::string out = out_capture.take();

  const RunSummary& s = player.session->summary();
  EXPECT_EQ(s.cycles, thinks);
  EXPECT_EQ(s.missed, 0);
  EXPECT_EQ(s.errors, 0);
  EXPECT_EQ(s.parse_failures, 0);
  EXPECT_GT(with_body, thinks / 2);  // it plays, not only turns its neck
  EXPECT_EQ(out.find("fullback-player HeliosL 10: cycles=" + std::to_string(thinks) + " missed=0 late=0"), 0u) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1);
}

TEST(Loopback, NormalModeDecidesAfterTheSeeOrRightAwayWithoutOne) {
  const auto lines = read_lines("normal_l10_excerpt.txt");
  FakeServer server;
  StdoutCapture out_capture;
  PlayerRun player(options_for(server));
  ASSERT_TRUE(server.recv_init(3000));
  std::size_t i = handshake(server, lines);

  while (i < lines.size() && !lines[i].starts_with("(sense_body")) server.send_game(lines[i++]);
  int cycles = 0;
  while (i < lines.size()) {
    // One cycle: sense_body and whatever follows it up to the next sense_body.
    ASSERT_TRUE(lines[i].starts_with("(sense_body")) << lines[i];
    server.send_game(lines[i++]);
    bool see = false;
    while (i < lines.size() && !lines[i].starts_with("(sense_body")) {
      see = see || lines[i].starts_with("(see ");
      server.send_game(lines[i++]);
    }
    ++cycles;
    // Without (think) the player decides by itself: after the see, or right away when none
    // is due. (How fast is not asserted here: a loaded machine must not fail the test.)
    const auto reply = server.recv_game(2000);
    ASSERT_TRUE(reply) << "no decision in cycle " << cycles << " (see=" << see << ")";
    EXPECT_FALSE(reply->ends_with("(done)")) << *reply;
    EXPECT_LE(body_commands(*reply), 1) << *reply;
    EXPECT_FALSE(server.recv_game(5)) << "two decisions in one cycle";
    std::this_thread::sleep_for(std::chrono::milliseconds(10));  // the rest of the 100 ms cycle, shortened
  }
  server.send_game("(hear 99 referee time_over)");
  const auto bye = server.recv_game(2000);
  ASSERT_TRUE(bye);
  EXPECT_EQ(*bye, "(bye)");
  EXPECT_EQ(player.wait(), kExitOk);
  out_capture.take();
  const RunSummary& s = player.session->summary();
  EXPECT_EQ(s.cycles, cycles);
  EXPECT_EQ(s.missed, 0);
  EXPECT_EQ(s.parse_failures, 0);
}

TEST(Loopback, LeavesWhenTheServerFallsSilent) {
  const auto lines = read_lines("synch_l10_excerpt.txt");
  FakeServer server;
  StdoutCapture out_capture;
  auto o = options_for(server);
  o.server_wait_seconds = 0.6;
  PlayerRun player(o);
  ASSERT_TRUE(server.recv_init(3000));
  std::size_t i = handshake(server, lines);
  for (int thinks = 0; i < lines.size() && thinks < 3; ++i) {
    server.send_game(lines[i]);
    if (lines[i] == "(think)") {
      ++thinks;
      ASSERT_TRUE(server.recv_game(2000));
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(player.wait(), kExitServerLost);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GT(s, 0.4);
  EXPECT_LT(s, 30.0);
  const std::string out = out_capture.take();
  EXPECT_NE(out.find("fullback-player HeliosL 10: cycles=3 "), std::string::npos) << out;
}

TEST(Loopback, GarbageAndErrorRepliesAreCounted) {
  const auto lines = read_lines("synch_l10_excerpt.txt");
  FakeServer server;
  StdoutCapture out_capture;
  PlayerRun player(options_for(server));
  ASSERT_TRUE(server.recv_init(3000));
  handshake(server, lines);
  server.send_game("(sense_body 1 (view_mode high");
  server.send_game("(error illegal_command_form)");
  server.send_game("(hear 1 referee time_over)");
  ASSERT_TRUE(server.recv_game(2000));
  EXPECT_EQ(player.wait(), kExitOk);
  out_capture.take();
  EXPECT_EQ(player.session->summary().parse_failures, 1);
  EXPECT_EQ(player.session->summary().errors, 1);
}

TEST(Loopback, InitRefusedGivesItsExitCode) {
  FakeServer server;
  StdoutCapture out_capture;
  StderrCapture err_capture;
  PlayerRun player(options_for(server));
  ASSERT_TRUE(server.recv_init(3000));
  server.send_init("(error no_more_team)");
  EXPECT_EQ(player.wait(), kExitInitRefused);
  const std::string out = out_capture.take();
  const std::string err = err_capture.take();
  EXPECT_NE(out.find("fullback-player HeliosL ?: cycles=0"), std::string::npos) << out;
  EXPECT_NE(err.find("two other teams"), std::string::npos) << err;
}

TEST(Loopback, InitIsRetriedThenGivenUp) {
  FakeServer server;
  StdoutCapture out_capture;
  StderrCapture err_capture;
  auto o = options_for(server);
  o.init_attempts = 3;
  o.init_timeout_seconds = 0.1;
  PlayerRun player(o);
  EXPECT_EQ(player.wait(), kExitNoInitReply);
  out_capture.take();
  const std::string err = err_capture.take();
  int seen = 0;
  while (server.recv_init(0)) ++seen;
  EXPECT_EQ(seen, 3);
  EXPECT_NE(err.find("no reply"), std::string::npos) << err;
}

TEST(Loopback, ReconnectSendsReconnect) {
  FakeServer server;
  StdoutCapture out_capture;
  auto o = options_for(server);
  o.reconnect_unum = 4;
  PlayerRun player(o);
  const auto init = server.recv_init(3000);
  ASSERT_TRUE(init);
  EXPECT_EQ(*init, "(reconnect HeliosL 4)");
  server.send_game("(reconnect l before_kick_off)");
  // No server_param after a reconnect: a (think) must still get its (done).
  server.send_game("(think)");
  const auto done = server.recv_game(2000);
  ASSERT_TRUE(done);
  EXPECT_TRUE(done->ends_with("(done)")) << *done;
  server.send_game("(hear 0 referee time_over)");
  EXPECT_TRUE(server.recv_game(2000));
  EXPECT_EQ(player.wait(), kExitOk);
  const std::string out = out_capture.take();
  EXPECT_NE(out.find("fullback-player HeliosL 4:"), std::string::npos) << out;
}

TEST(Loopback, OnlineCoachTurnsItsEyeOnAndAnswersThink) {
  FakeServer server;
  StdoutCapture out_capture;
  auto o = options_for(server);
  o.coach = true;
  o.port_given = true;  // the fake listens on one port for everything
  auto code = std::async(std::launch::async, [o] { return run_online_coach(o); });
  const auto init = server.recv_init(3000);
  ASSERT_TRUE(init);
  EXPECT_EQ(*init, "(init HeliosL (version 19))");
  server.send_game("(init l ok)");
  const auto eye = server.recv_game(2000);
  ASSERT_TRUE(eye);
  EXPECT_EQ(*eye, "(eye on)");
  for (int i = 0; i < 3; ++i) {
    server.send_game("(think)");
    const auto done = server.recv_game(2000);
    ASSERT_TRUE(done);
    EXPECT_EQ(*done, "(done)");
  }
  server.send_game("(hear 10 referee time_over)");
  const auto bye = server.recv_game(2000);
  ASSERT_TRUE(bye);
  EXPECT_EQ(*bye, "(bye)");
  EXPECT_EQ(code.get(), kExitOk);
  const std::string out = out_capture.take();
  EXPECT_NE(out.find("fullback-player HeliosL coach: cycles=3 "), std::string::npos) << out;
}

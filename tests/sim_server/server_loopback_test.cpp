// In-process loopback tests: the server runs in a thread on free ports; tiny UDP clients
// replay recorded traffic and play a few synch-mode cycles.
#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include <fullback/sim/server/server.h>

#include "fixture_util.h"
#include "udp_test_client.h"

namespace fullback::sim::server {
namespace {

using testing::UdpTestClient;

ServerConfig make_config(std::vector<const char*> extra) {
  std::vector<const char*> args = {"server::port=0", "server::coach_port=0", "server::olcoach_port=0",
                                   "server::game_logging=false", "server::text_logging=false",
                                   "player::random_seed=42", "--seed", "1",
                                   "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  std::string error;
  auto cfg = parse_server_args(args, error);
  EXPECT_TRUE(cfg) << error;
  return cfg ? *cfg : ServerConfig{};
}

/// Runs a Server in a background thread for the lifetime of the object.
class RunningServer {
 public:
  explicit RunningServer(ServerConfig cfg) : server_(std::move(cfg)) {
    std::string error;
    ok_ = server_.open(error);
    EXPECT_TRUE(ok_) << error;
    if (ok_) thread_ = std::thread([this] { server_.run(); done_ = true; });
  }
  ~RunningServer() { stop(); }
  void stop() {
    server_.request_stop();
    if (thread_.joinable()) thread_.join();
  }
  void join() { if (thread_.joinable()) thread_.join(); }
  Server& server() { return server_; }
  bool done() const { return done_; }

 private:
  Server server_;
  bool ok_ = false;
  std::atomic<bool> done_{false};
  std::thread thread_;
};

bool is_sensor(const std::string& m) {
  return m.rfind("(sense_body", 0) == 0 || m.rfind("(see ", 0) == 0 || m.rfind("(hear", 0) == 0 ||
         m.rfind("(think)", 0) == 0 || m.rfind("(fullstate", 0) == 0;
}

std::vector<std::string> drain_non_sensor(UdpTestClient& c, int ms) {
  std::vector<std::string> out;
  while (auto m = c.recv(ms))
    if (!is_sensor(*m)) out.push_back(*m);
  return out;
}

TEST(ServerLoopback, PlayerInitReplySequence) {
  RunningServer rs(make_config({"server::coach_w_referee=true"}));
  const auto port = rs.server().player_port();
  UdpTestClient c(port);
  c.send("(init ProtoL (version 19))");
  const auto recorded = testing::read_transcript("v19_init_player.txt");
  // Recorded replies up to (ok synch_see), compared by shape (ports differ) and exactly for
  // the deterministic ones.
  std::vector<std::string> expected;
  for (const auto& l : recorded) {
    if (l.sent) continue;
    expected.push_back(l.text);
    if (l.text == "(ok synch_see)") break;
  }
  ASSERT_EQ(expected.size(), 22u);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    auto m = c.recv(2000);
    ASSERT_TRUE(m) << "missing reply " << i;
    EXPECT_EQ(testing::shape(*m), testing::shape(expected[i])) << *m;
    // Everything but the port numbers is identical, including the 17 random player types
    // (player::random_seed=42).
    if (i == 1) {
      auto without_ports = [](std::string s) {
        for (const char* key : {"(coach_port ", "(olcoach_port ", "(port "}) {
          const auto b = s.find(key);
          if (b != std::string::npos) s.erase(b, s.find(')', b) - b);
        }
        return s;
      };
      EXPECT_EQ(without_ports(*m), without_ports(expected[i]));
    } else {
      EXPECT_EQ(*m, expected[i]);
    }
  }
  EXPECT_NE(c.dedicated_port(), 0);
  EXPECT_NE(c.dedicated_port(), port);
  // The dedicated port: sensors arrive from it; the shared port now refuses this address.
  auto sb = c.recv_until("(sense_body", 2000);
  ASSERT_TRUE(sb);
  EXPECT_EQ(c.last_port(), c.dedicated_port());
  c.send_shared("(init ProtoL (version 19))");
  auto err = c.recv_until("(error", 1000);
  ASSERT_TRUE(err);
  EXPECT_EQ(*err, "(error only_init_allowed_on_init_port)");
  // A second team and a goalie.
  UdpTestClient g(port);
  g.send("(init ProtoR (version 18) (goalie))");
  auto ir = g.recv(2000);
  ASSERT_TRUE(ir);
  EXPECT_EQ(*ir, "(init r 1 before_kick_off)");
  auto sp = g.recv(2000);
  ASSERT_TRUE(sp);
  EXPECT_EQ(testing::top_level_items(*sp).size(), 196u);  // v18 server_param
}

TEST(ServerLoopback, InitErrorsAsRecorded) {
  RunningServer rs(make_config({"server::coach_w_referee=true"}));
  const auto port = rs.server().player_port();
  // Fresh socket per request, as recorded (protocol/v19_init_errors.txt).
  const auto lines = testing::read_transcript("v19_init_errors.txt");
  int checked = 0;
  for (std::size_t i = 0; i + 1 < lines.size(); ++i) {
    if (!lines[i].sent || lines[i + 1].sent || lines[i + 1].text.rfind("(error", 0) != 0) continue;
    UdpTestClient c(port);
    c.send(lines[i].text);
    auto m = c.recv(2000);
    ASSERT_TRUE(m) << lines[i].text;
    EXPECT_EQ(*m, lines[i + 1].text) << lines[i].text;
    EXPECT_EQ(c.last_port(), port);  // errors come from the shared port
    ++checked;
  }
  EXPECT_EQ(checked, 6);

  // Team full, second goalie, third team, unknown reconnect (v19_error_cases.txt).
  std::vector<std::unique_ptr<UdpTestClient>> team;
  for (int u = 1; u <= 11; ++u) {
    team.push_back(std::make_unique<UdpTestClient>(port));
    team.back()->send(u == 1 ? "(init ProtoL (version 19) (goalie))" : "(init ProtoL (version 19))");
    auto m = team.back()->recv(2000);
    ASSERT_TRUE(m);
    EXPECT_EQ(*m, "(init l " + std::to_string(u) + " before_kick_off)");
  }
  auto expect_error = [&](const char* msg, const char* reply) {
    UdpTestClient c(port);
    c.send(msg);
    auto m = c.recv(2000);
    ASSERT_TRUE(m) << msg;
    EXPECT_EQ(*m, reply) << msg;
  };
  expect_error("(init ProtoL (version 19))", "(error no_more_player_or_goalie_or_illegal_client_version)");
  expect_error("(init ProtoR (version 19))", "(init r 1 before_kick_off)");
  expect_error("(init ProtoR (version 19) (goalie))", "(init r 2 before_kick_off)");
  expect_error("(init ProtoR (version 19) (goalie))", "(error no_more_player_or_goalie_or_illegal_client_version)");
  expect_error("(init ThirdTeam (version 19))", "(error no_more_team)");
  expect_error("(reconnect NoSuchTeam 1)", "(error no_such_team_or_player)");
  expect_error("(init ProtoL (version 17))", "(error no_more_player_or_goalie_or_illegal_client_version)");
  // The recorded cases file holds the same replies.
  std::ifstream f(std::string(FULLBACK_SIM_SERVER_DATA_DIR) + "/v19_error_cases.txt");
  std::stringstream ss;
  ss << f.rdbuf();
  for (const char* r : {"(error no_more_team)", "(error no_such_team_or_player)",
                        "(error no_more_player_or_goalie_or_illegal_client_version)"})
    EXPECT_NE(ss.str().find(r), std::string::npos) << r;
}

TEST(ServerLoopback, CommandRepliesAsRecorded) {
  RunningServer rs(make_config({"server::coach_w_referee=true"}));
  UdpTestClient c(rs.server().player_port());
  UdpTestClient mate(rs.server().player_port());
  mate.send("(init ProtoL (version 19))");
  ASSERT_TRUE(mate.recv(2000));
  const auto lines = testing::read_transcript("v19_errors_and_replies.txt");
  std::vector<std::string> expected, got;
  bool after_init = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto& l = lines[i];
    if (!after_init) {
      if (l.sent) {
        c.send(l.text);
        ASSERT_TRUE(c.recv_until("(ok synch_see)", 2000));
        while (i < lines.size() && lines[i].text != "(ok synch_see)") ++i;  // skip the recorded init replies
        after_init = true;
      }
      continue;
    }
    if (l.sent) {
      const bool no_nul = i + 1 < lines.size() && lines[i + 1].text == "(warning message_not_null_terminated)";
      if (l.text == "(attentionto our 2)") c.send("(attentionto our 1)");  // our mate is unum 1 here
      else c.send(l.text, !no_nul);
      for (auto& m : drain_non_sensor(c, 40)) got.push_back(m);
    } else if (!is_sensor(l.text)) {
      expected.push_back(l.text);
    }
  }
  EXPECT_EQ(got, expected);
}

TEST(ServerLoopback, SynchModeCyclesHearAndResult) {
  const std::string result_path = ::testing::TempDir() + "/sim_server_result.json";
  ServerConfig cfg = make_config({"server::synch_mode=true", "server::auto_mode=true", "server::connect_wait=10",
                                  "server::kick_off_wait=2", "server::fullstate_l=true", "--max-cycles", "40"});
  RunningServer rs(std::move(cfg));
  const auto port = rs.server().player_port();
  struct Stats { int think = 0, sense_body = 0, see = 0, fullstate = 0, heard_mate = 0, self = 0, bad = 0; std::set<std::string> hear_shapes; };
  const auto hear_recorded = testing::received("match_hear.txt", "(hear");
  std::set<std::string> recorded_hear;
  for (const auto& h : hear_recorded) recorded_hear.insert(testing::shape(h));

  auto play = [port](const char* init, Stats& s, int quit_after, bool talk) {
    UdpTestClient c(port);
    c.send(init);
    if (!c.recv_until("(ok synch_see)", 3000)) { ++s.bad; return; }
    int since_think_sb = 0;
    while (auto m = c.recv(3000)) {
      if (m->rfind("(think)", 0) == 0) {
        ++s.think;
        if (since_think_sb != 1) ++s.bad;  // exactly one sense_body per cycle
        since_think_sb = 0;
        if (s.think == quit_after) { c.send("(bye)"); return; }
        c.send(talk ? "(turn 10)(say \"hi\")(done)" : "(dash 50)(done)");
      } else if (m->rfind("(sense_body", 0) == 0) {
        ++s.sense_body;
        ++since_think_sb;
      } else if (m->rfind("(see ", 0) == 0) {
        ++s.see;
      } else if (m->rfind("(fullstate", 0) == 0) {
        ++s.fullstate;
      } else if (m->rfind("(hear", 0) == 0) {
        if (m->find(" our 1 \"hi\")") != std::string::npos) ++s.heard_mate;
        if (m->find(" self \"hi\")") != std::string::npos) ++s.self;
        s.hear_shapes.insert(testing::shape(*m));
      }
    }
  };
  Stats a, b, r;
  std::thread ta(play, "(init TeamA (version 19))", std::ref(a), 1000, true);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  // An online coach with eye on: see_global every cycle, (think) to answer with (done).
  int coach_think = 0, coach_see = 0, coach_heard = 0;
  std::thread tc([&] {
    UdpTestClient c(rs.server().coach_port());
    c.send("(init TeamA (version 19))");
    if (c.recv(3000).value_or("") != "(init l ok)") return;
    c.send("(eye on)");
    while (auto m = c.recv(3000)) {
      if (*m == "(think)") { ++coach_think; c.send("(done)"); }
      if (m->rfind("(see_global", 0) == 0) ++coach_see;
      if (m->find("(p \"TeamA\" 1) \"hi\")") != std::string::npos) ++coach_heard;
    }
  });
  std::thread tb(play, "(init TeamA (version 19))", std::ref(b), 1000, false);
  std::thread tr(play, "(init TeamB (version 18))", std::ref(r), 15, false);
  ta.join();
  tb.join();
  tr.join();
  tc.join();
  rs.join();
  EXPECT_GT(coach_think, 10);
  EXPECT_GE(coach_see, coach_think);
  EXPECT_GT(coach_heard, 5);
  EXPECT_TRUE(rs.done());
  const MatchResult& res = rs.server().result();
  EXPECT_EQ(res.end_reason, "max_cycles");
  EXPECT_EQ(res.steps, 40);
  EXPECT_EQ(res.team_l, "TeamA");
  EXPECT_EQ(res.team_r, "TeamB");
  EXPECT_EQ(res.missed_cycles, 0);
  ASSERT_EQ(res.disconnects.size(), 1u);
  EXPECT_EQ(res.disconnects[0].side, Side::Right);
  EXPECT_EQ(res.disconnects[0].reason, "bye");
  for (const Stats* s : {&a, &b, &r}) {
    EXPECT_EQ(s->bad, 0);
    EXPECT_GT(s->think, 10);
    EXPECT_GE(s->sense_body, s->think);
    // Normal view: a see every second cycle.
    EXPECT_GE(s->see, s->think / 2 - 1);
    EXPECT_LE(s->see, s->think / 2 + 2);
  }
  EXPECT_GT(a.fullstate, 10);
  EXPECT_EQ(r.fullstate, 0);
  EXPECT_GT(a.self, 5);
  EXPECT_GT(b.heard_mate, 5);
  for (const auto& sh : b.hear_shapes) EXPECT_TRUE(recorded_hear.count(sh)) << sh;
  ASSERT_FALSE(b.hear_shapes.empty());

  std::string error;
  ASSERT_TRUE(rs.server().write_result(result_path, error)) << error;
  std::ifstream f(result_path);
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string json = ss.str();
  EXPECT_NE(json.find("\"left\": \"TeamA\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"steps\": 40"), std::string::npos) << json;
  EXPECT_NE(json.find("\"reason\": \"bye\""), std::string::npos) << json;
}

TEST(ServerLoopback, TrainerAndCoach) {
  RunningServer rs(make_config({"server::coach_w_referee=true"}));
  UdpTestClient p(rs.server().player_port());
  p.send("(init ProtoL (version 19))");
  ASSERT_TRUE(p.recv_until("(ok synch_see)", 2000));
  UdpTestClient t(rs.server().trainer_port());
  t.send("(init (version 19))");
  auto m = t.recv(2000);
  ASSERT_TRUE(m);
  EXPECT_EQ(*m, "(init ok)");
  ASSERT_TRUE(t.recv_until("(player_type (id 17)", 2000));
  t.send("(look)");
  m = t.recv_until("(ok look", 2000);
  ASSERT_TRUE(m);
  EXPECT_EQ(*m, "(ok look 0 ((g r) 52.5 0) ((g l) -52.5 0) ((b) 0 0 0 0) ((p \"ProtoL\" 1) -3 -37 0 0 0 0))");
  t.send("(team_names)");
  m = t.recv_until("(ok team_names", 2000);
  ASSERT_TRUE(m);
  EXPECT_EQ(*m, "(ok team_names (team l ProtoL))\n");
  t.send("(check_ball)");
  m = t.recv_until("(ok check_ball", 2000);
  ASSERT_TRUE(m);
  EXPECT_EQ(*m, "(ok check_ball 0 in_field)");
  t.send("(foo)");
  EXPECT_EQ(t.recv_until("(error", 2000).value_or(""), "(error unknown_command)");
  t.send("(bye)");
  EXPECT_EQ(t.recv_until("(error", 2000).value_or(""), "(error unknown_command)");
  t.send("garbage");
  EXPECT_EQ(t.recv_until("(error", 2000).value_or(""), "(error illegal_command_form)");
  t.send("(change_mode no_such_mode)");
  EXPECT_EQ(t.recv_until("(error", 2000).value_or(""), "(error illegal_mode)");
  UdpTestClient t2(rs.server().trainer_port());
  t2.send("(init (version 19))");
  EXPECT_EQ(t2.recv(2000).value_or(""), "(error already_have_offline_coach)");

  UdpTestClient oc(rs.server().coach_port());
  oc.send("(init NoSuchTeam (version 19))");
  EXPECT_EQ(oc.recv(2000).value_or(""), "(error no_such_team)");
  UdpTestClient c(rs.server().coach_port());
  c.send("(init ProtoL (version 19))");
  EXPECT_EQ(c.recv(2000).value_or(""), "(init l ok)");
  c.send("(eye on)");
  EXPECT_EQ(c.recv_until("(ok eye", 2000).value_or(""), "(ok eye on)");
  auto sg = c.recv_until("(see_global", 2000);
  ASSERT_TRUE(sg);
  EXPECT_EQ(*sg, "(see_global 0 ((g r) 52.5 0) ((g l) -52.5 0) ((b) 0 0 0 0) ((p \"ProtoL\" 1) -3 -37 0 0 0 0))");
  c.send("(say (freeform \"hi\"))");
  EXPECT_EQ(c.recv_until("(ok say", 2000).value_or(""), "(ok say)");
  // Delivered at the next cycle; without a declared clang range as a placeholder.
  auto heard = p.recv_until("(hear", 2000);
  ASSERT_TRUE(heard);
  EXPECT_NE(heard->find(" online_coach_left (unsupported_clang))"), std::string::npos) << *heard;
  p.send("(clang (ver 7 8))");
  EXPECT_EQ(p.recv_until("(ok clang", 2000).value_or(""), "(ok clang (ver 7 8))");
  EXPECT_EQ(c.recv_until("(clang", 2000).value_or(""), "(clang (ver (p \"ProtoL\" 1) 7 8))");
  c.send("(say (freeform \"hi\"))");
  heard = p.recv_until("(hear", 2000);
  ASSERT_TRUE(heard);
  EXPECT_NE(heard->find(" online_coach_left (freeform \"hi\"))"), std::string::npos) << *heard;
  c.send("(team_graphic (0 0 \"8 8 1 1\" \". c None\"))");  // as recorded: too few lines
  EXPECT_EQ(c.recv_until("(error", 2000).value_or(""), "(error invalid_xpm_data)");
  c.send("(team_graphic (1 2 \"2 2 1 1\" \". c None\" \"..\" \"..\"))");
  EXPECT_EQ(c.recv_until("(ok team_graphic", 2000).value_or(""), "(ok team_graphic 1 2)");
  c.send("(foo)");
  EXPECT_EQ(c.recv_until("(error", 2000).value_or(""), "(error unknown_command)");
}

}  // namespace
}  // namespace fullback::sim::server

namespace fullback::sim::server {
namespace {

TEST(ServerLoopback, NormalModeTimingByeAndReconnect) {
  RunningServer rs(make_config({}));
  const auto port = rs.server().player_port();
  UdpTestClient c(port);
  c.send("(init ProtoL (version 19))");
  ASSERT_TRUE(c.recv_until("(ok synch_see)", 2000));
  // Real-time cycles: the server steps by itself (no think / done), a sense_body each cycle and
  // with the normal view a see right after every second one. (The cycle length is measured in
  // bench/sim_server, not asserted here.)
  constexpr int kCycles = 8;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  int sense = 0, see = 0;
  std::string last;
  while (sense < kCycles && std::chrono::steady_clock::now() < give_up) {
    auto m = c.recv(200);
    if (!m) continue;
    EXPECT_NE(m->rfind("(think)", 0), 0u) << "no think in normal mode";
    if (m->rfind("(sense_body", 0) == 0) ++sense;
    if (m->rfind("(see ", 0) == 0) {
      ++see;
      EXPECT_EQ(last.rfind("(sense_body", 0), 0u) << "see not right after sense_body";
    }
    last = *m;
  }
  EXPECT_EQ(sense, kCycles) << "the real-time server stopped stepping";
  EXPECT_GE(see, sense / 2 - 1);
  // Garbage on the shared and the dedicated port neither crashes the server nor stops it.
  {
    UdpTestClient junk(port);
    for (const char* g : {"", "(", ")))", "(init", "(init \"x\"", "(reconnect ProtoL abc)", "\xff\xfe"}) {
      junk.send_shared(g);
      c.send(g);
    }
    while (junk.recv(50)) {}
  }
  // bye: nothing more arrives, not even for a later command (protocol/v19_bye.txt).
  c.send("(bye)");
  while (c.recv(150)) {}
  c.send("(turn 30)");
  EXPECT_FALSE(c.recv(300).has_value());
  // reconnect from a new socket takes the slot back without resending the parameters.
  UdpTestClient r(port);
  r.send("(reconnect ProtoL 1)");
  auto m = r.recv(2000);
  ASSERT_TRUE(m);
  EXPECT_EQ(*m, "(reconnect l before_kick_off)");
  auto next = r.recv(2000);
  ASSERT_TRUE(next);
  EXPECT_EQ(next->rfind("(sense_body", 0), 0u) << *next;
  r.send("(turn 30)");
  auto sb = r.recv_until("(sense_body", 2000);
  ASSERT_TRUE(sb);
  sb = r.recv_until("(sense_body", 2000);
  ASSERT_TRUE(sb);
  EXPECT_NE(sb->find("(turn 1)"), std::string::npos) << *sb;
  rs.stop();
  ASSERT_EQ(rs.server().result().disconnects.size(), 1u);
  EXPECT_EQ(rs.server().result().end_reason, "stopped");
}

}  // namespace
}  // namespace fullback::sim::server

namespace fullback::sim::server {
namespace {

TEST(ServerLoopback, HearingCapacityEarAndPartialMessages) {
  // One listener, two opponents that both say something every cycle: per cycle the listener
  // hears one opponent message in full; the other is dropped, or arrives as "(hear T opp)"
  // once partial hearing for opponents is on (docs/physics.md 11).
  RunningServer rs(make_config({"server::synch_mode=true", "--max-cycles", "30"}));
  const auto port = rs.server().player_port();
  int full = 0, partial = 0, after_off = 0, cycles = 0;
  std::atomic<bool> ready{false};
  std::thread listener([&] {
    UdpTestClient c(port);
    c.send("(init Ears (version 19))");
    if (!c.recv_until("(ok synch_see)", 3000)) return;
    ready = true;
    while (auto m = c.recv(1000)) {
      if (*m == "(think)") {
        ++cycles;
        if (cycles == 8) c.send("(ear (on opp partial))(done)");
        else if (cycles == 16) c.send("(ear (off opp))(done)");
        else c.send("(done)");
      } else if (m->rfind("(hear", 0) == 0 && m->find("referee") == std::string::npos) {
        if (cycles > 17) ++after_off;
        else if (m->find(" opp \"") != std::string::npos) ++full;
        else if (m->find(" opp)") != std::string::npos) ++partial;
      }
    }
  });
  while (!ready) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  auto speaker = [&](const char* msg) {
    UdpTestClient c(port);
    c.send("(init Mouths (version 19))");
    if (!c.recv_until("(ok synch_see)", 3000)) return;
    while (auto m = c.recv(1000))
      if (*m == "(think)") c.send(msg);
  };
  std::thread s1(speaker, "(say \"one\")(done)");
  std::thread s2(speaker, "(say \"two\")(done)");
  listener.join();
  s1.join();
  s2.join();
  rs.join();
  EXPECT_GE(cycles, 25);
  // About one full message per cycle while both speak; partial ones only with partial on.
  EXPECT_GE(full, 12);
  EXPECT_LE(full, cycles);
  EXPECT_GE(partial, 5);
  EXPECT_LE(partial, 9);
  EXPECT_EQ(after_off, 0);
}

}  // namespace
}  // namespace fullback::sim::server

#include <zlib.h>

namespace fullback::sim::server {
namespace {

std::string hex_to_bytes(const std::string& hex) {
  std::string out;
  for (std::size_t i = 0; i + 1 < hex.size(); i += 2) out.push_back(static_cast<char>(std::stoi(hex.substr(i, 2), nullptr, 16)));
  return out;
}

/// Each server datagram is its own zlib stream.
std::string inflate_one(const std::string& bytes) {
  z_stream z{};
  inflateInit(&z);
  std::string out(65536, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  z.avail_in = static_cast<uInt>(bytes.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  inflate(&z, Z_SYNC_FLUSH);
  out.resize(out.size() - z.avail_out);
  inflateEnd(&z);
  return out;
}

TEST(ServerLoopback, CompressionWithTheRecordedClientStream) {
  RunningServer rs(make_config({}));
  UdpTestClient c(rs.server().player_port());
  c.send("(init ProtoL (version 19))");
  ASSERT_TRUE(c.recv_until("(ok synch_see)", 2000));
  c.send("(compression 1)");
  ASSERT_EQ(c.recv_until("(ok compression", 2000).value_or(""), "(ok compression 1)");
  // The client bytes rcssserver received in protocol/v19_compression.txt: a continuous zlib
  // stream holding "(turn 30)" and then "(bye)".
  std::vector<std::string> client_bytes;
  {
    std::ifstream f(std::string(FULLBACK_SIM_SERVER_DATA_DIR) + "/v19_compression.txt");
    for (std::string line; std::getline(f, line);)
      if (line.rfind("sendx ", 0) == 0) client_bytes.push_back(hex_to_bytes(line.substr(6)));
  }
  ASSERT_EQ(client_bytes.size(), 2u);
  int compressed = 0;
  bool turned = false;
  bool sent_turn = false;
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(3000);
  while (std::chrono::steady_clock::now() < end && !turned) {
    auto m = c.recv(500);
    if (!m) continue;
    ASSERT_GE(m->size(), 2u);
    EXPECT_EQ(static_cast<unsigned char>((*m)[0]), 0x78);  // zlib header of each datagram
    const std::string text = inflate_one(*m);
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.back(), '\0');
    ++compressed;
    if (!sent_turn) { c.send_raw(client_bytes[0]); sent_turn = true; }
    if (text.rfind("(sense_body", 0) == 0 && text.find("(turn 1)") != std::string::npos) turned = true;
  }
  EXPECT_GT(compressed, 2);
  EXPECT_TRUE(turned);
  c.send_raw(client_bytes[1]);  // (bye)
  while (c.recv(150)) {}
  c.send_raw(client_bytes[1]);
  EXPECT_FALSE(c.recv(300).has_value());
  rs.stop();
  ASSERT_EQ(rs.server().result().disconnects.size(), 1u);
}

}  // namespace
}  // namespace fullback::sim::server

// fullback-coach against the built-in simulator (the fullback-sim server, in this process on
// free ports): two players of our team and one opponent connect as raw UDP clients, the coach
// binary connects with a team file. The server must accept the coach's changes, and the
// changed player's world model must take on its new type; the opponent hears only the number.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <tuple>
#include <thread>

#include <fullback/coach/coach_settings.h>
#include <fullback/coach/type_choice.h>
#include <fullback/team_config/team_config.h>
#include <fullback/protocol/decoder.h>
#include <fullback/sim/server/server.h>
#include <fullback/world/world_model.h>

namespace fullback::coach {
namespace {

namespace fs = std::filesystem;
using protocol::MessageType;

class Udp {
 public:
  explicit Udp(std::uint16_t port) : fd_(::socket(AF_INET, SOCK_DGRAM, 0)) {
    peer_.sin_family = AF_INET;
    peer_.sin_port = htons(port);
    peer_.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  }
  ~Udp() { ::close(fd_); }
  void send(const std::string& text) {
    const std::string d = text + '\0';
    ::sendto(fd_, d.data(), d.size(), 0, reinterpret_cast<const sockaddr*>(&peer_), sizeof peer_);
  }
  /// One datagram within `ms`; the first reply's sender becomes the peer (dedicated port).
  std::optional<std::string> recv(int ms) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, ms) <= 0) return std::nullopt;
    char buf[8192];
    sockaddr_in from{};
    socklen_t len = sizeof from;
    const auto n = ::recvfrom(fd_, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &len);
    if (n <= 0) return std::nullopt;
    if (!followed_) {
      peer_ = from;
      followed_ = true;
    }
    std::string s(buf, static_cast<std::size_t>(n));
    while (!s.empty() && s.back() == '\0') s.pop_back();
    return s;
  }

 private:
  int fd_;
  sockaddr_in peer_{};
  bool followed_ = false;
};

// A player that keeps a world model from what it hears.
struct Player {
  Udp udp;
  protocol::Decoder decoder;
  GameParams params;
  world::WorldModel wm{params};
  std::vector<std::string> type_messages;
  int unum = 0;

  Player(std::uint16_t port, const std::string& team, bool goalie) : udp(port) {
    udp.send("(init " + team + " (version 19)" + (goalie ? " (goalie)" : "") + ")");
  }
  void pump(int ms) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
    while (std::chrono::steady_clock::now() < until) {
      const auto m = udp.recv(20);
      if (!m) continue;
      switch (decoder.decode(*m)) {
        case MessageType::Init:
          unum = decoder.init().unum;
          wm.set_identity(decoder.init().side, unum, false, "");
          break;
        case MessageType::ServerParam: params.server = decoder.server_params(); break;
        case MessageType::PlayerParam: params.player = decoder.player_params(); break;
        case MessageType::PlayerTypeMsg:
          params.types = decoder.player_types();
          params.type_count = decoder.player_type().id + 1;
          break;
        case MessageType::ChangePlayerType:
          type_messages.push_back(*m);
          wm.update_change_player_type(decoder.change_player_type());
          break;
        default: break;
      }
    }
  }
};

sim::server::ServerConfig server_config() {
  std::vector<const char*> args = {"server::port=0", "server::coach_port=0", "server::olcoach_port=0",
                                   "server::game_logging=false", "server::text_logging=false",
                                   "player::random_seed=42", "--seed", "1", "--quiet"};
  std::string error;
  auto cfg = sim::server::parse_server_args(args, error);
  EXPECT_TRUE(cfg) << error;
  return cfg ? *cfg : sim::server::ServerConfig{};
}

const char* kTeam = R"([team]
name = "CoachT"
[roles]
keeper = { goalie = true }
back = {}
forward = {}
[players]
1 = "keeper"
2 = "forward"
3 = "back"
4 = "back"
5 = "back"
6 = "back"
7 = "back"
8 = "back"
9 = "back"
10 = "back"
11 = "forward"
[coach]
order = [2]
[coach.wants]
forward = "speed"
)";

TEST(CoachLoopback, SimAcceptsTheCoachsChangesAndThePlayerTakesItsNewType) {
  sim::server::Server server(server_config());
  std::string error;
  ASSERT_TRUE(server.open(error)) << error;
  std::thread run([&] { server.run(); });

  Player goalie(server.player_port(), "CoachT", true);
  goalie.pump(300);
  Player forward(server.player_port(), "CoachT", false);
  Player opponent(server.player_port(), "OtherT", false);
  forward.pump(300);
  opponent.pump(100);
  ASSERT_EQ(goalie.unum, 1);
  ASSERT_EQ(forward.unum, 2);

  const fs::path dir = fs::temp_directory_path() / ("fullback-coach-loopback-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path team_file = dir / "team.toml";
  std::ofstream(team_file) << kTeam;
  const fs::path out_file = dir / "coach.out";

  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::freopen(out_file.c_str(), "w", stdout);
    const std::string port = std::to_string(server.coach_port());
    ::execl(FULLBACK_COACH_BIN, FULLBACK_COACH_BIN, "--team-config", team_file.c_str(), "--host", "127.0.0.1", "--port",
            port.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // The coach plans with the types the server sent (seed 42): player 2 chooses first and wants speed.
  const CoachSettings settings = settings_from_team(host::load_team_config(team_file));
  std::vector<TypeProfile> profiles;
  for (int i = 0; i < forward.params.type_count; ++i) profiles.push_back(profile_type(forward.params.types[static_cast<std::size_t>(i)], forward.params.server));
  TypeBudget budget;
  budget.type_count = static_cast<int>(profiles.size());
  for (int t = 0; t < budget.type_count; ++t) budget.left[static_cast<std::size_t>(t)] = 1;
  const auto plan = plan_types(profiles, budget, settings.choice);
  ASSERT_GT(plan[2], 0);

  for (int i = 0; i < 50 && forward.wm.state().self.type_id != plan[2]; ++i) {
    forward.pump(100);
    goalie.pump(0);
    opponent.pump(0);
  }
  opponent.pump(200);
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  server.request_stop();
  run.join();

  EXPECT_EQ(forward.wm.state().self.type_id, plan[2]);
  EXPECT_NE(std::find(forward.type_messages.begin(), forward.type_messages.end(), "(change_player_type 2 " + std::to_string(plan[2]) + ")"),
            forward.type_messages.end());
  EXPECT_NE(std::find(opponent.type_messages.begin(), opponent.type_messages.end(), "(change_player_type 2)"), opponent.type_messages.end());
  std::ifstream in(out_file);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string out = ss.str();
  EXPECT_NE(out.find("player 2 (forward, wants speed) -> type " + std::to_string(plan[2])), std::string::npos) << out;
  EXPECT_NE(out.find("accepted (ok change_player_type 2 " + std::to_string(plan[2]) + ")"), std::string::npos) << out;
  EXPECT_NE(out.find("accepted (ok change_player_type 1 0)"), std::string::npos) << out;
  EXPECT_NE(out.find("refused (no_such_player)"), std::string::npos) << out;  // players 3..11 never came
  EXPECT_NE(out.find("2 type change(s) accepted"), std::string::npos) << out;
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  fs::remove_all(dir);
}

// Runs fullback-coach with `args`, returns its exit status and stderr.
std::pair<int, std::string> run_coach(const std::vector<std::string>& args) {
  const fs::path err = fs::temp_directory_path() / ("fullback-coach-err-" + std::to_string(::getpid()));
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::freopen(err.c_str(), "w", stderr);
    std::vector<char*> argv{const_cast<char*>(FULLBACK_COACH_BIN)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(FULLBACK_COACH_BIN, argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  fs::remove(err);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
}

TEST(CoachBinary, BrokenTeamFileOrOptionsGiveAClearErrorAndExitCode) {
  const fs::path dir = fs::temp_directory_path() / ("fullback-coach-bad-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "bad.toml") << "[team]\nname = \"X\"\n[roles]\nk = { goalie = true }\n[coach]\nwants = 3\n";
  auto [code, err] = run_coach({"--team-config", (dir / "bad.toml").string()});
  EXPECT_EQ(code, 6);  // kExitBadConfig
  EXPECT_NE(err.find((dir / "bad.toml").string() + ":"), std::string::npos) << err;
  std::tie(code, err) = run_coach({"--team-config", (dir / "missing.toml").string()});
  EXPECT_EQ(code, 6);
  EXPECT_NE(err.find("file not found"), std::string::npos) << err;
  std::tie(code, err) = run_coach({"--port", "zero"});
  EXPECT_EQ(code, 1);  // kExitUsage
  EXPECT_NE(err.find("--port must be 1..65535"), std::string::npos) << err;
  // Nobody on the port: it gives up after --init-wait instead of hanging.
  std::tie(code, err) = run_coach({"--port", "1", "--init-wait", "0.5"});
  EXPECT_EQ(code, 3);  // kExitNoInitReply
  fs::remove_all(dir);
}

std::vector<std::string> replies(Udp& c, int ms) {
  std::vector<std::string> out;
  while (auto m = c.recv(ms))
    if (m->rfind("(see_global", 0) != 0 && m->rfind("(hear", 0) != 0) out.push_back(*m);
  return out;
}

bool has(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

// The limits rcssserver 19 puts on online-coach substitutions (docs/protocol.md §11,
// docs/physics.md §14.2).
TEST(CoachLoopback, SimKeepsTheServersTypeLimits) {
  sim::server::Server server(server_config());
  std::string error;
  ASSERT_TRUE(server.open(error)) << error;
  std::thread run([&] { server.run(); });
  Player a(server.player_port(), "LimitT", true);
  Player b(server.player_port(), "LimitT", false);
  a.pump(200);
  b.pump(200);
  Udp coach(server.coach_port());
  coach.send("(init LimitT (version 19))");
  auto r = replies(coach, 300);
  ASSERT_FALSE(r.empty());
  EXPECT_EQ(r.front(), "(init l ok)");
  coach.send("(change_player_type 1 3)");
  r = replies(coach, 200);
  EXPECT_TRUE(has(r, "(ok change_player_type 1 3)"));
  EXPECT_TRUE(has(r, "(change_player_type 1 3)"));
  coach.send("(change_player_type 2 3)");  // pt_max 1: player 1 has type 3
  EXPECT_TRUE(has(replies(coach, 200), "(warning max_of_that_type_on_field)"));
  coach.send("(change_player_type 1 3)");  // his own type again is fine
  EXPECT_TRUE(has(replies(coach, 200), "(ok change_player_type 1 3)"));
  coach.send("(change_player_type 2 18)");
  EXPECT_TRUE(has(replies(coach, 200), "(error out_of_range_player_type)"));
  coach.send("(change_player_type 9 4)");
  EXPECT_TRUE(has(replies(coach, 200), "(warning no_such_player)"));
  coach.send("(change_player_type 2 0)");  // type 0 counts too (allow_mult_default_type is off)
  EXPECT_TRUE(has(replies(coach, 200), "(ok change_player_type 2 0)"));
  coach.send("(change_player_type 1 0)");
  EXPECT_TRUE(has(replies(coach, 200), "(warning max_of_that_type_on_field)"));
  coach.send("(bye)");
  server.request_stop();
  run.join();
}

}  // namespace
}  // namespace fullback::coach

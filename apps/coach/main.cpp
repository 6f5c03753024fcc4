// fullback-coach: the online coach. Connects to the server's online-coach port, turns its eye on
// (in synch mode the server then waits for its (done) every cycle), and runs the type
// assignment of core/coach: one (change_player_type UNUM TYPE) datagram per change, one line on
// stdout per answered change, a summary line at the end.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <fullback/agent/run_summary.h>
#include <fullback/agent/udp_client.h>
#include <fullback/coach/coach_options.h>
#include <fullback/coach/coach_settings.h>
#include <fullback/coach/online_coach.h>
#include <fullback/team_config/team_config.h>
#include <fullback/protocol/decoder.h>
#include <fullback/protocol/encoder.h>

namespace {

using namespace fullback;
using agent::UdpClient;
using protocol::MessageType;

double clock_ms() {
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

struct Target {
  std::string host = "127.0.0.1";
  int port = 6002;
  double version = 19;
};

int run(const coach::CoachOptions& opt) {
  coach::CoachSettings settings;
  Target target;
  if (!opt.team_file.empty()) {
    try {
      const host::TeamConfig team = host::load_team_config(opt.team_file);
      settings = coach::settings_from_team(team);
      target = {team.host, team.coach_port, static_cast<double>(team.protocol_version)};
    } catch (const std::exception& e) {
      std::fprintf(stderr, "fullback-coach: %s\n", e.what());
      return agent::kExitBadConfig;
    }
  } else {
    settings = coach::default_settings("Fullback");
  }
  if (!opt.team_name.empty()) settings.team_name = opt.team_name;
  if (!opt.host.empty()) target.host = opt.host;
  if (opt.port) target.port = opt.port;
  if (opt.version > 0) target.version = opt.version;
  const std::string& team = settings.team_name;

  UdpClient client;
  if (const std::string err = client.open(target.host, target.port); !err.empty()) {
    std::fprintf(stderr, "fullback-coach %s: %s\n", team.c_str(), err.c_str());
    return agent::kExitSocket;
  }
  client.watch_signals();
  std::array<char, 512> tx{};
  const auto init = protocol::encode_coach_init(team, target.version, tx);
  if (!init.ok) {
    std::fprintf(stderr, "fullback-coach %s: %.*s\n", team.c_str(), static_cast<int>(init.error.size()), init.error.data());
    return agent::kExitUsage;
  }
  const std::string init_text(tx.data(), init.size);

  coach::OnlineCoach coach(settings);
  protocol::Decoder decoder;
  std::array<char, 8192> rx{};
  const auto flush_lines = [&] {
    for (const auto& line : coach.take_lines())
      if (!opt.quiet) std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  };
  const auto finish = [&](int code) {
    flush_lines();
    std::printf("fullback-coach %s: %d type change(s) accepted, %d refused, last cycle %d\n", team.c_str(), coach.accepted(),
                coach.refused(), coach.time());
    std::fflush(stdout);
    return code;
  };

  // init: the team must already have players, so no_such_team is asked again for a while.
  const double give_up = clock_ms() + opt.init_wait_seconds * 1000.0;
  bool connected = false;
  while (!connected) {
    if (clock_ms() > give_up) {
      std::fprintf(stderr, "fullback-coach %s: no init reply from %s:%d\n", team.c_str(), target.host.c_str(), target.port);
      return finish(agent::kExitNoInitReply);
    }
    client.send(init_text);
    const double deadline = clock_ms() + 500.0;
    for (double left; !connected && (left = deadline - clock_ms()) > 0;) {
      std::size_t n = 0;
      const auto st = client.receive(rx, n, left);
      if (st == UdpClient::Recv::Stopped) return finish(agent::kExitOk);
      if (st == UdpClient::Recv::Error) {  // e.g. refused: no server (yet) on that port
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        break;
      }
      if (st == UdpClient::Recv::Timeout) break;
      const auto type = decoder.decode({rx.data(), n});
      if (type == MessageType::Init && decoder.init().ok_form) {
        client.follow_last_sender();
        coach.on_message(type, decoder);
        connected = true;
      } else if (type == MessageType::Error) {
        const std::string what(decoder.reply().what);
        if (what != "no_such_team") {
          std::fprintf(stderr, "fullback-coach %s: the server refused the coach: (error %s)\n", team.c_str(), what.c_str());
          return finish(agent::kExitInitRefused);
        }
        // The players are still connecting: wait a little and ask again.
        std::size_t ignored = 0;
        client.receive(rx, ignored, 200.0);
        break;
      }
    }
  }
  client.send("(eye on)");

  double last = clock_ms();
  const double silence = opt.server_wait_seconds * 1000.0;
  for (;;) {
    std::size_t n = 0;
    const auto st = client.receive(rx, n, std::max(1.0, silence - (clock_ms() - last)));
    if (st == UdpClient::Recv::Stopped) {
      client.send("(bye)");
      return finish(agent::kExitOk);
    }
    if (st == UdpClient::Recv::Error) return finish(agent::kExitServerLost);
    if (st == UdpClient::Recv::Timeout) {
      if (clock_ms() - last >= silence) {
        std::fprintf(stderr, "fullback-coach %s: no message from the server; leaving\n", team.c_str());
        return finish(agent::kExitServerLost);
      }
      continue;
    }
    last = clock_ms();
    const auto type = decoder.decode({rx.data(), n});
    if (type == MessageType::Malformed) {
      std::fprintf(stderr, "fullback-coach %s: could not parse a message: %.*s\n", team.c_str(),
                   static_cast<int>(decoder.last_error().size()), decoder.last_error().data());
      continue;
    }
    coach.on_message(type, decoder);
    for (const auto& r : coach.decide()) client.send(coach::OnlineCoach::command(r));
    if (type == MessageType::Think) client.send("(done)");
    flush_lines();
    if (coach.game_over()) {
      client.send("(bye)");
      return finish(agent::kExitOk);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string_view> args(argv + 1, argv + argc);
  const auto parsed = coach::parse_coach_options(args);
  if (parsed.outcome == coach::ParsedCoachOptions::Outcome::Help) {
    std::fputs(coach::coach_usage().c_str(), stdout);
    return 0;
  }
  if (parsed.outcome == coach::ParsedCoachOptions::Outcome::Error) {
    std::fprintf(stderr, "fullback-coach: %s\n%s", parsed.error.c_str(), coach::coach_usage().c_str());
    return agent::kExitUsage;
  }
  return run(parsed.options);
}

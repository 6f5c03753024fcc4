// The minimal online coach: connects to the online-coach port, turns its eye on (so in synch
// mode the server sends it (think) and waits for its (done)), answers every think, and leaves
// at time_over, on server silence or on a signal.
#include <fullback/agent/player_session.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <string>

#include <fullback/agent/log.h>
#include <fullback/agent/udp_client.h>
#include <fullback/protocol/decoder.h>
#include <fullback/protocol/encoder.h>

namespace fullback::agent {
namespace {

double clock_ms() {
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

class CoachRun {
 public:
  explicit CoachRun(const PlayerOptions& o) : opt_(o) {}

  int run() {
    const int c = connect();
    if (c >= 0) return finish(c);
    if (!opt_.log_dir.empty()) {
      const std::string err = log_.open(opt_.log_dir, opt_.team + "-coach.log", opt_.log_level);
      if (!err.empty()) console(LogLevel::Warn, err);
    }
    client_.send("(eye on)");
    return finish(loop());
  }

 private:
  void console(LogLevel level, const std::string& text) const {
    if (level <= opt_.log_level) std::fprintf(stderr, "fullback-player %s coach: %s\n", opt_.team.c_str(), text.c_str());
  }

  int finish(int code) {
    log_.close();
    std::printf("%s\n", format_summary(opt_.team, "coach", summary_).c_str());
    std::fflush(stdout);
    return code;
  }

  int connect() {
    if (const std::string err = client_.open(opt_.host, opt_.connect_port()); !err.empty()) {
      console(LogLevel::Error, err);
      return kExitSocket;
    }
    client_.watch_signals();
    const auto init = protocol::encode_coach_init(opt_.team, opt_.version, tx_);
    if (!init.ok) {
      console(LogLevel::Error, std::string(init.error));
      return kExitUsage;
    }
    const std::string init_text(tx_.data(), init.size);
    for (int attempt = 1; attempt <= opt_.init_attempts; ++attempt) {
      client_.send(init_text);
      const double deadline = clock_ms() + opt_.init_timeout_seconds * 1000.0;
      for (double left; (left = deadline - clock_ms()) > 0;) {
        std::size_t n = 0;
        const auto st = client_.receive(rx_, n, left);
        if (st == UdpClient::Recv::Stopped) return kExitOk;
        if (st == UdpClient::Recv::Error) return kExitSocket;
        if (st == UdpClient::Recv::Timeout) break;
        const auto type = decoder_.decode({rx_.data(), n});
        if (type == protocol::MessageType::Init) {
          client_.follow_last_sender();
          return -1;
        }
        if (type == protocol::MessageType::Error) {
          ++summary_.errors;
          const InitFailure f = describe_init_error(decoder_.reply().what, opt_.team);
          console(LogLevel::Error, f.message + " (server: (error " + std::string(decoder_.reply().what) + "))");
          return f.exit_code;
        }
      }
    }
    console(LogLevel::Error, "no reply from the online coach port " + opt_.host + ":" + std::to_string(opt_.connect_port()));
    return kExitNoInitReply;
  }

  int loop() {
    double last = clock_ms();
    const double silence = opt_.server_wait_seconds * 1000.0;
    for (;;) {
      std::size_t n = 0;
      const auto st = client_.receive(rx_, n, std::max(1.0, silence - (clock_ms() - last)));
      if (st == UdpClient::Recv::Stopped) {
        client_.send("(bye)");
        return kExitOk;
      }
      if (st == UdpClient::Recv::Error) return kExitServerLost;
      if (st == UdpClient::Recv::Timeout) {
        if (clock_ms() - last >= silence) {
          console(LogLevel::Warn, "no message from the server; leaving");
          return kExitServerLost;
        }
        continue;
      }
      last = clock_ms();
      using protocol::MessageType;
      switch (decoder_.decode({rx_.data(), n})) {
        case MessageType::Think:
          client_.send("(done)");
          ++summary_.cycles;
          break;
        case MessageType::SeeGlobal:
          if (!synch_) ++summary_.cycles;
          break;
        case MessageType::ServerParam:
          synch_ = decoder_.server_params().synch_mode;
          break;
        case MessageType::Hear:
          if (decoder_.hear().sender == protocol::HearMessage::Sender::Referee && decoder_.hear().has_play_mode &&
              decoder_.hear().play_mode == PlayMode::TimeOver) {
            client_.send("(bye)");
            return kExitOk;
          }
          break;
        case MessageType::Error:
          ++summary_.errors;
          log_.text(LogLevel::Warn, "server", {rx_.data(), n});
          break;
        case MessageType::Malformed:
        case MessageType::Unknown:
          ++summary_.parse_failures;
          log_.text(LogLevel::Warn, "parse", {rx_.data(), n});
          break;
        default:
          break;
      }
    }
  }

  PlayerOptions opt_;
  UdpClient client_;
  protocol::Decoder decoder_;
  DebugLog log_;
  RunSummary summary_;
  bool synch_ = false;
  std::array<char, 8192> rx_{};
  std::array<char, 512> tx_{};
};

}  // namespace

int run_online_coach(const PlayerOptions& options) {
  CoachRun run(options);
  return run.run();
}

}  // namespace fullback::agent

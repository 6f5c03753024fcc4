#include <fullback/agent/player_session.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <exception>
#include <fstream>
#include <optional>
#include <string_view>
#include <variant>

#include <fullback/agent/command_legalizer.h>
#include <fullback/agent/command_tracker.h>
#include <fullback/agent/decision_timing.h>
#include <fullback/agent/latency_histogram.h>
#include <fullback/agent/log.h>
#include <fullback/agent/udp_client.h>
#include <fullback/protocol/decoder.h>
#include <fullback/protocol/encoder.h>
#include <fullback/world/accuracy_recorder.h>
#include <fullback/world/belief_recorder.h>
#include <fullback/world/fullstate_world_model.h>
#include <fullback/world/team_talk.h>
#include <fullback/world/world_model.h>

namespace fullback::agent {
namespace {

double now_ms() {
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

std::string_view text_of(const protocol::EncodeResult& r, const std::array<char, 8192>& buf) {
  return {buf.data(), r.size};
}

}  // namespace

struct PlayerSession::Impl {
  PlayerOptions opt;
  DecisionMaker& dm;
  UdpClient client;
  protocol::Decoder decoder;
  GameParams params;
  world::WorldModel wm{params};
  world::FullstateWorldModel fwm{params};
  DecisionTiming timing;
  CommandTracker tracker;
  DebugLog log;
  RunSummary summary;
  LatencyHistogram latency;     // sense_body -> commands sent, per decision
  std::ofstream accuracy_csv;
  std::optional<world::AccuracyRecorder> accuracy;  // WM vs FWM each decision, when asked for
  world::BeliefRecorder beliefs;                     // the WM each decision, for the replay

  Side side = Side::Neutral;
  int unum = 0;
  bool synch = false;
  bool game_over = false;
  bool frozen = false;
  int arm_movable = 0;
  int stopped = 0;              // steps at the same cycle number, for the log stamp
  int last_time = -1;
  int attention_sent = 0;       // the attentionto target the server has (0: none)
  double last_sense_at = 0;
  DecisionTrigger pending = DecisionTrigger::None;
  CommandSet sent_since_sense;  // what the world model dead-reckons with
  std::array<char, 8192> rx{};
  std::array<char, 8192> tx{};

  Impl(const PlayerOptions& o, DecisionMaker& d) : opt(o), dm(d) {}

  /// True when a console message of this level is shown; check it before building the text.
  bool shows(LogLevel level) const { return level <= opt.log_level; }

  void console(LogLevel level, const char* fmt, const std::string& a) const {
    if (!shows(level)) return;
    // One write: a team's players share the console, and their lines must not interleave.
    char text[1024];
    std::snprintf(text, sizeof text, fmt, a.c_str());
    std::string line = "fullback-player " + opt.team + " " + (unum > 0 ? std::to_string(unum) : "?") + ": ";
    line += text;
    line += '\n';
    std::fputs(line.c_str(), stderr);
  }

  bool send(std::string_view text) {
    if (client.send(text)) return true;
    console(LogLevel::Warn, "send failed: %s", client.last_error());
    return false;
  }

  void send_bye() {
    const auto r = protocol::encode_bye(tx);
    if (r.ok) send(text_of(r, tx));
  }

  int finish(int code) {
    dm.on_exit();
    beliefs.close();
    summary.cycles = timing.decisions();
    summary.missed = timing.missed();
    summary.late = timing.late();
    summary.lost_commands = tracker.lost();
    summary.latency_p50_ms = latency.quantile(0.5);
    summary.latency_p99_ms = latency.quantile(0.99);
    log.write(LogLevel::Info, "exit", "code=%d late_sees=%d unexpected_sees=%d see_wait=%.1fms", code, timing.late_sees(),
              timing.unexpected_sees(), timing.see_wait_ms());
    log.close();
    std::printf("%s\n", format_summary(opt.team, unum > 0 ? std::to_string(unum) : "?", summary).c_str());
    std::fflush(stdout);
    return code;
  }

  /// init or reconnect, with retries. Returns an exit code, or -1 when connected.
  int connect() {
    if (const std::string err = client.open(opt.host, opt.connect_port()); !err.empty()) {
      console(LogLevel::Error, "%s", err);
      return kExitSocket;
    }
    client.watch_signals();
    const auto init = opt.reconnect_unum > 0 ? protocol::encode_reconnect(opt.team, opt.reconnect_unum, tx)
                                             : protocol::encode_init(opt.team, opt.version, opt.goalie, tx);
    if (!init.ok) {
      console(LogLevel::Error, "%s", std::string(init.error));
      return kExitUsage;
    }
    const std::string init_text(text_of(init, tx));
    for (int attempt = 1; attempt <= opt.init_attempts; ++attempt) {
      send(init_text);
      const double deadline = now_ms() + opt.init_timeout_seconds * 1000.0;
      for (;;) {
        const double left = deadline - now_ms();
        if (left <= 0) break;
        std::size_t n = 0;
        const auto st = client.receive(rx, n, left);
        if (st == UdpClient::Recv::Stopped) return kExitOk;
        if (st == UdpClient::Recv::Error) {
          console(LogLevel::Error, "receive failed: %s", client.last_error());
          return kExitSocket;
        }
        if (st == UdpClient::Recv::Timeout) break;
        const auto type = decoder.decode({rx.data(), n});
        if (type == protocol::MessageType::Init || type == protocol::MessageType::Reconnect) {
          client.follow_last_sender();  // the dedicated port (docs/protocol.md §1)
          side = decoder.init().side;
          unum = type == protocol::MessageType::Init ? decoder.init().unum : opt.reconnect_unum;
          return -1;
        }
        if (type == protocol::MessageType::Error) {
          const InitFailure f = describe_init_error(decoder.reply().what, opt.team);
          console(LogLevel::Error, "%s", f.message + " (server: (error " + std::string(decoder.reply().what) + "))");
          ++summary.errors;
          return f.exit_code;
        }
      }
      if (attempt < opt.init_attempts)
        console(LogLevel::Warn, "%s", "no reply to init from " + opt.host + ":" + std::to_string(opt.connect_port()) +
                                          ", retrying (" + std::to_string(attempt) + "/" + std::to_string(opt.init_attempts) + ")");
    }
    console(LogLevel::Error, "%s", "no reply from the server at " + opt.host + ":" + std::to_string(opt.connect_port()) +
                                       " after " + std::to_string(opt.init_attempts) + " init attempts; is it running?");
    return kExitNoInitReply;
  }

  void configure_after_server_param() {
    synch = params.server.synch_mode;
    TimingConfig tc;
    tc.synch_mode = synch;
    tc.simulator_step_ms = params.server.simulator_step * params.server.slow_down_factor;
    timing = DecisionTiming(tc);
    tracker.set_strict(synch);
    log.write(LogLevel::Info, "system", "server_param: synch_mode=%d simulator_step=%d", synch ? 1 : 0,
              params.server.simulator_step);
  }

  // A new cycle: the world model dead-reckons, timing and the command tracker check the cycle.
  void on_sense_body(const protocol::SenseBodyMessage& sb, double t) {
    stopped = sb.time == last_time ? stopped + 1 : 0;
    last_time = sb.time;
    log.set_time(sb.time, stopped);
    const int missed_before = timing.missed();
    wm.update_sense_body(sb, sent_since_sense);
    sent_since_sense.clear();
    timing.on_sense_body(sb.time, sb.view_width, t);
    if (timing.missed() > missed_before) {
      // The gap tells a server burst (two steps back to back) from a stall on our side.
      log.write(LogLevel::Warn, "timing", "missed %d cycle(s): the previous sense_body came %.1f ms before",
                timing.missed() - missed_before, t - last_sense_at);
      if (shows(LogLevel::Info)) console(LogLevel::Info, "%s", "missed a cycle before " + std::to_string(sb.time));
    }
    if (const int lost = tracker.on_sense_body(counts_of(sb)); lost > 0) {
      log.write(LogLevel::Warn, "command", "%d command(s) lost (server counters behind)", lost);
      if (shows(LogLevel::Info))
        console(LogLevel::Info, "%s", std::to_string(lost) + " command(s) lost at " + std::to_string(sb.time));
    }
    last_sense_at = t;
    frozen = sb.tackle_expires > 0 || sb.foul_charged > 0;
    arm_movable = sb.arm_movable;
    const std::string_view width = view_width_name(sb.view_width);  // no allocation per cycle
    log.write(LogLevel::Debug, "sense", "sense_body width=%.*s see_expected=%d deadline=%+.1fms",
              static_cast<int>(width.size()), width.data(), timing.see_expected() ? 1 : 0,
              timing.deadline_ms() ? *timing.deadline_ms() - t : -1.0);
  }

  void on_think(double t) {
    if (!synch) {
      // Only a synch-mode server sends (think); after a reconnect no server_param told us.
      synch = true;
      timing.set_synch_mode(true);
      tracker.set_strict(true);
      log.write(LogLevel::Info, "system", "(think) received: synch mode");
    }
    if (timing.on_think(t)) pending = DecisionTrigger::Think;
    else send("(done)");  // every think needs its done, even a repeated one
  }

  void handle(std::string_view msg, double t) {
    using protocol::MessageType;
    const MessageType type = decoder.decode(msg);
    switch (type) {
      case MessageType::ServerParam:
        params.server = decoder.server_params();
        configure_after_server_param();
        break;
      case MessageType::PlayerParam:
        params.player = decoder.player_params();
        break;
      case MessageType::PlayerTypeMsg: {
        const PlayerType& pt = decoder.player_type();
        if (pt.id >= 0 && pt.id < kMaxPlayerTypes) {
          params.types[pt.id] = pt;
          if (pt.id + 1 > params.type_count) params.type_count = pt.id + 1;
        }
        break;
      }
      case MessageType::SenseBody:
        on_sense_body(decoder.sense_body(), t);
        break;
      case MessageType::See:
        wm.update_see(decoder.see());
        if (timing.on_see(decoder.see().time, t)) pending = DecisionTrigger::See;
        log.write(LogLevel::Debug, "see", "see %d objects=%d", decoder.see().time,
                  decoder.see().landmark_count + decoder.see().player_count + (decoder.see().has_ball ? 1 : 0));
        break;
      case MessageType::Hear: {
        const auto& h = decoder.hear();
        wm.update_hear(h);
        fwm.update_hear(h);
        if (h.sender == protocol::HearMessage::Sender::Referee) {
          log.text(LogLevel::Info, "referee", h.text);
          if (h.has_play_mode && h.play_mode == PlayMode::TimeOver) game_over = true;
        }
        break;
      }
      case MessageType::Fullstate:
        fwm.update_fullstate(decoder.fullstate());
        break;
      case MessageType::ChangePlayerType:
        wm.update_change_player_type(decoder.change_player_type());
        break;
      case MessageType::Think:
        on_think(t);
        break;
      case MessageType::Error:
        ++summary.errors;
        log.text(LogLevel::Warn, "server", msg);
        if (shows(LogLevel::Warn)) console(LogLevel::Warn, "%s", "server replied " + std::string(msg));
        break;
      case MessageType::Warning:
        log.text(LogLevel::Info, "server", msg);
        if (shows(LogLevel::Info)) console(LogLevel::Info, "%s", "server replied " + std::string(msg));
        break;
      case MessageType::Malformed:
      case MessageType::Unknown:
        ++summary.parse_failures;
        log.write(LogLevel::Warn, "parse", "%.*s", static_cast<int>(decoder.last_error().size()), decoder.last_error().data());
        log.text(LogLevel::Warn, "parse", msg);
        if (shows(LogLevel::Info)) console(LogLevel::Info, "%s", "could not parse a message: " + std::string(decoder.last_error()));
        break;
      default:
        log.text(LogLevel::Debug, "recv", msg, 120);
        break;
    }
  }

  void decide(DecisionTrigger trigger) {
    const double start = now_ms();
    wm.prepare_decision();
    if (fwm.has_data()) fwm.prepare_decision();
    if (accuracy && fwm.has_data()) accuracy->record(wm.state(), fwm.state(), wm.state().self.pos_count == 0);
    // No predictor reports a receiver to the session yet: 0 keeps the column for when one does.
    if (beliefs.is_open()) beliefs.record(wm.state(), 0);
    if (log.enabled(LogLevel::Debug)) {
      const WorldState& w = wm.state();
      log.write(LogLevel::Debug, "world", "%s valid=%d mode=%s self=(%.2f,%.2f) body=%.1f neck=%.1f count=%d stamina=%.0f "
                "ball=(%.2f,%.2f) v=(%.2f,%.2f) count=%d dist=%.2f kickable=%d players=%d",
                w.source == WorldSource::Noisy ? "wm" : "fwm", w.valid ? 1 : 0, std::string(play_mode_name(w.play_mode)).c_str(),
                w.self.pos.x, w.self.pos.y, w.self.body, w.self.neck, w.self.pos_count, w.self.stamina, w.ball.pos.x,
                w.ball.pos.y, w.ball.vel.x, w.ball.vel.y, w.ball.pos_count, w.self.ball_dist, w.self.kickable ? 1 : 0,
                w.player_count);
    }
    CommandSet cmds;
    const double budget = synch ? 50.0 : std::max(5.0, params.server.simulator_step - 25.0 - timing.see_wait_ms());
    DecisionInput in{wm.state(), fwm.has_data() ? &fwm.state() : nullptr, budget};
    try {
      dm.decide(in, cmds);
    } catch (const std::exception& e) {
      cmds.clear();
      log.write(LogLevel::Error, "decide", "decision maker threw: %s", e.what());
    } catch (...) {
      cmds.clear();
      log.write(LogLevel::Error, "decide", "decision maker threw");
    }
    if (opt.team_talk) add_team_talk(cmds);
    LegalityContext ctx;
    ctx.protocol_version = opt.version;
    ctx.goalie = opt.goalie;
    ctx.self_unum = unum;
    ctx.frozen = frozen;
    ctx.arm_movable = arm_movable;
    ctx.limits = limits_from(params.server);
    if (const auto r = legalize(cmds, ctx); r.changed())
      log.write(LogLevel::Debug, "command", "legalized: %d clipped, %d dropped", r.clipped, r.dropped);
    auto enc = protocol::encode_commands(cmds, ctx.limits, tx, synch);
    if (!enc.ok) {
      log.write(LogLevel::Error, "command", "encode failed: %.*s", static_cast<int>(enc.error.size()), enc.error.data());
      cmds.clear();
      enc = protocol::encode_commands(cmds, ctx.limits, tx, synch);
    }
    const std::string_view text = text_of(enc, tx);
    if (!text.empty()) send(text);
    tracker.on_sent(cmds);
    sent_since_sense = cmds;
    const double end = now_ms();
    if (last_sense_at > 0) latency.add(end - last_sense_at);
    const int late_before = timing.late();
    timing.on_decided(end, trigger);
    if (timing.late() > late_before)
      log.write(LogLevel::Warn, "timing", "late decision: sent %.1f ms after its %s (decision took %.2f ms)",
                timing.last_decision_delay_ms(), synch ? "think" : "sense_body", end - start);
    log.write(LogLevel::Debug, "decide", "%s %.2fms: %.*s",
              trigger == DecisionTrigger::Think ? "think" : trigger == DecisionTrigger::See ? "see" : "deadline",
              end - start, static_cast<int>(text.size()), text.data());
  }

  // The default say and attentionto (fullback/world/team_talk.h), where the decision set none.
  void add_team_talk(CommandSet& cmds) {
    const WorldState& w = wm.state();
    if (!cmds.say) {
      if (const auto text = world::compose_team_message(w, cmds)) cmds.say = Say{text->view()};
    }
    if (std::holds_alternative<std::monostate>(cmds.attention)) {
      const int target = world::attention_target(w);
      if (target > 0 && target != attention_sent) cmds.attention = AttentionTo{true, target};
    }
    if (const AttentionTo* a = std::get_if<AttentionTo>(&cmds.attention)) attention_sent = a->unum;
    else if (std::holds_alternative<AttentionToOff>(cmds.attention)) attention_sent = 0;
  }

  int loop() {
    double last_message = now_ms();
    const double silence_ms = opt.server_wait_seconds * 1000.0;
    for (;;) {
      const double t = now_ms();
      double wait = silence_ms - (t - last_message);
      if (pending != DecisionTrigger::None) wait = 0;  // drain what is queued, then decide
      else if (const auto d = timing.deadline_ms()) wait = std::min(wait, std::max(0.0, *d - t));
      if (wait < 0) wait = 0;
      std::size_t n = 0;
      const auto st = client.receive(rx, n, wait);
      if (st == UdpClient::Recv::Stopped) {
        log.write(LogLevel::Info, "system", "signal %d: leaving", client.stop_signal());
        send_bye();
        return kExitOk;
      }
      if (st == UdpClient::Recv::Error) {
        console(LogLevel::Error, "receive failed: %s", client.last_error());
        return kExitServerLost;
      }
      const double now = now_ms();
      if (st == UdpClient::Recv::Message) {
        last_message = now;
        handle({rx.data(), n}, now);
        if (game_over) {
          log.write(LogLevel::Info, "system", "time_over: bye");
          send_bye();
          return kExitOk;
        }
        continue;
      }
      // Timeout: the socket is empty.
      if (pending != DecisionTrigger::None) {
        const auto trig = pending;
        pending = DecisionTrigger::None;
        decide(trig);
      } else if (timing.deadline_reached(now)) {
        decide(DecisionTrigger::Deadline);
      } else if (now - last_message >= silence_ms) {
        console(LogLevel::Warn, "%s", "no message from the server for " + std::to_string(static_cast<int>(opt.server_wait_seconds)) +
                                          " s; leaving");
        log.write(LogLevel::Warn, "system", "server silent: leaving");
        return kExitServerLost;
      }
    }
  }

  int run() {
    const int c = connect();
    if (c >= 0) return finish(c);
    wm.set_identity(side, unum, opt.goalie, opt.team);
    fwm.set_identity(side, unum, opt.goalie, opt.team);
    if (!opt.log_dir.empty()) {
      const std::string err = log.open(opt.log_dir, opt.team + "-" + std::to_string(unum) + ".log", opt.log_level);
      if (!err.empty()) console(LogLevel::Warn, "%s", err);
    }
    if (!opt.wm_accuracy_dir.empty()) {
      const std::string path = opt.wm_accuracy_dir + "/" + opt.team + "-" + std::to_string(unum) + ".wm.csv";
      accuracy_csv.open(path);
      if (accuracy_csv) accuracy.emplace(accuracy_csv);
      else console(LogLevel::Warn, "%s", "cannot write the accuracy file " + path);
    }
    if (!opt.belief_log_dir.empty()) {
      const std::string path = opt.belief_log_dir + "/" + opt.team + "-" + std::to_string(unum) + ".belief";
      if (const std::string err = beliefs.open(path, side, unum, opt.team); !err.empty()) console(LogLevel::Warn, "%s", err);
    }
    log.write(LogLevel::Info, "system", "connected as %c %d (%s), server port %d", side_char(side), unum,
              opt.goalie ? "goalie" : "player", client.peer_port());
    return finish(loop());
  }
};

PlayerSession::PlayerSession(const PlayerOptions& options, DecisionMaker& decision_maker)
    : impl_(std::make_unique<Impl>(options, decision_maker)) {}
PlayerSession::~PlayerSession() = default;
int PlayerSession::run() { return impl_->run(); }
const RunSummary& PlayerSession::summary() const { return impl_->summary; }
std::string PlayerSession::who() const { return impl_->unum > 0 ? std::to_string(impl_->unum) : "?"; }

}  // namespace fullback::agent

#include <fullback/sim/server/server.h>

#include <sys/epoll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <random>

#include <zlib.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>

#include <fullback/sim/server/coach_view.h>
#include <fullback/sim/server/command_parser.h>
#include <fullback/sim/server/datagram_outbox.h>
#include <fullback/sim/server/datagram_reader.h>
#include <fullback/sim/server/game_log.h>
#include <fullback/sim/server/init_parser.h>
#include <fullback/sim/server/param_messages.h>
#include <fullback/sim/server/sensors.h>
#include <fullback/sim/server/text_buffer.h>

namespace fullback::sim::server {
namespace {

namespace asio = boost::asio;
using udp = asio::ip::udp;
using Clock = std::chrono::steady_clock;

constexpr std::size_t kMaxDatagram = 8192;
constexpr int kSynchTimeoutMs = 1250;
constexpr int kMaxMissedInRow = 20;

enum class ClientKind { Player, Coach, Trainer };

struct Client {
  Client(asio::io_context& io, ClientKind k) : kind(k), sock(io) {}
  ClientKind kind;
  udp::socket sock;
  udp::endpoint peer;
  int version = 19;
  Side side = Side::Neutral;
  int unum = 0;
  int index = -1;             ///< player slot
  bool alive = true;
  bool waiting_done = false;
  int see_counter = 1000;     ///< cycles since the last see (large: first see at once)
  SensorExtras extras;
  bool ear_complete[2] = {true, true};   ///< [our, opp]
  bool ear_partial[2] = {false, false};
  bool eye = false;
  bool ear = false;
  int clang_min = 0, clang_max = 0;   ///< player's declared clang range
  int compression = -1;               ///< zlib level after (compression N), -1 = off
  std::unique_ptr<z_stream, void (*)(z_stream*)> inflater{nullptr, [](z_stream* z) { inflateEnd(z); delete z; }};
};

struct PendingSay {
  int speaker = -1;           ///< player slot
  FixedText<128> text;
};

std::string json_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') { out.push_back('\\'); out.push_back(c); }
    else if (static_cast<unsigned char>(c) < 0x20) { char b[8]; std::snprintf(b, sizeof b, "\\u%04x", c); out += b; }
    else out.push_back(c);
  }
  return out;
}

double rad(double d) { return d * (M_PI / 180.0); }

/// Starts `/bin/sh -c command` in the background (server::team_l_start / team_r_start).
pid_t start_shell(const std::string& command) {
  pid_t pid = -1;
  const char* argv[] = {"/bin/sh", "-c", command.c_str(), nullptr};
  if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char* const*>(argv), environ) != 0) return -1;
  return pid;
}

}  // namespace

struct Server::Impl {
  explicit Impl(ServerConfig c, std::atomic<bool>& stop_flag)
      : cfg(std::move(c)),
        stop(stop_flag),
        seed(cfg.seed ? *cfg.seed : static_cast<std::uint64_t>(std::time(nullptr))),
        sim(make_params(cfg, seed), SimulatorOptions{seed, !(cfg.params.server.coach && !cfg.params.server.coach_w_referee)}),
        player_sock(io), trainer_sock(io), coach_sock(io) {
    says.reserve(64);
    for (auto& t : last_type) t = 0;
  }

  static GameParams make_params(const ServerConfig& c, std::uint64_t seed) {
    GameParams gp = c.params;
    generate_player_types(gp, seed);
    // The core may leave the table at the default type only; the server still announces
    // player_types types, so fill the rest with numbered copies of type 0.
    const int want = std::clamp(gp.player.player_types, 1, kMaxPlayerTypes);
    for (int i = gp.type_count; i < want; ++i) { gp.types[i] = gp.types[0]; }
    for (int i = 0; i < want; ++i) gp.types[i].id = i;
    gp.type_count = std::max(gp.type_count, want);
    gp.player.player_types = want;
    return gp;
  }

  int seed_used() const {
    return cfg.params.player.random_seed >= 0 ? cfg.params.player.random_seed : static_cast<int>(seed & 0x7fffffff);
  }
  const GameParams& gp() const { return sim.params(); }
  const ServerParams& sp() const { return sim.params().server; }
  const MatchState& st() const { return sim.state(); }

  // ---- output ------------------------------------------------------------------------------
  void console(const std::string& line) {
    if (!cfg.quiet) { std::fputs(line.c_str(), stdout); std::fputc('\n', stdout); std::fflush(stdout); }
  }
  void send(Client& c, TextBuffer& b) {
    if (!c.alive) return;
    b.put_nul();
    if (c.compression < 0) {
      outbox.add(c.sock.native_handle(), b.data(), b.size());
      return;
    }
    // Compressed: every datagram is its own zlib stream, sync-flushed, NUL included.
    z_stream z{};
    if (deflateInit(&z, c.compression) != Z_OK) return;
    zbuf.resize(deflateBound(&z, b.size()) + 16);
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(b.data()));
    z.avail_in = static_cast<uInt>(b.size());
    z.next_out = reinterpret_cast<Bytef*>(zbuf.data());
    z.avail_out = static_cast<uInt>(zbuf.size());
    const int r = deflate(&z, Z_SYNC_FLUSH);
    const std::size_t n = zbuf.size() - z.avail_out;
    deflateEnd(&z);
    if (r == Z_OK) outbox.add(c.sock.native_handle(), zbuf.data(), n);
  }

  /// (compression N): reply uncompressed, then compress both directions.
  void enable_compression(Client& c, int level) {
    if (level < 0 || level > 9) { send_text(c, "(error illegal_command_form)"); return; }
    out.clear();
    out.put("(ok compression ").put_int(level).put(')');
    send(c, out);
    if (!c.inflater) {
      auto* z = new z_stream{};
      if (inflateInit(z) != Z_OK) { delete z; return; }
      c.inflater.reset(z);
    }
    c.compression = level;
  }

  /// The client's datagrams after (compression N) are one continuous zlib stream.
  bool inflate_datagram(Client& c, std::string_view d, std::string_view& text) {
    z_stream* z = c.inflater.get();
    unzbuf.resize(kMaxDatagram * 4);
    z->next_in = reinterpret_cast<Bytef*>(const_cast<char*>(d.data()));
    z->avail_in = static_cast<uInt>(d.size());
    z->next_out = reinterpret_cast<Bytef*>(unzbuf.data());
    z->avail_out = static_cast<uInt>(unzbuf.size());
    const int r = inflate(z, Z_SYNC_FLUSH);
    if (r != Z_OK && r != Z_STREAM_END && r != Z_BUF_ERROR) return false;
    text = std::string_view(unzbuf.data(), unzbuf.size() - z->avail_out);
    return true;
  }
  void send_text(Client& c, std::string_view text) {
    out.clear();
    out.put(text);
    send(c, out);
  }
  void reply_shared(udp::socket& s, const udp::endpoint& to, std::string_view text) {
    out.clear();
    out.put(text).put_nul();
    boost::system::error_code ec;
    s.send_to(asio::buffer(out.data(), out.size()), to, 0, ec);
  }

  TeamNames names_for(Side observer) const {
    TeamNames n{team_name[0], team_name[1]};
    if (observer == Side::Right && !sp().fixed_teamname_l.empty()) n.left = sp().fixed_teamname_l;
    if (observer == Side::Left && !sp().fixed_teamname_r.empty()) n.right = sp().fixed_teamname_r;
    return n;
  }

  // ---- sockets -------------------------------------------------------------------------------
  bool bind(udp::socket& s, int port, std::string& error) {
    boost::system::error_code ec;
    const auto addr = asio::ip::make_address(cfg.host, ec);
    if (ec) { error = "bad --host address '" + cfg.host + "'"; return false; }
    s.open(udp::v4(), ec);
    if (!ec) s.bind(udp::endpoint(addr, static_cast<unsigned short>(port)), ec);
    if (!ec) s.non_blocking(true, ec);
    if (ec) { error = "cannot bind UDP port " + std::to_string(port) + ": " + ec.message(); return false; }
    return true;
  }

  bool open(std::string& error) {
    if (!bind(player_sock, sp().port, error) || !bind(trainer_sock, sp().coach_port, error) ||
        !bind(coach_sock, sp().olcoach_port, error))
      return false;
    if (epoll.fd < 0) { error = std::string("cannot create an epoll set: ") + std::strerror(errno); return false; }
    watch(player_sock.native_handle(), 0);
    watch(trainer_sock.native_handle(), 1);
    watch(coach_sock.native_handle(), 2);
    if (sp().game_logging) {
      std::string path = cfg.game_log_file;
      if (path.empty()) {
        std::string dir = sp().game_log_dir.empty() ? "./" : sp().game_log_dir;
        if (dir.back() != '/') dir.push_back('/');
        path = dir + (sp().game_log_fixed ? sp().game_log_fixed_name : std::string("incomplete")) + ".rcg";
      }
      log_path = path;
      if (!game_log.open(path, gp(), seed_used(), error)) return false;
    }
    if (!sp().team_l_start.empty()) launch(sp().team_l_start);
    return true;
  }

  void launch(const std::string& command) {
    const pid_t pid = start_shell(command);
    if (pid > 0) started.push_back(pid);
    else console("cannot start team command: " + command);
  }

  Client* new_client(ClientKind kind, const udp::endpoint& peer) {
    auto c = std::make_unique<Client>(io, kind);
    boost::system::error_code ec;
    c->sock.open(udp::v4(), ec);
    if (!ec) c->sock.bind(udp::endpoint(player_sock.local_endpoint().address(), 0), ec);
    if (!ec) c->sock.non_blocking(true, ec);
    // Connected: the kernel keeps the route, sends need no address, and only the peer's
    // datagrams reach this socket.
    if (!ec) c->sock.connect(peer, ec);
    if (ec) return nullptr;
    c->peer = peer;
    watch(c->sock.native_handle(), 3 + clients.size());
    clients.push_back(std::move(c));
    return clients.back().get();
  }

  bool registered(const udp::endpoint& ep) const {
    for (const auto& c : clients)
      if (c->alive && c->peer == ep) return true;
    return false;
  }

  /// Waits up to timeout_ms for datagrams on any socket and handles all that arrived.
  void poll_once(int timeout_ms) {
    outbox.flush();
    poll_and_handle(timeout_ms);
    outbox.flush();  // replies go out before the loop waits or steps again
  }

  // One epoll set for the life of the server: the three shared ports (tags 0-2) and every
  // client socket (tag 3 + its index in `clients`), so a wait costs what is ready, not what is
  // open (a poll(2) over 25 sockets ran twice per step before).
  void watch(int fd, std::uint64_t tag) {
    epoll_event ev{};
    ev.events = EPOLLIN;
    ev.data.u64 = tag;
    ::epoll_ctl(epoll.fd, EPOLL_CTL_ADD, fd, &ev);
  }

  void poll_and_handle(int timeout_ms) {
    const int r = ::epoll_wait(epoll.fd, events.data(), static_cast<int>(events.size()), std::max(0, timeout_ms));
    for (int k = 0; k < r; ++k) {
      const std::uint64_t tag = events[static_cast<std::size_t>(k)].data.u64;
      if (tag == 0) drain(player_sock, [this](std::string_view d, const udp::endpoint& from) { on_player_port(d, from); });
      else if (tag == 1) drain(trainer_sock, [this](std::string_view d, const udp::endpoint& from) { on_trainer_port(d, from); });
      else if (tag == 2) drain(coach_sock, [this](std::string_view d, const udp::endpoint& from) { on_coach_port(d, from); });
      else if (tag - 3 < clients.size()) {
        Client* c = clients[tag - 3].get();
        if (!c->alive) {  // gone (bye, reconnected elsewhere): stop watching, drop what it sent
          ::epoll_ctl(epoll.fd, EPOLL_CTL_DEL, c->sock.native_handle(), nullptr);
          continue;
        }
        drain(c->sock, [this, c](std::string_view d, const udp::endpoint&) { on_client(*c, d); });
      }
    }
  }

  /// Handles what the socket holds now: one recvmmsg per batch, no trailing EAGAIN call.
  template <class F>
  void drain(udp::socket& s, F&& handle) {
    for (int round = 0; round < 16; ++round) {
      const std::size_t n = reader.read(s.native_handle());
      for (std::size_t i = 0; i < n; ++i) {
        udp::endpoint from;
        std::memcpy(from.data(), &reader.from(i), sizeof(sockaddr_in));
        from.resize(sizeof(sockaddr_in));
        handle(reader.datagram(i), from);
      }
      if (n < reader.batch()) return;
    }
  }

  // ---- player connection ---------------------------------------------------------------------
  int team_index(std::string_view name) const {
    for (int i = 0; i < 2; ++i)
      if (!team_name[i].empty() && team_name[i] == name) return i;
    return -1;
  }
  int connected_players() const {
    int n = 0;
    for (const Player& p : st().players) n += p.enabled ? 1 : 0;
    return n;
  }

  void on_player_port(std::string_view d, const udp::endpoint& from) {
    if (registered(from)) { reply_shared(player_sock, from, "(error only_init_allowed_on_init_port)"); return; }
    const auto parsed = parse_player_init(d);
    if (!parsed.request) { reply_shared(player_sock, from, std::string("(error ") + std::string(parsed.error) + ")"); return; }
    const PlayerInitRequest& req = *parsed.request;
    if (req.reconnect) { reconnect_player(req, from); return; }
    if ((!sp().fixed_teamname_l.empty() && req.team == sp().fixed_teamname_l) ||
        (!sp().fixed_teamname_r.empty() && req.team == sp().fixed_teamname_r)) {
      reply_shared(player_sock, from, "(error conflict_with_fixed_teamname)");
      return;
    }
    int t = team_index(req.team);
    if (t < 0) {
      t = team_name[0].empty() ? 0 : team_name[1].empty() ? 1 : -1;
      if (t < 0) { reply_shared(player_sock, from, "(error no_more_team)"); return; }
    }
    const Side side = t == 0 ? Side::Left : Side::Right;
    bool has_goalie = false;
    for (int u = 1; u <= kTeamSize; ++u) {
      const Player& p = st().player(side, u);
      if (p.enabled && p.goalie) has_goalie = true;
    }
    const int version = static_cast<int>(req.version);
    if (next_unum[t] > kTeamSize || (req.goalie && has_goalie) || version < 18 || version > 19) {
      reply_shared(player_sock, from, "(error no_more_player_or_goalie_or_illegal_client_version)");
      return;
    }
    Client* c = new_client(ClientKind::Player, from);
    if (!c) { reply_shared(player_sock, from, "(error connection_failed)"); return; }
    if (team_name[t].empty()) {
      team_name[t] = req.team;
      if (t == 0 && !sp().team_r_start.empty()) launch(sp().team_r_start);  // right team after the left one
    }
    const int unum = next_unum[t]++;
    c->version = version;
    c->side = side;
    c->unum = unum;
    c->index = player_index(side, unum);
    c->extras.version = version;
    slot_version[c->index] = version;
    enable_player(side, unum, req.goalie);
    slot_client[c->index] = c;
    out.clear();
    out.put("(init ").put(side_char(side)).put(' ').put_int(unum).put(' ').put(play_mode_name(st().play_mode)).put(')');
    send(*c, out);
    send_params(*c);
    send_changed_types(*c);
    send_text(*c, "(ok synch_see)");
    console("A new (v" + std::to_string(version) + ") player (" + req.team + " " + std::to_string(unum) + ") connected.");
  }

  void enable_player(Side side, int unum, bool goalie) {
    if (!sim.add_player(side, unum, goalie)) {
      // Adapter while the core has no add_player: put the player on its parking spot.
      Player& p = sim.mutable_state().player(side, unum);
      p = Player{};
      p.side = side;
      p.unum = unum;
      p.goalie = goalie;
      p.enabled = true;
      p.pos = Vec2{-3.0 * unum * side_sign(side), -37.0};
      p.stamina = sp().stamina_max;
      p.capacity = sp().stamina_capacity;
    }
    const int idx = player_index(side, unum);
    hear_cap[idx][0] = hear_cap[idx][1] = sp().hear_max;
    last_type[idx] = st().players[idx].type;
  }

  void reconnect_player(const PlayerInitRequest& req, const udp::endpoint& from) {
    if (st().play_mode == PlayMode::PlayOn) { reply_shared(player_sock, from, "(error cannot_reconnect_while_playon)"); return; }
    const int t = team_index(req.team);
    if (t < 0 || req.unum < 1 || req.unum > kTeamSize) { reply_shared(player_sock, from, "(error no_such_team_or_player)"); return; }
    const Side side = t == 0 ? Side::Left : Side::Right;
    const int idx = player_index(side, req.unum);
    if (st().players[idx].card == Card::Red) { reply_shared(player_sock, from, "(error red_carded_player)"); return; }
    if (Client* old = slot_client[idx]) old->alive = false;
    Client* c = new_client(ClientKind::Player, from);
    if (!c) { reply_shared(player_sock, from, "(error socket_open_failed)"); return; }
    c->version = slot_version[idx] > 0 ? slot_version[idx] : 19;
    c->side = side;
    c->unum = req.unum;
    c->index = idx;
    c->extras.version = c->version;
    if (!st().players[idx].enabled) enable_player(side, req.unum, false);
    slot_client[idx] = c;
    if (req.unum >= next_unum[t]) next_unum[t] = req.unum + 1;
    out.clear();
    out.put("(reconnect ").put(side_char(side)).put(' ').put(play_mode_name(st().play_mode)).put(')');
    send(*c, out);
    console("A player (" + req.team + " " + std::to_string(req.unum) + ") reconnected.");
  }

  void send_params(Client& c) {
    out.clear();
    write_server_param(out, sp(), c.version);
    send(c, out);
    out.clear();
    write_player_param(out, gp().player, seed_used());
    send(c, out);
    for (int i = 0; i < gp().player.player_types; ++i) {
      out.clear();
      write_player_type(out, gp().type(i), c.version);
      send(c, out);
    }
  }

  /// (change_player_type ...) for every player whose type is not 0.
  void send_changed_types(Client& c) {
    for (const Player& p : st().players) {
      if (!p.enabled || p.type == 0) continue;
      out.clear();
      out.put("(change_player_type ").put_int(p.unum);
      if (c.kind == ClientKind::Trainer || p.side == c.side) out.put(' ').put_int(p.type);
      out.put(')');
      send(c, out);
    }
  }

  void disable_player(Client& c, std::string reason) {
    c.alive = false;
    if (c.index >= 0) {
      if (slot_client[c.index] == &c) slot_client[c.index] = nullptr;
      sim.remove_player(c.side, c.unum);
      Player& p = sim.mutable_state().players[c.index];
      if (p.enabled) {  // adapter while the core's remove_player is a stub
        p.enabled = false;
        p.pos = Vec2{-3.0 * c.unum * side_sign(c.side), -37.0};
        p.vel = Vec2{};
      }
      result.disconnects.push_back({c.side, c.unum, st().time, std::move(reason), st().play_mode != PlayMode::TimeOver});
      console("A player (" + team_name[c.side == Side::Right ? 1 : 0] + " " + std::to_string(c.unum) + ") disconnected.");
    }
  }

  // ---- player commands -----------------------------------------------------------------------
  bool resolve_team(const TeamRef& t, Side self, Side& out_side) const {
    switch (t.kind) {
      case TeamRef::Kind::Our: out_side = self; return true;
      case TeamRef::Kind::Opp: out_side = opposite(self); return true;
      case TeamRef::Kind::Left: out_side = Side::Left; return true;
      case TeamRef::Kind::Right: out_side = Side::Right; return true;
      case TeamRef::Kind::Name: {
        const int i = team_index(t.name.view());
        if (i < 0) return false;
        out_side = i == 0 ? Side::Left : Side::Right;
        return true;
      }
      case TeamRef::Kind::Any: return false;
    }
    return false;
  }

  void on_client(Client& c, std::string_view d) {
    if (!c.alive) return;
    if (c.compression >= 0 && c.inflater) {
      std::string_view text;
      if (!inflate_datagram(c, d, text)) return;  // a broken stream: ignored like garbage
      d = text;
    }
    if (c.kind == ClientKind::Player) on_player_message(c, d);
    else if (c.kind == ClientKind::Coach) on_coach_message(c, d);
    else on_trainer_message(c, d);
  }

  void on_player_message(Client& c, std::string_view d) {
    parse_player_datagram(d, CommandParserOptions{sp().say_msg_size}, parsed);
    if (parsed.not_null_terminated) send_text(c, "(warning message_not_null_terminated)");
    const Side side = c.side;
    const int unum = c.unum;
    for (std::size_t i = 0; i < parsed.count && c.alive; ++i) execute(c, parsed.commands[i], side, unum);
    if (parsed.illegal && c.alive) send_text(c, "(error illegal_command_form)");
    flush_referee();
  }

  void execute(Client& c, const ClientCommand& cmd, Side side, int unum) {
    std::visit([&](const auto& v) {
      using T = std::decay_t<decltype(v)>;
      if constexpr (std::is_same_v<T, Dash> || std::is_same_v<T, BipedalDash> || std::is_same_v<T, Turn> ||
                    std::is_same_v<T, Kick> || std::is_same_v<T, Tackle> || std::is_same_v<T, Catch> ||
                    std::is_same_v<T, Move>) {
        if constexpr (std::is_same_v<T, Move>) {
          if (st().play_mode == PlayMode::BeforeKickOff && sp().forbid_kick_off_offside && v.x >= -sp().player_size)
            send_text(c, "(warning moving_to_opponent_field)");
        }
        if (sim.apply_body(side, unum, BodyCommand{v}) == CommandResult::TooManyMoves)
          send_text(c, "(error too_many_moves)");
      } else if constexpr (std::is_same_v<T, LongKick>) {
        // parsed but disabled in rcssserver 19
      } else if constexpr (std::is_same_v<T, TurnNeck>) {
        sim.turn_neck(side, unum, v);
      } else if constexpr (std::is_same_v<T, ChangeView>) {
        sim.change_view(side, unum, v);
      } else if constexpr (std::is_same_v<T, ChangeFocus>) {
        sim.change_focus(side, unum, v);
      } else if constexpr (std::is_same_v<T, PointTo> || std::is_same_v<T, PointToOff>) {
        sim.point_to(side, unum, ArmCommand{v});
      } else if constexpr (std::is_same_v<T, Say>) {
        sim.count_say(side, unum);
        if (says.size() < 256) says.push_back({c.index, v.message});
      } else if constexpr (std::is_same_v<T, AttentionToCmd>) {
        Side ts;
        if (!resolve_team(v.team, side, ts) || v.unum < 1 || v.unum > kTeamSize) return;
        if (ts == side && v.unum == unum) return;
        if (!st().player(ts, v.unum).enabled) return;
        c.extras.attention_side = ts;
        c.extras.attention_unum = v.unum;
        ++c.extras.attention_count;
      } else if constexpr (std::is_same_v<T, AttentionToOff>) {
        c.extras.attention_side = Side::Neutral;
        c.extras.attention_unum = 0;
        ++c.extras.attention_count;
      } else if constexpr (std::is_same_v<T, EarCmd>) {
        int which[2] = {0, 1};
        int count = 2;
        if (v.team.kind != TeamRef::Kind::Any) {
          Side ts;
          if (!resolve_team(v.team, side, ts)) {
            send_text(c, std::string("(error no team with name ") + std::string(v.team.name.view()) + ")");
            return;
          }
          which[0] = ts == side ? 0 : 1;
          count = 1;
        }
        for (int k = 0; k < count; ++k) {
          if (v.complete) c.ear_complete[which[k]] = v.on;
          if (v.partial) c.ear_partial[which[k]] = v.on;
        }
      } else if constexpr (std::is_same_v<T, ClangVer>) {
        c.clang_min = v.min;
        c.clang_max = v.max;
        out.clear();
        out.put("(ok clang (ver ").put_int(v.min).put(' ').put_int(v.max).put("))");
        send(c, out);
        for (auto& k : clients) {
          if (!k->alive || k->kind != ClientKind::Coach || k->side != side) continue;
          out.clear();
          out.put("(clang (ver (p \"").put(team_name[side == Side::Right ? 1 : 0]).put("\" ").put_int(unum);
          out.put(") ").put_int(v.min).put(' ').put_int(v.max).put("))");
          send(*k, out);
        }
      } else if constexpr (std::is_same_v<T, SenseBodyReq>) {
        out.clear();
        write_sense_body(out, st(), gp(), c.index, c.extras);
        send(c, out);
      } else if constexpr (std::is_same_v<T, ScoreReq>) {
        const int own = side == Side::Right ? 1 : 0;
        out.clear();
        out.put("(score ").put_int(st().time).put(' ').put_int(st().score[own]).put(' ').put_int(st().score[1 - own]).put(')');
        send(c, out);
      } else if constexpr (std::is_same_v<T, SynchSeeReq>) {
        send_text(c, "(ok synch_see)");
      } else if constexpr (std::is_same_v<T, GaussianSeeReq>) {
        c.extras.gaussian_see = true;
        send_text(c, "(ok gaussian_see)");
      } else if constexpr (std::is_same_v<T, CompressionReq>) {
        enable_compression(c, v.level);
      } else if constexpr (std::is_same_v<T, DoneCmd>) {
        c.waiting_done = false;
      } else if constexpr (std::is_same_v<T, ByeCmd>) {
        disable_player(c, "bye");
      }
    }, cmd);
  }

  // ---- online coach --------------------------------------------------------------------------
  void on_coach_port(std::string_view d, const udp::endpoint& from) {
    if (registered(from)) { reply_shared(coach_sock, from, "(error only_init_allowed_on_init_port)"); return; }
    const auto parsed_init = parse_coach_init(d);
    if (!parsed_init.request) { reply_shared(coach_sock, from, std::string("(error ") + std::string(parsed_init.error) + ")"); return; }
    const auto& req = *parsed_init.request;
    const int t = team_index(req.team);
    if (t < 0) { reply_shared(coach_sock, from, "(error no_such_team)"); return; }
    if (coach_connected[t]) { reply_shared(coach_sock, from, "(error already_have_coach)"); return; }
    if (coach_gone[t]) { reply_shared(coach_sock, from, "(error connection_failed)"); return; }
    const int version = static_cast<int>(req.version);
    if (version < 5 || version > 19) { reply_shared(coach_sock, from, "(error illegal_client_version)"); return; }
    Client* c = new_client(ClientKind::Coach, from);
    if (!c) { reply_shared(coach_sock, from, "(error connection_failed)"); return; }
    c->version = version;
    c->side = t == 0 ? Side::Left : Side::Right;
    coach_connected[t] = true;
    out.clear();
    out.put("(init ").put(side_char(c->side)).put(" ok)");
    send(*c, out);
    send_params(*c);
    send_changed_types(*c);
    console("A new (v" + std::to_string(version) + ") online coach (" + req.team + ") connected.");
  }

  void on_coach_message(Client& c, std::string_view d) {
    std::string_view t[64];
    std::size_t n = 0;
    const auto nul = d.find('\0');
    if (nul != std::string_view::npos) d = d.substr(0, nul);
    const int own = c.side == Side::Right ? 1 : 0;
    // say and team_graphic carry long payloads: only their keyword is tokenised here.
    std::size_t b = 0;
    while (b < d.size() && d[b] == ' ') ++b;
    const bool long_form = d.substr(b).starts_with("(say ") || d.substr(b).starts_with("(team_graphic ");
    if (long_form) {
      t[0] = "(";
      t[1] = d.substr(b).starts_with("(say ") ? "say" : "team_graphic";
      n = 3;
    } else if (!tokenize_sexp(d, t, 64, n) || n < 3 || t[0] != "(") {
      send_text(c, "(error illegal_command_form)");
      return;
    }
    const std::string_view kw = t[1];
    if (kw == "eye" && n == 4) {
      c.eye = t[2] == "on";
      send_text(c, c.eye ? "(ok eye on)" : "(ok eye off)");
    } else if (kw == "look") {
      out.clear();
      write_global_view(out, "ok look", st(), gp(), names_for(c.side), true);
      send(c, out);
    } else if (kw == "team_names") {
      send_team_names(c);
    } else if (kw == "check_ball") {
      out.clear();
      out.put("(ok check_ball ").put_int(st().time).put(' ').put(ball_position_name(st(), gp())).put(')');
      send(c, out);
    } else if (kw == "say") {
      // The clang payload is everything between "(say " and the final ')'.
      const auto b = d.find("say") + 3;
      const auto e = d.rfind(')');
      std::string_view payload = e > b ? d.substr(b, e - b) : std::string_view{};
      while (!payload.empty() && payload.front() == ' ') payload.remove_prefix(1);
      if (payload.empty() || payload.front() != '(') { send_text(c, "(error could_not_parse_say)"); return; }
      const bool freeform = payload.starts_with("(freeform");
      int deliver = result.steps + 1;  // counted in steps: time stands still outside play_on
      if (st().play_mode == PlayMode::PlayOn) {
        // In play_on: freeform only inside the periodic window, and every message waits clang_mess_delay.
        const int since = st().time - play_on_since;
        if (freeform && !(since > sp().freeform_wait_period && since % 600 < sp().freeform_send_period)) {
          send_text(c, "(error cannot_say_freeform_while_playon)");
          return;
        }
        deliver = result.steps + sp().clang_mess_delay;
      }
      if (freeform && freeform_count[own] >= sp().say_coach_cnt_max) {
        send_text(c, "(error said_too_many_freeform_messages)");
        return;
      }
      if (freeform) ++freeform_count[own];
      const int version = payload.starts_with("(rule") || payload.starts_with("(del") ? 8 : 7;
      coach_msgs.push_back({own, deliver, version, std::string(payload)});
      send_text(c, "(ok say)");
    } else if (kw == "change_player_type" && n >= 5) {
      coach_change_type(c, t[2], t[3]);
    } else if (kw == "team_graphic") {
      coach_team_graphic(c, d);
    } else if (kw == "done") {
      c.waiting_done = false;
    } else if (kw == "bye") {
      c.alive = false;
      coach_connected[own] = false;
      coach_gone[own] = true;
    } else if (kw == "compression" && n == 4) {
      int level = -1;
      std::from_chars(t[2].data(), t[2].data() + t[2].size(), level);
      enable_compression(c, level);
    } else {
      send_text(c, "(error unknown_command)");
    }
  }

  /// (team_graphic (X Y "xpm line" ...)): checks the XPM tile's header against its line count.
  void coach_team_graphic(Client& c, std::string_view d) {
    std::size_t p = d.find('(', d.find("team_graphic"));
    int x = -1, y = -1;
    if (p == std::string_view::npos || std::sscanf(std::string(d.substr(p + 1, 32)).c_str(), "%d %d", &x, &y) != 2) {
      send_text(c, "(error illegal_command_form)");
      return;
    }
    std::vector<std::string_view> lines;
    for (std::size_t q = d.find('"', p); q != std::string_view::npos; q = d.find('"', q + 1)) {
      const std::size_t e = d.find('"', q + 1);
      if (e == std::string_view::npos) break;
      lines.push_back(d.substr(q + 1, e - q - 1));
      q = e;
    }
    int w = 0, h = 0, colors = 0, cpp = 0;
    const bool header = !lines.empty() &&
        std::sscanf(std::string(lines[0]).c_str(), "%d %d %d %d", &w, &h, &colors, &cpp) == 4;
    if (!header || w <= 0 || h <= 0 || colors <= 0 || static_cast<int>(lines.size()) != 1 + colors + h) {
      send_text(c, "(error invalid_xpm_data)");
      return;
    }
    out.clear();
    out.put("(ok team_graphic ").put_int(x).put(' ').put_int(y).put(')');
    send(c, out);
  }

  void coach_change_type(Client& c, std::string_view unum_s, std::string_view type_s) {
    int unum = 0, type = 0;
    try { unum = std::stoi(std::string(unum_s)); } catch (...) { send_text(c, "(error illegal_command_form)"); return; }
    if (unum < 1 || unum > kTeamSize || !st().player(c.side, unum).enabled) { send_text(c, "(warning no_such_player)"); return; }
    if (st().play_mode == PlayMode::PlayOn) { send_text(c, "(warning cannot_sub_while_playon)"); return; }
    try { type = std::stoi(std::string(type_s)); } catch (...) { send_text(c, "(error illegal_command_form)"); return; }
    if (type < 0 || type >= gp().player.player_types) { send_text(c, "(error out_of_range_player_type)"); return; }
    const int own = c.side == Side::Right ? 1 : 0;
    if (st().time > 0 && subs_used[own] >= gp().player.subs_max) { send_text(c, "(warning no_subs_left)"); return; }
    if (!sim.change_player_type(c.side, unum, type)) sim.mutable_state().player(c.side, unum).type = type;
    if (st().time > 0) ++subs_used[own];
    out.clear();
    out.put("(ok change_player_type ").put_int(unum).put(' ').put_int(type).put(')');
    send(c, out);
    broadcast_type_changes();
  }

  void send_team_names(Client& c) {
    out.clear();
    out.put("(ok team_names");
    if (!team_name[0].empty()) out.put(" (team l ").put(team_name[0]).put(')');
    if (!team_name[1].empty()) out.put(" (team r ").put(team_name[1]).put(')');
    out.put(")\n");
    send(c, out);
  }

  // ---- trainer -------------------------------------------------------------------------------
  void on_trainer_port(std::string_view d, const udp::endpoint& from) {
    if (!sp().coach && !sp().coach_w_referee) {
      reply_shared(trainer_sock, from, "(error connected_offline_coach_without_coach_mode)");
      return;
    }
    if (registered(from)) { reply_shared(trainer_sock, from, "(error only_init_allowed_on_init_port)"); return; }
    const auto parsed_init = parse_trainer_init(d);
    if (!parsed_init.request) {
      // Legacy: a first command other than init kicks off and is then executed; we only reply.
      reply_shared(trainer_sock, from, std::string("(error ") + std::string(parsed_init.error) + ")");
      return;
    }
    if (trainer_connected) { reply_shared(trainer_sock, from, "(error already_have_offline_coach)"); return; }
    Client* c = new_client(ClientKind::Trainer, from);
    if (!c) { reply_shared(trainer_sock, from, "(error connection_failed)"); return; }
    c->version = static_cast<int>(parsed_init.request->version);
    trainer_connected = true;
    send_text(*c, "(init ok)");
    send_params(*c);
    console("A new (v" + std::to_string(c->version) + ") offline coach connected.");
  }

  static bool num(std::string_view w, double& v) {
    if (w.empty()) return false;
    auto r = std::from_chars(w.data() + (w[0] == '+' ? 1 : 0), w.data() + w.size(), v);
    return r.ec == std::errc{} && r.ptr == w.data() + w.size();
  }

  void on_trainer_message(Client& c, std::string_view d) {
    std::string_view t[64];
    std::size_t n = 0;
    const auto nul = d.find('\0');
    if (nul != std::string_view::npos) d = d.substr(0, nul);
    if (!tokenize_sexp(d, t, 64, n) || n < 3 || t[0] != "(") { send_text(c, "(error illegal_command_form)"); return; }
    const std::string_view kw = t[1];
    if (kw == "eye" && n == 4) {
      c.eye = t[2] == "on";
      send_text(c, c.eye ? "(ok eye on)" : "(ok eye off)");
    } else if (kw == "ear" && n == 4) {
      c.ear = t[2] == "on";
      send_text(c, c.ear ? "(ok ear on)" : "(ok ear off)");
    } else if (kw == "look") {
      out.clear();
      write_global_view(out, "ok look", st(), gp(), TeamNames{team_name[0], team_name[1]}, true);
      send(c, out);
    } else if (kw == "team_names") {
      send_team_names(c);
    } else if (kw == "check_ball") {
      out.clear();
      out.put("(ok check_ball ").put_int(st().time).put(' ').put(ball_position_name(st(), gp())).put(')');
      send(c, out);
    } else if (kw == "start") {
      do_kick_off();
      send_text(c, "(ok start)");
    } else if (kw == "change_mode" && n == 4) {
      auto m = parse_play_mode(t[2]);
      if (!m) { send_text(c, "(error illegal_mode)"); return; }
      sim.change_mode(*m);
      if (st().play_mode != *m) sim.mutable_state().play_mode = *m;  // adapter for a stub core
      flush_referee();
      send_text(c, "(ok change_mode)");
    } else if (kw == "move") {
      trainer_move(c, t, n);
    } else if (kw == "recover") {
      sim.recover();
      send_text(c, "(ok recover)\n");
    } else if (kw == "say" && n >= 4) {
      std::string_view msg = t[2];
      if (!msg.empty() && msg.front() == '"' && msg.size() >= 2) msg = msg.substr(1, msg.size() - 2);
      trainer_says.emplace_back(msg);
      out.clear();
      out.put("(hear ").put_int(st().time).put(" referee \"").put(msg).put("\")");
      send(c, out);
      send_text(c, "(ok say)");
    } else if (kw == "change_player_type" && n >= 6) {
      const int ti = team_index(t[2]);
      double u = 0, ty = 0;
      if (ti < 0) { send_text(c, "(warning no_team_found)"); return; }
      if (!num(t[3], u) || !num(t[4], ty)) { send_text(c, "(error illegal_command_form)"); return; }
      const Side s = ti == 0 ? Side::Left : Side::Right;
      if (u < 1 || u > kTeamSize || !st().player(s, static_cast<int>(u)).enabled) { send_text(c, "(warning no_such_player)"); return; }
      if (ty < 0 || ty >= gp().player.player_types) { send_text(c, "(error out_of_range_player_type)"); return; }
      if (!sim.change_player_type(s, static_cast<int>(u), static_cast<int>(ty)))
        sim.mutable_state().player(s, static_cast<int>(u)).type = static_cast<int>(ty);
      out.clear();
      out.put("(ok change_player_type ").put(t[2]).put(' ').put_int(static_cast<int>(u)).put(' ').put_int(static_cast<int>(ty)).put(')');
      send(c, out);
      broadcast_type_changes();
    } else if (kw == "done") {
      c.waiting_done = false;
    } else if (kw == "compression" && n == 4) {
      int level = -1;
      std::from_chars(t[2].data(), t[2].data() + t[2].size(), level);
      enable_compression(c, level);
    } else {
      send_text(c, "(error unknown_command)");
    }
  }

  void trainer_move(Client& c, const std::string_view* t, std::size_t n) {
    // (move (ball) X Y [ANG [VX VY]]) / (move (player TEAM UNUM) X Y [BODY [VX VY]])
    if (n < 7 || t[2] != "(") { send_text(c, "(error illegal_object_form)"); return; }
    std::size_t i = 3;
    bool ball = false;
    Side side = Side::Neutral;
    int unum = 0;
    bool known = true;
    if (t[i] == "ball" && t[i + 1] == ")") { ball = true; i += 2; }
    else if (t[i] == "player" && i + 3 < n && t[i + 3] == ")") {
      const int ti = team_index(t[i + 1]);
      double u = 0;
      if (!num(t[i + 2], u)) { send_text(c, "(error illegal_object_form)"); return; }
      known = ti >= 0 && u >= 1 && u <= kTeamSize;
      side = ti == 1 ? Side::Right : Side::Left;
      unum = static_cast<int>(u);
      i += 4;
    } else { send_text(c, "(error illegal_object_form)"); return; }
    double v[5];
    int k = 0;
    for (; i < n - 1 && k < 5; ++i, ++k)
      if (!num(t[i], v[k])) { send_text(c, "(error illegal_command_form)"); return; }
    if (i != n - 1 || (k != 2 && k != 3 && k != 5)) { send_text(c, "(error illegal_command_form)"); return; }
    if (ball) {
      sim.move_ball(Vec2{v[0], v[1]}, k == 5 ? Vec2{v[3], v[4]} : Vec2{});
    } else if (known && st().player(side, unum).enabled) {
      std::optional<double> body;
      std::optional<Vec2> vel;
      if (k >= 3) body = std::clamp(v[2], -180.0, 180.0);
      if (k == 5) vel = Vec2{v[3], v[4]};
      sim.move_player(side, unum, Vec2{v[0], v[1]}, body, vel);
    }
    send_text(c, "(ok move)");
  }

  // ---- referee, hearing, sensors -------------------------------------------------------------
  void flush_referee() {
    if (sim.messages().empty()) return;
    for (const RefereeMessage& m : sim.messages()) {
      const std::string_view text = m.text.view();
      for (auto& c : clients) {
        if (!c->alive) continue;
        out.clear();
        if (c->kind == ClientKind::Trainer) {
          if (!c->ear) continue;
          out.put("(hear referee ").put_int(m.time).put(' ').put(text).put(')');
        } else {
          out.put("(hear ").put_int(m.time).put(" referee ").put(text).put(')');
        }
        send(*c, out);
      }
      if (text == "kick_off_l") console("Kick_off_left");
      else if (text == "kick_off_r") console("Kick_off_right");
      else if (text.starts_with("goal_l_") || text.starts_with("goal_r_")) console("Goal: " + std::string(text));
      game_log.write_msg(m.time, 1, std::string("(referee ") + std::string(text) + ")");
    }
    sim.clear_messages();
  }

  void broadcast_type_changes() {
    for (int i = 0; i < kPlayerSlots; ++i) {
      const Player& p = st().players[i];
      if (!p.enabled || p.type == last_type[i]) continue;
      last_type[i] = p.type;
      for (auto& c : clients) {
        if (!c->alive) continue;
        out.clear();
        out.put("(change_player_type ").put_int(p.unum);
        if (c->kind == ClientKind::Trainer || c->side == p.side) out.put(' ').put_int(p.type);
        out.put(')');
        send(*c, out);
      }
    }
  }

  void deliver_hear() {
    const int t = st().time;
    for (auto& lc : clients) {
      Client& c = *lc;
      if (!c.alive) continue;
      if (c.kind == ClientKind::Player) {
        const Player& me = st().players[c.index];
        for (const auto& ts : trainer_says) {
          out.clear();
          out.put("(hear ").put_int(t).put(" coach \"").put(ts).put("\")");
          send(c, out);
        }
        for (const auto& cm : coach_msgs) {
          if (cm.team != (c.side == Side::Right ? 1 : 0) || cm.deliver_at > result.steps) continue;
          out.clear();
          out.put("(hear ").put_int(t).put(cm.team == 0 ? " online_coach_left " : " online_coach_right ");
          // A player that did not declare a clang range covering the message gets a placeholder.
          if (c.clang_min <= cm.version && cm.version <= c.clang_max) out.put(cm.text);
          else out.put("(unsupported_clang)");
          out.put(')');
          send(c, out);
        }
        // Own messages are always echoed.
        order.clear();
        for (std::size_t k = 0; k < says.size(); ++k) {
          if (says[k].speaker == c.index) {
            out.clear();
            out.put("(hear ").put_int(t).put(" self \"").put(says[k].text.view()).put("\")");
            send(c, out);
          } else {
            const Player& sp_ = st().players[says[k].speaker];
            if (sp_.pos.dist(me.pos) <= sp().audio_cut_dist) order.push_back(static_cast<int>(k));
          }
        }
        if (order.empty()) continue;
        std::shuffle(order.begin(), order.end(), sim_rng());
        if (c.extras.attention_side != Side::Neutral) {
          const int target = player_index(c.extras.attention_side, c.extras.attention_unum);
          std::stable_partition(order.begin(), order.end(), [&](int k) { return says[k].speaker == target; });
        }
        for (int k : order) {
          const Player& spk = st().players[says[k].speaker];
          const int team = spk.side == c.side ? 0 : 1;
          int& cap = hear_cap[c.index][team];
          out.clear();
          if (cap >= sp().hear_decay) {
            cap -= sp().hear_decay;
            if (!c.ear_complete[team]) continue;
            const Vec2 rel = spk.pos - me.pos;
            double dir = std::atan2(rel.y, rel.x) - rad(me.body);
            while (dir > M_PI) dir -= 2 * M_PI;
            while (dir < -M_PI) dir += 2 * M_PI;
            out.put("(hear ").put_int(t).put(' ').put_int(static_cast<long>(dir * 180.0 / M_PI));
            if (team == 0) out.put(" our ").put_int(spk.unum);
            else out.put(" opp");
            out.put(" \"").put(says[k].text.view()).put("\")");
          } else {
            if (!c.ear_partial[team]) continue;
            out.put("(hear ").put_int(t);
            if (team == 0) out.put(" our ").put_int(spk.unum).put(')');
            else out.put(" opp)");
          }
          send(c, out);
        }
      } else {
        const bool listens = c.kind == ClientKind::Coach || c.ear;
        if (!listens) continue;
        if (c.kind == ClientKind::Coach) {
          for (const auto& ts : trainer_says) {  // the trainer's say reaches coaches as a referee message
            out.clear();
            out.put("(hear ").put_int(t).put(" referee ").put(ts).put(')');
            send(c, out);
          }
        }
        for (const auto& s : says) {
          const Player& spk = st().players[s.speaker];
          out.clear();
          out.put("(hear ").put_int(t).put(" (p \"").put(team_name[spk.side == Side::Right ? 1 : 0]).put("\" ");
          out.put_int(spk.unum);
          if (spk.goalie) out.put(" goalie");
          out.put(") \"").put(s.text.view()).put("\")");
          send(c, out);
        }
      }
    }
    says.clear();
    trainer_says.clear();
    std::erase_if(coach_msgs, [this](const CoachMsg& m) { return m.deliver_at <= result.steps; });
  }

  std::mt19937& sim_rng() { return sim.rng().engine(); }

  void send_sensors() {
    for (auto& lc : clients) {
      Client& c = *lc;
      if (!c.alive || c.kind != ClientKind::Player || !st().players[c.index].enabled) continue;
      out.clear();
      write_sense_body(out, st(), gp(), c.index, c.extras);
      send(c, out);
      if ((c.side == Side::Left && sp().fullstate_l) || (c.side == Side::Right && sp().fullstate_r)) {
        out.clear();
        write_fullstate(out, st(), gp(), c.index);
        send(c, out);
      }
    }
    deliver_hear();
    for (auto& lc : clients) {
      Client& c = *lc;
      if (!c.alive || c.kind != ClientKind::Player || !st().players[c.index].enabled) continue;
      ++c.see_counter;
      if (c.see_counter < see_period_cycles(st().players[c.index].view_width)) continue;
      c.see_counter = 0;
      out.clear();
      write_see(out, st(), gp(), c.index, c.extras, names_for(c.side), sim_rng());
      send(c, out);
    }
    for (auto& lc : clients) {
      Client& c = *lc;
      if (!c.alive || c.kind == ClientKind::Player || !c.eye) continue;
      out.clear();
      write_global_view(out, "see_global", st(), gp(),
                        c.kind == ClientKind::Coach ? names_for(c.side) : TeamNames{team_name[0], team_name[1]}, false);
      send(c, out);
    }
  }

  // ---- game flow -----------------------------------------------------------------------------
  void do_kick_off() {
    const PlayMode before = st().play_mode;
    sim.kick_off();
    if (st().play_mode == before && before == PlayMode::BeforeKickOff) {
      // Adapter for a core without a referee yet: the kick-off itself.
      sim.mutable_state().play_mode = kick_off_side_next == Side::Left ? PlayMode::KickOff_l : PlayMode::KickOff_r;
      out.clear();
      for (auto& c : clients) {
        if (!c->alive || c->kind == ClientKind::Trainer) continue;
        send_text(*c, kick_off_side_next == Side::Left ? "(hear 0 referee kick_off_l)" : "(hear 0 referee kick_off_r)");
      }
      console(kick_off_side_next == Side::Left ? "Kick_off_left" : "Kick_off_right");
    }
    kick_off_side_next = opposite(kick_off_side_next);
    kicked_off = true;
    flush_referee();
    broadcast_type_changes();
  }

  void auto_mode_tick() {
    if (!sp().auto_mode) return;
    if (st().play_mode == PlayMode::BeforeKickOff) {
      ++wait_steps;
      const bool full = connected_players() >= 2 * kTeamSize;
      if (!kicked_off) {
        if ((full && wait_steps >= sp().kick_off_wait) || wait_steps >= sp().connect_wait) { do_kick_off(); wait_steps = 0; }
      } else if (wait_steps >= sp().kick_off_wait) {
        do_kick_off();
        wait_steps = 0;
      }
    } else {
      wait_steps = 0;
    }
    if (st().play_mode == PlayMode::TimeOver) {
      if (++over_steps >= sp().game_over_wait) finish("game_over");
    }
  }

  void finish(std::string reason) {
    if (finished) return;
    finished = true;
    result.end_reason = std::move(reason);
  }

  void track_play_on() {
    if (st().play_mode != last_mode) {
      if (st().play_mode == PlayMode::PlayOn) play_on_since = st().time;
      last_mode = st().play_mode;
    }
  }

  void step_and_send() {
    sim.step();
    track_play_on();
    for (auto& cap : hear_cap)
      for (int& v : cap) v = std::min(sp().hear_max, v + sp().hear_inc);
    flush_referee();
    auto_mode_tick();
    broadcast_type_changes();
    ++result.steps;
    for (int i = 0; i < kPlayerSlots; ++i) {
      const Client* c = slot_client[i];
      log_extras[i] = c ? LogPlayerExtras{c->extras.attention_side, c->extras.attention_unum, c->extras.attention_count}
                        : LogPlayerExtras{};
    }
    game_log.write_step(st(), gp(), team_name[0], team_name[1], log_extras.data());
    send_sensors();
    if (cfg.max_cycles >= 0 && result.steps >= cfg.max_cycles) finish("max_cycles");
  }

  int ms_until(Clock::time_point tp) const {
    const auto d = std::chrono::duration_cast<std::chrono::milliseconds>(tp - Clock::now()).count();
    return d < 0 ? 0 : static_cast<int>(d) + 1;
  }

  bool anyone_waiting() const {
    for (const auto& c : clients)
      if (c->alive && c->waiting_done) return true;
    return false;
  }

  void run_synch() {
    int missed_in_row = 0;
    while (!finished && !stop.load()) {
      step_and_send();
      if (finished) break;
      const auto cycle_start = Clock::now();
      for (auto& c : clients) {
        if (!c->alive) continue;
        const bool waited = c->kind == ClientKind::Player ? st().players[c->index].enabled : c->eye;
        if (!waited) continue;
        c->waiting_done = true;
        send_text(*c, "(think)");
      }
      const auto deadline = cycle_start + std::chrono::milliseconds(kSynchTimeoutMs);
      const auto min_end = cycle_start + std::chrono::milliseconds(
          (st().time == 0 && st().play_mode == PlayMode::BeforeKickOff) ? 50 : 0);
      while (!stop.load()) {
        const bool waiting = anyone_waiting();
        const auto now = Clock::now();
        if (!waiting && now >= min_end) break;
        if (waiting && now >= deadline) break;
        poll_once(ms_until(waiting ? deadline : min_end));
        if (!anyone_waiting() && Clock::now() >= min_end) { poll_once(0); break; }
      }
      if (anyone_waiting()) {
        ++result.missed_cycles;
        console("Someone missed a cycle at " + std::to_string(st().time));
        for (auto& c : clients) c->waiting_done = false;
        if (++missed_in_row >= kMaxMissedInRow) finish("too_many_timeouts");
      } else {
        missed_in_row = 0;
      }
    }
  }

  void run_normal() {
    const auto step = std::chrono::milliseconds(std::max(1, sp().simulator_step * std::max(1, sp().slow_down_factor)));
    auto next = Clock::now() + step;
    while (!finished && !stop.load()) {
      poll_once(ms_until(next) > 10 ? 10 : ms_until(next));
      if (Clock::now() >= next) {
        step_and_send();
        next += step;
      }
    }
  }

  void run() {
    if (sp().synch_mode) run_synch();
    else run_normal();
    outbox.flush();
    if (!finished) finish(stop.load() ? "stopped" : "game_over");
    result.team_l = team_name[0];
    result.team_r = team_name[1];
    result.score_l = st().score[0];
    result.score_r = st().score[1];
    result.time = st().time;
    game_log.close();
    if (!log_path.empty() && cfg.game_log_file.empty() && !sp().game_log_fixed) rename_log();
    for (pid_t pid : started) waitpid(pid, nullptr, WNOHANG);  // reap those already done
    console("Game Over. Exiting...");
    console("Score: " + std::to_string(result.score_l) + " - " + std::to_string(result.score_r));
  }

  void rename_log() {
    std::string dir = log_path.substr(0, log_path.rfind('/') + 1);
    std::string name;
    if (sp().game_log_dated) {
      char date[64];
      const std::time_t now = std::time(nullptr);
      std::tm tm{};
      localtime_r(&now, &tm);
      std::strftime(date, sizeof date, sp().log_date_format.c_str(), &tm);
      name += date;
    }
    auto team = [](const std::string& s) { return s.empty() ? std::string("null") : s; };
    name += team(team_name[0]) + "_" + std::to_string(st().score[0]) + "-vs-" + team(team_name[1]) + "_" +
            std::to_string(st().score[1]) + ".rcg";
    std::rename(log_path.c_str(), (dir + name).c_str());
    log_path = dir + name;
  }

  ServerConfig cfg;
  std::atomic<bool>& stop;
  std::uint64_t seed;
  Simulator sim;
  asio::io_context io;
  udp::socket player_sock, trainer_sock, coach_sock;
  std::vector<std::unique_ptr<Client>> clients;
  struct EpollFd {
    int fd = ::epoll_create1(EPOLL_CLOEXEC);
    ~EpollFd() { if (fd >= 0) ::close(fd); }
  } epoll;
  std::array<epoll_event, 64> events{};
  DatagramOutbox outbox;
  DatagramReader reader{16, kMaxDatagram};
  std::vector<char> zbuf, unzbuf;   // compression buffers, grown once
  TextBuffer out;
  ParsedDatagram parsed;

  std::string team_name[2];
  int next_unum[2] = {1, 1};
  bool coach_connected[2] = {false, false};
  bool coach_gone[2] = {false, false};
  bool trainer_connected = false;
  int subs_used[2] = {0, 0};
  std::array<int, kPlayerSlots> slot_version{};
  std::array<Client*, kPlayerSlots> slot_client{};
  std::array<int, kPlayerSlots> last_type{};
  std::array<std::array<int, 2>, kPlayerSlots> hear_cap{};
  std::array<LogPlayerExtras, kPlayerSlots> log_extras{};

  std::vector<PendingSay> says;
  std::vector<std::string> trainer_says;
  struct CoachMsg { int team; int deliver_at; int version; std::string text; };  // deliver_at: step count
  int freeform_count[2] = {0, 0};
  int play_on_since = 0;
  PlayMode last_mode = PlayMode::BeforeKickOff;
  std::vector<CoachMsg> coach_msgs;
  std::vector<int> order;

  GameLog game_log;
  std::string log_path;
  std::vector<pid_t> started;
  Side kick_off_side_next = Side::Left;
  bool kicked_off = false;
  int wait_steps = 0;
  int over_steps = 0;
  bool finished = false;
  MatchResult result;
};

Server::Server(ServerConfig config) : impl_(std::make_unique<Impl>(std::move(config), stop_)) {}
Server::~Server() = default;

bool Server::open(std::string& error) { return impl_->open(error); }
std::uint16_t Server::player_port() const { return impl_->player_sock.local_endpoint().port(); }
std::uint16_t Server::trainer_port() const { return impl_->trainer_sock.local_endpoint().port(); }
std::uint16_t Server::coach_port() const { return impl_->coach_sock.local_endpoint().port(); }
void Server::run() { impl_->run(); }
const MatchResult& Server::result() const { return impl_->result; }
const Simulator& Server::simulator() const { return impl_->sim; }

std::string Server::result_json() const {
  const MatchResult& r = impl_->result;
  std::string j = "{\n";
  j += "  \"teams\": {\"left\": \"" + json_escape(r.team_l) + "\", \"right\": \"" + json_escape(r.team_r) + "\"},\n";
  j += "  \"score\": {\"left\": " + std::to_string(r.score_l) + ", \"right\": " + std::to_string(r.score_r) + "},\n";
  j += "  \"cycles\": " + std::to_string(r.time) + ",\n";
  j += "  \"steps\": " + std::to_string(r.steps) + ",\n";
  j += "  \"missed_cycles\": " + std::to_string(r.missed_cycles) + ",\n";
  j += "  \"end_reason\": \"" + json_escape(r.end_reason) + "\",\n";
  j += "  \"disconnects\": [";
  for (std::size_t i = 0; i < r.disconnects.size(); ++i) {
    const auto& d = r.disconnects[i];
    j += i ? ", " : "";
    j += "{\"side\": \"" + std::string(1, side_char(d.side)) + "\", \"unum\": " + std::to_string(d.unum) +
         ", \"time\": " + std::to_string(d.time) + ", \"reason\": \"" + json_escape(d.reason) +
         "\", \"during_game\": " + (d.during_game ? "true" : "false") + "}";
  }
  j += "]\n}\n";
  return j;
}

bool Server::write_result(const std::string& path, std::string& error) const {
  std::ofstream f(path);
  if (!f) { error = "cannot write result file '" + path + "'"; return false; }
  f << result_json();
  return static_cast<bool>(f);
}

}  // namespace fullback::sim::server

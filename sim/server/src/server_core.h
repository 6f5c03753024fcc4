#pragma once
// What every part of the server shares: the configuration, the simulator, the sockets, the
// teams and slots, the substitution bookkeeping, hearing, the game log and the result, plus the
// few messages more than one client handler sends (parameters, type changes, referee calls).
#include <array>
#include <atomic>
#include <cstdint>
#include <string>
#include <string_view>

#include <fullback/sim/server/game_log.h>
#include <fullback/sim/server/sensors.h>
#include <fullback/sim/server/server.h>
#include <fullback/sim/server/server_config.h>
#include <fullback/sim/server/text_buffer.h>
#include <fullback/sim/simulator.h>

#include "client.h"
#include "hearing.h"
#include "process_launcher.h"
#include "transport.h"

namespace fullback::sim::server {

class ServerCore {
 public:
  ServerCore(ServerConfig config, std::atomic<bool>& stop_flag);

  const GameParams& params() const { return sim.params(); }
  const ServerParams& server_params() const { return sim.params().server; }
  const MatchState& state() const { return sim.state(); }
  /// The player::random_seed the types were drawn with, as player_param announces it.
  int seed_used() const;

  void console(const std::string& line) const;
  void send(Client& c, TextBuffer& b) { transport.send(c, b); }
  void send_text(Client& c, std::string_view text);
  /// (compression N): the reply goes out uncompressed, then both directions compress.
  void enable_compression(Client& c, int level);

  /// Team 0 (left) / 1 (right) of a registered name, or -1.
  int team_index(std::string_view name) const;
  static int team_of(Side s) { return s == Side::Right ? 1 : 0; }
  static Side side_of_team(int team) { return team == 1 ? Side::Right : Side::Left; }
  const std::string& team_name_of(Side s) const { return team_name[team_of(s)]; }
  /// Team names as a player or coach of `observer` sees them (fixed names replace the real ones).
  TeamNames names_for(Side observer) const;
  TeamNames real_names() const { return TeamNames{team_name[0], team_name[1]}; }
  int connected_players() const;

  /// server_param, player_param and every player_type, in the client's version.
  void send_params(Client& c);
  /// (change_player_type ...) for every player whose type is not 0 (at connection).
  void send_changed_types(Client& c);
  /// Announces type changes since the last call to every client.
  void broadcast_type_changes();
  /// Sends the simulator's referee messages to every client and the game log.
  void flush_referee();
  /// The kick-off (trainer's start or auto mode); the first one also counts the types on the
  /// field as used for the substitution rules.
  void do_kick_off();
  void finish(std::string reason);

  ServerConfig cfg;
  std::atomic<bool>& stop;
  std::uint64_t seed;
  Simulator sim;
  Transport transport;
  TextBuffer out;  ///< the message being composed; every writer clears it first
  Hearing hearing;
  ProcessLauncher launcher;
  GameLog game_log;
  std::string log_path;
  MatchResult result;
  bool finished = false;

  std::string team_name[2];
  int next_unum[2] = {1, 1};
  bool coach_connected[2] = {false, false};
  bool coach_gone[2] = {false, false};
  bool trainer_connected = false;
  int subs_used[2] = {0, 0};
  std::array<std::array<int, kMaxPlayerTypes>, 2> type_uses{};  ///< per team, from the first kick-off on
  std::array<int, kPlayerSlots> slot_version{};
  std::array<Client*, kPlayerSlots> slot_client{};
  std::array<int, kPlayerSlots> last_type{};  ///< the type last announced per slot
  Side kick_off_side_next = Side::Left;
  bool kicked_off = false;
  int play_on_since = 0;  ///< time play_on began (the coaches' freeform window)
};

}  // namespace fullback::sim::server

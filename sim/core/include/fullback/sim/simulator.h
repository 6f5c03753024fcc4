#pragma once
// The in-process simulator: rcssserver 19 physics and referee, stepped from
// C++ without sockets. Copying a Simulator forks the match (state, random engine, parameters
// shared read-only), so a test can ask "what happens if ..." on a copy.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <fullback/sdk/commands.h>
#include <fullback/sdk/world_state.h>
#include <fullback/sim/match_state.h>
#include <fullback/sim/rng.h>
#include <fullback/sim/sim_event.h>

namespace fullback::sim {

struct SimulatorOptions {
  std::uint64_t seed = 1;
  /// false: no automatic referee (rcssserver's server::coach=true without coach_w_referee).
  bool referee = true;
};

class Simulator {
 public:
  /// params.types[0..type_count) must hold the player types; use generate_player_types() or the
  /// types the real server sent. type_count 0 or 1 → only the default type.
  explicit Simulator(GameParams params, SimulatorOptions options = {});

  const MatchState& state() const { return state_; }
  /// Direct access for tests and trainers; keep the invariants (enabled players, indices).
  MatchState& mutable_state() { return state_; }
  const GameParams& params() const { return *params_; }
  const SimulatorOptions& options() const { return options_; }
  Rng& rng() { return rng_; }

  // ---- connection ----------------------------------------------------------------------
  /// Enables the slot (side, unum) at the server's parking position with fresh stamina.
  /// false if the slot is taken, the unum is out of 1..11 or a second goalie is requested.
  bool add_player(Side side, int unum, bool goalie = false);
  void remove_player(Side side, int unum);

  // ---- player commands (immediate semantics, docs/protocol.md §7.3) -------------------------
  /// Applies a whole cycle's commands of one player in the server's order.
  CommandResult apply(Side side, int unum, const CommandSet& commands);
  CommandResult apply_body(Side side, int unum, const BodyCommand& command);
  CommandResult turn_neck(Side side, int unum, const TurnNeck& command);
  CommandResult change_view(Side side, int unum, const ChangeView& command);
  CommandResult change_focus(Side side, int unum, const ChangeFocus& command);
  CommandResult point_to(Side side, int unum, const ArmCommand& command);
  /// Counts a say (the audio itself is the server's business).
  CommandResult count_say(Side side, int unum);

  // ---- simulation ----------------------------------------------------------------------
  /// One server step (docs/physics.md §2).
  void step();
  /// Referee messages since the last clear_messages() (the server sends and clears them).
  std::span<const RefereeMessage> messages() const { return messages_; }
  void clear_messages() { messages_.clear(); }

  // ---- trainer (docs/protocol.md §12) -------------------------------------------------------
  /// (start): kick-off for the side whose turn it is.
  void kick_off();
  void change_mode(PlayMode mode);
  void move_ball(Vec2 pos, Vec2 vel = {});
  void move_player(Side side, int unum, Vec2 pos, std::optional<double> body = std::nullopt,
                   std::optional<Vec2> vel = std::nullopt);
  void recover();
  bool change_player_type(Side side, int unum, int type);

 private:
  std::shared_ptr<const GameParams> params_;
  SimulatorOptions options_;
  MatchState state_;
  Rng rng_;
  std::vector<RefereeMessage> messages_;
};

/// Heterogeneous types drawn as rcssserver 19 does (docs/physics.md §14.1), type 0 = defaults.
/// seed: player::random_seed if >= 0, otherwise fallback_seed.
void generate_player_types(GameParams& params, std::uint64_t fallback_seed);

}  // namespace fullback::sim

#pragma once
// Replays a recorded rcssserver scenario (tests/data/physics/*.jsonl) on the Simulator and
// measures how far the simulated states are from the recorded ones.
#include <functional>
#include <string>
#include <vector>

#include <fullback/sim/simulator.h>

#include "json_reader.h"

namespace fullback::sim::test {

struct ReplayErrors {
  double pos = 0;        ///< metres, ball and players
  double vel = 0;
  double angle = 0;      ///< degrees, body and neck
  double stamina = 0;    ///< stamina, also effort/recovery/capacity (absolute)
  int records = 0;       ///< records compared
  int mode_mismatches = 0;
  int score_mismatches = 0;
  int time_mismatches = 0;
  int message_mismatches = 0;
  int count_mismatches = 0;   ///< main player's command counters
  int flag_mismatches = 0;    ///< k / t flags
  int sense_body_checked = 0;
  int sense_body_mismatches = 0;  ///< (collision ...) and (tackle (expires) (count)) of every player
  std::vector<std::string> failures;  ///< first few human-readable mismatches
};

struct ReplayTolerance {
  double pos = 1e-3;
  double vel = 1e-3;
  double angle = 0.1;
  double stamina = 1e-3;   ///< plus 5e-6 relative: the fullstate prints 6 significant digits
};

/// Replays one fixture; throws std::runtime_error for unreadable input. `tweak` may change the
/// parameters read from the header (used to check that wrong physics is detected).
ReplayErrors replay_fixture(const std::string& path, const ReplayTolerance& tol = {},
                            const std::function<void(GameParams&)>& tweak = {});

/// The simulator parameters of a fixture header (server_options, player_type_0).
GameParams params_from_header(const Json& header);

/// Applies one player datagram such as "(turn 60)(turn_neck -30)" in order.
void apply_player_datagram(Simulator& sim, Side side, int unum, const std::string& datagram);
/// Applies one trainer command such as "(move (ball) 0 -30 0 0 0)".
void apply_trainer_command(Simulator& sim, const std::string& command, const std::string& left_team,
                           const std::string& right_team);

}  // namespace fullback::sim::test

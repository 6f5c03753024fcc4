#pragma once
// Compares a noisy WorldState with the fullstate truth of the same cycle and writes one CSV
// row per compared object. Columns:
//   time,kind,id,seen,ident,true_dist,pos_count,vel_count,pos_err,vel_err,body_err,play_on
// kind: self | ball | player. id: l7 / r3 for players. seen: 1 when a see arrived this cycle.
// ident: 1 when the WM player was matched by side and number, 0 when matched by distance.
// true_dist: true distance from self. Errors are metres, metres/cycle and degrees; -1 when
// the world model has no estimate (players it never identified or matched). play_on: 1 when the
// truth's play mode is play_on (the ball moves freely), so a summary can leave out set plays.
// Players the WM knows only without a number are matched to the nearest unclaimed true player
// of a compatible side (within 5 m).
#include <array>
#include <ostream>

#include <fullback/sdk/world_state.h>

namespace fullback::world {

struct AccuracyRow {
  int time = 0;
  enum class Kind : unsigned char { Self, Ball, Player } kind = Kind::Self;
  Side side = Side::Neutral;
  int unum = 0;
  bool seen = false;
  bool identified = false;
  double true_dist = 0;
  int pos_count = 0, vel_count = 0;
  double pos_err = -1, vel_err = -1, body_err = -1;
  bool play_on = true;
};

/// Computes the rows of one cycle into `out` (capacity 2 + kMaxPlayers); returns the count.
int compare_world_states(const WorldState& wm, const WorldState& truth, bool seen,
                         std::array<AccuracyRow, 2 + kMaxPlayers + 1>& out);

class AccuracyRecorder {
 public:
  explicit AccuracyRecorder(std::ostream& csv);   ///< writes the header line
  void record(const WorldState& wm, const WorldState& truth, bool seen);
  static void write_row(std::ostream& os, const AccuracyRow& r);

 private:
  std::ostream* os_;
  std::array<AccuracyRow, 2 + kMaxPlayers + 1> rows_{};
};

}  // namespace fullback::world

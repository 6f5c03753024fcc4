#pragma once
// Same-cycle kick contests in a game log: in synch mode the side whose commands reach the server
// first may win a simultaneous kick, so an arm that thinks longer can lose duels for that reason.
//
//   contest   between two consecutive shows A -> B while the play mode lets players kick, a player
//             of each side kicked (kick counter up) with the ball in A within that player's
//             kickable area (+ kick_tolerance).
//   winner    the side that makes the next kick alone (no player of the other side kicking in the
//             same step) within decide_cycles and before the play mode changes: who has the ball
//             after the duel. Otherwise the contest is undecided.
#include <array>
#include <string>
#include <string_view>

#include <fullback/match/rcg_reader.h>

namespace fullback::experiment {

struct KickContestOptions {
  double kick_tolerance = 0.05;  ///< metres beyond the kickable area (log positions are rounded)
  int decide_cycles = 30;
};

struct KickContestStats {
  int contests = 0;
  std::array<int, 2> won{};  ///< [0] left, [1] right
  int undecided() const { return contests - won[0] - won[1]; }
};

class KickContestCounter : public match::RcgHandler {
 public:
  explicit KickContestCounter(KickContestOptions o = {}) : opt_(o) {}
  void on_server_param(const match::RcgParams& params) override { params_ = params; }
  void on_player_type(int id, const match::RcgPlayerType& type) override;
  void on_playmode(int time, std::string_view mode) override;
  void on_show(const match::RcgShow& show) override;
  /// Call at the end of the log: an open contest stays undecided.
  const KickContestStats& stats() const { return stats_; }

 private:
  double kickable_area(int type) const;

  KickContestOptions opt_;
  match::RcgParams params_;
  static constexpr int kMaxTypes = 64;
  std::array<match::RcgPlayerType, kMaxTypes> types_{};
  bool have_types_ = false;
  bool playable_ = false;
  bool have_prev_ = false;
  match::RcgShow prev_;
  bool prev_playable_ = false;
  bool open_ = false;      ///< a contest waits for its winner
  int open_time_ = 0;
  KickContestStats stats_;
};

/// Reads a .rcg and counts its contests; ok false when the file is not a readable game log.
struct KickContestReport {
  bool ok = false;
  std::string error;
  KickContestStats stats;
};
KickContestReport count_kick_contests(const std::string& path, const KickContestOptions& o = {});
KickContestReport count_kick_contests_text(std::string_view text, const KickContestOptions& o = {});

}  // namespace fullback::experiment

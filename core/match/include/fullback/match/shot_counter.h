#pragma once
// Counts shots per side from a game log (.rcg), for fullback-match's reports. Neither server
// reports shots, so this is Fullback's own definition; numbers compare across teams and
// servers only under the same definition and options:
//
//   kick event   between two consecutive shows A -> B (B.time is A.time or A.time + 1) while the
//                play mode of A lets players kick (not before_kick_off, half_time, time_up,
//                time_over, goal_l/goal_r), a player's kick counter increases and the ball in A
//                is within that player's kickable area (player_size + ball_size +
//                kickable_margin of its heterogeneous type, + kick_tolerance). If no counter
//                increased but the ball's velocity differs from A's velocity times ball_decay by
//                more than velocity_jump (+ 2 ball_rand |v_A|, the server's ball noise), the
//                nearest player within kickable area + kick_tolerance is the kicker (tackles
//                from further away are not counted).
//   free path    from the ball position in A with the kick's velocity v1 = v_B / ball_decay; the
//                ball then moves v1 (1 - decay^n) / (1 - decay) after n cycles if nothing touches
//                it (ball_decay from server_param, default 0.94).
//   shot         a kick event whose free path crosses the opponent's goal line (x = +-52.5)
//                within max_flight_cycles, with |y| at the crossing <= goal_width/2 + goal_margin
//                (goal_width from server_param, default 14.02; margin default 1 m). Attributed to
//                the kicker's side. A shot kick by the same player within repeat_window_cycles of its
//                previous kick, with no kick by the other side and no play-mode change in
//                between, is the same shot (a two-step kick, a dribble into goal), not a new one.
//   on target    a shot whose crossing is within |y| <= goal_width/2.
//   goal         a shot that is its side's last kick event before the play mode turns
//                goal_<its side>, with no later kick by the other side alone (both sides kicking
//                in the same cycle is common in a tackle-free duel). A goal whose last kick by the
//                scoring side was not counted as a shot (e.g. a deflection) is added as a shot on
//                target. Own goals count for no one.
#include <array>
#include <string>

#include <fullback/match/rcg_reader.h>

namespace fullback::match {

struct ShotOptions {
  double goal_margin = 1.0;       ///< metres beyond each post that still count as a shot
  double kick_tolerance = 0.05;   ///< metres beyond the kickable area (log positions are rounded)
  double velocity_jump = 0.3;     ///< m/cycle, for kicks found without a kick counter
  int max_flight_cycles = 50;     ///< the free path must reach the goal line within this
  int repeat_window_cycles = 10;  ///< a shot kick this soon after the same player's shot is that shot
};

struct SideShots {
  int shots = 0;
  int on_target = 0;
  int goals = 0;  ///< goals scored from counted shots
};

struct ShotStats {
  std::array<SideShots, 2> side{};  ///< [0] left, [1] right
  int kicks = 0;                     ///< kick events found (both sides)
  const SideShots& left() const { return side[0]; }
  const SideShots& right() const { return side[1]; }
};

/// One counted shot, for a caller that wants to list them.
struct ShotEvent {
  int time = 0;               ///< show time of the kick (the ball leaves the foot in the next show)
  RcgSide side = RcgSide::Left;
  int unum = 0;
  double y_at_goal_line = 0;  ///< where the free path crosses the goal line
  bool on_target = false;
  bool from_goal = false;     ///< added when the goal was scored (the path did not predict it)
};

/// An RcgHandler that counts shots as defined above while a log streams through it.
class ShotCounter : public RcgHandler {
 public:
  explicit ShotCounter(ShotOptions options = {}) : opt_(options) {}

  void on_server_param(const RcgParams& params) override;
  void on_player_type(int id, const RcgPlayerType& type) override;
  void on_playmode(int time, std::string_view mode) override;
  void on_show(const RcgShow& show) override;

  const ShotStats& stats() const { return stats_; }

 protected:
  /// Called for each new shot (not for a repeated kick of the same shot).
  virtual void on_shot(const ShotEvent& /*shot*/) {}

 private:
  enum class Mode : unsigned char { Playable, Stopped, GoalLeft, GoalRight };

  double kickable_area(int type) const;
  void kick_event(int slot, const RcgShow& before, const RcgShow& after);

  ShotOptions opt_;
  RcgParams params_;
  static constexpr int kMaxTypes = 64;
  std::array<RcgPlayerType, kMaxTypes> types_{};
  ShotStats stats_;

  Mode mode_ = Mode::Stopped;  ///< the latest play-mode line
  long mode_serial_ = 0;       ///< +1 for each play-mode line
  bool have_prev_ = false;
  RcgShow prev_;
  Mode prev_mode_ = Mode::Stopped;
  long prev_serial_ = 0;

  /// Each side's latest kick event; cleared when the other side kicks alone or the play mode
  /// changes, so slot >= 0 means "this side touched the ball last".
  struct LastKick {
    int slot = -1;
    int time = 0;
    bool shot = false;       ///< that kick was (part of) a counted shot
    bool on_target = false;
  };
  std::array<LastKick, 2> last_{};
  bool pending_goal_ = false;   ///< a goal play mode came; credited at the next show
};

struct RcgShotReport {
  RcgReadResult read;
  ShotStats shots;
  std::string left_team, right_team;  ///< from the last (team ...) line ("" if none)
  int score_left = 0, score_right = 0;
  int last_time = 0;  ///< time of the last show: the match's length in cycles
};

/// Reads a .rcg file and counts its shots. read.ok is false (with read.error) when the file is
/// missing or not a text game log.
RcgShotReport count_shots(const std::string& path, const ShotOptions& options = {});
RcgShotReport count_shots_text(std::string_view text, const ShotOptions& options = {});

}  // namespace fullback::match

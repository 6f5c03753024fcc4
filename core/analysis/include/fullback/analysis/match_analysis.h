#pragma once
// What happened in one match, read from its game log (.rcg of fullback-sim or rcssserver): per
// side possession, passes and how they ended, interceptions, dribbles, shots with their
// positions, offside calls, goalie catches, stamina over time; and for every goal the attack
// that made it (how the ball was won, the last passes and dribbles, the shot) with where the
// conceding side's players stood. Built on the shot counter's kick events (shot_counter.h), so
// kicks and shots are the ones fullback-match counts.
//
// Positions are in the log's frame (the left side attacks +x) in the raw records and in each
// side's attacking frame (that side attacks +x) in the per-side numbers and shot lists.
#include <array>
#include <string>
#include <vector>

#include <fullback/match/rcg_reader.h>
#include <fullback/match/shot_counter.h>

namespace fullback::analysis {

using match::RcgSide;

struct Point {
  double x = 0, y = 0;
};

/// One shot in the shooter's attacking frame.
struct ShotRecord {
  int time = 0;
  int unum = 0;
  Point from;                ///< ball position at the kick
  double distance = 0;       ///< to the goal centre
  double y_at_goal_line = 0; ///< where its free path crosses the goal line (0 for a deflection)
  bool on_target = false;
  bool goal = false;
};

/// One step of the attack before a goal, in the scoring side's attacking frame.
struct AttackStep {
  enum class Kind { Pass, Dribble, Shot };
  Kind kind = Kind::Pass;
  int time = 0;   ///< cycle of its (first) kick
  int unum = 0;   ///< the kicker (the dribbler, the passer, the shooter)
  int to_unum = 0;  ///< pass receiver
  Point from, to; ///< ball at the first kick, ball where it was next kicked (the shot: its start)
  bool receiver_behind_line = false;  ///< pass: the receiver stood beyond the conceding side's last outfield player when it was kicked
};

/// How a goal was made. `won_by` says how the scoring side got the ball:
///   "interception" (a pass of the conceding side cut out), "tackle" (taken off a dribbler or a
///   loose touch), "restart:<play mode>" (its own set play), "kick_off".
/// `finish` labels the last action, first rule that fits:
///   "long_shot" (shot from more than 20 m), "through_ball" (the last pass reached a receiver
///   who was behind the conceding side's last outfield player when it was played), "dribble"
///   (the shooter carried the ball 8 m or more before the shot), "cross" (the last pass came
///   from |y| > 20 to |y| < 12), "set_piece" (won by a restart and at most one pass before the
///   shot), "combination" (anything else).
struct GoalRecord {
  int time = 0;
  RcgSide scorer_side = RcgSide::Left;
  int scorer = 0;
  std::string won_by;
  Point won_at;                   ///< where the scoring side first kicked the ball in this attack (its frame)
  int lost_by = 0;                ///< the conceding player whose touch came before the attack (0: none, a restart)
  Point lost_at;                  ///< where he kicked it (scoring side's frame)
  int attack_cycles = 0;          ///< from that kick to the shot
  int passes = 0;                 ///< completed passes in the attack
  std::vector<AttackStep> steps;  ///< the last steps, at most 6, oldest first; the last is the shot
  std::string finish;
  // The conceding side at the shot (scoring side's frame: their goal at x = +52.5):
  Point goalie;                   ///< the conceding goalie (0,0 when not found)
  double goalie_off_line = 0;     ///< goalie's distance from the ball-goal centre segment
  int defenders_goal_side = 0;    ///< outfield players between the ball and their goal line (x > ball x)
  double nearest_defender = 0;    ///< to the shooter (metres; 0 when none)
  double last_line_x = 0;         ///< deepest outfield player's x at the last pass (or the shot)
};

/// Mean and minimum outfield stamina of one side over a span of cycles.
struct StaminaSample {
  int from_cycle = 0;
  double mean = 0;      ///< share of stamina_max
  double min = 0;       ///< lowest single player, share of stamina_max
  int tired = 0;        ///< players below 25% at the end of the span
};

struct SideStats {
  std::string team;
  int goals = 0;
  int play_on_cycles_in_possession = 0;  ///< play-on cycles after this side's kick (last touch)
  double possession = 0;                 ///< share of the play-on cycles with a last touch
  int control_cycles = 0;                ///< play-on cycles with the ball in this side's kickable reach (nearest player)
  int longest_control = 0;               ///< longest run of such cycles by one player (a holder the other side leaves alone)
  int kicks = 0;
  int passes = 0;              ///< attempts: completed + intercepted + out
  int passes_completed = 0;
  int passes_intercepted = 0;  ///< cut out by the other side
  int passes_out = 0;          ///< ended in a restart of the other side
  double pass_success = 0;     ///< completed / passes (0 with no pass)
  int interceptions = 0;       ///< the other side's passes this side cut out
  int tackles_won = 0;         ///< the ball taken off the other side's dribbles or loose touches
  int dribbles = 0;            ///< runs of two or more touches by one player
  double dribble_metres = 0;
  int shots = 0, shots_on_target = 0;
  std::vector<ShotRecord> shot_list;
  int offsides = 0;            ///< offside calls against this side
  int fouls = 0;               ///< free kicks given away: foul_*, back_pass_*, free_kick_fault_*, catch_fault_*, illegal_defense_*
  int goalie_catches = 0;
  std::array<int, 3> ball_in_third{};  ///< play-on cycles with the ball in its own, middle, attacking third
  std::vector<StaminaSample> stamina;
};

struct MatchAnalysis {
  bool ok = false;
  std::string error;          ///< why not, naming the file
  std::string file;
  int cycles = 0;             ///< time of the last show
  int play_on_cycles = 0;
  std::array<SideStats, 2> side{};  ///< [0] left, [1] right
  std::vector<GoalRecord> goals;    ///< both sides, in time order (own goals leave `steps` empty)
};

struct AnalysisOptions {
  match::ShotOptions shots;
  int stamina_span_cycles = 500;  ///< width of a stamina sample
  double pass_speed = 1.2;        ///< m/cycle: a kick this fast that the other side takes next was a pass, slower a lost touch
};

MatchAnalysis analyse_rcg(const std::string& path, const AnalysisOptions& options = {});
MatchAnalysis analyse_rcg_text(std::string_view text, const AnalysisOptions& options = {});

}  // namespace fullback::analysis

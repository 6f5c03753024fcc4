#include <fullback/analysis/match_analysis.h>

#include <algorithm>
#include <cmath>
#include <string_view>

namespace fullback::analysis {

namespace {

using match::RcgPlayer;
using match::RcgShow;

constexpr double kGoalX = 52.5;
constexpr unsigned kGoalieState = 0x8;  // rcssserver's monitor state bit for the goalie
constexpr std::size_t kHistory = 256;   // touches kept for the goal records
constexpr int kMaxSteps = 6;

int side_index(int slot) { return slot < 11 ? 0 : 1; }
int unum_of(int slot) { return slot % 11 + 1; }

/// A position in the attacking frame of side `s` (0 left: as logged; 1 right: mirrored).
Point frame(int s, double x, double y) { return s == 0 ? Point{x, y} : Point{-x, -y}; }
double dist(Point a, Point b) { return std::hypot(a.x - b.x, a.y - b.y); }

bool ends_with(std::string_view s, std::string_view tail) {
  return s.size() >= tail.size() && s.substr(s.size() - tail.size()) == tail;
}
bool starts_with(std::string_view s, std::string_view head) { return s.substr(0, head.size()) == head; }

/// -1 for a mode of no side, else the side its `_l`/`_r` names.
int mode_side(std::string_view mode) {
  if (ends_with(mode, "_l")) return 0;
  if (ends_with(mode, "_r")) return 1;
  return -1;
}

/// Distance from p to the segment a-b.
double segment_distance(Point p, Point a, Point b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return dist(p, {a.x + t * dx, a.y + t * dy});
}

/// One kick event with the field as it was when the ball left the foot.
struct Touch {
  int time = 0;
  int slot = 0;
  Point ball;                 ///< log frame
  double speed = 0;           ///< ball speed after the kick (m/cycle)
  std::string mode;           ///< the play mode it was kicked in ("play_on" for open play)
  bool first_after_stop = false;
  std::array<Point, RcgShow::kSlots> players{};  ///< log frame
  std::array<bool, RcgShow::kSlots> present{};
  std::array<int, 2> goalie{-1, -1};
};

class Analyser final : public match::ShotCounter {
 public:
  Analyser(const AnalysisOptions& o, MatchAnalysis& out) : ShotCounter(o.shots), opt_(o), out_(out) {}

  void on_server_param(const match::RcgParams& p) override {
    ShotCounter::on_server_param(p);
    stamina_max_ = p.stamina_max > 0 ? p.stamina_max : 8000;
  }

  void on_team(int, std::string_view left, std::string_view right, int score_l, int score_r) override {
    out_.side[0].team.assign(left);
    out_.side[1].team.assign(right);
    out_.side[0].goals = score_l;
    out_.side[1].goals = score_r;
  }

  void on_playmode(int time, std::string_view mode) override {
    ShotCounter::on_playmode(time, mode);
    const int s = mode_side(mode);
    if (starts_with(mode, "offside_") && s >= 0) ++out_.side[s].offsides;
    // rcssserver shows a catch as goalie_catch_ball_<side>, fullback-sim goes from play on
    // straight to the catcher's free kick (every other free kick follows its foul's mode).
    if (s >= 0 && (starts_with(mode, "goalie_catch_ball_") || (starts_with(mode, "free_kick_l") && mode_ == "play_on") ||
                   (starts_with(mode, "free_kick_r") && mode_ == "play_on")))
      ++out_.side[s].goalie_catches;
    if (s >= 0 && (starts_with(mode, "foul_") || starts_with(mode, "back_pass_") || starts_with(mode, "free_kick_fault_") ||
                   starts_with(mode, "catch_fault_") || starts_with(mode, "illegal_defense_")))
      ++out_.side[s].fouls;
    if ((mode == "goal_l" || mode == "goal_r") && !(prev_goal_mode_ == mode && time == prev_goal_time_)) {
      record_goal(time, mode == "goal_l" ? 0 : 1);
      prev_goal_mode_.assign(mode);
      prev_goal_time_ = time;
    }
    if (mode != "play_on") {
      // Out of play: a kick of the other side that ran out was a pass that failed.
      const bool out_of_bounds = starts_with(mode, "kick_in_") || starts_with(mode, "corner_kick_") ||
                                 starts_with(mode, "goal_kick_");
      if (have_last_ && out_of_bounds && s >= 0 && side_index(last().slot) != s && last().speed >= opt_.pass_speed) {
        SideStats& loser = out_.side[side_index(last().slot)];
        ++loser.passes;
        ++loser.passes_out;
      }
      close_run();
      have_last_ = false;
      stopped_ = true;
      control_slot_ = -1;
    }
    mode_.assign(mode);
  }

  void on_show(const RcgShow& show) override {
    ShotCounter::on_show(show);  // kick events and shots of this step, in order
    out_.cycles = show.time;
    if (mode_ == "play_on") {
      ++out_.play_on_cycles;
      if (have_last_) ++out_.side[side_index(last().slot)].play_on_cycles_in_possession;
      count_control(show);
      for (int s = 0; s < 2; ++s) {
        const double x = frame(s, show.ball_x, show.ball_y).x;
        ++out_.side[s].ball_in_third[x < -17.5 ? 0 : x < 17.5 ? 1 : 2];
      }
    }
    sample_stamina(show);
    show_mode_ = mode_;
  }

  void finish() {
    close_run();
    flush_stamina();
    for (SideStats& s : out_.side) {
      s.pass_success = s.passes > 0 ? static_cast<double>(s.passes_completed) / s.passes : 0.0;
      s.possession = out_.play_on_cycles > 0 ? static_cast<double>(s.play_on_cycles_in_possession) / out_.play_on_cycles : 0;
    }
    const auto& st = stats();
    for (int s = 0; s < 2; ++s) {
      out_.side[s].shots = st.side[s].shots;
      out_.side[s].shots_on_target = st.side[s].on_target;
    }
  }

 protected:
  void on_kick(int slot, const RcgShow& before, const RcgShow& after) override {
    Touch t;
    t.time = before.time;
    t.slot = slot;
    t.ball = {before.ball_x, before.ball_y};
    t.speed = std::hypot(after.ball_vx, after.ball_vy);
    t.mode = show_mode_;
    t.first_after_stop = stopped_;
    stopped_ = false;
    for (int i = 0; i < RcgShow::kSlots; ++i) {
      const RcgPlayer& p = before.players[i];
      t.present[i] = p.present && p.state != 0;
      t.players[i] = {p.x, p.y};
      if (t.present[i] && (p.state & kGoalieState)) t.goalie[side_index(i)] = i;
    }
    for (int s = 0; s < 2; ++s)
      if (t.goalie[s] < 0 && t.present[s * 11]) t.goalie[s] = s * 11;  // no goalie bit: number 1
    ++out_.side[side_index(slot)].kicks;

    if (have_last_) {
      const Touch& p = last();
      if (p.slot == slot) {
        run_metres_ += dist(p.ball, t.ball);
        ++run_touches_;
      } else {
        close_run();
        SideStats& ps = out_.side[side_index(p.slot)];
        if (side_index(p.slot) == side_index(slot)) {
          ++ps.passes;
          ++ps.passes_completed;
        } else if (p.time == t.time) {
          // Both sides kicked in the same cycle: a duel, neither a pass nor a loss.
        } else if (p.speed >= opt_.pass_speed) {
          ++ps.passes;
          ++ps.passes_intercepted;
          ++out_.side[side_index(slot)].interceptions;
        } else {
          ++out_.side[side_index(slot)].tackles_won;
        }
      }
    }
    if (!have_last_ || last().slot != slot) {
      run_slot_ = slot;
      run_touches_ = 1;
      run_metres_ = 0;
    }
    if (history_.size() >= kHistory) history_.erase(history_.begin(), history_.begin() + kHistory / 2);
    history_.push_back(std::move(t));
    have_last_ = true;
  }

  void on_shot(const match::ShotEvent& e) override {
    const int s = e.side == RcgSide::Left ? 0 : 1;
    const int slot = s * 11 + e.unum - 1;
    ShotRecord r;
    r.time = e.time;
    r.unum = e.unum;
    r.y_at_goal_line = s == 0 ? e.y_at_goal_line : -e.y_at_goal_line;
    r.on_target = e.on_target;
    r.goal = e.from_goal;
    for (auto it = history_.rbegin(); it != history_.rend(); ++it)
      if (it->slot == slot && it->time == e.time) {
        r.from = frame(s, it->ball.x, it->ball.y);
        break;
      }
    r.distance = dist(r.from, {kGoalX, 0});
    auto& list = out_.side[s].shot_list;
    list.push_back(r);
    if (e.from_goal) return;
    // A goal already recorded for this kick (its play mode came before the shot was credited).
    for (const GoalRecord& g : out_.goals)
      if (!g.steps.empty() && g.scorer_side == e.side && g.steps.back().time == e.time) list.back().goal = true;
  }

 private:
  const Touch& last() const { return history_.back(); }

  /// The player nearest the ball, if it is within his kickable reach: his side controls the ball.
  void count_control(const RcgShow& show) {
    int best = -1;
    double best_d = 0;
    for (int i = 0; i < RcgShow::kSlots; ++i) {
      const RcgPlayer& p = show.players[i];
      if (!p.present || p.state == 0) continue;
      const double d = std::hypot(p.x - show.ball_x, p.y - show.ball_y);
      if (best < 0 || d < best_d) best = i, best_d = d;
    }
    if (best < 0 || best_d > kickable_area(show.players[best].type)) {
      control_slot_ = -1;
      return;
    }
    SideStats& s = out_.side[side_index(best)];
    ++s.control_cycles;
    control_run_ = best == control_slot_ ? control_run_ + 1 : 1;
    control_slot_ = best;
    s.longest_control = std::max(s.longest_control, control_run_);
  }

  void close_run() {
    if (run_touches_ >= 2) {
      SideStats& s = out_.side[side_index(run_slot_)];
      ++s.dribbles;
      s.dribble_metres += run_metres_;
    }
    run_touches_ = 0;
    run_metres_ = 0;
  }

  void sample_stamina(const RcgShow& show) {
    const int span = std::max(1, opt_.stamina_span_cycles);
    const int bucket = show.time / span;
    if (bucket != stamina_bucket_) flush_stamina();
    stamina_bucket_ = bucket;
    for (int s = 0; s < 2; ++s) {
      int tired = 0;
      for (int i = s * 11; i < s * 11 + 11; ++i) {
        const RcgPlayer& p = show.players[i];
        if (!p.present || p.state == 0 || (p.state & kGoalieState) || p.stamina < 0) continue;
        const double share = p.stamina / stamina_max_;
        acc_[s].sum += share;
        ++acc_[s].n;
        acc_[s].min = acc_[s].n == 1 ? share : std::min(acc_[s].min, share);
        if (share < 0.25) ++tired;
      }
      acc_[s].tired = tired;
    }
  }

  void flush_stamina() {
    if (stamina_bucket_ < 0) return;
    for (int s = 0; s < 2; ++s) {
      if (acc_[s].n == 0) continue;
      out_.side[s].stamina.push_back(
          {stamina_bucket_ * std::max(1, opt_.stamina_span_cycles), acc_[s].sum / acc_[s].n, acc_[s].min, acc_[s].tired});
      acc_[s] = {};
    }
  }

  /// The scoring side's last uninterrupted run of touches (the attack) and the field at its shot.
  void record_goal(int time, int scorer) {
    GoalRecord g;
    g.time = time;
    g.scorer_side = scorer == 0 ? RcgSide::Left : RcgSide::Right;
    const Touch* lost = nullptr;
    const std::vector<std::size_t> attack = attack_touches(time, scorer, lost);
    if (attack.empty()) {
      g.won_by = "own_goal";
      g.finish = "own_goal";
      out_.goals.push_back(std::move(g));
      return;
    }
    const Touch& start = history_[attack.front()];
    const Touch& shot = history_[attack.back()];
    g.scorer = unum_of(shot.slot);
    describe_start(g, start, lost, scorer);
    g.attack_cycles = shot.time - start.time;
    const Touch* last_pass = nullptr;
    std::vector<AttackStep> steps = attack_steps(attack, scorer, last_pass, g.passes);
    describe_defence(g, shot, last_pass ? *last_pass : shot, scorer);
    g.finish = finish_label(g, steps, frame(scorer, shot.ball.x, shot.ball.y));
    g.steps = std::move(steps);
    // The shot counter may already have listed this kick as a shot: mark it.
    for (ShotRecord& r : out_.side[scorer].shot_list)
      if (r.time == shot.time && r.unum == g.scorer) r.goal = true;
    out_.goals.push_back(std::move(g));
  }

  /// The attack's touches in order, the scorer's last touch last; empty for an own goal. `lost`:
  /// the other side's touch before the attack, nullptr when the attack began at a stop.
  std::vector<std::size_t> attack_touches(int time, int scorer, const Touch*& lost) const {
    // The scorer's last touch (a defender's touch after it, in the same cycle or a deflection
    // soon after, does not make it an own goal).
    std::size_t end = history_.size();
    while (end > 0 && side_index(history_[end - 1].slot) != scorer && time - history_[end - 1].time <= 30) --end;
    if (end == 0 || side_index(history_[end - 1].slot) != scorer) return {};
    // Back to the other side's last touch of its own (one in the same cycle as ours is a duel,
    // not a loss) or a stop.
    std::vector<std::size_t> attack{end - 1};
    for (std::size_t k = end - 1; k > 0 && !history_[k].first_after_stop;) {
      --k;
      const Touch& t = history_[k];
      if (side_index(t.slot) == scorer) attack.push_back(k);
      else if (t.time != history_[attack.back()].time) {
        lost = &t;
        break;
      }
    }
    std::reverse(attack.begin(), attack.end());
    return attack;
  }

  /// How the scorer's side got the ball: a restart, an interception or tackle (and where, from
  /// whom), or a loose ball.
  void describe_start(GoalRecord& g, const Touch& start, const Touch* lost, int scorer) const {
    const bool won_in_play = lost && !start.first_after_stop;
    if (start.mode != "play_on") g.won_by = starts_with(start.mode, "kick_off") ? "kick_off" : "restart:" + start.mode;
    else if (won_in_play) g.won_by = lost->speed >= opt_.pass_speed ? "interception" : "tackle";
    else g.won_by = "loose_ball";
    if (won_in_play) {
      g.lost_by = unum_of(lost->slot);
      g.lost_at = frame(scorer, lost->ball.x, lost->ball.y);
    }
    g.won_at = frame(scorer, start.ball.x, start.ball.y);
  }

  /// The conceding side's last outfield player at touch `t`, in the scorer's frame.
  double deepest_defender_x(const Touch& t, int scorer) const {
    const int conceder = 1 - scorer;
    double x = -kGoalX;
    for (int i = conceder * 11; i < conceder * 11 + 11; ++i)
      if (t.present[i] && i != t.goalie[conceder]) x = std::max(x, frame(scorer, t.players[i].x, t.players[i].y).x);
    return x;
  }

  /// The attack as steps: runs of one player's touches are dribbles, a change of player a pass,
  /// the last touch the shot (the last kMaxSteps kept, all passes counted into `passes`).
  /// `last_pass`: the touch that played the last pass, if any.
  std::vector<AttackStep> attack_steps(const std::vector<std::size_t>& attack, int scorer, const Touch*& last_pass,
                                       int& passes) const {
    std::vector<AttackStep> steps;
    for (std::size_t i = 0; i < attack.size();) {
      std::size_t j = i;
      while (j + 1 < attack.size() && history_[attack[j + 1]].slot == history_[attack[i]].slot) ++j;
      const Touch& a = history_[attack[i]];
      const Touch& b = history_[attack[j]];
      const Point at = frame(scorer, b.ball.x, b.ball.y);
      if (j > i && dist(a.ball, b.ball) >= 1.0)
        steps.push_back({AttackStep::Kind::Dribble, a.time, unum_of(a.slot), 0, frame(scorer, a.ball.x, a.ball.y), at, false});
      if (j + 1 < attack.size()) {
        const Touch& next = history_[attack[j + 1]];
        const Point receiver = frame(scorer, b.players[next.slot].x, b.players[next.slot].y);
        steps.push_back({AttackStep::Kind::Pass, b.time, unum_of(b.slot), unum_of(next.slot), at,
                         frame(scorer, next.ball.x, next.ball.y), receiver.x > deepest_defender_x(b, scorer)});
        ++passes;
        last_pass = &b;
      } else {
        steps.push_back({AttackStep::Kind::Shot, b.time, unum_of(b.slot), 0, at, at, false});
      }
      i = j + 1;
    }
    if (steps.size() > static_cast<std::size_t>(kMaxSteps)) steps.erase(steps.begin(), steps.end() - kMaxSteps);
    return steps;
  }

  /// The conceding side at the shot: its goalie and how far off the ball-goal line, defenders
  /// goal-side of the ball, the nearest one, and its last line when the last pass was played.
  void describe_defence(GoalRecord& g, const Touch& shot, const Touch& line_at, int scorer) const {
    const int conceder = 1 - scorer;
    const Point ball = frame(scorer, shot.ball.x, shot.ball.y);
    const int gk = shot.goalie[conceder];
    if (gk >= 0) {
      g.goalie = frame(scorer, shot.players[gk].x, shot.players[gk].y);
      g.goalie_off_line = segment_distance(g.goalie, ball, {kGoalX, 0});
    }
    double nearest = -1;
    for (int k = conceder * 11; k < conceder * 11 + 11; ++k) {
      if (!shot.present[k] || k == gk) continue;
      const Point p = frame(scorer, shot.players[k].x, shot.players[k].y);
      if (p.x > ball.x) ++g.defenders_goal_side;
      const double d = dist(p, ball);
      if (nearest < 0 || d < nearest) nearest = d;
    }
    g.nearest_defender = std::max(0.0, nearest);
    g.last_line_x = deepest_defender_x(line_at, scorer);
  }

  /// The finish, by the first rule that fits.
  static std::string finish_label(const GoalRecord& g, const std::vector<AttackStep>& steps, Point ball) {
    const AttackStep* pass = nullptr;
    for (auto it = steps.rbegin(); it != steps.rend(); ++it)
      if (it->kind == AttackStep::Kind::Pass) { pass = &*it; break; }
    const AttackStep* before_shot = steps.size() >= 2 ? &steps[steps.size() - 2] : nullptr;
    if (dist(ball, {kGoalX, 0}) > 20) return "long_shot";
    if (pass && pass == before_shot && pass->receiver_behind_line) return "through_ball";
    if (before_shot && before_shot->kind == AttackStep::Kind::Dribble && dist(before_shot->from, before_shot->to) >= 8)
      return "dribble";
    if (pass && std::abs(pass->from.y) > 20 && std::abs(pass->to.y) < 12) return "cross";
    if (starts_with(g.won_by, "restart:") && g.passes <= 1) return "set_piece";
    return "combination";
  }

  struct StaminaAcc {
    double sum = 0, min = 0;
    int n = 0, tired = 0;
  };

  AnalysisOptions opt_;
  MatchAnalysis& out_;
  double stamina_max_ = 8000;
  std::string mode_ = "before_kick_off";
  std::string show_mode_ = "before_kick_off";
  std::string prev_goal_mode_;
  int prev_goal_time_ = -1;
  std::vector<Touch> history_;
  bool have_last_ = false;
  bool stopped_ = true;
  int run_slot_ = 0, run_touches_ = 0;
  double run_metres_ = 0;
  int stamina_bucket_ = -1;
  int control_slot_ = -1, control_run_ = 0;
  std::array<StaminaAcc, 2> acc_{};
};

MatchAnalysis finish(MatchAnalysis a, const match::RcgReadResult& read) {
  a.ok = read.ok;
  a.error = read.error;
  return a;
}

}  // namespace

MatchAnalysis analyse_rcg(const std::string& path, const AnalysisOptions& options) {
  MatchAnalysis a;
  a.file = path;
  Analyser h(options, a);
  const auto read = match::read_rcg(path, h);
  h.finish();
  return finish(std::move(a), read);
}

MatchAnalysis analyse_rcg_text(std::string_view text, const AnalysisOptions& options) {
  MatchAnalysis a;
  Analyser h(options, a);
  const auto read = match::read_rcg_text(text, h);
  h.finish();
  return finish(std::move(a), read);
}

}  // namespace fullback::analysis

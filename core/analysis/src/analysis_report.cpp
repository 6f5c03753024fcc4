#include <fullback/analysis/analysis_report.h>

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string_view>

#include <fullback/sdk/json_text.h>

namespace fullback::analysis {

namespace {

std::string fmt(const char* f, double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}
std::string f1(double v) { return fmt("%.1f", v); }
std::string f2(double v) { return fmt("%.2f", v); }
std::string pct(double v) { return fmt("%.0f%%", 100.0 * v); }
std::string pct_of(int a, int b) { return b > 0 ? pct(static_cast<double>(a) / b) : "n/a"; }
std::string per(double v, int n) { return n > 0 ? f2(v / n) : "n/a"; }
std::string pt(Point p) { return "(" + f1(p.x) + ", " + f1(p.y) + ")"; }

std::string jpt(Point p) { return "[" + fmt("%.2f", p.x) + ", " + fmt("%.2f", p.y) + "]"; }

const char* kind_name(AttackStep::Kind k) {
  switch (k) {
    case AttackStep::Kind::Pass: return "pass";
    case AttackStep::Kind::Dribble: return "dribble";
    case AttackStep::Kind::Shot: return "shot";
  }
  return "?";
}

int band_of(double d) { return d < 10 ? 0 : d < 16.5 ? 1 : d < 25 ? 2 : 3; }
constexpr const char* kBands[4] = {"< 10 m", "10-16.5 m", "16.5-25 m", ">= 25 m"};

std::string side_label(const MatchAnalysis& a, int s) {
  const std::string& t = a.side[s].team;
  return (t.empty() ? std::string(s == 0 ? "left" : "right") : t) + (s == 0 ? " (l)" : " (r)");
}

void step_line(std::ostream& out, const AttackStep& st) {
  out << "  - " << st.time << ": " << kind_name(st.kind) << " by " << st.unum;
  if (st.kind == AttackStep::Kind::Pass)
    out << " to " << st.to_unum << ", " << pt(st.from) << " -> " << pt(st.to)
        << (st.receiver_behind_line ? ", receiver behind their last defender" : "");
  else if (st.kind == AttackStep::Kind::Dribble) out << ", " << pt(st.from) << " -> " << pt(st.to);
  else out << " from " << pt(st.from) << ", " << f1(std::hypot(52.5 - st.from.x, st.from.y)) << " m";
  out << '\n';
}

void add_team(TeamTotals& t, const SideStats& s, const MatchAnalysis& a, int side) {
  ++t.matches;
  t.goals += s.goals;
  t.shots += s.shots;
  t.shots_on_target += s.shots_on_target;
  t.passes += s.passes;
  t.passes_completed += s.passes_completed;
  t.passes_intercepted += s.passes_intercepted;
  t.passes_out += s.passes_out;
  t.interceptions += s.interceptions;
  t.tackles_won += s.tackles_won;
  t.dribbles += s.dribbles;
  t.dribble_metres += s.dribble_metres;
  t.offsides += s.offsides;
  t.fouls += s.fouls;
  t.control_share_sum += a.play_on_cycles > 0 ? static_cast<double>(s.control_cycles) / a.play_on_cycles : 0;
  t.longest_control = std::max(t.longest_control, s.longest_control);
  t.goalie_catches += s.goalie_catches;
  t.possession_sum += s.possession;
  const int thirds = s.ball_in_third[0] + s.ball_in_third[1] + s.ball_in_third[2];
  for (int i = 0; i < 3; ++i) t.third_share_sum[i] += thirds > 0 ? static_cast<double>(s.ball_in_third[i]) / thirds : 0;
  for (const ShotRecord& r : s.shot_list) {
    ++t.band_shots[band_of(r.distance)];
    if (r.goal) ++t.band_goals[band_of(r.distance)];
  }
  for (const StaminaSample& st : s.stamina) {
    auto& [sum, n] = t.stamina_by_cycle[st.from_cycle];
    sum += st.mean;
    ++n;
  }
  const RcgSide me = side == 0 ? RcgSide::Left : RcgSide::Right;
  for (const GoalRecord& g : a.goals) {
    if (g.scorer_side != me || g.won_by == "own_goal") continue;
    ++t.goals_by_finish[g.finish];
    ++t.goals_by_won_by[g.won_by.substr(0, g.won_by.find(':'))];
    if (g.won_at.x > 0) ++t.goals_won_in_opponent_half;
    if (g.lost_by > 0) ++t.conceder_lost_by[g.lost_by];
    t.defenders_goal_side_sum += g.defenders_goal_side;
    t.goalie_off_line_sum += g.goalie_off_line;
    t.nearest_defender_sum += g.nearest_defender;
  }
}

void team_rows(std::ostream& out, const TeamTotals& u, const TeamTotals& t, const std::string& un,
               const std::string& tn) {
  const int n = std::max(1, u.matches);
  out << "| per match | " << un << " | " << tn << " |\n|---|---|---|\n";
  auto row = [&](const char* name, const std::string& a, const std::string& b) {
    out << "| " << name << " | " << a << " | " << b << " |\n";
  };
  row("goals", per(u.goals, n), per(t.goals, n));
  row("shots (on target)", per(u.shots, n) + " (" + per(u.shots_on_target, n) + ")",
      per(t.shots, n) + " (" + per(t.shots_on_target, n) + ")");
  row("possession (play on)", pct(u.possession_sum / n), pct(t.possession_sum / n));
  row("ball at a player's feet (play on)", pct(u.control_share_sum / n), pct(t.control_share_sum / n));
  row("longest hold by one player (cycles)", std::to_string(u.longest_control), std::to_string(t.longest_control));
  row("passes", per(u.passes, n), per(t.passes, n));
  row("pass success", pct_of(u.passes_completed, u.passes), pct_of(t.passes_completed, t.passes));
  row("passes cut out", per(u.passes_intercepted, n), per(t.passes_intercepted, n));
  row("passes out of play", per(u.passes_out, n), per(t.passes_out, n));
  row("interceptions made", per(u.interceptions, n), per(t.interceptions, n));
  row("tackles / steals won", per(u.tackles_won, n), per(t.tackles_won, n));
  row("dribbles (m)", per(u.dribbles, n) + " (" + per(u.dribble_metres, n) + ")",
      per(t.dribbles, n) + " (" + per(t.dribble_metres, n) + ")");
  row("offside calls against", per(u.offsides, n), per(t.offsides, n));
  row("fouls (free kicks given away)", per(u.fouls, n), per(t.fouls, n));
  row("goalie catches", per(u.goalie_catches, n), per(t.goalie_catches, n));
  row("ball in own / middle / attacking third",
      pct(u.third_share_sum[0] / n) + " / " + pct(u.third_share_sum[1] / n) + " / " + pct(u.third_share_sum[2] / n),
      pct(t.third_share_sum[0] / n) + " / " + pct(t.third_share_sum[1] / n) + " / " + pct(t.third_share_sum[2] / n));
}

void shot_band_rows(std::ostream& out, const TeamTotals& u, const TeamTotals& t, const std::string& un,
                    const std::string& tn) {
  out << "\n| shot distance | " << un << " shots | goals | " << tn << " shots | goals |\n|---|---|---|---|---|\n";
  for (int b = 0; b < 4; ++b)
    out << "| " << kBands[b] << " | " << u.band_shots[b] << " | " << u.band_goals[b] << " | " << t.band_shots[b]
        << " | " << t.band_goals[b] << " |\n";
}

void goal_origin_rows(std::ostream& out, const TeamTotals& scorer, const std::string& title) {
  const int goals = [&] {
    int n = 0;
    for (const auto& [k, v] : scorer.goals_by_finish) n += v;
    return n;
  }();
  out << "\n" << title << " (" << goals << ", own goals left out):\n\n";
  if (goals == 0) return;
  out << "| finish | goals | share |\n|---|---|---|\n";
  for (const auto& [k, v] : scorer.goals_by_finish) out << "| " << k << " | " << v << " | " << pct_of(v, goals) << " |\n";
  out << "\n| ball won by | goals | share |\n|---|---|---|\n";
  for (const auto& [k, v] : scorer.goals_by_won_by) out << "| " << k << " | " << v << " | " << pct_of(v, goals) << " |\n";
  if (!scorer.conceder_lost_by.empty()) {
    out << "\nThe ball was lost (the other side's touch before the attack) by number:";
    for (const auto& [u, v] : scorer.conceder_lost_by) out << " " << u << " x" << v;
    out << ".\n";
  }
  out << "\nAttack started in the half it attacked: " << scorer.goals_won_in_opponent_half << " of " << goals
      << ". At the shot: " << per(scorer.defenders_goal_side_sum, goals)
      << " defenders goal-side of the ball, nearest defender " << per(scorer.nearest_defender_sum, goals)
      << " m from the ball, goalie " << per(scorer.goalie_off_line_sum, goals) << " m off the ball-goal line.\n";
}

void stamina_rows(std::ostream& out, const TeamTotals& u, const TeamTotals& t, const std::string& un,
                  const std::string& tn) {
  out << "\n| cycles from | " << un << " mean stamina | " << tn << " mean stamina |\n|---|---|---|\n";
  std::map<int, std::pair<std::string, std::string>> rows;
  for (const auto& [c, v] : u.stamina_by_cycle) rows[c].first = pct(v.first / v.second);
  for (const auto& [c, v] : t.stamina_by_cycle) rows[c].second = pct(v.first / v.second);
  for (const auto& [c, v] : rows)
    out << "| " << c << " | " << (v.first.empty() ? "n/a" : v.first) << " | " << (v.second.empty() ? "n/a" : v.second)
        << " |\n";
}

void goal_list(std::ostream& out, const GoalRecord& g, const std::string& prefix) {
  out << "- " << prefix << "cycle " << g.time << ", " << (g.won_by == "own_goal" ? "own goal" : "scorer " + std::to_string(g.scorer))
      << ": **" << g.finish << "**, ball won by " << g.won_by << " at " << pt(g.won_at)
      << (g.lost_by > 0 ? " (lost by " + std::to_string(g.lost_by) + ", kicked at " + pt(g.lost_at) + ")" : std::string())
      << ", " << g.passes
      << " passes in " << g.attack_cycles << " cycles; at the shot " << g.defenders_goal_side
      << " defenders goal-side, nearest " << f1(g.nearest_defender) << " m, goalie at " << pt(g.goalie) << " ("
      << f1(g.goalie_off_line) << " m off the line), last defender x " << f1(g.last_line_x) << "\n";
  for (const AttackStep& st : g.steps) step_line(out, st);
}

void side_json(std::ostream& out, const SideStats& s) {
  out << "{\"team\": " << json_string(s.team) << ", \"goals\": " << s.goals << ", \"possession\": " << fmt("%.4f", s.possession)
      << ", \"kicks\": " << s.kicks << ", \"passes\": " << s.passes << ", \"passes_completed\": " << s.passes_completed
      << ", \"passes_intercepted\": " << s.passes_intercepted << ", \"passes_out\": " << s.passes_out
      << ", \"pass_success\": " << fmt("%.4f", s.pass_success) << ", \"interceptions\": " << s.interceptions
      << ", \"tackles_won\": " << s.tackles_won << ", \"dribbles\": " << s.dribbles
      << ", \"dribble_metres\": " << fmt("%.1f", s.dribble_metres) << ", \"shots\": " << s.shots
      << ", \"shots_on_target\": " << s.shots_on_target << ", \"offsides\": " << s.offsides
      << ", \"goalie_catches\": " << s.goalie_catches << ", \"fouls\": " << s.fouls
      << ", \"control_cycles\": " << s.control_cycles << ", \"longest_control\": " << s.longest_control
      << ", \"ball_in_third\": [" << s.ball_in_third[0] << ", "
      << s.ball_in_third[1] << ", " << s.ball_in_third[2] << "], \"shot_list\": [";
  for (std::size_t i = 0; i < s.shot_list.size(); ++i) {
    const ShotRecord& r = s.shot_list[i];
    out << (i ? ", " : "") << "{\"time\": " << r.time << ", \"unum\": " << r.unum << ", \"from\": " << jpt(r.from)
        << ", \"distance\": " << fmt("%.2f", r.distance) << ", \"y_at_goal_line\": " << fmt("%.2f", r.y_at_goal_line)
        << ", \"on_target\": " << (r.on_target ? "true" : "false") << ", \"goal\": " << (r.goal ? "true" : "false") << "}";
  }
  out << "], \"stamina\": [";
  for (std::size_t i = 0; i < s.stamina.size(); ++i) {
    const StaminaSample& st = s.stamina[i];
    out << (i ? ", " : "") << "{\"from_cycle\": " << st.from_cycle << ", \"mean\": " << fmt("%.4f", st.mean)
        << ", \"min\": " << fmt("%.4f", st.min) << ", \"tired\": " << st.tired << "}";
  }
  out << "]}";
}

void goal_json(std::ostream& out, const GoalRecord& g) {
  out << "{\"time\": " << g.time << ", \"side\": \"" << (g.scorer_side == RcgSide::Left ? 'l' : 'r')
      << "\", \"scorer\": " << g.scorer << ", \"won_by\": " << json_string(g.won_by) << ", \"won_at\": " << jpt(g.won_at)
      << ", \"lost_by\": " << g.lost_by << ", \"lost_at\": " << jpt(g.lost_at)
      << ", \"attack_cycles\": " << g.attack_cycles << ", \"passes\": " << g.passes << ", \"finish\": " << json_string(g.finish)
      << ", \"goalie\": " << jpt(g.goalie) << ", \"goalie_off_line\": " << fmt("%.2f", g.goalie_off_line)
      << ", \"defenders_goal_side\": " << g.defenders_goal_side << ", \"nearest_defender\": " << fmt("%.2f", g.nearest_defender)
      << ", \"last_line_x\": " << fmt("%.2f", g.last_line_x) << ", \"steps\": [";
  for (std::size_t i = 0; i < g.steps.size(); ++i) {
    const AttackStep& st = g.steps[i];
    out << (i ? ", " : "") << "{\"kind\": \"" << kind_name(st.kind) << "\", \"time\": " << st.time << ", \"unum\": " << st.unum
        << ", \"to_unum\": " << st.to_unum << ", \"from\": " << jpt(st.from) << ", \"to\": " << jpt(st.to)
        << ", \"receiver_behind_line\": " << (st.receiver_behind_line ? "true" : "false") << "}";
  }
  out << "]}";
}

void totals_json(std::ostream& out, const TeamTotals& t) {
  const int n = std::max(1, t.matches);
  out << "{\"matches\": " << t.matches << ", \"goals\": " << t.goals << ", \"shots\": " << t.shots
      << ", \"shots_on_target\": " << t.shots_on_target << ", \"passes\": " << t.passes
      << ", \"passes_completed\": " << t.passes_completed << ", \"passes_intercepted\": " << t.passes_intercepted
      << ", \"passes_out\": " << t.passes_out << ", \"interceptions\": " << t.interceptions
      << ", \"tackles_won\": " << t.tackles_won << ", \"dribbles\": " << t.dribbles << ", \"offsides\": " << t.offsides
      << ", \"goalie_catches\": " << t.goalie_catches << ", \"fouls\": " << t.fouls
      << ", \"control_share\": " << fmt("%.4f", t.control_share_sum / n) << ", \"possession\": " << fmt("%.4f", t.possession_sum / n)
      << ", \"shot_bands\": [";
  for (int b = 0; b < 4; ++b)
    out << (b ? ", " : "") << "{\"band\": " << json_string(kBands[b]) << ", \"shots\": " << t.band_shots[b]
        << ", \"goals\": " << t.band_goals[b] << "}";
  out << "], \"goals_by_finish\": {";
  bool first = true;
  for (const auto& [k, v] : t.goals_by_finish) { out << (first ? "" : ", ") << json_string(k) << ": " << v; first = false; }
  out << "}, \"goals_by_won_by\": {";
  first = true;
  for (const auto& [k, v] : t.goals_by_won_by) { out << (first ? "" : ", ") << json_string(k) << ": " << v; first = false; }
  out << "}, \"stamina\": [";
  first = true;
  for (const auto& [c, v] : t.stamina_by_cycle) {
    out << (first ? "" : ", ") << "{\"from_cycle\": " << c << ", \"mean\": " << fmt("%.4f", v.first / v.second) << "}";
    first = false;
  }
  out << "]}";
}

}  // namespace

SeriesTotals aggregate(const std::vector<SeriesEntry>& entries) {
  SeriesTotals s;
  for (const SeriesEntry& e : entries) {
    if (!e.analysis.ok) {
      ++s.unreadable;
      continue;
    }
    ++s.matches;
    const int u = e.under_test_on_right ? 1 : 0;
    add_team(s.us, e.analysis.side[u], e.analysis, u);
    add_team(s.them, e.analysis.side[1 - u], e.analysis, 1 - u);
  }
  return s;
}

void write_match_markdown(std::ostream& out, const MatchAnalysis& a, int under_test) {
  out << "# Match analysis" << (a.file.empty() ? "" : ": " + a.file) << "\n\n";
  if (!a.ok) {
    out << "Not analysed: " << a.error << "\n";
    return;
  }
  const int l = under_test == 1 ? 1 : 0;
  const std::string ln = side_label(a, l), rn = side_label(a, 1 - l);
  out << ln << " " << a.side[l].goals << " : " << a.side[1 - l].goals << " " << rn << ", " << a.cycles << " cycles ("
      << a.play_on_cycles << " play on)";
  if (under_test >= 0) out << "; the team under test first";
  out << ".\n\n";
  std::vector<SeriesEntry> one{{0, l == 1, a}};
  const SeriesTotals t = aggregate(one);
  team_rows(out, t.us, t.them, ln, rn);
  shot_band_rows(out, t.us, t.them, ln, rn);
  stamina_rows(out, t.us, t.them, ln, rn);
  out << "\n## Goals\n\n";
  if (a.goals.empty()) out << "None.\n";
  for (const GoalRecord& g : a.goals)
    goal_list(out, g, side_label(a, g.scorer_side == RcgSide::Left ? 0 : 1) + ", ");
  out << "\nPositions in the scoring side's frame (it attacks +x, the goal at x = 52.5). The rules behind each label: "
         "apps/analyse/include/fullback/analysis/match_analysis.h.\n";
}

void write_match_json(std::ostream& out, const MatchAnalysis& a) {
  out << "{\"file\": " << json_string(a.file) << ", \"ok\": " << (a.ok ? "true" : "false")
      << ", \"error\": " << json_string(a.error) << ", \"cycles\": " << a.cycles << ", \"play_on_cycles\": " << a.play_on_cycles
      << ", \"left\": ";
  side_json(out, a.side[0]);
  out << ", \"right\": ";
  side_json(out, a.side[1]);
  out << ", \"goals\": [";
  for (std::size_t i = 0; i < a.goals.size(); ++i) {
    if (i) out << ", ";
    goal_json(out, a.goals[i]);
  }
  out << "]}\n";
}

void write_series_markdown(std::ostream& out, const std::vector<SeriesEntry>& entries, const std::string& us_name,
                           const std::string& them_name) {
  const SeriesTotals t = aggregate(entries);
  out << "# Series analysis: " << us_name << " vs " << them_name << "\n\n" << t.matches << " matches analysed";
  if (t.unreadable) out << " (" << t.unreadable << " logs unreadable)";
  out << ", per match unless said otherwise; " << us_name << " is the team under test.\n\n";
  team_rows(out, t.us, t.them, us_name, them_name);
  shot_band_rows(out, t.us, t.them, us_name, them_name);
  goal_origin_rows(out, t.them, "## How " + them_name + " scored");
  goal_origin_rows(out, t.us, "## How " + us_name + " scored");
  out << "\n## Stamina\n";
  stamina_rows(out, t.us, t.them, us_name, them_name);
  out << "\n## Goals against, one by one\n\n";
  int listed = 0;
  for (const SeriesEntry& e : entries) {
    if (!e.analysis.ok) continue;
    const RcgSide them = e.under_test_on_right ? RcgSide::Left : RcgSide::Right;
    for (const GoalRecord& g : e.analysis.goals)
      if (g.scorer_side == them) {
        goal_list(out, g, "match " + std::to_string(e.index) + ", ");
        ++listed;
      }
  }
  if (listed == 0) out << "None.\n";
}

void write_series_json(std::ostream& out, const std::vector<SeriesEntry>& entries) {
  const SeriesTotals t = aggregate(entries);
  out << "{\"matches\": " << t.matches << ", \"unreadable\": " << t.unreadable << ", \"us\": ";
  totals_json(out, t.us);
  out << ", \"them\": ";
  totals_json(out, t.them);
  out << ", \"per_match\": [";
  bool first = true;
  for (const SeriesEntry& e : entries) {
    out << (first ? "" : ", ") << "{\"index\": " << e.index << ", \"side\": \"" << (e.under_test_on_right ? 'r' : 'l')
        << "\", \"analysis\": ";
    write_match_json(out, e.analysis);
    out << "}";
    first = false;
  }
  out << "]}\n";
}

}  // namespace fullback::analysis

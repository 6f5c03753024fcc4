#include <fullback/experiment/experiment_report.h>

#include <cstdio>
#include <ostream>
#include <string>

namespace fullback::experiment {

ExperimentReport make_report(const ExperimentConfig& c, const std::string& server,
                             const std::vector<std::vector<MatchRecord>>& records) {
  ExperimentReport r;
  r.config = &c;
  r.server = server;
  for (std::size_t a = 0; a < c.arms.size(); ++a)
    r.arms.push_back(summarize_arm(c.arms[a].label, a < records.size() ? records[a] : std::vector<MatchRecord>{}));
  const ArmSummary* base = nullptr;
  for (const ArmSummary& s : r.arms)
    if (s.label == c.baseline) base = &s;
  if (!base) base = &r.arms.front();
  for (const ArmSummary& s : r.arms)
    if (&s != base) r.comparisons.push_back(compare_arms(s, *base));
  return r;
}

namespace {

std::string fmt(const char* f, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}

std::string pct_ci(const match::Proportion& p) {
  if (p.trials == 0) return "n/a";
  char buf[80];
  std::snprintf(buf, sizeof buf, "%.1f %% [%.1f, %.1f]", 100 * p.value, 100 * p.ci_low, 100 * p.ci_high);
  return buf;
}

std::string mean_ci(const MeanInterval& m, int decimals = 2) {
  if (m.n == 0) return "n/a";
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.*f [%.*f, %.*f]", decimals, m.mean, decimals, m.ci_low, decimals, m.ci_high);
  return buf;
}

std::string paper_or_dash(const std::optional<double>& v, const char* f) { return v ? fmt(f, *v) : "–"; }

std::string diff_text(const Difference& d, bool percent) {
  if (!d.defined) return "n/a";
  const double k = percent ? 100 : 1;
  char buf[128];
  std::snprintf(buf, sizeof buf, "%+.*f [%+.*f, %+.*f], p = %.3g", percent ? 1 : 2, k * d.value, percent ? 1 : 2,
                k * d.ci_low, percent ? 1 : 2, k * d.ci_high, d.p_value);
  return buf;
}

std::string json_str(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') { out += '\\'; out += c; }
    else if (static_cast<unsigned char>(c) < 0x20) out += ' ';
    else out += c;
  }
  return out + "\"";
}

std::string json_prop(const match::Proportion& p) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "{\"value\": %.4f, \"ci95\": [%.4f, %.4f], \"successes\": %d, \"trials\": %d}", p.value,
                p.ci_low, p.ci_high, p.successes, p.trials);
  return buf;
}

std::string json_mean(const MeanInterval& m) {
  if (m.n == 0) return "null";
  char buf[160];
  std::snprintf(buf, sizeof buf, "{\"mean\": %.4f, \"ci95\": [%.4f, %.4f], \"sd\": %.4f, \"n\": %d}", m.mean, m.ci_low,
                m.ci_high, m.sd, m.n);
  return buf;
}

std::string json_opt(const std::optional<double>& v) { return v ? fmt("%.4f", *v) : "null"; }

std::string json_diff(const Difference& d) {
  if (!d.defined) return "null";
  char buf[200];
  std::snprintf(buf, sizeof buf, "{\"value\": %.4f, \"ci95\": [%.4f, %.4f], \"p\": %.4g, \"test\": ", d.value, d.ci_low,
                d.ci_high, d.p_value);
  return buf + json_str(d.test) + "}";
}

std::string json_dist(const std::map<int, int>& d) {
  std::string out = "{";
  for (const auto& [k, v] : d) out += (out.size() > 1 ? ", " : "") + json_str(std::to_string(k)) + ": " + std::to_string(v);
  return out + "}";
}

}  // namespace

void write_markdown(std::ostream& out, const ExperimentReport& r) {
  const ExperimentConfig& c = *r.config;
  out << "# Experiment " << c.name << "\n\n";
  if (!c.description.empty()) out << c.description << "\n\n";
  out << "Opponent **" << c.opponent.label << "** (`" << c.opponent.team_name << "`), server `" << r.server << "`, "
      << (c.synch_mode ? "synch mode" : "normal mode") << ", half time " << c.half_time_seconds << " s ("
      << c.half_time_seconds * 10 << " cycles), " << (c.alternate_sides ? "sides alternating" : "arm always on the left")
      << ", " << c.matches << " matches per arm planned. Intervals are 95 %: Wilson for rates, Student t for means.\n\n";

  out << "## Results per arm\n\n";
  out << "| arm | matches (valid / played) | W / D / L | win rate | expected win rate W/(W+L) | goals for | goals against |"
         " shots for | shots against |\n";
  out << "|---|---|---|---|---|---|---|---|---|\n";
  for (const ArmSummary& a : r.arms) {
    const auto& m = a.matches;
    out << "| " << a.label << " | " << m.valid << " / " << m.played << " | " << m.wins << " / " << m.draws << " / " << m.losses
        << " | " << pct_ci(m.win_rate) << " | " << pct_ci(m.expected_win_rate) << " | " << mean_ci(a.goals_for) << " | "
        << mean_ci(a.goals_against) << " | " << mean_ci(a.shots_for) << " | " << mean_ci(a.shots_against) << " |\n";
  }
  out << '\n';

  bool any_paper = false;
  for (const TeamSpec& t : c.arms)
    any_paper = any_paper || t.paper.win_rate || t.paper.expected_win_rate || t.paper.goals_for || t.paper.goals_against;
  if (any_paper) {
    out << "## Beside the paper\n\n";
    out << "| arm | win rate: paper / ours | expected win rate: paper / ours | goals for: paper / ours | goals against: paper / ours | paper |\n";
    out << "|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < r.arms.size(); ++i) {
      const ArmSummary& a = r.arms[i];
      const PaperNumbers& p = c.arms[i].paper;
      const auto& m = a.matches;
      out << "| " << a.label << " | " << paper_or_dash(p.win_rate, "%.2f %%") << " / " << pct_ci(m.win_rate) << " | "
          << paper_or_dash(p.expected_win_rate, "%.2f %%") << " / " << pct_ci(m.expected_win_rate) << " | "
          << paper_or_dash(p.goals_for, "%.2f") << " / " << mean_ci(a.goals_for) << " | "
          << paper_or_dash(p.goals_against, "%.2f") << " / " << mean_ci(a.goals_against) << " | "
          << (p.source.empty() ? "" : p.source) << " |\n";
    }
    out << '\n';
  }

  if (!r.comparisons.empty()) {
    out << "## Differences from the baseline (" << c.baseline << ")\n\n";
    out << "Arm minus baseline, 95 % interval, two-sided p. Rates: Newcombe's hybrid score interval and a pooled "
           "two-proportion z test (percentage points). Goals: Welch's interval and t test.\n\n";
    out << "| arm | win rate | expected win rate | goals for | goals against | goal difference |\n";
    out << "|---|---|---|---|---|---|\n";
    for (const ArmComparison& d : r.comparisons)
      out << "| " << d.arm << " | " << diff_text(d.win_rate, true) << " | " << diff_text(d.expected_win_rate, true) << " | "
          << diff_text(d.goals_for, false) << " | " << diff_text(d.goals_against, false) << " | "
          << diff_text(d.goal_difference, false) << " |\n";
    out << '\n';
  }

  out << "## Speed: command latency and same-cycle kick contests\n\n";
  out << "Latency is the time from a cycle's sense_body arriving at a player to its commands leaving it (each "
         "player's p50 and p99 from its exit summary, averaged over the team, then over matches; mean [95 % interval] "
         "in ms). A kick contest is a step in which players of both sides kick the ball; the side that next kicks "
         "alone won it (docs/experiment.md).\n\n";
  out << "| arm | latency p50 (arm) | latency p99 (arm) | latency p50 (opponent) | latency p99 (opponent) |"
         " contests / match | contests won by the arm (of decided) |\n";
  out << "|---|---|---|---|---|---|---|\n";
  for (const ArmSummary& a : r.arms) {
    const int valid = a.matches.valid;
    out << "| " << a.label << " | " << mean_ci(a.latency_p50, 3) << " | " << mean_ci(a.latency_p99, 3) << " | "
        << mean_ci(a.opponent_latency_p50, 3) << " | " << mean_ci(a.opponent_latency_p99, 3) << " | "
        << (valid > 0 ? fmt("%.1f", static_cast<double>(a.contests) / valid) : std::string("n/a")) << " | "
        << pct_ci(a.contests_won_share) << " (" << a.contests_won << " of " << a.contests_won + a.contests_lost
        << ") |\n";
  }
  out << "\nGoal distributions (Fig. 1): `goals.png`.\n";
}

void write_json(std::ostream& out, const ExperimentReport& r) {
  const ExperimentConfig& c = *r.config;
  out << "{\n  \"experiment\": " << json_str(c.name) << ",\n  \"server\": " << json_str(r.server)
      << ",\n  \"opponent\": " << json_str(c.opponent.label) << ",\n  \"half_time_seconds\": " << c.half_time_seconds
      << ",\n  \"matches_planned\": " << c.matches << ",\n  \"baseline\": " << json_str(c.baseline) << ",\n  \"arms\": [";
  for (std::size_t i = 0; i < r.arms.size(); ++i) {
    const ArmSummary& a = r.arms[i];
    const auto& m = a.matches;
    const PaperNumbers& p = c.arms[i].paper;
    out << (i ? ",\n" : "\n") << "    {\"label\": " << json_str(a.label) << ", \"team_name\": "
        << json_str(c.arms[i].team_name) << ", \"fullstate\": " << (c.arms[i].fullstate ? "true" : "false")
        << ",\n     \"played\": " << m.played << ", \"valid\": " << m.valid << ", \"wins\": " << m.wins
        << ", \"draws\": " << m.draws << ", \"losses\": " << m.losses << ",\n     \"win_rate\": " << json_prop(m.win_rate)
        << ",\n     \"expected_win_rate\": " << json_prop(m.expected_win_rate)
        << ",\n     \"goals_for\": " << json_mean(a.goals_for) << ",\n     \"goals_against\": " << json_mean(a.goals_against)
        << ",\n     \"goal_difference\": " << json_mean(a.goal_difference)
        << ",\n     \"shots_for\": " << json_mean(a.shots_for) << ",\n     \"shots_against\": " << json_mean(a.shots_against)
        << ",\n     \"latency_p50_ms\": " << json_mean(a.latency_p50) << ", \"latency_p99_ms\": " << json_mean(a.latency_p99)
        << ",\n     \"opponent_latency_p50_ms\": " << json_mean(a.opponent_latency_p50)
        << ", \"opponent_latency_p99_ms\": " << json_mean(a.opponent_latency_p99)
        << ",\n     \"kick_contests\": " << a.contests << ", \"kick_contests_won\": " << a.contests_won
        << ", \"kick_contests_lost\": " << a.contests_lost << ", \"kick_contests_won_share\": " << json_prop(a.contests_won_share)
        << ",\n     \"goals_for_distribution\": " << json_dist(m.goals_for_distribution)
        << ",\n     \"goals_against_distribution\": " << json_dist(m.goals_against_distribution)
        << ",\n     \"goal_difference_distribution\": " << json_dist(m.goal_difference_distribution)
        << ",\n     \"paper\": {\"win_rate\": " << json_opt(p.win_rate) << ", \"expected_win_rate\": "
        << json_opt(p.expected_win_rate) << ", \"goals_for\": " << json_opt(p.goals_for) << ", \"goals_against\": "
        << json_opt(p.goals_against) << ", \"source\": " << json_str(p.source) << "}}";
  }
  out << "\n  ],\n  \"comparisons\": [";
  for (std::size_t i = 0; i < r.comparisons.size(); ++i) {
    const ArmComparison& d = r.comparisons[i];
    out << (i ? ",\n" : "\n") << "    {\"arm\": " << json_str(d.arm) << ", \"baseline\": " << json_str(d.baseline)
        << ", \"win_rate\": " << json_diff(d.win_rate) << ", \"expected_win_rate\": " << json_diff(d.expected_win_rate)
        << ", \"goals_for\": " << json_diff(d.goals_for) << ", \"goals_against\": " << json_diff(d.goals_against)
        << ", \"goal_difference\": " << json_diff(d.goal_difference) << "}";
  }
  out << (r.comparisons.empty() ? "]\n}\n" : "\n  ]\n}\n");
}

}  // namespace fullback::experiment

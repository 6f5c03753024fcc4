#include <fullback/match/match_report.h>

#include <cstdio>
#include <ostream>
#include <string_view>

#include <fullback/sdk/json_text.h>

namespace fullback::match {

namespace {

std::string pct(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f%%", 100.0 * v);
  return buf;
}

std::string num(double v, int decimals = 2) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string json_distribution(const std::map<int, int>& d) {
  std::string out = "{";
  char buf[48];
  for (const auto& [k, v] : d) {
    std::snprintf(buf, sizeof buf, "%s\"%d\": %d", out.size() > 1 ? ", " : "", k, v);
    out += buf;
  }
  out += '}';
  return out;
}

std::string json_proportion(const Proportion& p) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "{\"value\": %.4f, \"ci95\": [%.4f, %.4f], \"successes\": %d, \"trials\": %d}",
                p.value, p.ci_low, p.ci_high, p.successes, p.trials);
  return buf;
}

std::string interval(const Proportion& p) {
  if (p.trials == 0) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f%% [%.1f%%, %.1f%%]", 100.0 * p.value, 100.0 * p.ci_low, 100.0 * p.ci_high);
  return buf;
}

/// A count that may be missing (-1) as JSON.
std::string json_count(int v) { return v < 0 ? std::string("null") : std::to_string(v); }

/// An average that may be missing (-1): "n/a" in text, null in JSON.
std::string avg_or_na(double v) { return v < 0 ? std::string("n/a") : num(v); }
std::string json_avg(double v) { return v < 0 ? std::string("null") : num(v, 4); }

void distribution_rows(std::ostream& out, const std::map<int, int>& d, int total, std::string_view indent) {
  for (const auto& [k, v] : d) {
    out << indent << (k >= 0 ? " " : "") << k << ": " << v;
    if (total > 0) out << " (" << pct(static_cast<double>(v) / total) << ")";
    out << '\n';
  }
}

}  // namespace

void write_console_table(std::ostream& out, const SeriesInfo& info, const MatchSummary& s) {
  out << info.left_name << " vs " << info.right_name << " on " << info.server << ": " << s.played << " matches, "
      << s.valid << " valid, " << s.invalid << " invalid\n";
  out << "  wins / draws / losses   " << s.wins << " / " << s.draws << " / " << s.losses << '\n';
  out << "  win rate (95% CI)       " << interval(s.win_rate) << '\n';
  out << "  expected win rate       " << interval(s.expected_win_rate) << "   (W/(W+L))\n";
  out << "  avg goals for/against   " << num(s.avg_goals_for) << " / " << num(s.avg_goals_against) << '\n';
  if (s.avg_shots_for >= 0)
    out << "  avg shots for/against   " << num(s.avg_shots_for) << " / " << num(s.avg_shots_against)
        << "   (on target " << num(s.avg_shots_on_target_for) << " / " << num(s.avg_shots_on_target_against) << "; "
        << s.shot_matches << " of " << s.valid << " valid matches)\n";
  else
    out << "  avg shots for/against   n/a   (no readable game log)\n";
  out << "  disconnects             " << s.disconnects << '\n';
  out << "  goals for:\n";
  distribution_rows(out, s.goals_for_distribution, s.valid, "    ");
  out << "  goals against:\n";
  distribution_rows(out, s.goals_against_distribution, s.valid, "    ");
  out << "  goal difference:\n";
  distribution_rows(out, s.goal_difference_distribution, s.valid, "    ");
}

void write_json(std::ostream& out, const SeriesInfo& info, const MatchSummary& s,
                const std::vector<MatchResult>& results) {
  out << "{\n";
  out << "  \"left\": " << json_string(info.left_name) << ",\n";
  out << "  \"right\": " << json_string(info.right_name) << ",\n";
  out << "  \"server\": " << json_string(info.server) << ",\n";
  out << "  \"half_time_seconds\": " << info.half_time_seconds << ",\n";
  out << "  \"played\": " << s.played << ", \"valid\": " << s.valid << ", \"invalid\": " << s.invalid << ",\n";
  out << "  \"wins\": " << s.wins << ", \"draws\": " << s.draws << ", \"losses\": " << s.losses << ",\n";
  out << "  \"win_rate\": " << json_proportion(s.win_rate) << ",\n";
  out << "  \"expected_win_rate\": " << json_proportion(s.expected_win_rate) << ",\n";
  out << "  \"avg_goals_for\": " << num(s.avg_goals_for, 4) << ", \"avg_goals_against\": " << num(s.avg_goals_against, 4)
      << ",\n";
  out << "  \"avg_shots_for\": " << json_avg(s.avg_shots_for) << ", \"avg_shots_against\": "
      << json_avg(s.avg_shots_against) << ", \"avg_shots_on_target_for\": " << json_avg(s.avg_shots_on_target_for)
      << ", \"avg_shots_on_target_against\": " << json_avg(s.avg_shots_on_target_against)
      << ", \"shot_matches\": " << s.shot_matches << ", \"shot_margin_m\": " << num(info.shot_margin_m, 2) << ",\n";
  out << "  \"disconnects\": " << s.disconnects << ",\n";
  out << "  \"goals_for_distribution\": " << json_distribution(s.goals_for_distribution) << ",\n";
  out << "  \"goals_against_distribution\": " << json_distribution(s.goals_against_distribution) << ",\n";
  out << "  \"goal_difference_distribution\": " << json_distribution(s.goal_difference_distribution) << ",\n";
  out << "  \"matches\": [";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const MatchResult& r = results[i];
    out << (i ? ",\n    " : "\n    ") << "{\"index\": " << r.index << ", \"valid\": " << (r.valid ? "true" : "false")
        << ", \"goals_for\": " << r.goals_for << ", \"goals_against\": " << r.goals_against
        << ", \"side\": \"" << (r.under_test_on_right ? 'r' : 'l') << '"'
        << ", \"shots_for\": " << json_count(r.shots_for) << ", \"shots_against\": " << json_count(r.shots_against)
        << ", \"shots_on_target_for\": " << json_count(r.shots_on_target_for)
        << ", \"shots_on_target_against\": " << json_count(r.shots_on_target_against)
        << ", \"disconnects\": " << r.disconnects << ", \"cycles\": " << r.cycles
        << ", \"wall_seconds\": " << num(r.wall_seconds, 1);
    if (!r.valid) out << ", \"invalid_reason\": " << json_string(r.invalid_reason);
    if (!r.shots_note.empty()) out << ", \"shots_note\": " << json_string(r.shots_note);
    out << "}";
  }
  out << (results.empty() ? "]\n" : "\n  ]\n");
  out << "}\n";
}

void write_markdown(std::ostream& out, const SeriesInfo& info, const MatchSummary& s) {
  out << "## " << info.left_name << " vs " << info.right_name << "\n\n";
  out << "Server: `" << info.server << "`, half time " << info.half_time_seconds << " s, " << s.played
      << " matches (" << s.valid << " valid, " << s.invalid << " invalid, " << s.disconnects << " disconnects).\n\n";
  out << "| W | D | L | win rate (95% CI) | expected win rate W/(W+L) (95% CI) | goals for | goals against |"
         " shots for | shots against |\n";
  out << "|---|---|---|---|---|---|---|---|---|\n";
  out << "| " << s.wins << " | " << s.draws << " | " << s.losses << " | " << interval(s.win_rate) << " | "
      << interval(s.expected_win_rate) << " | " << num(s.avg_goals_for) << " | " << num(s.avg_goals_against) << " | "
      << avg_or_na(s.avg_shots_for) << " | " << avg_or_na(s.avg_shots_against) << " |\n\n";
  if (s.avg_shots_for >= 0)
    out << "Shots (on target) per match from the game logs of " << s.shot_matches << " of " << s.valid
        << " valid matches: " << num(s.avg_shots_for) << " (" << num(s.avg_shots_on_target_for) << ") for, "
        << num(s.avg_shots_against) << " (" << num(s.avg_shots_on_target_against)
        << ") against. A shot is a kick whose free ball path crosses the goal line at most "
        << num(info.shot_margin_m, 1) << " m outside the posts (docs/match.md).\n\n";
  out << "| goal difference | matches |\n|---|---|\n";
  for (const auto& [k, v] : s.goal_difference_distribution) out << "| " << k << " | " << v << " |\n";
  out << '\n';
}

}  // namespace fullback::match

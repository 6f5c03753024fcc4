#include <fullback/analysis/analysis_report.h>

#include <gtest/gtest.h>

#include <sstream>

namespace fullback::analysis {
namespace {

const std::string kGoalLog = FULLBACK_MATCH_TEST_DATA "/fullback_sim_goal.rcg";
const std::string kShotLog = FULLBACK_MATCH_TEST_DATA "/rcssserver_shot.rcg";

TEST(AnalysisReport, SeriesTotalsFollowTheTeamUnderTestAcrossSides) {
  // The goal log has "Default" on the left (it scores), the shot log "Default" on the right.
  std::vector<SeriesEntry> entries{{0, false, analyse_rcg(kGoalLog)}, {1, true, analyse_rcg(kShotLog)}};
  ASSERT_TRUE(entries[0].analysis.ok && entries[1].analysis.ok);
  const SeriesTotals t = aggregate(entries);
  EXPECT_EQ(t.matches, 2);
  EXPECT_EQ(t.us.matches, 2);
  EXPECT_EQ(t.us.goals, entries[0].analysis.side[0].goals + entries[1].analysis.side[1].goals);
  EXPECT_EQ(t.them.goals, entries[0].analysis.side[1].goals + entries[1].analysis.side[0].goals);
  EXPECT_EQ(t.them.shots, entries[0].analysis.side[1].shots + entries[1].analysis.side[0].shots);
  EXPECT_EQ(t.us.band_goals[0], 1);  // the goal from under 10 m
  int finishes = 0;
  for (const auto& [k, v] : t.us.goals_by_finish) finishes += v;
  EXPECT_EQ(finishes, t.us.goals);
  // Swapping the sides swaps the totals.
  for (SeriesEntry& e : entries) e.under_test_on_right = !e.under_test_on_right;
  const SeriesTotals s = aggregate(entries);
  EXPECT_EQ(s.us.goals, t.them.goals);
  EXPECT_EQ(s.them.shots, t.us.shots);
}

TEST(AnalysisReport, AnUnreadableLogIsCountedNotSummed) {
  std::vector<SeriesEntry> entries{{0, false, analyse_rcg(kGoalLog)}, {1, false, analyse_rcg("/nonexistent.rcg")}};
  const SeriesTotals t = aggregate(entries);
  EXPECT_EQ(t.matches, 1);
  EXPECT_EQ(t.unreadable, 1);
  std::ostringstream md;
  write_series_markdown(md, entries, "Default", "Starter");
  EXPECT_NE(md.str().find("1 logs unreadable"), std::string::npos);
}

TEST(AnalysisReport, MatchMarkdownListsTheGoalAndItsSteps) {
  const MatchAnalysis a = analyse_rcg(kGoalLog);
  std::ostringstream md;
  write_match_markdown(md, a, 0);
  const std::string s = md.str();
  EXPECT_NE(s.find("| pass success |"), std::string::npos);
  EXPECT_NE(s.find("cycle " + std::to_string(a.goals.at(0).time)), std::string::npos);
  EXPECT_NE(s.find("shot by 10 from"), std::string::npos);
  std::ostringstream missing;
  write_match_markdown(missing, analyse_rcg("/nonexistent.rcg"));
  EXPECT_NE(missing.str().find("Not analysed"), std::string::npos);
}

TEST(AnalysisReport, JsonCarriesTheSidesAndGoals) {
  const MatchAnalysis a = analyse_rcg(kGoalLog);
  std::ostringstream js;
  write_match_json(js, a);
  const std::string s = js.str();
  EXPECT_EQ(s.front(), '{');
  EXPECT_NE(s.find("\"left\": {\"team\": \"" + a.side[0].team + "\""), std::string::npos);
  EXPECT_NE(s.find("\"finish\": \"" + a.goals.at(0).finish + "\""), std::string::npos);
  // Balanced braces and brackets: a truncated writer would leave them open.
  int braces = 0, brackets = 0;
  for (char c : s) {
    braces += c == '{' ? 1 : c == '}' ? -1 : 0;
    brackets += c == '[' ? 1 : c == ']' ? -1 : 0;
  }
  EXPECT_EQ(braces, 0);
  EXPECT_EQ(brackets, 0);
  std::vector<SeriesEntry> entries{{3, true, a}};
  std::ostringstream series;
  write_series_json(series, entries);
  EXPECT_NE(series.str().find("\"index\": 3, \"side\": \"r\""), std::string::npos);
}

}  // namespace
}  // namespace fullback::analysis

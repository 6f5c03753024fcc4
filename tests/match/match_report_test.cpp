#include <fullback/match/match_report.h>

#include <gtest/gtest.h>

#include <sstream>

namespace fullback::match {
namespace {

MatchSummary sample(std::vector<MatchResult>& rs) {
  for (int i = 0; i < 4; ++i) {
    MatchResult r;
    r.index = i;
    r.valid = true;
    r.goals_for = i;
    r.goals_against = 1;
    rs.push_back(r);
  }
  MatchResult bad;
  bad.index = 4;
  bad.invalid_reason = "timeout \"x\"";
  rs.push_back(bad);
  return summarize(rs);
}

TEST(Report, ConsoleTableShowsRatesWithIntervals) {
  std::vector<MatchResult> rs;
  const MatchSummary s = sample(rs);
  std::ostringstream out;
  write_console_table(out, {"Fullback", "Starter", "fullback-sim", 30}, s);
  const std::string t = out.str();
  EXPECT_NE(t.find("2 / 1 / 1"), std::string::npos) << t;
  EXPECT_NE(t.find("win rate (95% CI)       50.0% ["), std::string::npos) << t;
  EXPECT_NE(t.find("expected win rate       66.7%"), std::string::npos) << t;
}

TEST(Report, JsonHasTheSummaryAndEscapedReasons) {
  std::vector<MatchResult> rs;
  const MatchSummary s = sample(rs);
  std::ostringstream out;
  write_json(out, {"Fullback", "Starter", "fullback-sim", 30}, s, rs);
  const std::string j = out.str();
  EXPECT_NE(j.find("\"wins\": 2, \"draws\": 1, \"losses\": 1"), std::string::npos) << j;
  EXPECT_NE(j.find("\"goal_difference_distribution\": {\"-1\": 1, \"0\": 1, \"1\": 1, \"2\": 1}"), std::string::npos)
      << j;
  EXPECT_NE(j.find("\"invalid_reason\": \"timeout \\\"x\\\"\""), std::string::npos) << j;
}

TEST(Report, RatesWithoutTrialsAreNotAvailable) {
  MatchResult draw;
  draw.valid = true;
  std::ostringstream out;
  write_console_table(out, {"A", "B", "fullback-sim", 30}, summarize({draw}));
  EXPECT_NE(out.str().find("expected win rate       n/a"), std::string::npos) << out.str();
}

TEST(Report, ShotsWithoutGameLogsReadNotAvailable) {
  std::vector<MatchResult> rs;
  const MatchSummary s = sample(rs);  // no shots anywhere
  std::ostringstream table, json, md;
  write_console_table(table, {"A", "B", "fullback-sim", 30}, s);
  write_json(json, {"A", "B", "fullback-sim", 30}, s, rs);
  write_markdown(md, {"A", "B", "fullback-sim", 30}, s);
  EXPECT_NE(table.str().find("avg shots for/against   n/a"), std::string::npos) << table.str();
  EXPECT_NE(json.str().find("\"avg_shots_for\": null"), std::string::npos) << json.str();
  EXPECT_NE(json.str().find("\"shots_for\": null"), std::string::npos) << json.str();
  EXPECT_EQ(json.str().find("\"shots_for\": -1"), std::string::npos) << json.str();
  EXPECT_NE(md.str().find("| n/a | n/a |"), std::string::npos) << md.str();
}

TEST(Report, ShotsFromSomeMatchesAreShownWithTheirCount) {
  std::vector<MatchResult> rs;
  sample(rs);
  rs[0].shots_for = 4;
  rs[0].shots_against = 1;
  rs[0].shots_on_target_for = 3;
  rs[0].shots_on_target_against = 0;
  const MatchSummary s = summarize(rs);
  std::ostringstream table, md;
  write_console_table(table, {"A", "B", "fullback-sim", 30}, s);
  write_markdown(md, {"A", "B", "fullback-sim", 30, 2.0}, s);
  EXPECT_NE(table.str().find("avg shots for/against   4.00 / 1.00   (on target 3.00 / 0.00; 1 of 4 valid matches)"),
            std::string::npos)
      << table.str();
  EXPECT_NE(md.str().find("| 4.00 | 1.00 |"), std::string::npos) << md.str();
  EXPECT_NE(md.str().find("2.0 m outside the posts"), std::string::npos) << md.str();
}

TEST(Report, MarkdownTableRow) {
  std::vector<MatchResult> rs;
  const MatchSummary s = sample(rs);
  std::ostringstream out;
  write_markdown(out, {"Fullback", "Starter", "fullback-sim", 30}, s);
  EXPECT_NE(out.str().find("| 2 | 1 | 1 | 50.0% ["), std::string::npos) << out.str();
}

}  // namespace
}  // namespace fullback::match

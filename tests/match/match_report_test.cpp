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

TEST(Report, MarkdownTableRow) {
  std::vector<MatchResult> rs;
  const MatchSummary s = sample(rs);
  std::ostringstream out;
  write_markdown(out, {"Fullback", "Starter", "fullback-sim", 30}, s);
  EXPECT_NE(out.str().find("| 2 | 1 | 1 | 50.0% ["), std::string::npos) << out.str();
}

}  // namespace
}  // namespace fullback::match

#include <fullback/match/match_runner.h>

#include <gtest/gtest.h>

#include <filesystem>

namespace fullback::match {
namespace {

TEST(Placeholders, ExpandsKnownNamesAndKeepsOthers) {
  EXPECT_EQ(expand_placeholders("start -h {host} -p {port} -c {olcoach_port} {match} {logdir} {other}", "127.0.0.1",
                                6000, 6002, 3, "/tmp/l"),
            "start -h 127.0.0.1 -p 6000 -c 6002 3 /tmp/l {other}");
  EXPECT_EQ(expand_placeholders("unterminated {port", "h", 1, 2, 0, "d"), "unterminated {port");
}

TEST(ServerOutput, ReadsTheLastScoreAndDisconnects) {
  ServerOutcome o;
  EXPECT_TRUE(parse_server_output("Kick_off_left\nA player disconnected : (T 3)\n\tScore: 1 - 0\n"
                                  "half_time\n\tScore: 3 - 2\n",
                                  o));
  EXPECT_EQ(o.left_goals, 3);
  EXPECT_EQ(o.right_goals, 2);
  EXPECT_EQ(o.disconnects, 1);
  EXPECT_FALSE(parse_server_output("Segmentation fault\n", o));
  EXPECT_FALSE(parse_server_output("Score: x - 1\nScore: 2 -\n", o));
  EXPECT_TRUE(parse_server_output("Score:4-1", o));
  EXPECT_EQ(o.left_goals, 4);
  EXPECT_EQ(o.right_goals, 1);
}

TEST(RunSeries, PlaysMatchesInParallelAndMapsSides) {
  const auto out = std::filesystem::temp_directory_path() / "fullback_match_runner_test";
  std::filesystem::remove_all(out);
  RunnerConfig cfg;
  cfg.server = FAKE_SERVER;
  cfg.left_cmd = "sleep 60";   // teams that never finish: the runner must stop them
  cfg.right_cmd = "sleep 60";
  cfg.team_exit_grace_seconds = 0.2;
  cfg.matches = 4;
  cfg.jobs = 2;
  cfg.base_port = 29100;
  cfg.alternate_sides = true;
  cfg.right_team_delay_seconds = 0.05;
  cfg.timeout_seconds = 20;
  cfg.out_dir = out.string();
  int calls = 0;
  const auto results = run_series(cfg, [&](const std::vector<MatchResult>& done, int total) {
    ++calls;
    EXPECT_EQ(total, 4);
    EXPECT_LE(done.size(), 4u);
  });
  ASSERT_EQ(results.size(), 4u);
  EXPECT_EQ(calls, 4);
  for (const MatchResult& r : results) {
    ASSERT_TRUE(r.valid) << r.invalid_reason;
    EXPECT_EQ(r.disconnects, 1);
    // The fake server always reports left 2 - right 1; odd matches put us on the right.
    EXPECT_EQ(r.goals_for, r.index % 2 == 0 ? 2 : 1) << r.index;
    EXPECT_EQ(r.goals_against, r.index % 2 == 0 ? 1 : 2) << r.index;
    EXPECT_LT(r.wall_seconds, 15.0);
  }
  EXPECT_TRUE(std::filesystem::exists(out / "match_0" / "server.log"));
  std::filesystem::remove_all(out);
}

TEST(RunSeries, MissingScoreMakesTheMatchInvalid) {
  const auto out = std::filesystem::temp_directory_path() / "fullback_match_runner_test_invalid";
  RunnerConfig cfg;
  cfg.server = "true";
  cfg.left_cmd = "true";
  cfg.right_cmd = "true";
  cfg.matches = 1;
  cfg.right_team_delay_seconds = 0;
  cfg.out_dir = out.string();
  const auto results = run_series(cfg, nullptr);
  ASSERT_EQ(results.size(), 1u);
  EXPECT_FALSE(results[0].valid);
  EXPECT_EQ(results[0].invalid_reason, "no final score in server output");
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace fullback::match

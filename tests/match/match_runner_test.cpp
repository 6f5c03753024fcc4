#include <fullback/match/match_runner.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fullback/match/match_report.h>

#include "synthetic_rcg.h"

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

TEST(ServerOutput, CountsEachTeamsConnectedPlayers) {
  ServerOutcome o;
  std::string log = "A new (v19) online coach (Early) connected.\n";
  for (int u = 1; u <= 11; ++u) log += "A new (v19) player (Fullback " + std::to_string(u) + ") connected.\n";
  for (int u = 1; u <= 9; ++u) log += "A new (v18) player (HELIOS_base " + std::to_string(u) + ") connected.\n";
  log += "A player (HELIOS_base 3) reconnected.\nScore: 0 - 1\n";
  ASSERT_TRUE(parse_server_output(log, o));
  EXPECT_TRUE(o.saw_connections);
  EXPECT_EQ(o.team[0], "Fullback");
  EXPECT_EQ(o.team[1], "HELIOS_base");
  EXPECT_EQ(o.players[0], 11);
  EXPECT_EQ(o.players[1], 9);
  EXPECT_EQ(team_shortfall(o, 11), "team 'HELIOS_base' connected 9 of 11 players");
  EXPECT_EQ(team_shortfall(o, 9), "");
  EXPECT_EQ(team_shortfall(o, 0), "");

  // One team never came (its players all failed at start): not a match.
  ASSERT_TRUE(parse_server_output("A new (v19) player (Only 1) connected.\nScore: 25 - 0\n", o));
  EXPECT_EQ(team_shortfall(o, 11), "only one team ('Only') connected");
  // A server that lists no connections (the fake one below) is not judged.
  ASSERT_TRUE(parse_server_output("Score: 2 - 1\n", o));
  EXPECT_FALSE(o.saw_connections);
  EXPECT_EQ(team_shortfall(o, 11), "");
}

TEST(RunSeries, PlaysMatchesInParallelAndMapsSides) {
  const auto out = std::filesystem::temp_directory_path() / "fullback_match_runner_test";
  std::filesystem::remove_all(out);
  RunnerConfig cfg;
  cfg.server = FAKE_SERVER;
  // Teams that never finish: the runner must stop them (each says so in its log when it is).
  cfg.left_cmd = "trap 'echo stopped; exit 0' TERM; sleep 60 & wait";
  cfg.right_cmd = cfg.left_cmd;
  cfg.team_exit_grace_seconds = 1.0;  // time for the shells to set their trap on a loaded machine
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
    for (const char* log : {"team_l.log", "team_r.log"}) {
      std::ifstream in(out / ("match_" + std::to_string(r.index)) / log);
      std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      EXPECT_NE(text.find("stopped"), std::string::npos) << "match " << r.index << ": " << log << " was not stopped";
    }
    // No game log was written: shots are unknown, not zero.
    EXPECT_EQ(r.shots_for, -1);
    EXPECT_EQ(r.shots_against, -1);
    EXPECT_NE(r.shots_note.find("cannot open"), std::string::npos) << r.shots_note;
  }
  EXPECT_TRUE(std::filesystem::exists(out / "match_0" / "server.log"));
  std::filesystem::remove_all(out);
}

/// A log in which the left team has two shots (one on target) and the right team one.
std::string two_to_one_shots_log() {
  testing::SyntheticRcg g;
  g.players = {{'l', 9, 35.0, 0.0}, {'r', 9, -35.0, 3.0}};
  g.playmode("play_on");
  g.kick(0, 35.5, 0.0, 2.5, 0.0);
  g.playmode("goal_kick_r");
  g.show(47, 9, 0, 0);
  g.playmode("play_on");
  g.kick(0, 35.5, 0.0, 2.5, 7.5 / 6.8);  // just wide of the post
  g.playmode("goal_kick_r");
  g.show(47, 9, 0, 0);
  g.playmode("play_on");
  g.kick(1, -35.5, 3.0, -2.5, 0.0);
  g.show(0, 0, 0, 0);
  return g.text();
}

TEST(RunSeries, ShotsFromTheGameLogReachTheReportsForTheTeamUnderTest) {
  const auto out = std::filesystem::temp_directory_path() / "fullback_match_runner_test_shots";
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out);
  const auto rcg = out / "staged.rcg";
  {
    std::ofstream f(rcg);
    f << two_to_one_shots_log();
  }
  ::setenv("FAKE_RCG", rcg.c_str(), 1);
  RunnerConfig cfg;
  cfg.server = FAKE_SERVER;
  cfg.left_cmd = "true";
  cfg.right_cmd = "true";
  cfg.matches = 2;
  cfg.alternate_sides = true;
  cfg.base_port = 29200;
  cfg.right_team_delay_seconds = 0;
  cfg.team_exit_grace_seconds = 0.2;
  cfg.out_dir = (out / "series").string();
  const auto results = run_series(cfg, nullptr);
  ::unsetenv("FAKE_RCG");
  ASSERT_EQ(results.size(), 2u);
  ASSERT_TRUE(results[0].valid) << results[0].invalid_reason;
  EXPECT_TRUE(std::filesystem::exists(out / "series" / "match_0" / "match_0.rcg"));
  // Match 0: the team under test is left (2 shots, 1 on target); match 1 puts it on the right.
  EXPECT_EQ(results[0].shots_for, 2);
  EXPECT_EQ(results[0].shots_against, 1);
  EXPECT_EQ(results[0].shots_on_target_for, 1);
  EXPECT_EQ(results[0].shots_on_target_against, 1);
  EXPECT_TRUE(results[0].shots_note.empty()) << results[0].shots_note;
  EXPECT_EQ(results[1].shots_for, 1);
  EXPECT_EQ(results[1].shots_against, 2);
  EXPECT_EQ(results[0].cycles, 9);  // the staged log's last show: 3 x (kick: 2 shows, 1 more)

  const MatchSummary s = summarize(results);
  std::ostringstream json, table;
  write_json(json, {"A", "B", "fake", 30}, s, results);
  write_console_table(table, {"A", "B", "fake", 30}, s);
  EXPECT_NE(json.str().find("\"avg_shots_for\": 1.5000, \"avg_shots_against\": 1.5000"), std::string::npos)
      << json.str();
  EXPECT_NE(json.str().find("\"side\": \"l\", \"shots_for\": 2, \"shots_against\": 1"), std::string::npos)
      << json.str();
  EXPECT_NE(json.str().find("\"side\": \"r\", \"shots_for\": 1, \"shots_against\": 2"), std::string::npos)
      << json.str();
  EXPECT_NE(table.str().find("avg shots for/against   1.50 / 1.50"), std::string::npos) << table.str();
  std::filesystem::remove_all(out);
}

TEST(ApplyGameLog, AnUnreadableLogLeavesShotsUnknown) {
  MatchResult r;
  r.valid = true;
  RcgShotReport log;
  log.read.error = "x.rcg: cannot open game log";
  apply_game_log(log, "A", "B", r);
  EXPECT_EQ(r.shots_for, -1);
  EXPECT_EQ(r.shots_against, -1);
  EXPECT_EQ(r.shots_note, log.read.error);
  log.read.ok = true;  // readable but empty (the server died before the first cycle)
  apply_game_log(log, "A", "B", r);
  EXPECT_EQ(r.shots_for, -1);
}

TEST(ApplyGameLog, TeamNamesInTheLogCorrectTheSides) {
  RcgShotReport log;
  log.read.ok = true;
  log.read.stats.shows = 10;
  log.left_team = "Opp";
  log.right_team = "Ours";  // the team under test connected late and got the right side
  log.shots.side[0].shots = 5;
  log.shots.side[1].shots = 2;
  MatchResult r;
  r.valid = true;
  r.goals_for = 3;  // as read with the assumed sides: left 3 - right 1
  r.goals_against = 1;
  apply_game_log(log, "Ours", "Opp", r);
  EXPECT_TRUE(r.under_test_on_right);
  EXPECT_EQ(r.goals_for, 1);
  EXPECT_EQ(r.goals_against, 3);
  EXPECT_EQ(r.shots_for, 2);
  EXPECT_EQ(r.shots_against, 5);

  MatchResult unnamed;  // labels that are not the teams' names change nothing
  unnamed.goals_for = 3;
  apply_game_log(log, "left", "right", unnamed);
  EXPECT_FALSE(unnamed.under_test_on_right);
  EXPECT_EQ(unnamed.goals_for, 3);
  EXPECT_EQ(unnamed.shots_for, 5);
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

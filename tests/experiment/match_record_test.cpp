#include <fullback/experiment/match_record.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fullback::experiment {
namespace {

namespace fs = std::filesystem;

TEST(TeamLatency, ReadsThePlayersSummaryLines) {
  const auto t = read_team_latency(
      "fullback-player A 1: cycles=600 missed=0 late=0 lost_commands=0 errors=0 parse_failures=0 latency_p50_ms=0.200 latency_p99_ms=2.000\n"
      "[plugin] player 1 role 'goalie' ...\n"
      "fullback-player A 2: cycles=600 missed=0 late=0 lost_commands=0 errors=0 parse_failures=0 latency_p50_ms=0.400 latency_p99_ms=6.000\n"
      "fullback-player A ?: cycles=0 missed=0 late=0 lost_commands=0 errors=0 parse_failures=0 latency_p50_ms=0.000 latency_p99_ms=0.000\n"
      "fullback-player A 3: cycles=600 missed=0 late=0 lost_commands=0 errors=0 parse_failures=0\n");
  EXPECT_EQ(t.players, 2) << "one never played, one is an older player without latency";
  EXPECT_DOUBLE_EQ(t.p50_ms, 0.3);
  EXPECT_DOUBLE_EQ(t.p99_ms, 4.0);
  EXPECT_DOUBLE_EQ(t.max_p99_ms, 6.0);
  EXPECT_EQ(read_team_latency("HELIOS_base: started\n").players, 0);
}

TEST(MatchRecord, RoundTripsAndRejectsPartialFiles) {
  const fs::path dir = fs::temp_directory_path() / "fullback_match_record_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  MatchRecord r;
  r.result.index = 5;
  r.result.valid = true;
  r.result.goals_for = 2;
  r.result.goals_against = 1;
  r.result.shots_for = 7;
  r.result.shots_against = -1;
  r.result.under_test_on_right = true;
  r.result.cycles = 6000;
  r.result.shots_note = "no log\nsecond line";
  r.half_time_seconds = 300;
  r.server = "/x/fullback-sim";
  r.opponent = "Opp";
  r.arm_latency = {11, 0.25, 3.5, 9.0};
  r.contests_read = true;
  r.contests = 4;
  r.contests_won = 3;
  r.contests_lost = 1;
  write_record(dir / "result.txt", r);
  EXPECT_FALSE(fs::exists(dir / "result.txt.tmp"));
  const auto back = read_record(dir / "result.txt");
  ASSERT_TRUE(back);
  EXPECT_EQ(back->result.index, 5);
  EXPECT_TRUE(back->result.valid);
  EXPECT_EQ(back->result.goals_for, 2);
  EXPECT_EQ(back->result.shots_against, -1);
  EXPECT_TRUE(back->result.under_test_on_right);
  EXPECT_EQ(back->result.shots_note, "no log second line");
  EXPECT_EQ(back->half_time_seconds, 300);
  EXPECT_EQ(back->server, "/x/fullback-sim");
  EXPECT_EQ(back->opponent, "Opp");
  EXPECT_EQ(back->arm_latency.players, 11);
  EXPECT_DOUBLE_EQ(back->arm_latency.p99_ms, 3.5);
  EXPECT_EQ(back->contests_won, 3);

  // Cut short (a killed run) or foreign: not a record, the match is played again.
  std::string text;
  {
    std::ifstream in(dir / "result.txt");
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(dir / "cut.txt") << text.substr(0, text.size() / 2);
  EXPECT_FALSE(read_record(dir / "cut.txt"));
  std::ofstream(dir / "other.txt") << "something else\nend\n";
  EXPECT_FALSE(read_record(dir / "other.txt"));
  EXPECT_FALSE(read_record(dir / "missing.txt"));
  fs::remove_all(dir);
}

TEST(MatchRecord, ContestsFromTheArmsSide) {
  KickContestReport log;
  log.ok = true;
  log.stats.contests = 5;
  log.stats.won = {3, 1};
  MatchRecord r;
  apply_contests(log, true, r);
  EXPECT_EQ(r.contests_won, 1);
  EXPECT_EQ(r.contests_lost, 3);
  apply_contests(log, false, r);
  EXPECT_EQ(r.contests_won, 3);
}

}  // namespace
}  // namespace fullback::experiment

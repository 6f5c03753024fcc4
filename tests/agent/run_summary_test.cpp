#include <fullback/agent/run_summary.h>

#include <gtest/gtest.h>

using namespace fullback::agent;

TEST(RunSummary, FormatsOneLine) {
  RunSummary s;
  s.cycles = 6000;
  s.missed = 1;
  s.late = 2;
  s.lost_commands = 3;
  s.errors = 4;
  s.parse_failures = 5;
  s.latency_p50_ms = 0.25;
  s.latency_p99_ms = 12.5;
  EXPECT_EQ(format_summary("Team", "7", s),
            "fullback-player Team 7: cycles=6000 missed=1 late=2 lost_commands=3 errors=4 parse_failures=5"
            " latency_p50_ms=0.250 latency_p99_ms=12.500");
}

TEST(RunSummary, InitErrorsHaveClearMessages) {
  const auto full = describe_init_error("no_more_player_or_goalie_or_illegal_client_version", "Red");
  EXPECT_NE(full.message.find("full"), std::string::npos);
  EXPECT_EQ(full.exit_code, kExitInitRefused);
  EXPECT_NE(describe_init_error("no_more_team", "Red").message.find("two other teams"), std::string::npos);
  EXPECT_NE(describe_init_error("cannot_reconnect_while_playon", "Red").message.find("play_on"), std::string::npos);
  EXPECT_NE(describe_init_error("something_new", "Red").message.find("something_new"), std::string::npos);
}

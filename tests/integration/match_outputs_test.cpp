// The readers the match tests judge by: they must see each kind of trouble, or the match tests
// could not fail.
#include <gtest/gtest.h>

#include "match_outputs.h"

namespace fullback::integration {
namespace {

TEST(ConsoleReport, ReadsSummariesSlotStatisticsAndProblems) {
  const auto c = read_console(
      "fullback-team: started player 1 (goalie), pid 12\n"
      "[plugin] player 1 runs role 'goalie' of /x/starter.toml\n"
      "fullback-player Fullback 1: cycles=210 missed=2 late=1 lost_commands=3 errors=4 parse_failures=5\n"
      "[plugin] player 1 kick slot: calls=7 exceptions=1 overruns=2 fallbacks=3 fwm_missing=4 max_ms=0.25\n"
      "[plugin] player 9 role 'forward' kick slot: plugin 'chain' threw: boom; using the fallback (1 so far)\n"
      "fullback-team: player pid 33 ended with exit code 6\n"
      "fullback-player My-Team ?: cycles=0 missed=0 late=0 lost_commands=0 errors=0 parse_failures=0\n"
      "fullback-player Fullback 4: no message from the server for 5 s; leaving\n"
      "core/world/src/x.cpp:12:5: runtime error: signed integer overflow\n");
  ASSERT_EQ(c.summaries.size(), 2u);
  const PlayerSummary& s = c.summaries[0];
  EXPECT_EQ(s.team, "Fullback");
  EXPECT_EQ(s.who, "1");
  EXPECT_EQ(s.cycles, 210);
  EXPECT_EQ(s.missed, 2);
  EXPECT_EQ(s.late, 1);
  EXPECT_EQ(s.lost_commands, 3);
  EXPECT_EQ(s.errors, 4);
  EXPECT_EQ(s.parse_failures, 5);
  EXPECT_EQ(c.summaries[1].team, "My-Team");
  EXPECT_EQ(c.summaries[1].who, "?");
  ASSERT_EQ(c.slots.size(), 1u);
  EXPECT_EQ(c.slots[0].unum, 1);
  EXPECT_EQ(c.slots[0].slot, "kick");
  EXPECT_EQ(c.slots[0].calls, 7);
  EXPECT_EQ(c.slots[0].exceptions, 1);
  EXPECT_EQ(c.slots[0].overruns, 2);
  EXPECT_EQ(c.slots[0].fallbacks, 3);
  EXPECT_EQ(c.slots[0].fwm_missing, 4);
  EXPECT_DOUBLE_EQ(c.slots[0].max_ms, 0.25);
  ASSERT_EQ(c.problems.size(), 4u);
  EXPECT_NE(c.problems[0].find("threw: boom"), std::string::npos);
  EXPECT_NE(c.problems[1].find("exit code 6"), std::string::npos);
  EXPECT_NE(c.problems[2].find("leaving"), std::string::npos);
  EXPECT_NE(c.problems[3].find("runtime error"), std::string::npos);
}

TEST(ConsoleReport, CutSummariesAreProblemsOtherLinesAreNot) {
  const auto c = read_console(
      "fullback-player Fullback 3: cycles=12 missed=0\n"          // cut short
      "fullback-player Fullback 3: cycles=x missed=0 late=0 lost_commands=0 errors=0 parse_failures=0\n"
      "A new (v19) player (Fullback 3) connected.\n");
  EXPECT_TRUE(c.summaries.empty());
  EXPECT_EQ(c.problems.size(), 2u) << "a summary that does not read is itself a problem";
}

TEST(SimResult, ReadsTheSimsJson) {
  const SimResult r = read_sim_result(R"({
  "teams": {"left": "A", "right": "B"},
  "score": {"left": 2, "right": 1},
  "cycles": 200,
  "steps": 233,
  "missed_cycles": 3,
  "end_reason": "game_over",
  "disconnects": [{"side": "l", "unum": 4, "time": 50, "reason": "bye", "during_game": true},
                  {"side": "r", "unum": 2, "time": 200, "reason": "bye", "during_game": false}]
})");
  EXPECT_EQ(r.team_l, "A");
  EXPECT_EQ(r.team_r, "B");
  EXPECT_EQ(r.score_l, 2);
  EXPECT_EQ(r.score_r, 1);
  EXPECT_EQ(r.cycles, 200);
  EXPECT_EQ(r.steps, 233);
  EXPECT_EQ(r.missed_cycles, 3);
  EXPECT_EQ(r.end_reason, "game_over");
  EXPECT_EQ(r.disconnects, 2);
  EXPECT_EQ(r.disconnects_during_game, 1);
  EXPECT_THROW(read_sim_result("{\"cycles\": 3}"), std::runtime_error);
  EXPECT_THROW(read_sim_result("not json"), std::runtime_error);
}

TEST(GameLogSummary, CountsShowsPlayersKicksAndBallTravel) {
  const auto g = read_game_log(
      "ULG6\n"
      "(playmode 0 before_kick_off)\n"
      "(show 0 ((b) 0 0 0 0)"
      " ((l 1) 0 0x9 -50 0 0 0 0 0 (v h 90) (fp 0 0) (s 8000 1 1 130600) (c 0 0 0 0 0 0 0 0 0 0 0 0))"
      " ((r 1) 0 0 3 -37 0 0 0 0 (v h 90) (fp 0 0) (s 8000 1 1 130600) (c 0 0 0 0 0 0 0 0 0 0 0 0)))\n"
      "(show 1 ((b) 3 4 0 0)"
      " ((l 1) 0 0x1 -50 0 0 0 0 0 (v h 90) (fp 0 0) (s 8000 1 1 130600) (f r 1) (c 2 0 0 0 0 0 0 0 0 0 0 0))"
      " ((r 1) 2 0x3 10 0 0 0 0 0 1.5 2 (v h 90) (fp 0 0) (s 8000 1 1 130600) (c 1 0 0 0 0 0 0 0 0 0 0 0)))\n"
      "(playmode 2 time_over)\n"
      "(show 2 ((b) 3 4 0 0)"
      " ((l 1) 0 0 -3 -37 0 0 0 0 (v h 90) (fp 0 0) (s 8000 1 1 130600) (c 0 0 0 0 0 0 0 0 0 0 0 0))"
      " ((r 1) 0 0 3 -37 0 0 0 0 (v h 90) (fp 0 0) (s 8000 1 1 130600) (c 0 0 0 0 0 0 0 0 0 0 0 0)))\n");
  EXPECT_EQ(g.shows, 3);
  EXPECT_EQ(g.last_time, 2);
  EXPECT_TRUE(g.time_over);
  EXPECT_EQ(g.left_players, 1);
  EXPECT_EQ(g.right_players, 1);
  EXPECT_EQ(g.kicks, 3);
  EXPECT_DOUBLE_EQ(g.ball_max_dist, 5.0);
  EXPECT_DOUBLE_EQ(g.ball_path, 5.0);

  const auto empty = read_game_log("ULG6\n(show 0 ((b) 0 0 0 0) ((l 1) 0 0 -3 -37 0 0 0 0 (v h 90) (c 0 0 0)))\n");
  EXPECT_FALSE(empty.time_over);
  EXPECT_EQ(empty.left_players, 0);
  EXPECT_EQ(empty.kicks, 0);
}

}  // namespace
}  // namespace fullback::integration

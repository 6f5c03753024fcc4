#include <fullback/analysis/match_analysis.h>

#include <gtest/gtest.h>

#include <fullback/match/shot_counter.h>

#include "staged_match.h"

namespace fullback::analysis {
namespace {

using testing::StagedMatch;

/// Left passes 2 -> 3, 3's pass is cut out by right 5, who dribbles and plays a long ball to 9
/// behind left's last defender; 9 scores from 12.5 m.
struct CounterAttack {
  StagedMatch m;
  std::size_t l1, l2, l3, l4, r5, r9;
  bool staged = true;

  CounterAttack() {
    l1 = m.add('l', 1, -50, 0);
    l2 = m.add('l', 2, -15.5, 0);
    l3 = m.add('l', 3, -5, 0.3);
    l4 = m.add('l', 4, -35, -8);
    r5 = m.add('r', 5, 5, 0.3);
    r9 = m.add('r', 9, -40, 3);
    m.place_ball(-15, 0);
    m.playmode("play_on");
    m.hold();
    m.kick(l2, 2.0, 0);
    staged &= m.roll_to(l3);
    m.kick(l3, 1.5, 0);
    staged &= m.roll_to(r5);
    m.kick(r5, -0.7, 0);
    m.follow(r5);
    m.kick(r5, -0.7, 0);
    m.follow(r5);
    const double dx = -40 - m.ball_x(), dy = 3 - m.ball_y();
    const double len = std::hypot(dx, dy);
    m.kick(r5, 2.9 * dx / len, 2.9 * dy / len);
    staged &= m.roll_to(r9);
    m.kick(r9, -2.5, -0.2);
    m.idle(6);
    m.playmode("goal_r");
    m.hold();
    m.playmode("kick_off_l");
    m.hold();
  }
};

TEST(MatchAnalysis, CountsPassesInterceptionsAndDribbles) {
  CounterAttack c;
  ASSERT_TRUE(c.staged);
  const MatchAnalysis a = analyse_rcg_text(c.m.rcg.text());
  ASSERT_TRUE(a.ok) << a.error;
  const SideStats& left = a.side[0];
  const SideStats& right = a.side[1];
  EXPECT_EQ(left.passes, 2);
  EXPECT_EQ(left.passes_completed, 1);
  EXPECT_EQ(left.passes_intercepted, 1);
  EXPECT_DOUBLE_EQ(left.pass_success, 0.5);
  EXPECT_EQ(right.interceptions, 1);
  EXPECT_EQ(right.passes, 1);
  EXPECT_EQ(right.passes_completed, 1);
  EXPECT_EQ(right.dribbles, 1);
  EXPECT_NEAR(right.dribble_metres, 1.4, 0.05);
  EXPECT_EQ(left.tackles_won + right.tackles_won, 0);
  EXPECT_GT(right.possession, left.possession);  // the long ball rolls for many cycles
  EXPECT_LE(left.possession + right.possession, 1.0);
}

TEST(MatchAnalysis, RecordsHowTheGoalWasMade) {
  CounterAttack c;
  ASSERT_TRUE(c.staged);
  const MatchAnalysis a = analyse_rcg_text(c.m.rcg.text());
  ASSERT_EQ(a.goals.size(), 1u);
  const GoalRecord& g = a.goals[0];
  EXPECT_EQ(g.scorer_side, RcgSide::Right);
  EXPECT_EQ(g.scorer, 9);
  EXPECT_EQ(g.won_by, "interception");
  EXPECT_NEAR(g.won_at.x, -5.0, 1.2);  // right's frame: log x ~ 5 mirrored
  EXPECT_EQ(g.lost_by, 3);             // left 3's pass was cut out
  EXPECT_NEAR(g.lost_at.x, 5.0, 1.5);
  EXPECT_EQ(g.passes, 1);
  EXPECT_EQ(g.finish, "through_ball");
  ASSERT_EQ(g.steps.size(), 3u);
  EXPECT_EQ(g.steps[0].kind, AttackStep::Kind::Dribble);
  EXPECT_EQ(g.steps[1].kind, AttackStep::Kind::Pass);
  EXPECT_EQ(g.steps[1].to_unum, 9);
  EXPECT_TRUE(g.steps[1].receiver_behind_line);
  EXPECT_EQ(g.steps[2].kind, AttackStep::Kind::Shot);
  // At the shot: left 4 (the deepest, log (-35, -8)) is not goal-side; the goalie is at (50, 0)
  // in the scorer's frame, 0.3 m or so off the ball-goal line.
  EXPECT_EQ(g.defenders_goal_side, 0);
  EXPECT_NEAR(g.last_line_x, 35.0, 1e-6);
  EXPECT_NEAR(g.goalie.x, 50.0, 1e-6);
  EXPECT_LT(g.goalie_off_line, 1.0);
  ASSERT_EQ(a.side[1].shot_list.size(), 1u);
  const ShotRecord& s = a.side[1].shot_list[0];
  EXPECT_NEAR(g.nearest_defender, std::hypot(35 - s.from.x, 8 - s.from.y), 1e-6);
  EXPECT_TRUE(s.on_target);
  EXPECT_TRUE(s.goal);
  EXPECT_NEAR(s.distance, 12.5, 1.2);
  EXPECT_EQ(a.side[1].shots, 1);
}

TEST(MatchAnalysis, AGoalStraightFromARestartIsWonByTheRestart) {
  StagedMatch m;
  const auto l7 = m.add('l', 7, 36, 0);
  m.add('r', 1, 50, 5);
  m.place_ball(36.5, 0);
  m.playmode("free_kick_l");
  m.hold();
  m.kick(l7, 2.5, 0.1);
  m.playmode("play_on");
  m.idle(12);
  m.playmode("goal_l");
  m.hold();
  const MatchAnalysis a = analyse_rcg_text(m.rcg.text());
  ASSERT_TRUE(a.ok) << a.error;
  ASSERT_EQ(a.goals.size(), 1u);
  EXPECT_EQ(a.goals[0].won_by, "restart:free_kick_l");
  EXPECT_EQ(a.goals[0].lost_by, 0) << "nobody lost it: the restart gave it";
  EXPECT_EQ(a.goals[0].finish, "set_piece");
}

TEST(MatchAnalysis, LongShotsAndOwnGoalsAreLabelled) {
  StagedMatch m;
  const auto l9 = m.add('l', 9, 20, 0);
  m.add('r', 1, 50, 0);
  m.place_ball(20.5, 0);
  m.playmode("play_on");
  m.hold();
  m.kick(l9, 2.8, 0.1);
  m.idle(20);
  m.playmode("goal_l");
  m.hold();
  const MatchAnalysis a = analyse_rcg_text(m.rcg.text());
  ASSERT_EQ(a.goals.size(), 1u);
  EXPECT_EQ(a.goals[0].finish, "long_shot");
  EXPECT_EQ(a.goals[0].won_by, "loose_ball");

  StagedMatch own;
  const auto r2 = own.add('r', 2, 40, 0);
  own.place_ball(40.5, 0);
  own.playmode("play_on");
  own.hold();
  own.kick(r2, 2.0, 0);  // right 2 plays the ball into its own goal (the right defends +x)
  own.idle(1);
  const MatchAnalysis b = analyse_rcg_text(own.rcg.text() + "(playmode 30 goal_l)\n");
  ASSERT_EQ(b.goals.size(), 1u);
  EXPECT_EQ(b.goals[0].finish, "own_goal");  // left scored, but only the right touched the ball
  EXPECT_TRUE(b.goals[0].steps.empty());
}

TEST(MatchAnalysis, CountsOffsidesCatchesAndOutOfPlayPasses) {
  StagedMatch m;
  const auto l7 = m.add('l', 7, 0, 0);
  m.add('r', 1, 50, 0);
  m.place_ball(0.5, 0);
  m.playmode("play_on");
  m.hold();
  m.kick(l7, 0, 2.5);  // out over the touch line
  m.idle(12);
  m.playmode("kick_in_r");
  m.hold();
  m.playmode("offside_l");
  m.hold();
  m.playmode("goalie_catch_ball_r");
  m.hold();
  m.playmode("back_pass_l");
  m.hold();
  m.playmode("free_kick_r");  // the back pass's free kick: not a catch
  m.hold();
  m.playmode("play_on");
  m.hold();
  m.playmode("free_kick_l");  // fullback-sim: a catch goes from play on to the free kick
  m.hold();
  m.playmode("foul_charge_r");
  m.hold();
  const MatchAnalysis a = analyse_rcg_text(m.rcg.text());
  ASSERT_TRUE(a.ok);
  EXPECT_EQ(a.side[0].passes, 1);
  EXPECT_EQ(a.side[0].passes_out, 1);
  EXPECT_EQ(a.side[0].passes_completed, 0);
  EXPECT_EQ(a.side[0].offsides, 1);
  EXPECT_EQ(a.side[1].offsides, 0);
  EXPECT_EQ(a.side[1].goalie_catches, 1);
  EXPECT_EQ(a.side[0].goalie_catches, 1);
  EXPECT_EQ(a.side[0].fouls, 1);
  EXPECT_EQ(a.side[1].fouls, 1);
}

TEST(MatchAnalysis, MeasuresHowLongAPlayerKeepsTheBall) {
  StagedMatch m;
  m.add('l', 8, 0.5, 0);  // 0.5 m from the ball: within his kickable area
  m.add('r', 6, 6, 0);
  m.place_ball(0, 0);
  m.playmode("play_on");
  for (int i = 0; i < 30; ++i) m.hold();
  m.rcg.players[0].x = 5.5;  // he leaves it; their 6 is nearer, but not within reach
  for (int i = 0; i < 5; ++i) m.hold();
  const MatchAnalysis a = analyse_rcg_text(m.rcg.text());
  EXPECT_EQ(a.side[0].control_cycles, 30);
  EXPECT_EQ(a.side[0].longest_control, 30);
  EXPECT_EQ(a.side[1].control_cycles, 0);
}

TEST(MatchAnalysis, StaminaIsSampledPerSpan) {
  StagedMatch m;
  m.add('l', 2, 0, 0);
  m.add('r', 2, 10, 0);
  m.place_ball(0, 20);
  m.playmode("play_on");
  for (int i = 0; i < 30; ++i) m.hold();
  AnalysisOptions o;
  o.stamina_span_cycles = 10;
  const MatchAnalysis a = analyse_rcg_text(m.rcg.text(), o);
  ASSERT_EQ(a.side[0].stamina.size(), 4u);  // cycles 1..30: spans from 0, 10, 20, 30
  EXPECT_EQ(a.side[0].stamina[1].from_cycle, 10);
  EXPECT_DOUBLE_EQ(a.side[0].stamina[1].mean, 1.0);  // the staged players show stamina 8000 of 8000
  EXPECT_EQ(a.side[0].stamina[1].tired, 0);
}

TEST(MatchAnalysis, ReadsAFullbackSimGoal) {
  const std::string path = FULLBACK_MATCH_TEST_DATA "/fullback_sim_goal.rcg";
  const MatchAnalysis a = analyse_rcg(path);
  ASSERT_TRUE(a.ok) << a.error;
  const auto shots = match::count_shots(path);
  EXPECT_EQ(a.side[0].goals, shots.score_left);
  EXPECT_EQ(a.side[0].shots, shots.shots.left().shots);
  EXPECT_EQ(a.side[1].shots, shots.shots.right().shots);
  ASSERT_EQ(a.goals.size(), 1u);
  EXPECT_EQ(a.goals[0].scorer_side, RcgSide::Left);
  EXPECT_EQ(a.goals[0].scorer, 10);
  EXPECT_EQ(a.goals[0].steps.back().kind, AttackStep::Kind::Shot);
  ASSERT_FALSE(a.side[0].shot_list.empty());
  EXPECT_TRUE(a.side[0].shot_list.back().goal);
  EXPECT_LT(a.side[0].shot_list.back().distance, 10.0);
  ASSERT_FALSE(a.side[0].stamina.empty());
  for (const StaminaSample& s : a.side[0].stamina) {
    EXPECT_GT(s.mean, 0.0);
    EXPECT_LE(s.mean, 1.0);
    EXPECT_LE(s.min, s.mean);
  }
}

TEST(MatchAnalysis, ReadsAnRcssserverLog) {
  const std::string path = FULLBACK_MATCH_TEST_DATA "/rcssserver_shot.rcg";
  const MatchAnalysis a = analyse_rcg(path);
  ASSERT_TRUE(a.ok) << a.error;
  const auto shots = match::count_shots(path);
  EXPECT_EQ(a.side[0].shots, shots.shots.left().shots);
  EXPECT_EQ(a.side[0].shots_on_target, shots.shots.left().on_target);
  EXPECT_EQ(a.cycles, shots.last_time);
  EXPECT_EQ(a.side[0].team, shots.left_team);
  EXPECT_TRUE(a.goals.empty());
  EXPECT_GT(a.side[0].kicks + a.side[1].kicks, 0);
}

TEST(MatchAnalysis, AMissingLogIsAnErrorNamingIt) {
  const MatchAnalysis a = analyse_rcg("/nonexistent/match_9.rcg");
  EXPECT_FALSE(a.ok);
  EXPECT_NE(a.error.find("/nonexistent/match_9.rcg"), std::string::npos);
  const MatchAnalysis b = analyse_rcg_text("not a game log\n(show 1 ((b) 0 0 0 0))\n");
  EXPECT_FALSE(b.ok);
  EXPECT_TRUE(b.goals.empty());
}

}  // namespace
}  // namespace fullback::analysis

#include <fullback/match/shot_counter.h>

#include <gtest/gtest.h>

#include <vector>

#include "synthetic_rcg.h"

namespace fullback::match {
namespace {

using testing::SyntheticRcg;

const std::string kData = FULLBACK_MATCH_TEST_DATA;

/// Keeps the shot list as well as the totals.
struct ShotList : ShotCounter {
  using ShotCounter::ShotCounter;
  std::vector<ShotEvent> shots;
  void on_shot(const ShotEvent& e) override { shots.push_back(e); }
};

/// l9 near the right goal, r9 near the left goal, l7 in midfield.
SyntheticRcg attackers() {
  SyntheticRcg g;
  g.players = {{'l', 9, 35.0, 0.0}, {'r', 9, -35.0, 3.0}, {'l', 7, 0.0, 10.0}};
  g.playmode("play_on");
  return g;
}

TEST(ShotCounter, AKickTowardsTheGoalIsAShotAndAPassIsNot) {
  SyntheticRcg g = attackers();
  g.kick(0, 35.5, 0.0, 2.5, 0.3);   // l9 shoots: crosses x=52.5 at y ~ 2.2
  g.show(0, 0, 0, 0);
  g.kick(2, 0.5, 10.0, 2.0, -1.5);  // l7 passes sideways: nowhere near the goal
  g.show(0, 0, 0, 0);
  const RcgShotReport r = count_shots_text(g.text());
  ASSERT_TRUE(r.read.ok) << r.read.error;
  EXPECT_EQ(r.read.stats.skipped, 0);
  EXPECT_EQ(r.shots.kicks, 2);
  EXPECT_EQ(r.shots.left().shots, 1);
  EXPECT_EQ(r.shots.left().on_target, 1);
  EXPECT_EQ(r.shots.left().goals, 0);
  EXPECT_EQ(r.shots.right().shots, 0);
  EXPECT_EQ(r.left_team, "Ours");
}

TEST(ShotCounter, AttributesShotsToTheKickersSideAndDirection) {
  SyntheticRcg g = attackers();
  g.kick(1, -35.5, 3.0, -2.5, 0.0);  // r9 shoots at the left goal
  g.show(0, 0, 0, 0);
  g.kick(1, -35.5, 3.0, 2.5, 0.0);   // r9 kicks towards the far (its own) goal: no shot
  g.show(0, 0, 0, 0);
  ShotList list;
  ASSERT_TRUE(read_rcg_text(g.text(), list).ok);
  EXPECT_EQ(list.stats().right().shots, 1);
  EXPECT_EQ(list.stats().left().shots, 0);
  ASSERT_EQ(list.shots.size(), 1u);
  EXPECT_EQ(list.shots[0].side, RcgSide::Right);
  EXPECT_EQ(list.shots[0].unum, 9);
  EXPECT_EQ(list.shots[0].time, 1);
  EXPECT_NEAR(list.shots[0].y_at_goal_line, 3.0, 1e-9);
}

TEST(ShotCounter, TheMarginSeparatesNearMissesFromWideKicks) {
  // From (35.5, 0) the ball needs a path factor 17/vx to reach the line; vy sets where.
  auto y_at_line = [](double vx, double vy) { return vy * (17.0 / vx); };
  SyntheticRcg g = attackers();
  g.kick(0, 35.5, 0.0, 2.5, 7.5 / y_at_line(2.5, 1.0));  // 7.5 m: outside the post, inside 1 m
  g.playmode("goal_kick_r");  // the ball went out; a new play mode starts a new shot
  g.show(47, 9, 0, 0);
  g.playmode("play_on");
  g.kick(0, 35.5, 0.0, 2.5, 8.5 / y_at_line(2.5, 1.0));  // 8.5 m: wide
  g.show(0, 0, 0, 0);
  const RcgShotReport r = count_shots_text(g.text());
  EXPECT_EQ(r.shots.left().shots, 1);
  EXPECT_EQ(r.shots.left().on_target, 0);

  ShotOptions wide;
  wide.goal_margin = 2.0;
  EXPECT_EQ(count_shots_text(g.text(), wide).shots.left().shots, 2);
}

TEST(ShotCounter, ASlowKickThatStopsShortIsNoShot) {
  SyntheticRcg g = attackers();
  g.kick(0, 35.5, 0.0, 0.8, 0.0);  // reaches about 35.5 + 0.8 / 0.06 = 48.8 < 52.5
  g.show(0, 0, 0, 0);
  const RcgShotReport r = count_shots_text(g.text());
  EXPECT_EQ(r.shots.kicks, 1);
  EXPECT_EQ(r.shots.left().shots, 0);
}

TEST(ShotCounter, AKickCounterNeedsTheBallInKickableRange) {
  SyntheticRcg g = attackers();
  g.players[0].x = 30.0;  // 5.5 m from the ball: its kick command cannot have touched it
  g.kick(0, 35.5, 0.0, 2.5, 0.0);
  const RcgShotReport r = count_shots_text(g.text());
  EXPECT_EQ(r.shots.kicks, 0);
  EXPECT_EQ(r.shots.left().shots, 0);
}

TEST(ShotCounter, AVelocityJumpNearAPlayerCountsWithoutAKickCounter) {
  SyntheticRcg g = attackers();
  g.kick(0, 35.5, 0.0, 2.5, 0.0, /*count=*/false);
  const RcgShotReport r = count_shots_text(g.text());
  EXPECT_EQ(r.shots.kicks, 1);
  EXPECT_EQ(r.shots.left().shots, 1);
}

TEST(ShotCounter, NoKicksWhilePlayIsStopped) {
  SyntheticRcg g = attackers();
  g.playmode("before_kick_off");
  g.kick(0, 35.5, 0.0, 2.5, 0.0);
  const RcgShotReport r = count_shots_text(g.text());
  EXPECT_EQ(r.shots.kicks, 0);
  EXPECT_EQ(r.shots.left().shots, 0);
}

TEST(ShotCounter, RepeatedKicksOfOnePlayerAreOneShotButLaterOnesAreNew) {
  SyntheticRcg g = attackers();
  g.show(35.5, 0, 0, 0);
  ++g.players[0].kicks;
  g.players[0].x = 36.5;               // the kicker follows the ball
  g.show(37.0, 0, 1.5 * 0.94, 0);      // first kick of a two-step kick, already heading for goal
  ++g.players[0].kicks;
  g.show(39.5, 0, 2.5 * 0.94, 0);      // the second, harder one: the same shot
  const RcgShotReport once = count_shots_text(g.text());
  EXPECT_EQ(once.shots.kicks, 2);
  EXPECT_EQ(once.shots.left().shots, 1);

  g.players[0].x = 44.5;
  for (int i = 0; i < 15; ++i) g.show(45, 0, 0, 0);  // much later (a rebound), the same player again
  ++g.players[0].kicks;
  g.show(47.5, 0, 2.5 * 0.94, 0);
  EXPECT_EQ(count_shots_text(g.text()).shots.left().shots, 2);
}

TEST(ShotCounter, AKickByTheOtherSideInBetweenStartsANewShot) {
  SyntheticRcg g = attackers();
  g.players[1].x = 38.5;  // r9 stands where the first shot passes
  g.players[1].y = 0.0;
  g.kick(0, 35.5, 0.0, 2.5, 0.0);  // ball at 38 after the kick
  ++g.players[1].kicks;            // r9 blocks: the ball comes back to l9
  g.players[0].x = 36.5;
  g.show(37.0, 0, -0.94, 0);
  ++g.players[0].kicks;            // l9 again, 2 cycles after its first shot
  g.show(39.5, 0, 2.35, 0);
  const RcgShotReport r = count_shots_text(g.text());
  EXPECT_EQ(r.shots.kicks, 3);
  EXPECT_EQ(r.shots.left().shots, 2);
}

TEST(ShotCounter, AGoalAfterADuelKickGoesToTheScoringSide) {
  SyntheticRcg g = attackers();
  g.players[1].x = 36.0;  // r9 kicks the ball in the same cycle as l9
  g.players[1].y = 0.5;
  g.show(35.5, 0, 0, 0);
  ++g.players[0].kicks;
  ++g.players[1].kicks;
  g.show(38.0, 0, 2.35, 0);
  g.show(40.2, 0, 2.2, 0);
  g.playmode("goal_l");
  g.show(52.6, 0, 0, 0);
  const RcgShotReport r = count_shots_text(g.text());
  EXPECT_EQ(r.shots.kicks, 2);
  EXPECT_EQ(r.shots.left().shots, 1);
  EXPECT_EQ(r.shots.left().goals, 1);
  EXPECT_EQ(r.shots.right().shots, 0);
  EXPECT_EQ(r.shots.right().goals, 0);
}

TEST(ShotCounter, AGoalIsCreditedToTheLastShotOfTheScoringSide) {
  SyntheticRcg g = attackers();
  g.kick(0, 35.5, 0.0, 2.5, 0.0);
  for (int i = 0; i < 3; ++i) g.show(45 + i, 0, 2, 0);
  g.playmode("goal_l");
  g.show(52.6, 0, 0, 0);
  const RcgShotReport r = count_shots_text(g.text());
  EXPECT_EQ(r.shots.left().shots, 1);
  EXPECT_EQ(r.shots.left().on_target, 1);
  EXPECT_EQ(r.shots.left().goals, 1);
  EXPECT_EQ(r.shots.right().goals, 0);
}

TEST(ShotCounter, AGoalAfterAnUncountedKickAddsAShotAndAnOwnGoalCountsForNoOne) {
  SyntheticRcg g = attackers();
  g.kick(0, 35.5, 0.0, 2.5, 3.0);  // wide by the prediction, deflected in
  g.playmode("goal_l");
  g.show(52.6, 5, 0, 0);
  g.playmode("kick_off_r");
  g.show(0, 0, 0, 0);
  g.playmode("play_on");
  g.players[1].x = 45;  // r9 back in defence puts it into its own goal
  g.players[1].y = 0;
  g.kick(1, 45.5, 0.0, 2.5, 0.0);
  g.playmode("goal_l");
  g.show(52.6, 0, 0, 0);
  const RcgShotReport r = count_shots_text(g.text());
  EXPECT_EQ(r.shots.left().shots, 1);
  EXPECT_EQ(r.shots.left().on_target, 1);
  EXPECT_EQ(r.shots.left().goals, 1);
  EXPECT_EQ(r.shots.right().shots, 0);
  EXPECT_EQ(r.shots.right().goals, 0);
}

TEST(ShotCounter, FindsTheShotInARealRcssserverLog) {
  // rcssserver 19: l10 kicks at cycle 580 from (26.4, 6.2); the ball leaves at 2.25 m/cycle.
  ShotList list;
  const RcgReadResult r = read_rcg(kData + "/rcssserver_shot.rcg", list);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(list.shots.size(), 1u);
  EXPECT_EQ(list.shots[0].side, RcgSide::Left);
  EXPECT_EQ(list.shots[0].unum, 10);
  EXPECT_EQ(list.shots[0].time, 580);
  EXPECT_TRUE(list.shots[0].on_target);
  EXPECT_EQ(list.stats().left().goals, 0);
  EXPECT_EQ(list.stats().right().shots, 0);
  EXPECT_GT(list.stats().kicks, 1);  // passes before the shot are kicks, not shots
}

TEST(ShotCounter, CreditsTheGoalInARealFullbackSimLog) {
  // fullback-sim, Default vs Starter: l10 shoots at cycle 169 in a duel with r7 (both kick in
  // that cycle), the ball rolls in at 173 (goal_l).
  ShotList list;
  const RcgReadResult r = read_rcg(kData + "/fullback_sim_goal.rcg", list);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(list.shots.size(), 1u);
  EXPECT_EQ(list.shots[0].side, RcgSide::Left);
  EXPECT_EQ(list.shots[0].unum, 10);
  EXPECT_EQ(list.shots[0].time, 169);
  EXPECT_FALSE(list.shots[0].from_goal);
  EXPECT_EQ(list.stats().left().goals, 1);
  EXPECT_EQ(list.stats().left().on_target, 1);
}

}  // namespace
}  // namespace fullback::match

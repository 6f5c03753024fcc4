#include <fullback/sdk/skills/intercept_table.h>
#include <fullback/sdk/skills/physics.h>

#include <gtest/gtest.h>

#include <random>

#include "scene.h"

namespace fullback::skills {
namespace {

using test::Scene;

TEST(InterceptTable, OrdersPlayersByDistanceToAStoppedBall) {
  Scene s;
  s.self({-20, 0}, 0.0).ball({0, 0});
  const int opp_near = s.opponent({3, 0}, 180.0);
  const int mate_near = s.teammate({-6, 0}, 0.0);
  const int opp_far = s.opponent({10, 0}, 180.0);
  const int mate_far = s.teammate({-12, 0}, 0.0);
  InterceptTable t;
  t.update(s.ws);
  EXPECT_EQ(t.first_opponent().index, opp_near);
  EXPECT_EQ(t.second_opponent().index, opp_far);
  EXPECT_EQ(t.first_teammate().index, mate_near);
  EXPECT_EQ(t.second_teammate().index, mate_far);
  EXPECT_LT(t.player_steps(opp_near), t.player_steps(mate_near));
  EXPECT_LT(t.player_steps(mate_near), t.player_steps(opp_far));
  EXPECT_LT(t.player_steps(opp_far), t.player_steps(mate_far));
  EXPECT_LT(t.player_steps(mate_far), t.self_steps());
  EXPECT_EQ(t.our_steps(), t.player_steps(mate_near));
  EXPECT_EQ(t.their_steps(), t.player_steps(opp_near));
}

TEST(InterceptTable, PlayerEstimateAgreesWithSelfSimulation) {
  // A player facing a stopped ball: the table's estimate and the self simulation of a self
  // standing in the same place must agree.
  for (double d : {3.0, 7.5, 15.0}) {
    for (double body : {0.0, 90.0, 180.0}) {
      Scene s;
      s.self({0, 0}, body).ball({d, 0});
      const int i = s.opponent({0, 0}, body);
      InterceptTable t;
      InterceptTableOptions opt;
      opt.opponent_reach_per_count = 0.0;
      t.update(s.ws, opt);
      EXPECT_NEAR(t.player_steps(i), t.self_steps(), 1) << d << " " << body;
    }
  }
}

TEST(InterceptTable, RollingBallFavoursThePlayerAhead) {
  Scene s;
  s.self({-30, 20}, 0.0).ball({0, 0}, {2.0, 0.0});
  const int behind = s.opponent({-2, 3}, 0.0);
  const int ahead = s.teammate({15, 3}, 180.0);
  InterceptTable t;
  t.update(s.ws);
  ASSERT_GE(t.player_steps(ahead), 0);
  EXPECT_LT(t.player_steps(ahead), t.player_steps(behind) < 0 ? 1000 : t.player_steps(behind));
  // The ball position at the intercept step is the ball's free roll.
  const int n = t.player_steps(ahead);
  const Vec2 expect = inertia_point(Vec2{0, 0}, Vec2{2.0, 0.0}, n, s.ws.params->server.ball_decay);
  EXPECT_NEAR(t.ball_pos_at(n).x, expect.x, 1e-9);
  EXPECT_LE(t.ball_pos_at(n).dist(Vec2{15, 3}), 1.085 + n * 1.05);
  EXPECT_EQ(t.first_teammate().index, ahead);
  EXPECT_NEAR(t.first_teammate().ball_pos.x, expect.x, 1e-9);
}

TEST(InterceptTable, StaleAndUnknownPlayersAreHandled) {
  Scene s;
  s.self({-30, 0}, 0.0).ball({0, 0});
  const int stale = s.opponent({2, 0}, 180.0);
  s.ws.players[stale].pos_count = 20;  // beyond max_pos_count: skipped
  const int unknown = s.add(Side::Neutral, {1.5, 0});
  const int older = s.opponent({6, 0}, 180.0);
  const int fresh = s.opponent({5, 0}, 180.0);
  InterceptTable t;
  t.update(s.ws);
  EXPECT_EQ(t.player_steps(stale), -1);
  EXPECT_EQ(t.player_steps(unknown), -1);
  EXPECT_EQ(t.first_opponent().index, fresh);
  const int fresh_steps = t.player_steps(older);
  s.ws.players[older].pos_count = 5;  // may have come closer: estimated faster
  t.update(s.ws);
  EXPECT_LT(t.player_steps(older), fresh_steps);
  // A stale teammate gets slower instead.
  const int mate = s.teammate({-4, 0}, 0.0);
  t.update(s.ws);
  const int mate_fresh = t.player_steps(mate);
  s.ws.players[mate].pos_count = 5;
  t.update(s.ws);
  EXPECT_GT(t.player_steps(mate), mate_fresh);
}

TEST(InterceptTable, TurnCostCountsForBodyDirection) {
  Scene s;
  s.self({-30, 0}, 0.0).ball({0, 0}, {0.0, 0.0});
  const int facing = s.opponent({0, 6}, -90.0);
  const int away = s.opponent({0, -6}, -90.0);
  InterceptTable t;
  t.update(s.ws);
  EXPECT_EQ(t.player_steps(away), t.player_steps(facing) + 1);
}

TEST(InterceptTable, RefreshRecomputesOncePerCycle) {
  Scene s;
  s.self({-10, 0}, 0.0).ball({0, 0});
  s.ws.time = 17;
  InterceptTable t;
  EXPECT_TRUE(t.refresh(s.ws));
  const int steps = t.self_steps();
  s.self({-5, 0}, 0.0);
  EXPECT_FALSE(t.refresh(s.ws));  // same cycle: kept
  EXPECT_EQ(t.self_steps(), steps);
  s.ws.time = 18;
  EXPECT_TRUE(t.refresh(s.ws));
  EXPECT_LT(t.self_steps(), steps);
  EXPECT_EQ(t.time(), 18);
}

TEST(InterceptTable, TacklingPlayersAndGoalies) {
  Scene s;
  s.self({-30, 0}, 0.0).ball({0, 0});
  const int a = s.opponent({4, 0}, 180.0);
  const int b = s.opponent({0, 4}, -90.0);
  InterceptTable t;
  t.update(s.ws);
  EXPECT_EQ(t.player_steps(a), t.player_steps(b));
  s.ws.players[a].tackling = true;  // frozen for a while
  t.update(s.ws);
  EXPECT_EQ(t.player_steps(a), t.player_steps(b) + InterceptTableOptions{}.tackle_penalty);
  EXPECT_EQ(t.first_opponent().index, b);

  // Their goalie in their penalty area reaches a ball passing 1.25 m away by catching it.
  Scene g;
  g.self({-30, 0}, 0.0).ball({46, 1.25});
  const int keeper = g.opponent({46, 0}, 90.0);
  t.update(g.ws);
  EXPECT_GT(t.player_steps(keeper), 0);
  g.ws.players[keeper].goalie = true;
  t.update(g.ws);
  EXPECT_EQ(t.player_steps(keeper), 0);
}

TEST(InterceptTable, UnusableWorldGivesEmptyTable) {
  WorldState ws;
  InterceptTable t;
  t.update(ws);
  EXPECT_EQ(t.self_steps(), -1);
  EXPECT_FALSE(t.first_opponent().valid());
  EXPECT_EQ(t.our_steps(), -1);
}

}  // namespace
}  // namespace fullback::skills

namespace fullback::skills {
namespace {

TEST(InterceptTable, EstimatesTrackTheSelfSimulationOnRandomScenes) {
  // The table's cheap estimate for a player standing where the self stands, against the full
  // self simulation (which in turn is checked against a brute-force search in
  // self_intercept_test): equal or one step off in most scenes, never far off.
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int close = 0, total = 0;
  for (int i = 0; i < 200; ++i) {
    test::Scene s;
    const double body = 360.0 * u(rng) - 180.0;
    s.self({0, 0}, body).ball(Vec2::polar(2.0 + 18.0 * u(rng), 360.0 * u(rng)),
                              Vec2::polar(2.0 * u(rng), 360.0 * u(rng)));
    const int idx = s.opponent({0, 0}, body);
    InterceptTableOptions opt;
    opt.opponent_reach_per_count = 0.0;
    InterceptTable t;
    t.update(s.ws, opt);
    if (t.self_steps() < 0 || t.player_steps(idx) < 0) {
      EXPECT_EQ(t.self_steps() < 0, t.player_steps(idx) < 0) << i;
      continue;
    }
    ++total;
    const int diff = t.player_steps(idx) - t.self_steps();
    EXPECT_LE(std::abs(diff), 3) << i;
    if (std::abs(diff) <= 1) ++close;
  }
  ASSERT_GT(total, 150);
  EXPECT_GE(close, total * 9 / 10);
}

}  // namespace
}  // namespace fullback::skills

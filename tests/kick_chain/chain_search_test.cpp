// The search: budgets, depth, parent pointers, best node anywhere in the tree, a pure evaluator.
#include <gtest/gtest.h>

#include <random>

#include <fullback/kick_chain/reach_model.h>

#include "chain_test_util.h"

namespace {

using namespace fullback;
using namespace fullback::kick_chain;
using testkit::Scenario;

// The value of a one-action path to `target` that always works minus the same one working half
// the time: what the evaluator charges for that risk.
double risk_price(const Scene& sc, const ChainConfig& cfg, const PredictState& st, Vec2 target) {
  ChainAction safe, risky;
  safe.target = risky.target = target;
  safe.success = 1.0;
  risky.success = 0.5;
  ChainPath ps, pr;
  ps.actions[0] = &safe;
  pr.actions[0] = &risky;
  ps.length = pr.length = 1;
  return evaluate(sc, cfg, st, ps) - evaluate(sc, cfg, st, pr);
}

// A busy midfield scene: many teammates and opponents, so there is always more to expand.
Scenario busy_scene() {
  Scenario s = Scenario{}.self(8, {0, 0}, 0.0).ball({0.6, 0});
  const Vec2 mates[] = {{-20, -15}, {-20, 15}, {-5, -20}, {-5, 20}, {10, -10}, {10, 10}, {20, -20}, {20, 20}, {25, 0}, {-30, 0}};
  for (int i = 0; i < 10; ++i) s.teammate(i + 2 == 8 ? 1 : i + 2, mates[i]);
  const Vec2 opps[] = {{5, -5}, {5, 5}, {15, 0}, {15, -15}, {15, 15}, {28, -8}, {28, 8}, {28, 0}, {-5, 0}, {35, -20}};
  for (int i = 0; i < 10; ++i) s.opponent(i + 2, opps[i]);
  s.opponent(1, {50, 0}, true);
  return s;
}

TEST(ChainSearch, NodeBudgetIsRespected) {
  for (int budget : {1, 10, 50, 500}) {
    ChainPlanner planner(chain_test::config("max_nodes = " + std::to_string(budget) + "\ntime_budget_ms = 80.0"));
    ASSERT_TRUE(planner.plan(busy_scene().view()));
    const SearchStats& st = planner.search().stats();
    EXPECT_LE(st.nodes_evaluated, budget);
    if (!st.time_limit_hit) {  // only a machine stalled for 80 ms stops it by the clock
      EXPECT_EQ(st.nodes_evaluated, budget) << "the busy scene has more than " << budget << " candidates";
      EXPECT_TRUE(st.node_limit_hit);
    }
  }
}

TEST(ChainSearch, TimeBudgetStopsTheSearch) {
  // A budget far below what 20000 nodes take (a clock that advances 0.01 ms at every reading):
  // the clock, not the count, ends the search.
  ChainPlanner planner(chain_test::config("max_nodes = 20000\ntime_budget_ms = 0.05\nmax_depth = 6"));
  double now_ms = 0;
  planner.search().set_clock([](void* t) { return *static_cast<double*>(t) += 0.01; }, &now_ms);
  ASSERT_TRUE(planner.plan(busy_scene().view()));
  const SearchStats& st = planner.search().stats();
  EXPECT_TRUE(st.time_limit_hit);
  EXPECT_FALSE(st.node_limit_hit);
  EXPECT_LT(st.nodes_evaluated, 20000);
}

// In synch mode the wall clock is only a cap (synch_time_budget_ms): the same search that the
// 0.05 ms budget stops runs to its node budget.
TEST(ChainSearch, InSynchModeTheNodeBudgetDecides) {
  ChainPlanner planner(chain_test::config("max_nodes = 300\ntime_budget_ms = 0.05\nsynch_time_budget_ms = 80\nmax_depth = 6"));
  double now_ms = 0;
  planner.search().set_clock([](void* t) { return *static_cast<double*>(t) += 0.01; }, &now_ms);
  Scenario real_time = busy_scene();
  ASSERT_TRUE(planner.plan(real_time.view()));
  EXPECT_TRUE(planner.search().stats().time_limit_hit);
  Scenario synch = busy_scene();
  synch.game_params().server.synch_mode = true;
  ASSERT_TRUE(planner.plan(synch.view()));
  EXPECT_FALSE(planner.search().stats().time_limit_hit);
  EXPECT_TRUE(planner.search().stats().node_limit_hit);
  EXPECT_EQ(planner.search().stats().nodes_evaluated, 300);
}

TEST(ChainSearch, ChainsReachDepthTwoAndMore) {
  ChainPlanner planner(chain_test::config());
  ASSERT_TRUE(planner.plan(busy_scene().view()));
  EXPECT_GE(planner.search().stats().max_depth_reached, 2);
  ChainPlanner one(chain_test::config("max_depth = 1"));
  ASSERT_TRUE(one.plan(busy_scene().view()));
  EXPECT_EQ(one.search().stats().max_depth_reached, 1);
  EXPECT_EQ(one.search().stats().expansions, 1);
}

TEST(ChainSearch, BestIsTheBestValuedNodeOfTheTreeAndParentsLeadToTheRoot) {
  ChainPlanner planner(chain_test::config());
  ASSERT_TRUE(planner.plan(busy_scene().view()));
  const ChainSearch& s = planner.search();
  double best = -1e300;
  for (int i = 1; i < s.node_count(); ++i) {
    best = std::max(best, s.node(i).value);
    const ChainNode& n = s.node(i);
    ASSERT_GE(n.parent, 0);
    ASSERT_LT(n.parent, i) << "parents are created before children";
    EXPECT_EQ(s.node(n.parent).depth + 1, n.depth);
  }
  EXPECT_EQ(s.best_value(), best);
  if (s.node_count() > 1) {
    EXPECT_GT(s.best(), 0) << "the root is chosen only when no action exists";
  }
  const ChainPath p = s.path_to(s.best());
  EXPECT_EQ(p.length, s.node(s.best()).depth);
  if (p.length > 0) {
    EXPECT_EQ(s.first_action(), p.actions[0]);
  }
}

TEST(ChainSearch, OpponentsAdvanceInThePredictedState) {
  ChainPlanner planner(chain_test::config());
  ASSERT_TRUE(planner.plan(busy_scene().view()));
  const ChainSearch& s = planner.search();
  const PredictState& root = planner.root();
  bool some_moved_closer = false;
  for (int i = 1; i < s.node_count() && !some_moved_closer; ++i) {
    const PredictState& st = s.node(i).state;
    for (int o = 0; o < planner.scene().opp_count; ++o)
      if (st.opps[static_cast<std::size_t>(o)].dist(st.ball) + 0.5 < root.opps[static_cast<std::size_t>(o)].dist(st.ball))
        some_moved_closer = true;
  }
  EXPECT_TRUE(some_moved_closer);
}

TEST(ChainSearch, EvaluatorIsAPureFunctionWithTerminalValues) {
  ChainPlanner planner(chain_test::config());
  ASSERT_TRUE(planner.plan(busy_scene().view()));
  const ChainConfig cfg = chain_test::config();
  const Scene& sc = planner.scene();
  PredictState st = planner.root();
  const double v1 = evaluate(sc, cfg, st, ChainPath{});
  EXPECT_EQ(v1, evaluate(sc, cfg, st, ChainPath{}));
  EXPECT_EQ(v1, planner.search().root_value());
  st.ball = {20, 40};  // beyond the touch line
  EXPECT_EQ(evaluate(sc, cfg, st, ChainPath{}), cfg.eval.out_of_pitch);
  st.ball = {-52.4, 1.0};
  EXPECT_EQ(evaluate(sc, cfg, st, ChainPath{}), cfg.eval.own_goal);
  // A risky path is worth less than the same state reached safely.
  EXPECT_GT(risk_price(sc, cfg, planner.root(), {}), 0.0);
}

// eval_risk_near_goal: the same failure probability costs (1 + gain * closeness) times more
// where a lost ball is a chance for them, and nothing more upfield or when the gain is 0.
TEST(ChainSearch, RiskNearOurGoalCostsMoreThanTheSameRiskUpfield) {
  const auto risk_cost = [](Vec2 ball, std::string_view toml) {
    ChainPlanner planner(chain_test::config(toml));
    EXPECT_TRUE(planner.plan(Scenario{}.self(4, ball, 0.0).ball(ball + Vec2{0.6, 0}).opponent(9, {0, 30}).view()));
    return risk_price(planner.scene(), chain_test::config(toml), planner.root(), ball + Vec2{0.6, 4.0});
  };
  const std::string gain = "eval_risk = 40.0\neval_risk_near_goal = 3.0\neval_risk_near_goal_dist = 35.0";
  const double plain = 40.0 * 0.5;
  EXPECT_NEAR(risk_cost({-45, 0}, "eval_risk = 40.0"), plain, 1e-9);
  EXPECT_NEAR(risk_cost({10, 0}, gain), plain, 1e-9) << "63 m from our goal: beyond the distance";
  // The ball at (-44.4, 0), lost half way to (-44.4, 4): at (-44.4, 2), 8.3 m from our goal.
  const double closeness = 1.0 - std::hypot(-44.4 + 52.5, 2.0) / 35.0;
  EXPECT_NEAR(risk_cost({-45, 0}, gain), plain * (1.0 + 3.0 * closeness), 1e-6);
}

// opponent_reach_per_step: an opponent 2 m beyond his reach of a long pass's 20th position
// cuts it out once every cycle of the ball's travel lends him 0.2 m more.
TEST(ChainSearch, ReachPerStepLetsAnOpponentJustOutOfReachCutOutALongPass) {
  const auto reaches = [](double per_step) {
    const std::string toml = "opponent_reach_per_step = " + std::to_string(per_step);
    const ChainConfig cfg = chain_test::config(toml);
    // Find his type's reach first, then place him.
    ChainPlanner probe(cfg);
    EXPECT_TRUE(probe.plan(Scenario{}.self(6, {0, 0}, 0.0).ball({0.6, 0}).opponent(4, {0, 30}).view()));
    const Scene& ps = probe.scene();
    BallPath path;
    fill_kick_path(ps, {0.6, 0}, {2.0, 0}, 20, path);
    const Vec2 end = path.pos[20];
    const double control = ps.kickable[0] + cfg.opponent_dist_bonus;
    const Vec2 opp = end + Vec2{0, ps.reach[0][19] + control + 2.0};
    ChainPlanner planner(cfg);
    EXPECT_TRUE(planner.plan(Scenario{}.self(6, {0, 0}, 0.0).ball({0.6, 0}).opponent(4, opp).view()));
    return opponents_reach(planner.scene(), cfg, planner.root(), path, 0, false, 0);
  };
  EXPECT_GT(reaches(0.0), 20);
  EXPECT_LE(reaches(0.2), 20);
}

// eval_hold: a forward on the touchline with their players around him at 6-9 m holds the ball
// (its risk is nil, any pass or dribble risks it); each hold of a path costing more, he plays on.
TEST(ChainSearch, AHoldCostMakesAStalledHolderPlayOn) {
  const auto first = [](std::string_view toml) {
    ChainPlanner planner(chain_test::config(toml));
    const Scenario s = Scenario{}.self(9, {15.3, -32.4}, 0.0).ball({15.9, -32.4}).teammate(6, {4, -22}).teammate(10, {18, -12})
                           .opponent(2, {14.5, -24.0}).opponent(3, {22.8, -19.5}).opponent(4, {22.0, -27.9})
                           .opponent(5, {20.4, -5.6}).opponent(1, {50.5, -4.7}, true);
    EXPECT_TRUE(planner.plan(s.view()));
    const ChainAction* a = planner.search().first_action();
    return a ? a->kind : ActionKind::Shoot;
  };
  EXPECT_EQ(first("eval_hold = 0.0"), ActionKind::Hold);
  EXPECT_NE(first("eval_hold = 20.0"), ActionKind::Hold);
  EXPECT_NE(first("eval_hold = 20.0\neval_hold_min_x = 0.0"), ActionKind::Hold) << "the ball at x = 15.9: beyond 0";
  EXPECT_EQ(first("eval_hold = 20.0\neval_hold_min_x = 20.0"), ActionKind::Hold) << "nearer our goal than 20: free";
}

TEST(ChainSearch, RandomScenesNeverExceedTheBudgetAndAlwaysDecide) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(-45, 45), uy(-30, 30);
  ChainPlanner planner(chain_test::config());
  for (int k = 0; k < 40; ++k) {
    const Vec2 self{ux(rng), uy(rng)};
    Scenario s = Scenario{}.self(7, self, 0.0).ball(self + Vec2{0.6, 0});
    for (int i = 0; i < 10; ++i) s.teammate(i < 6 ? i + 1 : i + 2, {ux(rng), uy(rng)});
    for (int i = 0; i < 11; ++i) s.opponent(i + 1, {ux(rng), uy(rng)}, i == 0);
    ASSERT_TRUE(planner.plan(s.view()));
    EXPECT_LE(planner.search().stats().nodes_evaluated, 500);
    const auto d = testkit::run_decision(chain_test::plugin(), chain_test::params(), s);
    ASSERT_TRUE(d.kick);
    EXPECT_TRUE(d.commands.has_body()) << d.kick->label();
  }
}

}  // namespace

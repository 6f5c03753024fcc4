// "This situation -> this decision" for the chain kick plugin.
#include <gtest/gtest.h>

#include <variant>

#include <fullback/kick_chain/generators.h>

#include "chain_test_util.h"

namespace {

using namespace fullback;
using chain_test::plugin;
using testkit::Scenario;
using Cat = KickDecision::Category;

// Self with the ball at its feet, facing +x.
Scenario with_ball(int unum, Vec2 pos) { return Scenario{}.self(unum, pos, 0.0).ball(pos + Vec2{0.6, 0.0}); }

std::string chain_of(const Scenario& s, std::string_view toml = "") {
  kick_chain::ChainPlanner planner(chain_test::config(toml));
  planner.plan(s.view());
  return chain_test::describe(planner.search());
}

TEST(ChainScenario, OpenTeammateAheadWithAClearLaneGetsThePass) {
  const auto s = with_ball(6, {-10, 0})
                     .teammate(9, {8, 4})
                     .opponent(4, {20, 18})    // a deep defence (#9 is onside), far from the lane
                     .opponent(5, {22, -16})
                     .opponent(2, {-4, 22})
                     .opponent(1, {50, 0}, true);
  const auto d = testkit::run_decision(plugin(), chain_test::params(), s);
  ASSERT_TRUE(d.kick);
  EXPECT_EQ(d.kick->category, Cat::Pass) << d.kick->label() << " / " << chain_of(s);
  EXPECT_EQ(d.kick->target_unum, 9) << d.kick->label();
  EXPECT_TRUE(std::holds_alternative<Kick>(d.commands.body));
  EXPECT_GT(d.kick->first_kick_speed, 0.5);
}

TEST(ChainScenario, OpenShotLaneInsideThePenaltyAreaShoots) {
  const auto s = with_ball(9, {40, -3}).opponent(1, {51.5, 2.5}, true).opponent(3, {44, -12}).teammate(10, {38, 10});
  const auto d = testkit::run_decision(plugin(), chain_test::params(), s);
  ASSERT_TRUE(d.kick);
  EXPECT_EQ(d.kick->category, Cat::Shoot) << d.kick->label() << " / " << chain_of(s);
  EXPECT_NEAR(d.kick->target.x, 52.5, 1e-9);
  EXPECT_LT(d.kick->target.y, 0.0) << "goalie stands at y > 0: aim at the open side";
  EXPECT_TRUE(std::holds_alternative<Kick>(d.commands.body));
}

TEST(ChainScenario, CoveredTeammateAndFreeSpaceAheadDribbles) {
  const auto s = with_ball(7, {-5, 0})
                     .teammate(9, {12, 0})
                     .opponent(4, {12.8, 0.8})  // two markers on the only teammate
                     .opponent(5, {12.6, -0.9})
                     .opponent(1, {50, 0}, true);
  const auto d = testkit::run_decision(plugin(), chain_test::params(), s);
  ASSERT_TRUE(d.kick);
  EXPECT_EQ(d.kick->category, Cat::Dribble) << d.kick->label() << " / " << chain_of(s);
  EXPECT_GT(d.kick->target.x, -5.0);
}

TEST(ChainScenario, BlockedLanesAndCloseOpponentsHoldOrKickSafely) {
  const auto s = with_ball(4, {-30, 0})
                     .teammate(6, {-20, 0})
                     .opponent(9, {-21, 0.5})   // on the receiver
                     .opponent(10, {-21, -0.5})
                     .opponent(11, {-28.5, 1.2})  // pressing the holder from all sides
                     .opponent(8, {-28.6, -1.3})
                     .opponent(7, {-31.6, 1.0})
                     .opponent(6, {-31.4, -1.2});
  const auto d = testkit::run_decision(plugin(), chain_test::params(), s);
  ASSERT_TRUE(d.kick);
  EXPECT_TRUE(d.kick->category == Cat::Hold || d.kick->category == Cat::Clear) << d.kick->label() << " / " << chain_of(s);
  EXPECT_TRUE(d.commands.has_body());
}

// Our goalie may not catch a teammate's pass, and his clearance under pressure was the first
// touch of helios-base's goals: by default he is nobody's receiver, even as the only free man.
TEST(ChainScenario, OurGoalieIsNoReceiverUnlessPassesToHimAreAllowed) {
  const auto s = with_ball(3, {-38, 12})
                     .goalie_teammate(1, {-50, 0})
                     .teammate(6, {-25, 14})
                     .opponent(9, {-25.8, 14.4})  // on the only other receiver
                     .opponent(10, {-36.8, 13.0})  // pressing the holder
                     .opponent(11, {-36.9, 10.9});
  const auto receiver_usable = [&](std::string_view toml) {
    kick_chain::ChainPlanner planner(chain_test::config(toml));
    EXPECT_TRUE(planner.plan(s.view()));
    const auto& sc = planner.scene();
    for (int i = 0; i < sc.mate_count; ++i)
      if (sc.mate_unum[static_cast<std::size_t>(i)] == 1) return static_cast<int>(sc.mate_usable[static_cast<std::size_t>(i)]);
    return -1;
  };
  EXPECT_EQ(receiver_usable(""), 0);
  EXPECT_EQ(receiver_usable("pass_to_goalie = true"), 1);
  const auto d = testkit::run_decision(plugin(), chain_test::params(), s);
  ASSERT_TRUE(d.kick);
  EXPECT_NE(d.kick->target_unum, 1) << d.kick->label() << " / " << chain_of(s);
}

TEST(ChainScenario, BlockedShotButFreeTeammateInFrontOfGoalPassesThenShoots) {
  // Self at the edge of the box, defenders in the shot cone; #10 alone in front of goal.
  const auto s = with_ball(9, {34, -12})
                     .teammate(10, {38, 8})
                     .opponent(1, {50.5, -3}, true)
                     .opponent(2, {37.9, -9.8})
                     .opponent(3, {40, -8})
                     .opponent(4, {39, -11})
                     .opponent(5, {28, -4})
                     .opponent(6, {46, 14});  // the last defender: #10 is onside
  kick_chain::ChainPlanner planner(chain_test::config());
  ASSERT_TRUE(planner.plan(s.view()));
  const auto& search = planner.search();
  const auto cfg = chain_test::config();
  EXPECT_LT(kick_chain::best_shot(planner.scene(), cfg, planner.root(), true).success, cfg.min_success)
      << "the direct shot is blocked";
  const kick_chain::ChainPath p = search.path_to(search.best());
  ASSERT_GE(p.length, 2) << chain_test::describe(search);
  EXPECT_TRUE(kick_chain::is_pass(p.actions[0]->kind)) << chain_test::describe(search);
  EXPECT_EQ(p.last()->kind, kick_chain::ActionKind::Shoot) << chain_test::describe(search);
  const auto d = testkit::run_decision(plugin(), chain_test::params(), s);
  ASSERT_TRUE(d.kick);
  EXPECT_EQ(d.kick->category, Cat::Pass) << d.kick->label();
  EXPECT_EQ(d.kick->target_unum, 10) << d.kick->label();
}

TEST(ChainScenario, ThroughPassIntoSpaceBehindTheDefence) {
  // #11 on the offside line with the defence square and nobody behind it but the goalie.
  const auto s = with_ball(8, {5, 0})
                     .teammate(11, {24, -10})
                     .opponent(2, {25, -26})
                     .opponent(3, {25, 5})
                     .opponent(4, {25, 16})
                     .opponent(6, {14, 8})
                     .opponent(1, {50, 0}, true);
  kick_chain::ChainPlanner planner(chain_test::config("lead_pass_max_depth = 0\ndirect_pass_max_depth = 0\ndribble_max_depth = 0"));
  ASSERT_TRUE(planner.plan(s.view()));
  const auto* first = planner.search().first_action();
  ASSERT_NE(first, nullptr) << chain_test::describe(planner.search());
  EXPECT_EQ(first->kind, kick_chain::ActionKind::ThroughPass) << chain_test::describe(planner.search());
  EXPECT_GT(first->target.x, 25.0);
}

TEST(ChainScenario, DecisionLabelCarriesWhatTheLabelGeneratorNeeds) {
  const auto s = with_ball(6, {-10, 0}).teammate(9, {8, 4}).opponent(1, {50, 0}, true).opponent(2, {30, 20});
  const auto d = testkit::run_decision(plugin(), chain_test::params(), s);
  ASSERT_TRUE(d.kick);
  ASSERT_EQ(d.kick->category, Cat::Pass) << d.kick->label();
  EXPECT_TRUE(d.kick->description == KickDescription::DirectPass || d.kick->description == KickDescription::LeadPass ||
              d.kick->description == KickDescription::ThroughPass)
      << kick_description_name(d.kick->description);
  EXPECT_NEAR(d.kick->first_kick_dir, (d.kick->target - s.state().ball.pos).dir_deg(), 1e-6);
  EXPECT_GT(d.kick->first_kick_speed, 0.0);
  EXPECT_LE(d.kick->first_kick_speed, 3.0);
}

TEST(ChainScenario, EvaluatorWeightsFromTomlChangeTheChoice) {
  // A free teammate 12 m ahead and free space: with the defaults the pass wins; when progress
  // counts for nothing and time costs a lot, keeping the ball (hold) is best.
  const auto s = with_ball(6, {-10, 0}).teammate(9, {2, 0}).opponent(1, {50, 0}, true).opponent(3, {20, 15});
  const auto base = testkit::run_decision(plugin(), chain_test::params(), s);
  ASSERT_TRUE(base.kick);
  EXPECT_NE(base.kick->category, Cat::Hold) << base.kick->label();
  const auto lazy = chain_test::params("eval_ball_x = 0.0\neval_goal_dist = 0.0\neval_time = 5.0");
  const auto d = testkit::run_decision(plugin(), lazy, s);
  ASSERT_TRUE(d.kick);
  EXPECT_EQ(d.kick->category, Cat::Hold) << d.kick->label() << " / " << chain_of(s, "eval_ball_x = 0.0\neval_goal_dist = 0.0\neval_time = 5.0");
  // Backwards progress valued: the ball does not go as far forward as with the defaults.
  const auto back = chain_test::params("eval_ball_x = -1.0\neval_goal_dist = 0.0");
  const auto b = testkit::run_decision(plugin(), back, s);
  ASSERT_TRUE(b.kick);
  EXPECT_LT(b.kick->target.x, base.kick->target.x) << b.kick->label() << " vs " << base.kick->label();
}

TEST(ChainScenario, WingerCrossesToTheFreeTeammateInFrontOfGoal) {
  const auto s = with_ball(7, {42, -18})
                     .teammate(9, {38, 2})
                     .opponent(1, {51.5, 0}, true)
                     .opponent(2, {45, -16})    // at the winger
                     .opponent(3, {46, 12})     // the last defender: #9 is onside
                     .opponent(4, {30, -10});
  kick_chain::ChainPlanner planner(chain_test::config("direct_pass_max_depth = 0\nlead_pass_max_depth = 0\nthrough_pass_max_depth = 0"));
  ASSERT_TRUE(planner.plan(s.view()));
  const auto* first = planner.search().first_action();
  ASSERT_NE(first, nullptr) << chain_test::describe(planner.search());
  EXPECT_EQ(first->kind, kick_chain::ActionKind::Cross) << chain_test::describe(planner.search());
  EXPECT_EQ(planner.scene().mate_unum[static_cast<std::size_t>(first->to)], 9);
}

}  // namespace

namespace {

TEST(ChainScenario, OpponentBesideTheShooterOneKickShotInsteadOfParkingTheBall) {
  // The full-speed shot needs a parking kick first, which the opponent at the shooter's side
  // would use; the fastest one kick scores before anyone gets there.
  const auto s = fullback::testkit::Scenario{}
                     .self(9, {41, -2}, 0.0)
                     .ball({41.6, -2})
                     .opponent(1, {51.8, 1.5}, true)
                     .opponent(4, {41.9, -0.9})
                     .opponent(5, {47, 9});
  const auto d = fullback::testkit::run_decision(plugin(), chain_test::params(), s);
  ASSERT_TRUE(d.kick);
  EXPECT_EQ(d.kick->category, Cat::Shoot) << d.kick->label() << " / " << chain_of(s);
  EXPECT_LT(d.kick->first_kick_speed, 2.99) << d.kick->label();
  EXPECT_GE(d.kick->first_kick_speed, 2.0) << d.kick->label();
  // The chain's own shot (not the pressed last resort) is the one-kick variant.
  kick_chain::ChainPlanner planner(chain_test::config());
  ASSERT_TRUE(planner.plan(s.view()));
  const auto shot = kick_chain::best_shot(planner.scene(), chain_test::config(), planner.root(), true);
  EXPECT_GE(shot.success, chain_test::config().min_success);
  EXPECT_EQ(shot.kicks, 1);
  const auto full_cfg = chain_test::config("shoot_min_one_kick_speed = 3.0");
  EXPECT_LT(kick_chain::best_shot(planner.scene(), full_cfg, planner.root(), true).success, full_cfg.min_success)
      << "the parked full-speed shot is blocked";
}

}  // namespace

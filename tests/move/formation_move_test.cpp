// The formation move plugin: "this situation -> this decision".
#include <gtest/gtest.h>

#include <cmath>
#include <variant>

#include <fullback/sdk/geom/angle.h>
#include <fullback/testkit/run_decision.h>

#include "formation.h"
#include "move_tactics.h"

FULLBACK_DECLARE_PLUGIN(move, formation);

namespace {

using namespace fullback;
using testkit::Scenario;

const PluginDescriptor& plugin() { return fullback_plugin_descriptor_move_formation(); }
const char* kFile = FULLBACK_FORMATIONS_DIR "/default-433.toml";

Params params(const std::string& extra = "") {
  return testkit::params_for(plugin(), "formation = \"" + std::string(kFile) + "\"\n" + extra, "role.toml");
}

/// Direction (global) a dash pushes the player: body + dash dir.
double dash_heading(const Scenario& s, const Dash& d) { return normalize_deg(s.state().self.body + d.dir); }

TEST(FormationMove, FastestTeammateIntercepts) {
  // Number 7 (home near x = -21 for this ball) is next to the ball; 8 is far away.
  const auto s = Scenario{}.self(7, {0, 0}, 0.0).ball({5, 0}, {-0.2, 0}).teammate(8, {20, 10}).opponent(9, {25, 0});
  const auto d = testkit::run_decision(plugin(), params(), s);
  const auto* dash = std::get_if<Dash>(&d.commands.body);
  ASSERT_NE(dash, nullptr) << "facing the ball: runs at it";
  EXPECT_GT(dash->power, 30.0);
  EXPECT_LT(angle_diff_deg(dash_heading(s, *dash), 0.0), 20.0);
}

TEST(FormationMove, NonFastestGoesHome) {
  // Teammate 8 stands at the ball: number 7 heads for its formation home (behind it) instead.
  const auto s = Scenario{}.self(7, {10, 0}, 0.0).ball({15, 0}, {-0.2, 0}).teammate(8, {14.6, 0}).opponent(9, {35, 0});
  const auto d = testkit::run_decision(plugin(), params(), s);
  const auto set = formation::FormationSet::load_file(kFile);
  const Vec2 home = set.of(formation::Situation::PlayOn).position(7, {14.6, 0});
  ASSERT_LT(home.x, 10.0 - 3.0);  // behind: it must turn round, not run at the ball
  const auto* turn = std::get_if<Turn>(&d.commands.body);
  ASSERT_NE(turn, nullptr);
  EXPECT_GT(std::fabs(turn->moment), 90.0);
  // Already facing home: dashes towards it.
  const auto s2 = Scenario{}.self(7, {10, 0}, 180.0).ball({15, 0}, {-0.2, 0}).teammate(8, {14.6, 0}).opponent(9, {35, 0});
  const auto d2 = testkit::run_decision(plugin(), params(), s2);
  const auto* dash = std::get_if<Dash>(&d2.commands.body);
  ASSERT_NE(dash, nullptr);
  EXPECT_LT(angle_diff_deg(dash_heading(s2, *dash), (home - Vec2{10, 0}).dir_deg()), 20.0);
}

TEST(FormationMove, NearestDefenderBlocksADribblerHeadingToGoal) {
  // Opponent 9 dribbles at (-25, 5) towards our goal; centre back 3 at (-35, 0) is the nearest.
  const Vec2 threat{-24.6, 5};
  const Vec2 block = formation::block_point(threat, {-52.5, 0}, 2.0);
  EXPECT_LT(block.x, threat.x);
  const double to_block = (block - Vec2{-35, 0}).dir_deg();
  auto s = Scenario{}.self(3, {-35, 0}, to_block).ball(threat, {-0.4, 0}).opponent(9, {-25, 5}, false, {-0.4, 0})
               .teammate(6, {-10, 10}).teammate(2, {-40, -20});
  const auto d = testkit::run_decision(plugin(), params(), s);
  const auto* dash = std::get_if<Dash>(&d.commands.body);
  ASSERT_NE(dash, nullptr) << "runs to the block point, away from its deep home";
  EXPECT_GT(dash->power, 80.0);
  EXPECT_LT(angle_diff_deg(dash_heading(s, *dash), to_block), 20.0);
  // With block = false it goes back to its home (behind it): a turn.
  const auto d2 = testkit::run_decision(plugin(), params("block = false"), s);
  EXPECT_TRUE(std::holds_alternative<Turn>(d2.commands.body));
  // A teammate nearer the dribbler blocks instead; number 3 does not run at it.
  s.teammate(4, {-27, 4});
  const auto d3 = testkit::run_decision(plugin(), params(), s);
  EXPECT_FALSE(std::holds_alternative<Dash>(d3.commands.body) &&
               angle_diff_deg(dash_heading(s, std::get<Dash>(d3.commands.body)), to_block) < 20.0);
}

TEST(FormationMove, AGoalSideDefenderBlocksADribblerThatBeatTheNearestOne) {
  // A helios-base winger dribbles at (-20, 20) towards our goal; our 7 at (-17, 21) is nearest
  // but behind him. Defender 2 at (-36, 14) is goal-side: he blocks, and 7 presses from behind.
  const Vec2 threat{-20, 20}, goal{-52.5, 0};
  const Vec2 spot = formation::block_point(threat, goal, 2.0);
  formation::Spots others;
  others.pos[0] = {-17, 21};
  others.count = 1;
  EXPECT_EQ(formation::defend_role({-36, 14}, others, threat, spot, goal, 8.0), formation::DefendRole::Blocker);
  formation::Spots blocker;
  blocker.pos[0] = {-36, 14};
  blocker.count = 1;
  EXPECT_EQ(formation::defend_role({-17, 21}, blocker, threat, spot, goal, 8.0), formation::DefendRole::Chaser);
  EXPECT_EQ(formation::defend_role({-17, 21}, blocker, threat, spot, goal, 0.0), formation::DefendRole::None);
  // No one goal-side: the nearest blocks, as before.
  formation::Spots behind;
  behind.pos[0] = {-10, 25};
  behind.count = 1;
  EXPECT_EQ(formation::defend_role({-17, 21}, behind, threat, spot, goal, 8.0), formation::DefendRole::Blocker);

  // The plugin: number 2, facing the block point, runs there although 7 is nearer the dribbler.
  const double to_block = (spot - Vec2{-36, 14}).dir_deg();
  const auto s = Scenario{}.self(2, {-36, 14}, to_block).ball({-20.4, 20}, {-0.5, -0.2})
                     .opponent(11, {-20, 20}, false, {-0.5, -0.2}).teammate(7, {-17, 21}).teammate(3, {-38, -5});
  const auto d = testkit::run_decision(plugin(), params(), s);
  const auto* dash = std::get_if<Dash>(&d.commands.body);
  ASSERT_NE(dash, nullptr);
  EXPECT_GT(dash->power, 80.0);
  EXPECT_LT(angle_diff_deg(dash_heading(s, *dash), to_block), 20.0);
  // Number 7 (midfielder, behind him) chases the dribbler rather than going home.
  const double to_threat = (threat - Vec2{-17, 21}).dir_deg();
  const auto s7 = Scenario{}.self(7, {-17, 21}, to_threat).ball({-20.4, 20}, {-0.5, -0.2})
                      .opponent(11, {-20, 20}, false, {-0.5, -0.2}).teammate(2, {-36, 14}).teammate(3, {-38, -5});
  const auto d7 = testkit::run_decision(plugin(), params("block_max_x = 25"), s7);
  const auto* dash7 = std::get_if<Dash>(&d7.commands.body);
  ASSERT_NE(dash7, nullptr);
  EXPECT_LT(angle_diff_deg(dash_heading(s7, *dash7), to_threat), 30.0);
  const auto d7off = testkit::run_decision(plugin(), params("block_max_x = 25\nchase_dist = 0"), s7);
  const auto* dash7off = std::get_if<Dash>(&d7off.commands.body);
  EXPECT_FALSE(dash7off && angle_diff_deg(dash_heading(s7, *dash7off), to_threat) < 30.0);
}

TEST(FormationMove, BlockerGoalSideAndCloseChallengesForTheBall) {
  // Number 3 already stands on the block point, facing the dribbler: it goes for the ball
  // (a dash) instead of waiting there (press_dist = 0: it only keeps facing the threat). The
  // plain "fastest teammate intercepts" rule is off, so only the press can make it run.
  const Vec2 ball{-24.6, 5};
  const Vec2 spot = formation::block_point(ball, {-52.5, 0}, 2.0);
  const auto s = Scenario{}.self(3, spot, (ball - spot).dir_deg()).ball(ball).opponent(9, {-24.2, 5}).teammate(6, {-10, 10});
  const auto d = testkit::run_decision(plugin(), params("intercept = false"), s);
  ASSERT_TRUE(std::holds_alternative<Dash>(d.commands.body)) << d.commands.body.index();
  const auto d2 = testkit::run_decision(plugin(), params("intercept = false\npress_dist = 0"), s);
  EXPECT_FALSE(std::holds_alternative<Dash>(d2.commands.body));
}

TEST(FormationMove, GoalieCatchesACatchableBall) {
  const auto s = Scenario{}.self(1, {-48, 0}, 0.0).goalie().ball({-47.2, 0.1}, {-0.6, 0}).opponent(9, {-38, 0});
  const auto d = testkit::run_decision(plugin(), params(), s);
  const auto* c = std::get_if<Catch>(&d.commands.body);
  ASSERT_NE(c, nullptr);
  EXPECT_LT(std::fabs(c->dir), 20.0);
}

TEST(FormationMove, GoalieDoesNotCatchABallATeammateTouchedLast) {
  // Back 3 played the ball back to the goalie from (-40, 0): catching it is a back pass (their
  // indirect free kick in our goal area). Once one of theirs has touched it since, he catches.
  const testkit::TestContext ctx;
  auto goalie = testkit::create_plugin(plugin(), params(), ctx);
  const auto passed = Scenario{}.self(1, {-48, 0}, 0.0).goalie().ball({-40.5, 0}, {-1.6, 0}).teammate(3, {-40, 0})
                          .opponent(9, {-30, 0}).time(10);
  testkit::decide_once(*goalie, passed);
  const auto arrives = Scenario{}.self(1, {-48, 0}, 0.0).goalie().ball({-47.2, 0.1}, {-0.6, 0}).teammate(3, {-41, 0})
                           .opponent(9, {-38, 0}).time(11);
  EXPECT_FALSE(std::holds_alternative<Catch>(testkit::decide_once(*goalie, arrives).commands.body));
  EXPECT_TRUE(std::holds_alternative<Catch>(
      testkit::run_decision(plugin(), params("goalie_no_back_pass = false"), arrives).commands.body));
  const auto touched = Scenario{}.self(1, {-48, 0}, 0.0).goalie().ball({-44, 0.1}, {-1.0, 0}).teammate(3, {-41, 0})
                           .opponent(9, {-43.6, 0.4}).time(12);
  testkit::decide_once(*goalie, touched);
  const auto again = Scenario{}.self(1, {-48, 0}, 0.0).goalie().ball({-47.2, 0.1}, {-0.6, 0}).teammate(3, {-41, 0})
                         .opponent(9, {-44, 0}).time(13);
  EXPECT_TRUE(std::holds_alternative<Catch>(testkit::decide_once(*goalie, again).commands.body));
}

TEST(FormationMove, GoalieStandsBetweenBallAndGoal) {
  const Vec2 ball{-30, -15}, goal{-52.5, 0};
  const Vec2 spot = formation::goalie_point(ball, goal, 3.0, 6.5);
  EXPECT_NEAR((spot - goal).cross(ball - goal), 0.0, 1e-9);   // on the ball-goal line
  EXPECT_GT((spot - goal).dot(ball - goal), 0.0);              // towards the ball
  EXPECT_LE(spot.x, -52.5 + 5.5);
  // The goalie off its line (at the far post) moves to that spot; the ball is the opponent's.
  const Vec2 from{-51, 6};
  const double to_spot = (spot - from).dir_deg();
  const auto s = Scenario{}.self(1, from, to_spot).goalie().ball(ball).opponent(9, {-30.5, -15}).teammate(5, {-20, 20});
  const auto d = testkit::run_decision(plugin(), params(), s);
  const auto* dash = std::get_if<Dash>(&d.commands.body);
  ASSERT_NE(dash, nullptr);
  EXPECT_LT(angle_diff_deg(dash_heading(s, *dash), to_spot), 20.0);
}

TEST(FormationMove, GoalieRunsToMeetAShotOnGoal) {
  // A helios-base goal in our frame: a 2.6 m/cycle shot from 13 m at the near post while the
  // goalie stands 3 m out in the middle. It must run (full power) to the first point of the
  // ball's path within its catch reach, not edge along its positioning spot.
  const Vec2 ball{-39.3, 0.8}, vel{-2.47, 0.83}, from{-49.5, -0.2};
  const auto t = formation::save_target(ball, vel, 0.94, from, 0.9, 1.2, -52.5, 7.01);
  ASSERT_TRUE(t.on_goal);
  ASSERT_TRUE(t.in_time);
  EXPECT_GT(t.point.y, 2.0);
  EXPECT_GT(t.point.x, -52.5);
  const double to_point = (t.point - from).dir_deg();
  const auto s = Scenario{}.self(1, from, to_point).goalie().ball(ball, vel).opponent(9, {-38.5, 0.5}).teammate(4, {-45, -8});
  const auto d = testkit::run_decision(plugin(), params(), s);
  const auto* dash = std::get_if<Dash>(&d.commands.body);
  ASSERT_NE(dash, nullptr);
  EXPECT_GT(dash->power, 90.0);
  EXPECT_LT(angle_diff_deg(dash_heading(s, *dash), to_point), 20.0);
  // Too far for him: he still goes for where it crosses the line, inside the posts.
  const auto late = formation::save_target({-45, 0}, {-2.5, 2.0}, 0.94, {-50, -6}, 0.9, 1.2, -52.5, 7.01);
  ASSERT_TRUE(late.on_goal);
  EXPECT_FALSE(late.in_time);
  EXPECT_LE(late.point.y, 7.01);
  EXPECT_NEAR(late.point.x, -52.2, 1e-9);
  // Wide of the post, or rolling away from the goal: not a shot on goal.
  EXPECT_FALSE(formation::save_target(ball, {-2.47, 2.2}, 0.94, from, 0.9, 1.2, -52.5, 7.01).on_goal);
  EXPECT_FALSE(formation::save_target(ball, {1.0, 0}, 0.94, from, 0.9, 1.2, -52.5, 7.01).on_goal);
}

TEST(FormationMove, GoalieTakesOurGoalKickWhenNearest) {
  // Our goal kick, ball at the goal area corner ahead of the goalie: it walks there; with a
  // teammate nearer the ball, it stays on its line instead (turning to the ball).
  auto s = Scenario{}.self(1, {-50, 0}, 0.0).goalie().ball({-47, 9}).play_mode(PlayMode::GoalKick_l).teammate(2, {-36, -20});
  s.self_info().body = (Vec2{-47, 9} - Vec2{-50, 0}).dir_deg();
  const auto d = testkit::run_decision(plugin(), params(), s);
  const auto* dash = std::get_if<Dash>(&d.commands.body);
  ASSERT_NE(dash, nullptr);
  EXPECT_LT(angle_diff_deg(dash_heading(s, *dash), s.self_info().body), 20.0);
  s.teammate(3, {-46.5, 8.5});
  const auto d2 = testkit::run_decision(plugin(), params(), s);
  EXPECT_FALSE(std::holds_alternative<Dash>(d2.commands.body) &&
               angle_diff_deg(dash_heading(s, std::get<Dash>(d2.commands.body)), s.self_info().body) < 20.0);
}

TEST(FormationMove, LowStaminaLowersDashPower) {
  // Number 7 far behind its home, ball deep in their half with teammate 9 on it: not urgent.
  auto s = Scenario{}.self(7, {-40, 0}, 0.0).ball({30, 0}).teammate(9, {29.5, 0}).opponent(4, {35, 2});
  const auto rested = testkit::run_decision(plugin(), params(), s);
  const auto* d1 = std::get_if<Dash>(&rested.commands.body);
  ASSERT_NE(d1, nullptr);
  EXPECT_GT(d1->power, 90.0);
  s.stamina(3000);  // below 0.5 * 8000
  const auto tired = testkit::run_decision(plugin(), params("low_stamina_power = 40"), s);
  const auto* d2 = std::get_if<Dash>(&tired.commands.body);
  ASSERT_NE(d2, nullptr);
  EXPECT_LE(d2->power, 40.0 + 1e-9);
  EXPECT_GT(d2->power, 0.0);
  EXPECT_DOUBLE_EQ(formation::positioning_dash_power(100, 40, 3000, 4000, true), 100.0);  // urgent: full power
}

TEST(FormationMove, SavesTheStaminaCapacityForTheRestOfTheHalf) {
  // The same run home as above, late in the first half with little capacity left: slower.
  auto s = Scenario{}.self(7, {-40, 0}, 0.0).ball({30, 0}).teammate(9, {29.5, 0}).opponent(4, {35, 2}).time(2500);
  s.self_info().stamina_capacity = 10000;  // 500 cycles left: enough for 10000 / (45 * 500) = 44% of full recovery
  const auto d = testkit::run_decision(plugin(), params(), s);
  const auto* dash = std::get_if<Dash>(&d.commands.body);
  ASSERT_NE(dash, nullptr);
  EXPECT_LT(dash->power, 50.0);
  EXPECT_GE(dash->power, 25.0 - 1e-9) << "never below min_capacity_power";
  const auto d_full = testkit::run_decision(plugin(), params("capacity_saving = false"), s);
  const auto* full = std::get_if<Dash>(&d_full.commands.body);
  ASSERT_NE(full, nullptr);
  EXPECT_GT(full->power, 90.0);
  // Just after half time the capacity is full again: full power.
  s.time(3001);
  s.self_info().stamina_capacity = 130600;
  const auto d_second = testkit::run_decision(plugin(), params(), s);
  const auto* second = std::get_if<Dash>(&d_second.commands.body);
  ASSERT_NE(second, nullptr);
  EXPECT_GT(second->power, 90.0);
  EXPECT_EQ(formation::cycles_left_in_half(2500, 300, 100, 2), 500);
  EXPECT_EQ(formation::cycles_left_in_half(6500, 300, 100, 2), 0);  // extra time: no budget
  EXPECT_DOUBLE_EQ(formation::capacity_share(1e6, 45, 100), 1.0);
}

TEST(FormationMove, FarFromTheBallSmallHomeShiftsAreIgnored) {
  // Number 2, 2.5 m from its home with the ball 50 m away: stays (turns to the ball); with the
  // ball near, the same gap is closed.
  const auto set = formation::FormationSet::load_file(kFile);
  const Vec2 ball_far{40, 20};
  const Vec2 home = set.of(formation::Situation::PlayOn).position(2, ball_far);
  const Vec2 self = home + Vec2{-2.5, 0};
  const auto far = Scenario{}.self(2, self, 0.0).ball(ball_far).teammate(9, {39.5, 20}).opponent(4, {45, 22});
  EXPECT_FALSE(std::holds_alternative<Dash>(testkit::run_decision(plugin(), params(), far).commands.body));
  EXPECT_TRUE(std::holds_alternative<Dash>(testkit::run_decision(plugin(), params("tolerance_rate = 0"), far).commands.body));
  EXPECT_DOUBLE_EQ(formation::home_tolerance(1.0, 0.07, 3.5, 5.0), 1.0);
  EXPECT_DOUBLE_EQ(formation::home_tolerance(1.0, 0.07, 3.5, 100.0), 3.5);
}

TEST(FormationMove, OurBallTheForwardRunsToTheirOffsideLine) {
  // Teammate 7 has the ball at the centre spot; their last two defenders stand at x = 19 and 20
  // (the world model's offside line is set by hand: scenarios do not derive it).
  // Centre forward 10 stands at its home (x = 9 for this ball): it stays. With attack_depth it
  // runs to 1 m behind their line, and stops there (never offside). Their ball: it stays home.
  const auto set = formation::FormationSet::load_file(kFile);
  const Vec2 home = set.of(formation::Situation::PlayOn).position(10, {0, 0});
  auto ours = Scenario{}.self(10, home, 0.0).ball({0, 0}).teammate(7, {-0.3, 0}).opponent(4, {20, 2}).opponent(3, {19, -6})
                  .opponent(1, {50, 0}, true);
  const auto line_at_20 = [](Scenario& s) {
    s.raw_state().offside_line_x = 20.0;
    s.raw_state().offside_line_count = 0;
  };
  line_at_20(ours);
  EXPECT_FALSE(std::holds_alternative<Dash>(testkit::run_decision(plugin(), params(), ours).commands.body));
  const auto d = testkit::run_decision(plugin(), params("attack_depth = 1.0"), ours);
  const auto* dash = std::get_if<Dash>(&d.commands.body);
  ASSERT_NE(dash, nullptr) << "runs forward to their line";
  EXPECT_LT(angle_diff_deg(dash_heading(ours, *dash), 0.0), 20.0);
  auto there = Scenario{}.self(10, {18.6, home.y}, 0.0).ball({0, 0}).teammate(7, {-0.3, 0}).opponent(4, {20, 2})
                   .opponent(3, {19, -6}).opponent(1, {50, 0}, true);
  line_at_20(there);
  EXPECT_FALSE(std::holds_alternative<Dash>(testkit::run_decision(plugin(), params("attack_depth = 1.0"), there).commands.body));
  auto theirs = Scenario{}.self(10, home, 0.0).ball({0, 0}).opponent(8, {-0.3, 0}).opponent(4, {20, 2}).opponent(3, {19, -6})
                    .opponent(1, {50, 0}, true).teammate(7, {-8, 0});
  line_at_20(theirs);
  EXPECT_FALSE(std::holds_alternative<Dash>(testkit::run_decision(plugin(), params("attack_depth = 1.0"), theirs).commands.body));
}

TEST(FormationMove, TheirKickInNearOurGoalGetsUsBackAtFullSpeedAndMarksRunnersFurtherOut) {
  // Their kick-in at (-24.6, 34), late in the half with little stamina capacity left: back 5 is
  // 10 m upfield of its home, facing it. Saving capacity it walks back; with set_play_urgent_x it runs.
  const auto set = formation::FormationSet::load_file(kFile);
  const Vec2 ball{-24.6, 34};
  const Vec2 home = set.of(formation::Situation::TheirSetPlay).position(5, ball);
  const Vec2 self = home + Vec2{10, 0};
  auto s = Scenario{}.self(5, self, 180.0).ball(ball).play_mode(PlayMode::KickIn_r).opponent(7, {-24, 33}).time(2500);
  s.self_info().stamina_capacity = 10000;
  const auto d_slow = testkit::run_decision(plugin(), params(), s);
  const auto* slow = std::get_if<Dash>(&d_slow.commands.body);
  ASSERT_NE(slow, nullptr);
  EXPECT_LT(slow->power, 50.0);
  const auto d_fast = testkit::run_decision(plugin(), params("set_play_urgent_x = 0"), s);
  const auto* fast = std::get_if<Dash>(&d_fast.commands.body);
  ASSERT_NE(fast, nullptr);
  EXPECT_GT(fast->power, 90.0);
  // Their runner 13 m from the home, behind our line: marked only with the set-play radius.
  const Vec2 runner = home + Vec2{-9, 9};
  ASSERT_GT(runner.dist(home), 10.0);
  auto r = Scenario{}.self(5, home, 180.0).ball(ball).play_mode(PlayMode::KickIn_r).opponent(7, {-24, 33}).opponent(9, runner);
  EXPECT_FALSE(std::holds_alternative<Dash>(testkit::run_decision(plugin(), params(), r).commands.body)) << "stays home";
  const auto d = testkit::run_decision(plugin(), params("set_play_mark_radius = 15"), r);
  const auto* to_runner = std::get_if<Dash>(&d.commands.body);
  const auto* turn = std::get_if<Turn>(&d.commands.body);
  EXPECT_TRUE(to_runner || turn) << "goes to mark the runner";
  if (to_runner) {
    EXPECT_LT(angle_diff_deg(dash_heading(r, *to_runner), (runner - home).dir_deg()), 30.0);
  }
}

TEST(FormationMove, NoTackleThroughTheDribblerInOurPenaltyArea) {
  // Their 9 has the ball at (-43.6, 0) in our penalty area, standing at (-44.2, 0.1); centre back 3
  // is right behind him facing the ball (intercepting is off: the block decides). A likely tackle,
  // but through the dribbler: a foul call gives them an indirect free kick in our area. With
  // avoid_foul_x it does not tackle there; upfield of it, it does.
  const auto at = [](double x) {
    auto s = Scenario{}.self(3, {x - 1.4, 0}, 0.0).ball({x, 0}).opponent(9, {x - 0.6, 0.1}).teammate(2, {x + 3, -10}).teammate(4, {x + 3, 10});
    s.self_info().tackle_probability = 0.88;  // the world model's (scenarios do not derive it)
    return s;
  };
  EXPECT_TRUE(std::holds_alternative<Tackle>(testkit::run_decision(plugin(), params("intercept = false"), at(-43.6)).commands.body));
  EXPECT_FALSE(std::holds_alternative<Tackle>(
      testkit::run_decision(plugin(), params("intercept = false\navoid_foul_x = -36"), at(-43.6)).commands.body));
  EXPECT_TRUE(std::holds_alternative<Tackle>(
      testkit::run_decision(plugin(), params("intercept = false\navoid_foul_x = -36"), at(-23.6)).commands.body));
}

TEST(FormationMove, MovesToKickOffPositionInOwnHalf) {
  const auto s = Scenario{}.self(10, {20, 5}).ball({0, 0}).play_mode(PlayMode::BeforeKickOff);
  const auto d = testkit::run_decision(plugin(), params(), s);
  const auto* mv = std::get_if<Move>(&d.commands.body);
  ASSERT_NE(mv, nullptr);
  EXPECT_LT(mv->x, 0.0);
  EXPECT_GT(std::hypot(mv->x, mv->y), 9.15);  // their kick-off formation by default: outside the circle
}

TEST(FormationMove, KeepsDistanceAtTheirSetPlay) {
  // Their free kick at (-20, 0): nobody stays inside 9.15 m of the ball.
  const auto s = Scenario{}.self(7, {-20, 3}, 0.0).ball({-20, 0}).play_mode(PlayMode::FreeKick_r).opponent(9, {-20.5, 0});
  const auto d = testkit::run_decision(plugin(), params(), s);
  ASSERT_TRUE(d.commands.has_body());
  // Whatever the command, it does not head for the ball.
  if (const auto* dash = std::get_if<Dash>(&d.commands.body)) {
    EXPECT_GT(angle_diff_deg(dash_heading(s, *dash), -90.0), 45.0);
  }
}

// Our goal kick stays a set play until the ball leaves the penalty area. The back who kicked it
// short may not run after it (a free_kick_fault gave them a free kick at our penalty area in
// rcssserver matches): the next teammate goes; once he has been at the ball, the taker is free.
TEST(FormationMove, GoalKickTakerLeavesTheBallInTheAreaToATeammate) {
  const testkit::TestContext ctx;
  auto taker = testkit::create_plugin(plugin(), params(), ctx);
  auto mate = testkit::create_plugin(plugin(), params(), ctx);
  const Vec2 spot{-47, 9.16};
  const auto at_spot4 = Scenario{}.self(4, spot + Vec2{-0.6, 0}, 0.0).ball(spot).teammate(5, {-40, 20}).opponent(9, {-30, 10})
                            .play_mode(PlayMode::GoalKick_l);
  const auto at_spot5 = Scenario{}.self(5, {-40, 20}, 0.0).ball(spot).teammate(4, spot + Vec2{-0.6, 0}).opponent(9, {-30, 10})
                            .play_mode(PlayMode::GoalKick_l);
  testkit::decide_once(*taker, at_spot4);
  testkit::decide_once(*mate, at_spot5);
  // 4 kicked: the ball lies 1.8 m from him, still in the area and still goal_kick_l.
  const Vec2 ball = spot + Vec2{-1.2, 0.3};
  const Vec2 p4 = spot + Vec2{-3.0, 0.3};
  const auto kicked4 = Scenario{}.self(4, p4, 0.0).ball(ball).teammate(5, {-40, 20}).opponent(9, {-30, 10})
                           .play_mode(PlayMode::GoalKick_l).time(1);
  const auto kicked5 = Scenario{}.self(5, {-40, 20}, (ball - Vec2{-40, 20}).dir_deg()).ball(ball).teammate(4, p4)
                           .opponent(9, {-30, 10}).play_mode(PlayMode::GoalKick_l).time(1);
  const auto fresh = testkit::run_decision(plugin(), params(), kicked4);
  const auto* run = std::get_if<Dash>(&fresh.commands.body);
  ASSERT_NE(run, nullptr) << "a player who did not take the kick walks to the ball";
  EXPECT_LT(angle_diff_deg(dash_heading(kicked4, *run), 0.0), 30.0);
  const auto d4 = testkit::decide_once(*taker, kicked4);
  const auto* dash4 = std::get_if<Dash>(&d4.commands.body);
  EXPECT_FALSE(dash4 && dash4->power > 0 && angle_diff_deg(dash_heading(kicked4, *dash4), 0.0) < 30.0)
      << "the taker runs after his own goal kick";
  const auto d5 = testkit::decide_once(*mate, kicked5);
  const auto* dash5 = std::get_if<Dash>(&d5.commands.body);
  ASSERT_NE(dash5, nullptr) << "the next teammate goes for it";
  EXPECT_LT(angle_diff_deg(dash_heading(kicked5, *dash5), (ball - Vec2{-40, 20}).dir_deg()), 30.0);
}

// After our restart kick the taker may not touch the ball again (after a dash) before another
// player has (free_kick_fault): the taker leaves the slow ball, the next teammate goes for it.
TEST(FormationMove, RestartTakerLeavesItsOwnKickToATeammate) {
  const testkit::TestContext ctx;
  auto taker = testkit::create_plugin(plugin(), params(), ctx);
  auto mate = testkit::create_plugin(plugin(), params(), ctx);
  // Our free kick at (0, 0): 7 stands at the ball, 8 is 6 m away; the opponents keep their distance.
  const auto fk7 = Scenario{}.self(7, {-0.8, 0}, 0.0).ball({0, 0}).teammate(8, {6, -2}).opponent(9, {12, 0})
                       .play_mode(PlayMode::FreeKick_l);
  const auto fk8 = Scenario{}.self(8, {6, -2}, 180.0).ball({0, 0}).teammate(7, {-0.8, 0}).opponent(9, {12, 0})
                       .play_mode(PlayMode::FreeKick_l);
  testkit::decide_once(*taker, fk7);
  testkit::decide_once(*mate, fk8);
  // 7 kicked a weak ball: play on, the ball 1.5 m ahead of 7 rolling on; 7 is still the fastest to it.
  const auto po7 = Scenario{}.self(7, {-0.8, 0}, 0.0).ball({0.7, 0}, {0.3, 0}).teammate(8, {6, -2}).opponent(9, {12, 0}).time(3);
  const auto d7 = testkit::decide_once(*taker, po7);
  const auto* dash7 = std::get_if<Dash>(&d7.commands.body);
  EXPECT_FALSE(dash7 && dash7->power > 0 && angle_diff_deg(dash_heading(po7, *dash7), 0.0) < 30.0)
      << "the taker runs at its own restart kick";
  // Without the restart (a fresh player in the same play on), 7 intercepts: the memory made the difference.
  const auto fresh = testkit::run_decision(plugin(), params(), po7);
  const auto* dash_fresh = std::get_if<Dash>(&fresh.commands.body);
  ASSERT_NE(dash_fresh, nullptr);
  EXPECT_LT(angle_diff_deg(dash_heading(po7, *dash_fresh), 0.0), 30.0);
  // 8 knows 7 took it, and goes for the ball itself (facing it: a dash towards it).
  const auto po8 = Scenario{}.self(8, {6, -2}, (Vec2{1.5, 0} - Vec2{6, -2}).dir_deg()).ball({0.7, 0}, {0.3, 0})
                       .teammate(7, {-0.8, 0}).opponent(9, {12, 0}).time(3);
  const auto d8 = testkit::decide_once(*mate, po8);
  const auto* dash8 = std::get_if<Dash>(&d8.commands.body);
  ASSERT_NE(dash8, nullptr) << "the teammate of the taker intercepts";
  EXPECT_LT(angle_diff_deg(dash_heading(po8, *dash8), (Vec2{1.5, 0} - Vec2{6, -2}).dir_deg()), 30.0);
  // Once an opponent has been at the ball, 7 may play it again.
  const auto touched = Scenario{}.self(7, {-0.8, 0}, 0.0).ball({1.0, 0}, {0.3, 0}).teammate(8, {6, -2})
                           .opponent(9, {1.9, 0.4}).time(4);
  const auto d7b = testkit::decide_once(*taker, touched);
  const auto* dash7b = std::get_if<Dash>(&d7b.commands.body);
  ASSERT_NE(dash7b, nullptr);
  EXPECT_LT(angle_diff_deg(dash_heading(touched, *dash7b), 0.0), 30.0);
}

TEST(FormationMove, MarksTheFreeThreatNearItsHome) {
  // Their ball: 9 has it at (-15, 0) and midfielder 6 blocks it (goal-side of it: a blocker
  // behind it would leave the block to a defender). Opponent 10 waits free at
  // (-30, 8), near the home of back 4: 4 marks it, goal side and leaning towards the ball.
  const auto set = formation::FormationSet::load_file(kFile);
  const Vec2 home = set.of(formation::Situation::PlayOn).position(4, {-15, 0});
  const Vec2 opp{-30, 8}, ball{-15, 0};
  const Vec2 mark = opp + ((Vec2{-52.5, 0} - opp).normalized() + (ball - opp).normalized() * 0.5).normalized() * 1.5;
  ASSERT_LT(home.dist(opp), 10.0);
  ASSERT_GT(home.dist(mark), 3.0);
  const auto s = Scenario{}.self(4, home, (mark - home).dir_deg()).ball(ball).opponent(9, {-14.6, 0}).opponent(10, opp)
                     .teammate(6, {-17, -2}).teammate(3, {-25, -6});
  const auto d = testkit::run_decision(plugin(), params(), s);
  const auto* dash = std::get_if<Dash>(&d.commands.body);
  ASSERT_NE(dash, nullptr) << "runs to the mark point";
  EXPECT_LT(angle_diff_deg(dash_heading(s, *dash), (mark - home).dir_deg()), 20.0);
  // mark = false: it stays at its home (arrived: only turns).
  EXPECT_FALSE(std::holds_alternative<Dash>(testkit::run_decision(plugin(), params("mark = false"), s).commands.body));
  // A teammate already next to 10 marks it; 4 keeps its home.
  auto s2 = s;
  s2.teammate(5, {-31, 7});
  EXPECT_FALSE(std::holds_alternative<Dash>(testkit::run_decision(plugin(), params(), s2).commands.body));
  // Our ball (teammate 6 on it): no marking.
  const auto ours = Scenario{}.self(4, home, (mark - home).dir_deg()).ball(ball).teammate(6, {-15.4, 0}).opponent(10, opp)
                        .opponent(9, {-10, 0}).teammate(3, {-25, -6});
  EXPECT_FALSE(std::holds_alternative<Dash>(testkit::run_decision(plugin(), params(), ours).commands.body));
}

void expect_param_error(const std::string& toml, const std::string& part) {
  const testkit::TestContext ctx;
  try {
    testkit::create_plugin(plugin(), testkit::params_for(plugin(), toml, "config/roles/back.toml"), ctx);
    FAIL() << "expected ParamError for " << toml;
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(FormationMove, ParameterErrorsAreReported) {
  expect_param_error("intercept = true", "key 'formation' for move plugin 'formation' is required but missing");
  expect_param_error("formation = \"missing.toml\"", "missing.toml: formation file cannot be read");
  expect_param_error(std::string("formation = \"") + kFile + "\"\nblock_dist = -1\n", "config/roles/back.toml:2:");
  expect_param_error(std::string("formation = \"") + kFile + "\"\ndash_powr = 80\n", "unknown key 'dash_powr'");
}

}  // namespace

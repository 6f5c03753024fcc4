// Executing the chosen action: restart rules (no second touch after a dash), dribble pace.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <variant>

#include <fullback/kick_chain/execute.h>
#include <fullback/kick_chain/generators.h>
#include <fullback/sdk/geom/angle.h>
#include <fullback/sdk/skills/dribble.h>
#include <fullback/sdk/skills/physics.h>

#include "chain_test_util.h"

namespace {

using namespace fullback;
using chain_test::plugin;
using testkit::Scenario;
using Cat = KickDecision::Category;

// Free space ahead on the right wing; the only teammate stands behind: in play on the holder
// dribbles forward, but on our kick-in a dribble (kick, dash, kick) is a free-kick fault.
Scenario wing_restart(PlayMode m) {
  return Scenario{}
      .time(200)
      .play_mode(m)
      .self(7, {0, -33.4}, 90.0)
      .ball({0, -33.9})
      .teammate(3, {-9, -22})
      .opponent(1, {50, 0}, true)
      .opponent(6, {-2, -10})
      .opponent(8, {20, -5});
}

TEST(ChainExecution, InPlayOnTheWingerDribblesForward) {
  const auto d = testkit::run_decision(plugin(), chain_test::params(), wing_restart(PlayMode::PlayOn));
  ASSERT_TRUE(d.kick);
  EXPECT_EQ(d.kick->category, Cat::Dribble) << d.kick->label();
}

TEST(ChainExecution, OurKickInIsPassedNeverDribbledOrHeld) {
  const auto d = testkit::run_decision(plugin(), chain_test::params(), wing_restart(PlayMode::KickIn_l));
  ASSERT_TRUE(d.kick);
  EXPECT_TRUE(d.kick->category == Cat::Pass || d.kick->category == Cat::Clear) << d.kick->label();
  EXPECT_TRUE(std::holds_alternative<Kick>(d.commands.body));
}

TEST(ChainExecution, APassNeedingMoreKicksLooksAtItsTargetMeanwhile) {
  // A fast pass from a ball behind the holder parks the ball first (more kicks to come): the
  // holder turns its neck to where the pass goes and sees the receiver's area once more before
  // the ball leaves. A one-kick pass leaves the neck to the view slot, and so does the option off.
  using namespace kick_chain;
  const auto s = Scenario{}
                     .self(7, {0, 0}, 0.0)
                     .ball({-0.55, 0.1})
                     .teammate(9, {14, 14})
                     .opponent(1, {50, 0}, true)
                     .opponent(5, {30, -20});
  ChainPlanner planner(chain_test::config());
  ASSERT_TRUE(planner.plan(s.view()));
  int to = -1;
  for (std::size_t k = 0; k < planner.scene().mate_unum.size(); ++k)
    if (planner.scene().mate_unum[k] == 9) to = static_cast<int>(k);
  ASSERT_GE(to, 0);
  ChainAction pass;
  pass.kind = ActionKind::DirectPass;
  pass.to = static_cast<std::int8_t>(to);
  pass.target = {14, 14};
  pass.first_dir = 45.0;
  const auto run = [&](double speed, bool look, int& kicks) {
    ChainConfig cfg = chain_test::config();
    cfg.look_at_pass_target = look;
    pass.first_speed = speed;
    CommandSet cmds;
    const WorldView view = s.view();
    Actions act(cmds, view);
    const KickDecision d = execute(planner.scene(), cfg, &pass, view, act, ExecuteHints{}, &kicks);
    EXPECT_EQ(d.category, Cat::Pass) << d.label();
    return cmds.turn_neck;
  };
  int kicks = 0;
  const auto neck = run(2.7, true, kicks);
  ASSERT_GT(kicks, 1);
  ASSERT_TRUE(neck.has_value());
  EXPECT_NEAR(neck->moment, 45.0, 1e-6);  // body 0, neck 0: face to the target's direction
  EXPECT_FALSE(run(2.7, false, kicks).has_value());
  const auto one = run(0.8, true, kicks);
  ASSERT_EQ(kicks, 1);
  EXPECT_FALSE(one.has_value());
}

TEST(ChainExecution, KicksRightAfterOurRestartKickKeepTheRestartRules) {
  // The restart kick parked the ball (a multi-kick pass); the next cycle is play on, with no dash
  // in between: a dribble now would be a second touch after a dash. Later it is free again.
  testkit::TestContext ctx;
  auto obj = testkit::create_plugin(plugin(), chain_test::params(), ctx);
  const auto first = testkit::decide_once(*obj, wing_restart(PlayMode::KickIn_l));
  ASSERT_TRUE(first.kick);
  const auto next = testkit::decide_once(*obj, wing_restart(PlayMode::PlayOn).time(201));
  ASSERT_TRUE(next.kick);
  EXPECT_NE(next.kick->category, Cat::Dribble) << next.kick->label();
  EXPECT_NE(next.kick->category, Cat::Hold) << next.kick->label();
  const auto later = testkit::decide_once(*obj, wing_restart(PlayMode::PlayOn).time(230));
  ASSERT_TRUE(later.kick);
  EXPECT_EQ(later.kick->category, Cat::Dribble) << later.kick->label();
}

TEST(ChainExecution, TheRestartTakerStaysBarredWhileNobodyElseHasBeenAtTheBall) {
  // Small kicks for five cycles after the kick-in, a cycle without the ball, then it is at his
  // feet again: no one else has touched it, so a dribble would still be a free_kick_fault. With a
  // teammate at the ball the bar ends (he may have touched it).
  testkit::TestContext ctx;
  auto obj = testkit::create_plugin(plugin(), chain_test::params(), ctx);
  ASSERT_TRUE(testkit::decide_once(*obj, wing_restart(PlayMode::KickIn_l)).kick);
  for (int t = 201; t <= 205; ++t) ASSERT_TRUE(testkit::decide_once(*obj, wing_restart(PlayMode::PlayOn).time(t)).kick);
  const auto again = testkit::decide_once(*obj, wing_restart(PlayMode::PlayOn).time(207));
  ASSERT_TRUE(again.kick);
  EXPECT_NE(again.kick->category, Cat::Dribble) << again.kick->label();
  EXPECT_NE(again.kick->category, Cat::Hold) << again.kick->label();
  const auto mate_there = testkit::decide_once(*obj, wing_restart(PlayMode::PlayOn).time(208).teammate(8, {0.6, -33.3}));
  ASSERT_TRUE(mate_there.kick);
  const auto free = testkit::decide_once(*obj, wing_restart(PlayMode::PlayOn).time(209));
  ASSERT_TRUE(free.kick);
  EXPECT_EQ(free.kick->category, Cat::Dribble) << free.kick->label();
}

TEST(ChainExecution, CarryLengthFollowsTheDribblesOfOneDirection) {
  using namespace kick_chain;
  ChainAction a, b, c, p;
  a.kind = b.kind = c.kind = ActionKind::Dribble;
  a.target = {3, 0};
  b.target = {6, 0.5};
  c.target = {7, 3.5};  // turns away by more than 40 degrees: the run ends before it
  p.kind = ActionKind::DirectPass;
  ChainPath path;
  path.actions = {&a, &b, &c};
  path.length = 3;
  EXPECT_NEAR(carry_length(path, {0, 0}), 3.0 + Vec2(3, 0.5).length(), 1e-9);
  path.actions = {&p, &a};
  path.length = 2;
  EXPECT_EQ(carry_length(path, {0, 0}), 0.0);
}

TEST(ChainExecution, LongFreeDribbleKicksTheBallFartherAheadThanAShortOne) {
  // Nobody near: the chain dribbles on and on; the first kick sends the ball farther than the
  // default two-dash dribble kick, so the dribbler runs instead of stopping every third cycle.
  const auto s = Scenario{}.self(9, {-10, 0}, 0.0).ball({-9.4, 0}).opponent(1, {50, 0}, true).opponent(5, {30, 20});
  const auto d = testkit::run_decision(plugin(), chain_test::params(), s);
  ASSERT_TRUE(d.kick);
  ASSERT_EQ(d.kick->category, Cat::Dribble) << d.kick->label();
  CommandSet short_cmd;
  const auto r = skills::dribble(s.state(), d.kick->target, short_cmd);
  ASSERT_EQ(r.action, skills::DribbleAction::Kick);
  const Kick* k = std::get_if<Kick>(&d.commands.body);
  const Kick* ks = std::get_if<Kick>(&short_cmd.body);
  ASSERT_TRUE(k && ks);
  EXPECT_GT(k->power, ks->power + 5.0) << d.kick->label();
}

}  // namespace

namespace {

// Two opponents on the holder and the goalie in the middle of the goal: no action is likely
// enough (min_success), the chain's tree is empty.
Scenario pressed_at(Vec2 self) {
  return Scenario{}
      .self(9, self, 0.0)
      .ball(self + Vec2{0.6, 0.0})
      .opponent(1, {51.5, 0}, true)
      .opponent(4, self + Vec2{1.2, 0.9})
      .opponent(5, self + Vec2{1.1, -1.0})
      .opponent(6, self + Vec2{-0.4, 1.3});
}

TEST(ChainExecution, PressedInRangeShootsInsteadOfHolding) {
  const auto s = pressed_at({38, -4});
  kick_chain::ChainPlanner planner(chain_test::config());
  ASSERT_TRUE(planner.plan(s.view()));
  ASSERT_EQ(planner.search().first_action(), nullptr) << chain_test::describe(planner.search());
  const auto d = testkit::run_decision(plugin(), chain_test::params(), s);
  ASSERT_TRUE(d.kick);
  EXPECT_EQ(d.kick->category, Cat::Shoot) << d.kick->label();
  EXPECT_NEAR(d.kick->target.x, 52.5, 1e-9);
  EXPECT_TRUE(std::holds_alternative<Kick>(d.commands.body));
  // Without the last resort (no margin accepted and any hold clearance) the pressed holder holds.
  const auto old = testkit::run_decision(plugin(), chain_test::params("last_resort_shot_margin = 0\npressed_hold_clearance = -10.0"), s);
  ASSERT_TRUE(old.kick);
  EXPECT_NE(old.kick->category, Cat::Shoot) << old.kick->label();
}

TEST(ChainExecution, PressedFarFromGoalClearsWhenHoldingWouldLoseTheBall) {
  const auto s = pressed_at({-5, 10});
  kick_chain::ChainPlanner planner(chain_test::config());
  ASSERT_TRUE(planner.plan(s.view()));
  ASSERT_EQ(planner.search().first_action(), nullptr) << chain_test::describe(planner.search());
  const auto d = testkit::run_decision(plugin(), chain_test::params("pressed_hold_clearance = 5.0"), s);
  ASSERT_TRUE(d.kick);
  EXPECT_EQ(d.kick->category, Cat::Clear) << d.kick->label();
  const auto lax = testkit::run_decision(plugin(), chain_test::params("pressed_hold_clearance = -10.0"), s);
  ASSERT_TRUE(lax.kick);
  EXPECT_EQ(lax.kick->category, Cat::Hold) << lax.kick->label();
}

}  // namespace

namespace {

// Ball velocity right after kick k on the scenario's state (noise-free).
Vec2 ball_vel_after(const Scenario& s, const Kick& k) {
  const WorldState& ws = s.state();
  const ServerParams& sp = ws.params->server;
  const PlayerType& type = ws.params->type(ws.self.type_id);
  const double rate = skills::kick_power_rate(sp, type, skills::to_body_frame(ws.ball.pos, ws.self.pos, ws.self.body));
  return skills::ball_velocity_after_kick(sp, ws.ball.vel, Vec2::polar(k.power * rate, ws.self.body + k.dir));
}

TEST(ChainExecution, AShotUnderWayKicksOneKickFewerEachCycle) {
  // Free shot, but the full speed needs parking kicks first (three here). Deciding the same shot
  // again in the next cycles (the ball did not end where the plan wanted: here, not at all) must
  // not park it forever: one kick fewer each cycle, the third kick goes at the goal.
  const auto at = [](int t) { return Scenario{}.time(t).self(9, {40, 3}, 90.0).ball({40.2, 3.6}).opponent(1, {52, -3}, true); };
  const auto ball_dir_error = [&](const testkit::Decision& d) {
    const Kick* k = std::get_if<Kick>(&d.commands.body);
    if (!k || !d.kick) return 999.0;
    const Vec2 to_target = d.kick->target - at(0).state().ball.pos;
    return std::fabs(normalize_deg(ball_vel_after(at(0), *k).dir_deg() - to_target.dir_deg()));
  };
  testkit::TestContext ctx;
  auto obj = testkit::create_plugin(plugin(), chain_test::params(), ctx);
  const auto first = testkit::decide_once(*obj, at(300));
  ASSERT_TRUE(first.kick);
  ASSERT_EQ(first.kick->category, Cat::Shoot) << first.kick->label();
  ASSERT_GT(ball_dir_error(first), 10.0) << "the first kick parks the ball";
  const auto second = testkit::decide_once(*obj, at(301));
  const auto third = testkit::decide_once(*obj, at(302));
  ASSERT_TRUE(second.kick && third.kick);
  EXPECT_EQ(third.kick->category, Cat::Shoot) << third.kick->label();
  EXPECT_LT(ball_dir_error(third), 5.0) << "the last kick of the plan sends the ball at the goal";
  // A fresh plugin (nothing under way) parks it again.
  auto fresh = testkit::create_plugin(plugin(), chain_test::params(), ctx);
  EXPECT_GT(ball_dir_error(testkit::decide_once(*fresh, at(302))), 10.0);
}

}  // namespace

namespace {

TEST(ChainExecution, PressedInMidfieldPassesToTheLikeliestTeammateRatherThanClearing) {
  // Every planned action is too risky (opponents on the ball, the only teammate's marker close
  // enough; lead passes off to keep the scene small), but a quick one-kick pass gets to the
  // teammate about when his marker does: better than a blind clearing kick.
  const std::string cfg_text = "lead_pass_max_depth = 0\nthrough_pass_max_depth = 0\npressed_hold_clearance = 5.0";
  const auto s = Scenario{}
                     .self(6, {5, 0}, 0.0)
                     .ball({5.6, 0})
                     .opponent(1, {51.5, 0}, true)
                     .opponent(9, {6.9, 0.5})
                     .opponent(8, {4.0, -1.4})
                     .teammate(10, {-2, 8})
                     .opponent(7, {-5.5, 12.5});
  const auto cfg = chain_test::config(cfg_text);
  kick_chain::ChainPlanner planner(cfg);
  ASSERT_TRUE(planner.plan(s.view()));
  ASSERT_EQ(planner.search().first_action(), nullptr) << chain_test::describe(planner.search());
  int margin = 0;
  const auto pass = kick_chain::last_resort_pass(planner.scene(), cfg, planner.root(), margin);
  ASSERT_GE(margin, -cfg.last_resort_pass_margin) << "the scene needs a nearly possible pass";
  EXPECT_EQ(planner.scene().mate_unum[static_cast<std::size_t>(pass.to)], 10);
  const auto d = testkit::run_decision(plugin(), chain_test::params(cfg_text), s);
  ASSERT_TRUE(d.kick);
  EXPECT_EQ(d.kick->category, Cat::Pass) << d.kick->label();
  EXPECT_EQ(d.kick->target_unum, 10) << d.kick->label();
  const auto strict = testkit::run_decision(plugin(), chain_test::params(cfg_text + "\nlast_resort_pass_min_x = 50.0"), s);
  ASSERT_TRUE(strict.kick);
  EXPECT_EQ(strict.kick->category, Cat::Clear) << strict.kick->label();
}

}  // namespace

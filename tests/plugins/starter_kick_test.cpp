#include <gtest/gtest.h>

#include <cmath>
#include <variant>

#include <fullback/testkit/run_decision.h>

FULLBACK_DECLARE_PLUGIN(kick, starter_kick);

namespace {

using namespace fullback;
using testkit::Scenario;
using Cat = KickDecision::Category;

const PluginDescriptor& plugin() { return fullback_plugin_descriptor_kick_starter_kick(); }

TEST(StarterKick, ShootsNearGoalAwayFromTheGoalie) {
  const auto s = Scenario{}.self(9, {40, 0}).ball({40.5, 0}).opponent(1, {51, 2}, true);
  const auto d = testkit::run_decision(plugin(), {}, s);
  ASSERT_TRUE(d.kick);
  EXPECT_EQ(d.kick->category, Cat::Shoot);
  EXPECT_LT(d.kick->target.y, 0.0) << "goalie is at y > 0: aim at the other post";
  // No body command from the plugin: the first kick speed becomes the kick.
  const auto* kick = std::get_if<Kick>(&d.commands.body);
  ASSERT_NE(kick, nullptr);
  EXPECT_GT(kick->power, 80.0);
}

TEST(StarterKick, DribblesForwardInOpenSpace) {
  const auto s = Scenario{}.self(6, {-10, 0}).ball({-9.5, 0}).opponent(5, {10, 0});
  const auto d = testkit::run_decision(plugin(), {}, s);
  ASSERT_TRUE(d.kick);
  EXPECT_EQ(d.kick->category, Cat::Dribble);
  EXPECT_GT(d.kick->target.x, -9.5);
  EXPECT_NEAR(d.kick->first_kick_dir, 0.0, 1e-9);
}

TEST(StarterKick, PressedPassesToTheFreeTeammateAhead) {
  const auto s = Scenario{}
                     .self(6, {-10, 0})
                     .ball({-9.5, 0})
                     .opponent(5, {-8, 1})
                     .teammate(9, {5, 10})
                     .teammate(10, {5, -10})
                     .opponent(3, {6, -9});
  const auto d = testkit::run_decision(plugin(), {}, s);
  ASSERT_TRUE(d.kick);
  EXPECT_EQ(d.kick->category, Cat::Pass);
  EXPECT_EQ(d.kick->target_unum, 9) << d.kick->label();
  EXPECT_EQ(d.kick->description, KickDescription::DirectPass);
}

TEST(StarterKick, PressedWithNobodyFreeClears) {
  const auto s = Scenario{}.self(4, {-30, 5}).ball({-29.5, 5}).opponent(9, {-28, 5});
  const auto d = testkit::run_decision(plugin(), {}, s);
  ASSERT_TRUE(d.kick);
  EXPECT_EQ(d.kick->category, Cat::Clear);
}

TEST(StarterKick, ShootDistanceComesFromParams) {
  const auto s = Scenario{}.self(9, {20, 0}).ball({20.5, 0});
  EXPECT_EQ(testkit::run_decision(plugin(), {}, s).kick->category, Cat::Dribble);
  const auto far = testkit::params_for(plugin(), "shoot_dist = 40");
  EXPECT_EQ(testkit::run_decision(plugin(), far, s).kick->category, Cat::Shoot);
}

TEST(StarterKick, OutOfRangeParamNamesItsPosition) {
  const auto params = testkit::params_for(plugin(), "shoot_speed = 5.0", "roles/fw.toml");
  const testkit::TestContext ctx;
  try {
    testkit::create_plugin(plugin(), params, ctx);
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_STREQ(e.what(), "roles/fw.toml:1:15: key 'shoot_speed' for kick plugin 'starter_kick' = 5 is out of range [0.1, 3]");
  }
}

TEST(StarterKick, SceneFromTomlFile) {
  const auto s = testkit::Scenario::from_file(FULLBACK_TEST_DATA "/scenarios/shot_on_goal.toml");
  const auto d = testkit::run_decision(plugin(), {}, s);
  ASSERT_TRUE(d.kick);
  EXPECT_EQ(d.kick->category, Cat::Shoot);
}

}  // namespace

namespace {

// Our restart (free kick, kick-in, ...): no dribble, which the taker would follow with a dash
// and a second touch (free_kick_fault); one kick that leaves the kicker.
TEST(StarterKick, OwnRestartPassesOrKicksLongInsteadOfDribbling) {
  auto s = Scenario{}.self(6, {-10, 0}).ball({-9.5, 0}).opponent(5, {5, 0}).play_mode(PlayMode::FreeKick_l);
  auto d = testkit::run_decision(plugin(), {}, s);
  ASSERT_TRUE(d.kick);
  EXPECT_NE(d.kick->category, Cat::Dribble) << d.kick->label();
  EXPECT_GE(d.kick->first_kick_speed, 2.0) << d.kick->label();
  // The same scene in play on dribbles: the restart rule is what changed it.
  s.play_mode(PlayMode::PlayOn);
  EXPECT_EQ(testkit::run_decision(plugin(), {}, s).kick->category, Cat::Dribble);
  // With a free teammate in reach, the restart is a pass to it, fast enough to get there.
  s.play_mode(PlayMode::KickIn_l).teammate(9, {10, 8});
  d = testkit::run_decision(plugin(), {}, s);
  EXPECT_EQ(d.kick->category, Cat::Pass) << d.kick->label();
  EXPECT_EQ(d.kick->target_unum, 9);
  EXPECT_GT(d.kick->first_kick_speed * (1.0 / (1.0 - 0.94)), Vec2(10, 8).dist({-9.5, 0})) << "the pass reaches the receiver";
  // On the right side the restart mode is *_r.
  s.side(Side::Right).play_mode(PlayMode::KickIn_r);
  EXPECT_EQ(testkit::run_decision(plugin(), {}, s).kick->category, Cat::Pass);
}

}  // namespace

namespace {

// The default goalie (goalie_catch = true) with a ball an opponent played into the box: it catches
// rather than clearing from the goal line; a teammate's ball (a back pass) is still kicked.
TEST(StarterKick, GoalieCatchesABallTheirPlayerSentInButNotABackPass) {
  const auto p = testkit::params_for(plugin(), "pressure_dist = 20\ngoalie_catch = true");
  const auto s = Scenario{}.self(1, {-50, 0}, 0.0).goalie().ball({-49.4, 0.2}, {-0.8, 0}).opponent(9, {-44, 1})
                     .teammate(4, {-38, -6});
  const auto d = testkit::run_decision(plugin(), p, s);
  const auto* c = std::get_if<Catch>(&d.commands.body);
  ASSERT_NE(c, nullptr) << d.commands.body.index();
  EXPECT_LT(std::abs(c->dir), 30.0);
  // Off (the starter team's default): it kicks.
  EXPECT_TRUE(std::holds_alternative<Kick>(testkit::run_decision(plugin(), {}, s).commands.body));
  // A teammate nearer the ball than any opponent: a back pass, kicked away.
  const auto back = Scenario{}.self(1, {-50, 0}, 0.0).goalie().ball({-49.4, 0.2}, {-0.8, 0}).opponent(9, {-30, 1})
                        .teammate(4, {-44, -1});
  EXPECT_TRUE(std::holds_alternative<Kick>(testkit::run_decision(plugin(), p, back).commands.body));
}

}  // namespace

namespace {

// The goalie's free kick from the hands: a teammate 15 m away, 5 m clear of their nearest player.
// The starter's defaults pass to him; the default goalie's (restart_min_free 10) kicks long.
TEST(StarterKick, GoalieRestartPassesOnlyToAClearTeammate) {
  const auto s = Scenario{}.self(1, {-47, 0}, 0.0).goalie().ball({-46.4, 0}).play_mode(PlayMode::FreeKick_l)
                     .teammate(4, {-35, -9}).opponent(9, {-30, -8}).opponent(10, {-25, 10});
  const auto d = testkit::run_decision(plugin(), {}, s);
  ASSERT_TRUE(d.kick);
  EXPECT_EQ(d.kick->category, Cat::Pass);
  EXPECT_EQ(d.kick->target_unum, 4);
  const auto p = testkit::params_for(plugin(), "restart_min_free = 10\nrestart_end_speed = 2.0");
  const auto d2 = testkit::run_decision(plugin(), p, s);
  ASSERT_TRUE(d2.kick);
  EXPECT_EQ(d2.kick->category, Cat::Clear);
  EXPECT_NEAR(d2.kick->first_kick_speed, 3.0, 1e-9);
  // A teammate clear of them gets a faster pass than the starter's (2.0 m/cycle left at him).
  const auto clear = Scenario{}.self(1, {-47, 0}, 0.0).goalie().ball({-46.4, 0}).play_mode(PlayMode::FreeKick_l)
                         .teammate(4, {-35, -9}).opponent(9, {-15, -8});
  const auto fast = testkit::run_decision(plugin(), p, clear);
  const auto slow = testkit::run_decision(plugin(), {}, clear);
  ASSERT_TRUE(fast.kick && slow.kick);
  EXPECT_EQ(fast.kick->category, Cat::Pass);
  EXPECT_GT(fast.kick->first_kick_speed, slow.kick->first_kick_speed + 0.5);
}

}  // namespace

namespace {

// The goalie's free kick from the hands with their forwards straight ahead and no teammate clear:
// the straight long ball goes to them; with open_clear it goes into the open lane wide of them.
// A pressed clearance in play on stays straight unless play_on_open_clear says otherwise.
TEST(StarterKick, OpenClearAvoidsTheForwardsInFront) {
  const auto s = Scenario{}.self(1, {-48, 0}, 0.0).goalie().ball({-47.4, 0}).play_mode(PlayMode::FreeKick_l)
                     .opponent(9, {-38, 0}).opponent(10, {-37, 4}).opponent(11, {-37, -4}).opponent(8, {-30, 8});
  const auto straight = testkit::run_decision(plugin(), testkit::params_for(plugin(), "pressure_dist = 20"), s);
  ASSERT_TRUE(straight.kick);
  ASSERT_EQ(straight.kick->category, Cat::Clear);
  EXPECT_LT(std::abs(straight.kick->first_kick_dir), 15.0);
  const auto p = testkit::params_for(plugin(), "pressure_dist = 20\nopen_clear = true");
  const auto open = testkit::run_decision(plugin(), p, s);
  ASSERT_TRUE(open.kick);
  ASSERT_EQ(open.kick->category, Cat::Clear);
  EXPECT_GE(std::abs(open.kick->first_kick_dir), 30.0);
  EXPECT_LE(std::abs(open.kick->first_kick_dir), 50.0 + 1e-9);
  // The open lane is away from their players: below, the side without number 8.
  EXPECT_LT(open.kick->first_kick_dir, 0.0);
  auto play_on = s;
  play_on.play_mode(PlayMode::PlayOn);
  const auto pressed = testkit::run_decision(plugin(), p, play_on);
  ASSERT_TRUE(pressed.kick);
  EXPECT_LT(std::abs(pressed.kick->first_kick_dir), 15.0);
  // play_on_open_clear: the pressed clearance takes the open lane too.
  const auto p2 = testkit::params_for(plugin(), "pressure_dist = 20\nplay_on_open_clear = true");
  const auto pressed_open = testkit::run_decision(plugin(), p2, play_on);
  ASSERT_TRUE(pressed_open.kick);
  ASSERT_EQ(pressed_open.kick->category, Cat::Clear);
  EXPECT_LE(pressed_open.kick->first_kick_dir, -30.0 + 1e-9);
  EXPECT_GE(pressed_open.kick->first_kick_dir, -50.0 - 1e-9);
}

}  // namespace

#include <gtest/gtest.h>

#include <cmath>
#include <variant>

#include <fullback/testkit/run_decision.h>

FULLBACK_DECLARE_PLUGIN(move, starter_positioning);

namespace {

using namespace fullback;
using testkit::Scenario;

const PluginDescriptor& plugin() { return fullback_plugin_descriptor_move_starter_positioning(); }

TEST(StarterPositioning, NearestToBallChasesIt) {
  // Self (7) at (0,0) facing +x, ball 10 m ahead; teammate 8 is farther from the ball.
  const auto s = Scenario{}.self(7, {0, 0}, 0.0).ball({10, 0}).teammate(8, {-20, 10});
  const auto d = testkit::run_decision(plugin(), {}, s);
  const auto* dash = std::get_if<Dash>(&d.commands.body);
  ASSERT_NE(dash, nullptr) << "facing the ball: should dash towards it";
  EXPECT_GT(dash->power, 50.0);
}

TEST(StarterPositioning, NearestToBallTurnsFirstWhenFacingAway) {
  const auto s = Scenario{}.self(7, {0, 0}, 180.0).ball({10, 0});
  const auto d = testkit::run_decision(plugin(), {}, s);
  const auto* turn = std::get_if<Turn>(&d.commands.body);
  ASSERT_NE(turn, nullptr);
  EXPECT_NEAR(std::fabs(turn->moment), 180.0, 1.0);
}

TEST(StarterPositioning, OthersGoToTheirHomeShiftedWithTheBall) {
  // Player 2's home from params is (-30, -10); ball at (20, 0) shifts it by 0.5 * 20 in x.
  const auto params = testkit::params_for(plugin(), R"(
home_x = [-50, -30, -30, -30, -30, -15, -15, -15, -5, -5, -5]
home_y = [0, -10, -3, 3, 10, -10, 0, 10, -15, 0, 15]
ball_follow_x = 0.5
ball_follow_y = 0.0
)");
  // Self is at (-20, -10) facing +x (target (-20,-10) reached): it only turns to the ball.
  const auto at_home = Scenario{}.self(2, {-20, -10}, 0.0).ball({20, 0}).teammate(9, {15, 0});
  auto d = testkit::run_decision(plugin(), params, at_home);
  ASSERT_TRUE(std::holds_alternative<Turn>(d.commands.body));
  // From (-40, -10) facing +x it dashes towards (-20, -10).
  const auto behind = Scenario{}.self(2, {-40, -10}, 0.0).ball({20, 0}).teammate(9, {15, 0});
  d = testkit::run_decision(plugin(), params, behind);
  ASSERT_TRUE(std::holds_alternative<Dash>(d.commands.body));
}

TEST(StarterPositioning, MovesHomeBeforeKickOff) {
  const auto s = Scenario{}.self(10, {0, 0}).ball({0, 0}).play_mode(PlayMode::BeforeKickOff);
  const auto d = testkit::run_decision(plugin(), {}, s);
  const auto* mv = std::get_if<Move>(&d.commands.body);
  ASSERT_NE(mv, nullptr);
  EXPECT_DOUBLE_EQ(mv->x, -8.0);  // default 4-3-3 home of number 10
  EXPECT_DOUBLE_EQ(mv->y, 0.0);
}

TEST(StarterPositioning, RejectsHomeListsOfTheWrongLength) {
  const auto params = testkit::params_for(plugin(), "home_x = [1, 2]\nhome_y = [1, 2]\n", "back.toml");
  const testkit::TestContext ctx;
  try {
    testkit::create_plugin(plugin(), params, ctx);
    FAIL() << "expected ParamError";
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("need 11 values"), std::string::npos) << e.what();
  }
}

TEST(StarterPositioning, UnknownKeyNamesFileLineAndKnownKeys) {
  const auto params = testkit::params_for(plugin(), "chase = true\n  dash_powr = 80\n", "config/roles/back.toml");
  const testkit::TestContext ctx;
  try {
    testkit::create_plugin(plugin(), params, ctx);
    FAIL() << "expected ParamError";
  } catch (const ParamError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("config/roles/back.toml:2:3: unknown key 'dash_powr' for move plugin 'starter_positioning' (known: home_x", 0), 0u) << msg;
  }
}

}  // namespace

namespace {

// The taker of our restart must not touch the ball again (after a dash) before another player
// has: it lets the ball go, and the nearest other teammate chases it instead.
TEST(StarterPositioning, RestartTakerDoesNotChaseItsOwnKick) {
  const testkit::TestContext ctx;
  auto taker = testkit::create_plugin(plugin(), {}, ctx);
  // Our free kick: self (7) walks to the ball, it is the nearest.
  auto s = Scenario{}.self(7, {-0.8, 0}, 0.0).ball({0, 0}).teammate(8, {10, 10}).play_mode(PlayMode::FreeKick_l);
  auto d = testkit::decide_once(*taker, s);
  ASSERT_TRUE(std::holds_alternative<Dash>(d.commands.body) || std::holds_alternative<Turn>(d.commands.body));
  // It kicked (play on now); the ball rolls slowly, 2 m ahead: still the nearest, but no chase.
  s.play_mode(PlayMode::PlayOn).time(3).ball({2, 0}, {0.3, 0});
  d = testkit::decide_once(*taker, s);
  const auto* dash = std::get_if<Dash>(&d.commands.body);
  EXPECT_FALSE(dash && std::fabs(dash->dir) < 30.0 && dash->power > 0) << "runs at its own restart kick";
  // A fresh player in the same play on (no restart seen) chases as usual: the memory did it.
  const auto fresh = testkit::run_decision(plugin(), {}, s);
  EXPECT_TRUE(std::holds_alternative<Dash>(fresh.commands.body));
  // Once an opponent has been at the ball, the taker may play it again.
  s.time(4).opponent(9, {2.8, 0.3});
  d = testkit::decide_once(*taker, s);
  ASSERT_TRUE(std::holds_alternative<Dash>(d.commands.body));
}

TEST(StarterPositioning, TeammateOfTheTakerChasesInstead) {
  const testkit::TestContext ctx;
  auto mate = testkit::create_plugin(plugin(), {}, ctx);
  // Our kick-in taken by 7; self (8) is second nearest to the ball.
  const auto s = Scenario{}.self(8, {5, 0}, 180.0).ball({0, 0}).teammate(7, {-0.8, 0}).play_mode(PlayMode::KickIn_l);
  testkit::decide_once(*mate, s);
  // 7 kicked: play on, the ball rolls towards self; 7 is still the nearest to it.
  const auto s2 = Scenario{}.self(8, {5, 0}, 180.0).ball({2, 0}, {0.3, 0}).teammate(7, {-0.7, 0}).time(3);
  const auto d = testkit::decide_once(*mate, s2);
  ASSERT_TRUE(std::holds_alternative<Dash>(d.commands.body)) << "facing the ball (180 deg): dashes at it";
  // Without the restart memory, 7 is nearest and self would go home (turn round first, away from the ball).
  const auto fresh = testkit::run_decision(plugin(), {}, s2);
  EXPECT_FALSE(std::holds_alternative<Dash>(fresh.commands.body) && std::fabs(std::get<Dash>(fresh.commands.body).dir) < 30.0);
}

}  // namespace

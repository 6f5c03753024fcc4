#include <fullback/sdk/skills/actions_bridge.h>
#include <fullback/sdk/skills/smart_kick.h>

#include <gtest/gtest.h>

#include <utility>

#include "scene.h"

namespace fullback::skills {
namespace {

TEST(ActionsBridge, ForwardsASkillsBodyCommandOnce) {
  test::Scene s;
  s.self({0, 0}, 0.0).ball({0.5, 0.0});
  const WorldView view(s.ws);
  CommandSet out;
  Actions act(out, view);
  CommandSet tmp;
  ASSERT_TRUE(smart_kick(view.state(), Vec2{20, 0}, 2.0, tmp).ok);
  EXPECT_TRUE(forward_body(tmp, act));
  ASSERT_TRUE(std::holds_alternative<Kick>(out.body));
  EXPECT_DOUBLE_EQ(std::get<Kick>(out.body).power, std::get<Kick>(tmp.body).power);
  EXPECT_DOUBLE_EQ(std::get<Kick>(out.body).dir, std::get<Kick>(tmp.body).dir);
  // The first body command of a cycle wins.
  CommandSet dash;
  dash.body = Dash{50.0, 90.0};
  EXPECT_FALSE(forward_body(dash, act));
  EXPECT_TRUE(std::holds_alternative<Kick>(out.body));
}

TEST(ActionsBridge, MapsEveryBodyCommand) {
  test::Scene s;
  const WorldView view(s.ws);
  auto forwarded = [&](BodyCommand b) {
    CommandSet out, in;
    Actions act(out, view);
    in.body = b;
    const bool ok = forward_body(in, act);
    return std::pair{ok, out.body};
  };
  EXPECT_EQ(std::get<Dash>(forwarded(Dash{60.0, -45.0}).second).dir, -45.0);
  EXPECT_EQ(std::get<Turn>(forwarded(Turn{33.0}).second).moment, 33.0);
  EXPECT_EQ(std::get<Tackle>(forwarded(Tackle{10.0, true}).second).foul, std::optional<bool>(true));
  EXPECT_EQ(std::get<Catch>(forwarded(Catch{-20.0}).second).dir, -20.0);
  EXPECT_EQ(std::get<Move>(forwarded(Move{-10.0, 4.0}).second).y, 4.0);
  EXPECT_FALSE(forwarded(BipedalDash{}).first);
  EXPECT_FALSE(forwarded(std::monostate{}).first);
}

}  // namespace
}  // namespace fullback::skills

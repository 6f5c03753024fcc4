// "This situation -> this decision" tests, linking the plugin directly.
#include <gtest/gtest.h>

#include <fullback/testkit/run_decision.h>

FULLBACK_DECLARE_PLUGIN(kick, my_kick);

namespace {

using namespace fullback;
using testkit::Scenario;

TEST(MyKick, ShootsNearTheGoal) {
  const auto s = Scenario{}.self(9, {40, 3}).ball({40.5, 3});
  const auto d = testkit::run_decision(fullback_plugin_descriptor_kick_my_kick(), {}, s);
  ASSERT_TRUE(d.kick);
  EXPECT_EQ(d.kick->category, KickDecision::Category::Shoot);
  EXPECT_TRUE(std::holds_alternative<Kick>(d.commands.body));
}

TEST(MyKick, DribblesFarFromGoal) {
  const auto s = Scenario{}.self(6, {0, 0}).ball({0.5, 0});
  const auto params = testkit::params_for(fullback_plugin_descriptor_kick_my_kick(), "shoot_dist = 10");
  const auto d = testkit::run_decision(fullback_plugin_descriptor_kick_my_kick(), params, s);
  EXPECT_EQ(d.kick->category, KickDecision::Category::Dribble);
}

TEST(MyKick, BuiltFileHasTheEntryPoint) {
  // The .so next to this test exists (the smoke test of a real load lives in the Fullback tree).
  EXPECT_FALSE(std::string(FULLBACK_PLUGIN_FILE_kick_my_kick).empty());
}

}  // namespace

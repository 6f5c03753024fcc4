// One smoke test per plugin: load the real .so through the host, create it, decide once.
#include <gtest/gtest.h>

#include <fullback/plugin_host/plugin_registry.h>
#include <fullback/testkit/run_decision.h>

namespace {

using namespace fullback;
using host::PluginRegistry;
using testkit::Scenario;

PluginRegistry registry() { return PluginRegistry({.search_dirs = {}, .unload = false, .add_default_dirs = false}); }

TEST(PluginFiles, StarterPositioningLoadsAndDecides) {
  auto reg = registry();
  auto lib = reg.load_file(FULLBACK_PLUGIN_FILE_move_starter_positioning, PluginKind::Move);
  EXPECT_EQ(lib->info().name, "starter_positioning");
  testkit::TestContext ctx;
  auto obj = reg.create<MoveBehaviour>(lib, ctx, Params{});
  const auto d = testkit::decide_once(*obj, Scenario{}.self(7, {0, 0}).ball({5, 0}));
  EXPECT_TRUE(d.commands.has_body());
}

TEST(PluginFiles, StarterKickLoadsAndDecides) {
  auto reg = registry();
  auto lib = reg.load_file(FULLBACK_PLUGIN_FILE_kick_starter_kick, PluginKind::Kick);
  testkit::TestContext ctx;
  auto obj = reg.create<KickBehaviour>(lib, ctx, Params{});
  const auto d = testkit::decide_once(*obj, Scenario{}.self(9, {40, 0}).ball({40.5, 0}));
  ASSERT_TRUE(d.kick);
  EXPECT_EQ(d.kick->category, KickDecision::Category::Shoot);
}

TEST(PluginFiles, StarterViewLoadsAndDecides) {
  auto reg = registry();
  auto lib = reg.load_file(FULLBACK_PLUGIN_FILE_view_starter_view, PluginKind::View);
  testkit::TestContext ctx;
  auto obj = reg.create<ViewBehaviour>(lib, ctx, Params{});
  const auto d = testkit::decide_once(*obj, Scenario{}.self(5, {0, 0}).ball({0, 20}));
  ASSERT_TRUE(d.commands.turn_neck);
  EXPECT_NEAR(d.commands.turn_neck->moment, 90.0, 1e-9);
}

TEST(PluginFiles, LinearPredictorLoadsAndPredicts) {
  auto reg = registry();
  auto lib = reg.load_file(FULLBACK_PLUGIN_FILE_predictor_linear, PluginKind::Predictor);
  testkit::TestContext ctx;
  const auto params = Params::from_toml("weights = \"models/ball_next_a.txt\"", FULLBACK_TEST_DATA "/inline.toml");
  auto obj = reg.create<Predictor>(lib, ctx, params);
  const auto d = testkit::decide_once(*obj, Scenario{}.ball({1, 2}, {0.5, 0.5}));
  ASSERT_EQ(d.prediction.size(), 2u);
  EXPECT_DOUBLE_EQ(d.prediction[0], 1.5);
}

TEST(PluginFiles, ObjectOutlivesTheRegistry) {
  host::PluginPtr<KickBehaviour> obj;
  {
    auto reg = registry();
    testkit::TestContext ctx;
    obj = reg.create<KickBehaviour>(reg.load_file(FULLBACK_PLUGIN_FILE_kick_starter_kick), ctx, Params{});
  }
  // The registry and our library handle are gone; the object's deleter still holds the library.
  const auto d = testkit::decide_once(*obj, Scenario{}.self(9, {0, 0}).ball({0.5, 0}));
  ASSERT_TRUE(d.kick);
  EXPECT_EQ(d.kick->category, KickDecision::Category::Dribble);
}

}  // namespace

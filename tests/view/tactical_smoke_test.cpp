// Loads the real fullback-view-tactical.so through the host, creates it, decides once.
#include <gtest/gtest.h>

#include <fullback/plugin_host/plugin_registry.h>
#include <fullback/testkit/run_decision.h>

namespace {

using namespace fullback;

TEST(TacticalSmoke, LoadsAndDecides) {
  host::PluginRegistry reg({.search_dirs = {}, .unload = false, .add_default_dirs = false});
  auto lib = reg.load_file(FULLBACK_PLUGIN_FILE_view_tactical, PluginKind::View);
  EXPECT_EQ(lib->info().name, "tactical");
  testkit::TestContext ctx;
  auto obj = reg.create<ViewBehaviour>(lib, ctx, Params{});
  const auto d = testkit::decide_once(*obj, testkit::Scenario{}.self(5, {0, 0}).ball({0, 5}));
  ASSERT_TRUE(d.view);
  EXPECT_EQ(d.view->width, ViewWidth::Narrow);
  EXPECT_TRUE(d.commands.turn_neck);
}

}  // namespace

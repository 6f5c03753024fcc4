// Loads the real fullback-move-formation.so through the host, creates it, decides once.
#include <gtest/gtest.h>

#include <fullback/plugin_host/plugin_registry.h>
#include <fullback/testkit/run_decision.h>

namespace {

using namespace fullback;

TEST(FormationSmoke, LoadsAndDecides) {
  host::PluginRegistry reg({.search_dirs = {}, .unload = false, .add_default_dirs = false});
  auto lib = reg.load_file(FULLBACK_PLUGIN_FILE_move_formation, PluginKind::Move);
  EXPECT_EQ(lib->info().name, "formation");
  testkit::TestContext ctx("back", 3);
  const auto params = Params::from_toml("formation = \"default-433.toml\"", FULLBACK_FORMATIONS_DIR "/role.toml");
  auto obj = reg.create<MoveBehaviour>(lib, ctx, params);
  const auto d = testkit::decide_once(*obj, testkit::Scenario{}.self(3, {0, 0}).ball({30, 0}).teammate(9, {29, 0}));
  EXPECT_TRUE(d.commands.has_body());
}

}  // namespace

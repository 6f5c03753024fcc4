// The real fullback-kick-chain.so through the plugin host: loads, creates, decides.
#include <gtest/gtest.h>

#include <fullback/plugin_host/plugin_registry.h>
#include <fullback/testkit/run_decision.h>

namespace {

using namespace fullback;

TEST(ChainPluginFile, LoadsThroughTheHostAndShoots) {
  host::PluginRegistry reg({.search_dirs = {}, .unload = false, .add_default_dirs = false});
  auto lib = reg.load_file(FULLBACK_PLUGIN_FILE_kick_chain, PluginKind::Kick);
  EXPECT_EQ(lib->info().name, "chain");
  testkit::TestContext ctx;
  auto obj = reg.create<KickBehaviour>(lib, ctx, Params{});
  const auto s = testkit::Scenario{}.self(9, {42, 0}, 0.0).ball({42.6, 0}).opponent(1, {51.5, 3}, true);
  const auto d = testkit::decide_once(*obj, s);
  ASSERT_TRUE(d.kick);
  EXPECT_EQ(d.kick->category, KickDecision::Category::Shoot) << d.kick->label();
  EXPECT_TRUE(d.commands.has_body());
}

}  // namespace

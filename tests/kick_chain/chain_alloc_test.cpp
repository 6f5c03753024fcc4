// Zero allocations per decision once warm: a counting global operator new
// (fullback_test_counting_new) around decide().
#include <gtest/gtest.h>

#include <random>

#include <fullback/test/counting_new.h>

#include "chain_test_util.h"

namespace {

using namespace fullback;

TEST(ChainAllocations, WarmDecisionsAllocateNothing) {
  const testkit::TestContext ctx;
  auto plugin = testkit::create_plugin(chain_test::plugin(), {}, ctx);
  auto* kick = dynamic_cast<KickBehaviour*>(plugin.get());
  ASSERT_NE(kick, nullptr);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(-45, 45), uy(-30, 30);
  std::vector<testkit::Scenario> scenes;
  for (int k = 0; k < 20; ++k) {
    const Vec2 self{ux(rng), uy(rng)};
    testkit::Scenario s = testkit::Scenario{}.self(7, self, 0.0).ball(self + Vec2{0.6, 0});
    for (int i = 0; i < 10; ++i) s.teammate(i < 6 ? i + 1 : i + 2, {ux(rng), uy(rng)});
    for (int i = 0; i < 11; ++i) s.opponent(i + 1, {ux(rng), uy(rng)}, i == 0);
    scenes.push_back(s);
  }
  scenes.push_back(testkit::Scenario{}.self(9, {42, 0}, 0.0).ball({42.6, 0}).opponent(1, {51.5, 3}, true));
  int decided = 0;
  for (int round = 0; round < 2; ++round) {
    for (const auto& s : scenes) {
      const WorldView view = s.view();
      CommandSet cmds;
      Actions act(cmds, view);
      const long before = fullback::test::new_calls();
      const KickDecision d = kick->decide(view, act);
      const long after = fullback::test::new_calls();
      if (round == 1) {
        EXPECT_EQ(after - before, 0) << d.label();
        ++decided;
      }
    }
  }
  EXPECT_EQ(decided, static_cast<int>(scenes.size()));
}

}  // namespace

// Zero allocations per decision once warm: a counting global operator new around decide().
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "chain_test_util.h"

namespace {
std::atomic<long> g_allocs{0};  // test-only instrumentation
}

// GCC 12 pairs the inlined sized delete with gtest's allocation and warns; both sides are ours.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t n) {
  g_allocs.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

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
      const long before = g_allocs.load();
      const KickDecision d = kick->decide(view, act);
      const long after = g_allocs.load();
      if (round == 1) {
        EXPECT_EQ(after - before, 0) << d.label();
        ++decided;
      }
    }
  }
  EXPECT_EQ(decided, static_cast<int>(scenes.size()));
}

}  // namespace

// Skills allocate nothing per call: this binary counts global operator new calls and runs every
// skill around a scene with opponents.
#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>

#include <fullback/sdk/skills/skills.h>

#include <gtest/gtest.h>

#include "scene.h"

namespace {
std::atomic<long> g_news{0};  // test instrumentation only
}

// GCC 12 pairs the inlined sized delete with gtest's allocation and warns; both sides are ours.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t n) {
  g_news.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  g_news.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace fullback::skills {
namespace {

TEST(SkillsAllocations, NoneOnAnyCall) {
  auto scene = std::make_unique<test::Scene>();  // allocated before counting starts
  test::Scene& s = *scene;
  s.self({0, 0}, 20.0, {0.2, 0.1}).ball({0.6, 0.2}, {0.3, -0.2});
  s.opponent({2.0, 1.0}, 180.0);
  s.opponent({-6.0, 3.0}, 0.0, {0.3, 0.0});
  s.teammate({8.0, -4.0}, 90.0);
  s.ws.self.goalie = true;
  auto table = std::make_unique<InterceptTable>();
  const long before = g_news.load();
  for (int i = 0; i < 3; ++i) {
    CommandSet cmd;
    turn_to_point(s.ws, Vec2{10, 10}, cmd);
    go_to_point(s.ws, Vec2{-10, 5}, cmd);
    smart_kick(s.ws, Vec2{-30, 0}, 2.5, cmd);
    hold_ball(s.ws, cmd);
    dribble(s.ws, Vec2{30, 0}, cmd);
    tackle(s.ws, Vec2{30, 0}, TackleOptions{}, cmd);
    goalie_catch(s.ws, cmd);
    intercept(s.ws, cmd);
    table->update(s.ws);
    s.ball({6.0, -3.0}, {-1.0, 0.8});  // the not-kickable paths on the next rounds
    dribble(s.ws, Vec2{30, 0}, cmd);
    intercept(s.ws, cmd);
    table->update(s.ws);
    s.ball({0.6, 0.2}, {0.3, -0.2});
  }
  EXPECT_EQ(g_news.load() - before, 0);
  EXPECT_GE(table->self_steps(), 0);
}

}  // namespace
}  // namespace fullback::skills

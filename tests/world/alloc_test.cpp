// Once warm, a world-model cycle (sense_body + see + hear + prepare_decision) allocates
// nothing: the global operator new is replaced here to count allocations.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include <fullback/wm_accuracy/transcript.h>
#include <fullback/world/fullstate_world_model.h>
#include <fullback/world/world_model.h>

namespace {
std::atomic<long> g_allocations{0};
}

// GCC 12 pairs the inlined sized delete with gtest's allocation and warns; both sides are ours.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace fullback {
namespace {

TEST(WorldAllocations, NoneOnceWarm) {
  std::string error;
  auto t = wm_accuracy::load_transcript(FULLBACK_WORLD_TEST_DATA "/synch_fullstate_l10_t0-399.txt", error);
  ASSERT_TRUE(t) << error;
  world::WorldModel wm(t->params);
  world::FullstateWorldModel fwm(t->params);
  wm.set_identity(t->side, t->unum, t->goalie, t->team_name);
  fwm.set_identity(t->side, t->unum, t->goalie, t->team_name);
  long during = 0;
  for (std::size_t i = 0; i < t->cycles.size(); ++i) {
    const auto& c = t->cycles[i];
    const long before = g_allocations.load();
    for (const auto& m : c.type_changes) wm.update_change_player_type(m);
    wm.update_sense_body(c.sense_body, c.last_sent);
    if (c.has_see) wm.update_see(c.see);
    if (c.has_fullstate) fwm.update_fullstate(c.fullstate);
    for (const auto& h : c.hears) {
      wm.update_hear(h);
      fwm.update_hear(h);
    }
    wm.prepare_decision();
    fwm.prepare_decision();
    if (i >= 20) during += g_allocations.load() - before;
  }
  EXPECT_EQ(during, 0);
  EXPECT_TRUE(wm.state().valid);
}

}  // namespace
}  // namespace fullback

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

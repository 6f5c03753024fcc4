// Hot paths allocate nothing once warm: the command parser and the sensor writers.
// Own executable: it replaces the global operator new to count allocations.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include <fullback/sim/server/command_parser.h>
#include <fullback/sim/server/coach_view.h>
#include <fullback/sim/server/sensors.h>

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
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace fullback::sim::server {
namespace {

TEST(Allocations, ParserAndSensorsAllocateNothingWhenWarm) {
  GameParams gp;
  gp.type_count = 18;
  MatchState st;
  st.time = 10;
  st.ball.pos = {5, 3};
  st.ball.vel = {1, 0.5};
  for (int i = 0; i < kPlayerSlots; ++i) {
    Player& p = st.players[i];
    p.enabled = true;
    p.side = i < kTeamSize ? Side::Left : Side::Right;
    p.unum = i % kTeamSize + 1;
    p.pos = {-45.0 + 4.2 * i, -30.0 + 2.9 * i};
    p.vel = {0.1, -0.05};
    p.body = 13.0 * i;
    p.arm_timer = i % 2 ? 3 : 20;
    p.arm_target = {0, 0};
  }
  std::mt19937 rng(1);
  TextBuffer out;
  ParsedDatagram parsed;
  const std::string_view datagram = "(dash 100 30)(turn_neck -20)(say \"hello\")(attentionto our 3)(done)";
  auto run = [&] {
    for (int i = 0; i < kPlayerSlots; ++i) {
      out.clear();
      write_sense_body(out, st, gp, i, SensorExtras{});
      out.clear();
      write_fullstate(out, st, gp, i);
      out.clear();
      write_see(out, st, gp, i, SensorExtras{}, TeamNames{"TeamA", "TeamB"}, rng);
    }
    out.clear();
    write_global_view(out, "see_global", st, gp, TeamNames{"TeamA", "TeamB"}, false);
    parse_player_datagram(datagram, CommandParserOptions{}, parsed);
  };
  run();  // warm up: the buffer grows to the largest message
  const long before = g_allocations.load();
  for (int k = 0; k < 10; ++k) run();
  EXPECT_EQ(g_allocations.load() - before, 0);
  // The counter does count: a fresh buffer allocates.
  TextBuffer fresh;
  EXPECT_GT(g_allocations.load() - before, 0);
  EXPECT_EQ(parsed.count, 5u);
}

}  // namespace
}  // namespace fullback::sim::server

// Hot paths allocate nothing once warm: the command parser and the sensor writers.
// Own executable: it links the counting global operator new (fullback_test_counting_new).
#include <gtest/gtest.h>

#include <fullback/sim/server/command_parser.h>
#include <fullback/sim/server/coach_view.h>
#include <fullback/sim/server/sensors.h>
#include <fullback/test/counting_new.h>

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
  const long before = fullback::test::new_calls();
  for (int k = 0; k < 10; ++k) run();
  EXPECT_EQ(fullback::test::new_calls() - before, 0);
  // The counter does count: a fresh buffer allocates.
  TextBuffer fresh;
  EXPECT_GT(fullback::test::new_calls() - before, 0);
  EXPECT_EQ(parsed.count, 5u);
}

}  // namespace
}  // namespace fullback::sim::server

// Cost of the per-cycle messages the server builds for every player.
#include <benchmark/benchmark.h>

#include <random>

#include <fullback/sim/server/command_parser.h>
#include <fullback/sim/server/sensors.h>

namespace {

using namespace fullback;
using namespace fullback::sim;
using namespace fullback::sim::server;

MatchState busy() {
  MatchState st;
  st.time = 100;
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
  }
  return st;
}

void BM_See(benchmark::State& s) {
  GameParams gp;
  gp.type_count = 18;
  const MatchState st = busy();
  std::mt19937 rng(1);
  TextBuffer out;
  int i = 0;
  for (auto _ : s) {
    out.clear();
    write_see(out, st, gp, i++ % kPlayerSlots, SensorExtras{}, TeamNames{"TeamA", "TeamB"}, rng);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_See);

void BM_SenseBody(benchmark::State& s) {
  GameParams gp;
  const MatchState st = busy();
  TextBuffer out;
  for (auto _ : s) {
    out.clear();
    write_sense_body(out, st, gp, 3, SensorExtras{});
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_SenseBody);

void BM_Fullstate(benchmark::State& s) {
  GameParams gp;
  const MatchState st = busy();
  TextBuffer out;
  for (auto _ : s) {
    out.clear();
    write_fullstate(out, st, gp, 3);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_Fullstate);

void BM_ParseCommands(benchmark::State& s) {
  const std::string_view d = "(dash 100 30)(turn_neck -20)(change_view wide)(attentionto our 3)(done)(say \"RP).Xx<.NR\")";
  ParsedDatagram out;
  for (auto _ : s) {
    parse_player_datagram(d, CommandParserOptions{}, out);
    benchmark::DoNotOptimize(out.count);
  }
}
BENCHMARK(BM_ParseCommands);

}  // namespace

BENCHMARK_MAIN();

// What --belief-log costs a player each cycle: formatting one record of a full world model
// (22 players) into the recorder's buffer, with its share of the writes to disk.
#include <benchmark/benchmark.h>

#include <filesystem>

#include <fullback/world/belief_recorder.h>

namespace {

using namespace fullback;

WorldState full_world() {
  WorldState w;
  w.self.side = Side::Right;
  w.self.pos = {-12.34, 5.67};
  w.ball.pos = {3.21, -7.65};
  w.ball.pos_count = 1;
  w.player_count = kMaxPlayers;
  for (int i = 0; i < kMaxPlayers; ++i) {
    PlayerInfo& p = w.players[static_cast<std::size_t>(i)];
    p.side = i < 11 ? Side::Left : Side::Right;
    p.unum = i % 11 + 1;
    p.pos = {-50.0 + 4.5 * i, 30.0 - 2.5 * i};
    p.pos_count = i % 7;
  }
  return w;
}

void BM_BeliefRecord(benchmark::State& state) {
  const auto path = std::filesystem::temp_directory_path() / "belief_bench.belief";
  world::BeliefRecorder rec;
  if (!rec.open(path.string(), Side::Right, 7, "Bench").empty()) {
    state.SkipWithError("cannot write the belief file");
    return;
  }
  WorldState w = full_world();
  for (auto _ : state) {
    ++w.time;
    rec.record(w, 0);
  }
  rec.close();
  state.counters["bytes_per_record"] =
      static_cast<double>(std::filesystem::file_size(path)) / static_cast<double>(std::max<long>(1, rec.records()));
  std::filesystem::remove(path);
}
BENCHMARK(BM_BeliefRecord);

}  // namespace

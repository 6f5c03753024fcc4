// Game-log reading speed: the trimmed rcssserver 19 piece's shows repeated to a full match's
// size (about 3000 shows, ~13 MB), parsed and shot-counted from memory and from a file.
#include <fullback/match/shot_counter.h>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

std::string full_match_text() {
  std::ifstream in(FULLBACK_TEST_DATA_DIR "/match/rcssserver_shot.rcg", std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string piece = ss.str();
  const std::size_t first_show = piece.find("(show ");
  if (first_show == std::string::npos) return {};
  std::string text = piece;
  while (text.size() < 13'000'000) text += piece.substr(first_show);
  return text;
}

void BM_CountShotsText(benchmark::State& state) {
  const std::string text = full_match_text();
  if (text.empty()) {
    state.SkipWithError("test data missing");
    return;
  }
  long shows = 0;
  for (auto _ : state) {
    const auto r = fullback::match::count_shots_text(text);
    shows = r.read.stats.shows;
    benchmark::DoNotOptimize(r.shots.kicks);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(text.size()));
  state.counters["shows"] = static_cast<double>(shows);
}
BENCHMARK(BM_CountShotsText)->Unit(benchmark::kMillisecond);

void BM_CountShotsFile(benchmark::State& state) {
  const std::string text = full_match_text();
  const auto path = std::filesystem::temp_directory_path() / "fullback_bench_rcg.rcg";
  std::ofstream(path, std::ios::binary) << text;
  for (auto _ : state) {
    const auto r = fullback::match::count_shots(path.string());
    benchmark::DoNotOptimize(r.shots.kicks);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(text.size()));
  std::filesystem::remove(path);
}
BENCHMARK(BM_CountShotsFile)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

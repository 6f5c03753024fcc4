// Cost of a dataset row inside the player's cycle: feature extraction over a full scene (22
// players), sorting, normalisation, and the writer's whole on_kick (extraction on WM and FWM,
// labels, batched .npy writes amortised). Target: <= 20 us a row.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>
#include <random>
#include <vector>

#include <fullback/dataset/dataset_writer.h>
#include <fullback/sdk/features/extractor.h>
#include <fullback/sdk/features/schema.h>
#include <fullback/sdk/features/sorting.h>
#include <fullback/testkit/scenario.h>

namespace {

using namespace fullback;
using namespace fullback::features;

std::vector<testkit::Scenario> scenes() {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> ux(-50, 50), uy(-33, 33);
  std::vector<testkit::Scenario> out;
  for (int k = 0; k < 16; ++k) {
    const Vec2 self{ux(rng), uy(rng)};
    testkit::Scenario s = testkit::Scenario{}.self(7, self, 0.0).ball(self + Vec2{0.6, 0});
    for (int i = 1; i <= 11; ++i) {
      if (i != 7) s.teammate(i, {ux(rng), uy(rng)});
      s.opponent(i, {ux(rng), uy(rng)}, i == 1);
    }
    out.push_back(s);
  }
  return out;
}

void BM_ExtractFeatures(benchmark::State& st) {
  const auto sc = scenes();
  std::vector<float> f(kFeatureCount);
  std::size_t i = 0;
  for (auto _ : st) {
    extract_features(sc[i++ % sc.size()].view(), f);
    benchmark::DoNotOptimize(f.data());
  }
}
BENCHMARK(BM_ExtractFeatures);

void BM_SortAndNormalise(benchmark::State& st) {
  const auto sc = scenes();
  std::vector<float> f(kFeatureCount), g(kFeatureCount);
  extract_features(sc[0].view(), f);
  (void)dataset_schema();
  for (auto _ : st) {
    apply_sorting(f, Sorting::UnumFk, g);
    normalise_features(g);
    benchmark::DoNotOptimize(g.data());
  }
}
BENCHMARK(BM_SortAndNormalise);

// The writer's whole row with truth on: WM and FWM extraction, meta, labels, and the batched
// write (64 rows a flush) into a temporary directory.
void BM_WriterRow(benchmark::State& st) {
  const auto sc = scenes();
  std::vector<testkit::Scenario> truth = sc;
  for (auto& t : truth) t.source(WorldSource::Fullstate);
  const auto dir = std::filesystem::temp_directory_path() / ("fullback_features_bench_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  {
    dataset::WriterOptions o;
    o.dir = dir;
    o.truth = true;
    o.flush_rows = 64;
    o.team = "Bench";
    dataset::DatasetWriter w(o, nullptr);
    KickDecision d;
    d.category = KickCategory::Pass;
    d.target_unum = 9;
    std::size_t i = 0;
    for (auto _ : st) {
      const std::size_t k = i++ % sc.size();
      const agent::DecisionInput in{sc[k].state(), &truth[k].state(), 50.0};
      w.on_kick(in, truth[k].state(), d);
    }
  }
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_WriterRow);

}  // namespace

BENCHMARK_MAIN();

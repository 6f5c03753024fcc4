// Extraction, labels and sorting allocate nothing once warm (they run inside the player's cycle).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <random>
#include <vector>

#include <fullback/dataset/dataset_writer.h>
#include <fullback/sdk/features/extractor.h>
#include <fullback/sdk/features/schema.h>
#include <fullback/sdk/features/sorting.h>
#include <fullback/test/counting_new.h>
#include <fullback/testkit/scenario.h>

namespace {

using namespace fullback;
using namespace fullback::features;

TEST(FeatureAllocations, WarmExtractionAllocatesNothing) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(-50, 50), uy(-33, 33);
  std::vector<testkit::Scenario> scenes;
  for (int k = 0; k < 10; ++k) {
    const Vec2 self{ux(rng), uy(rng)};
    testkit::Scenario s = testkit::Scenario{}.self(7, self, 0.0).ball(self + Vec2{0.6, 0});
    for (int i = 0; i < 10; ++i) s.teammate(i < 6 ? i + 1 : i + 2, {ux(rng), uy(rng)});
    for (int i = 0; i < 11; ++i) s.opponent(i + 1, {ux(rng), uy(rng)}, i == 0);
    s.unknown_player({ux(rng), uy(rng)});
    scenes.push_back(s);
  }
  (void)dataset_schema();  // built once, before the loop (normalise_features uses it)
  std::vector<float> f(kFeatureCount), g(kFeatureCount), l(kLabelCount);
  KickDecision d;
  d.category = KickCategory::Pass;
  for (const auto& s : scenes) {
    const WorldView v = s.view();
    const long before = fullback::test::new_calls();
    extract_features(v, f);
    extract_labels(d, 7, l);
    apply_sorting(f, Sorting::AkgFk, g);
    (void)target_index(f, Sorting::Afc, 3);
    normalise_features(g);
    EXPECT_EQ(fullback::test::new_calls() - before, 0);
  }
}

}  // namespace

namespace {

using namespace fullback;
using namespace fullback::features;

// The writer's row (WM and FWM extraction, meta, labels) allocates nothing once its files are
// open; only a flush (every flush_rows rows) may (the meta file).
TEST(FeatureAllocations, WriterRowsBetweenFlushesAllocateNothing) {
  const auto dir = std::filesystem::temp_directory_path() / ("fullback_writer_alloc_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  testkit::Scenario s = testkit::Scenario{}.self(7, {10, 0}, 0.0).ball({10.6, 0}).teammate(9, {30, 5}).opponent(1, {50, 0}, true);
  testkit::Scenario truth = s;
  truth.source(WorldSource::Fullstate);
  {
    fullback::dataset::WriterOptions o;
    o.dir = dir;
    o.truth = true;
    o.flush_rows = 1000;
    o.team = "Alloc";
    fullback::dataset::DatasetWriter w(o, nullptr);
    KickDecision d;
    d.category = KickCategory::Hold;
    const agent::DecisionInput in{s.state(), &truth.state(), 50.0};
    w.on_kick(in, truth.state(), d);  // opens the files
    for (int i = 0; i < 100; ++i) {
      const long before = fullback::test::new_calls();
      w.on_kick(in, truth.state(), d);
      EXPECT_EQ(fullback::test::new_calls() - before, 0) << "row " << i;
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace

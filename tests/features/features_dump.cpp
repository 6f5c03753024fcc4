// features_dump DIR N SEED: random scenes for the C++/Python agreement tests
// (train/fullback_data/tests/test_cpp_agreement.py):
//   DIR/scenes.npy    (N, features)           extract_features of each scene
//   DIR/orders.npy    (N, 10 * 2 * 11)        sort_team per sorting (x .. akg_fk), ours then theirs
//   DIR/targets.npy   (N, 1 + 10)             a target unum, then target_index per sorting
//   DIR/ds/           a dataset written by DatasetWriter from the first 300 scenes (truth on,
//                     flush every 16 rows), with a torn row appended to one file
//   DIR/expected.npy  (300, row width)        the rows that dataset must hold, computed directly
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <vector>

#include <fullback/dataset/dataset_writer.h>
#include <fullback/dataset/npy_file.h>
#include <fullback/sdk/features/extractor.h>
#include <fullback/sdk/features/schema.h>
#include <fullback/sdk/features/sorting.h>
#include <fullback/testkit/scenario.h>

namespace {

using namespace fullback;
using namespace fullback::features;
namespace fs = std::filesystem;

// Scenes meant to stress the sort keys: positions on a coarse grid now and then (ties), players
// on the holder's spot or the field centre (zero vectors), unknown numbers, empty slots.
testkit::Scenario random_scene(std::mt19937& rng) {
  std::uniform_real_distribution<double> ux(-52, 52), uy(-34, 34), u01(0, 1);
  std::uniform_int_distribution<int> unum(1, 11), grid(-5, 5);
  auto pos = [&]() -> Vec2 {
    const double r = u01(rng);
    if (r < 0.2) return {grid(rng) * 10.0, grid(rng) * 6.0};
    if (r < 0.23) return {0.0, 0.0};
    return {ux(rng), uy(rng)};
  };
  const int me = unum(rng);
  const Vec2 self = pos();
  testkit::Scenario s = testkit::Scenario{}.time(static_cast<int>(u01(rng) * 6000)).self(me, self, ux(rng)).ball(self + Vec2{0.5, 0.2});
  if (u01(rng) < 0.5) s.side(Side::Right);
  for (int u = 1; u <= 11; ++u) {
    if (u != me && u01(rng) < 0.75) s.teammate(u01(rng) < 0.1 ? 0 : u, u01(rng) < 0.05 ? self : pos());
    if (u01(rng) < 0.75) s.opponent(u01(rng) < 0.15 ? 0 : u, pos(), u == 1);
  }
  if (u01(rng) < 0.3) s.unknown_player(pos());
  return s;
}

bool write_matrix(const fs::path& p, const std::vector<float>& data, int cols) {
  dataset::NpyWriter w;
  if (!w.create(p, cols) || !w.append(data)) {
    std::fprintf(stderr, "features_dump: %s\n", w.error().c_str());
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: features_dump DIR N SEED\n");
    return 2;
  }
  const fs::path dir = argv[1];
  const int n = std::atoi(argv[2]);
  std::mt19937 rng(static_cast<unsigned>(std::atoi(argv[3])));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::vector<float> scenes, orders, targets, expected;
  std::vector<float> f(kFeatureCount);
  std::array<int, kSlotsPerTeam> order{};
  std::uniform_int_distribution<int> target(0, 11);
  dataset::WriterOptions wo;
  wo.dir = dir / "ds";
  wo.truth = true;
  wo.flush_rows = 16;
  wo.match = 3;
  wo.team = "Dump";
  auto writer = std::make_unique<dataset::DatasetWriter>(wo, nullptr);
  const int dataset_rows = std::min(n, 300);
  for (int i = 0; i < n; ++i) {
    testkit::Scenario s = random_scene(rng);
    s.raw_state().their_team_name.assign("DumpOpp");
    const WorldState& ws = s.state();
    const ExtractInfo info = extract_features(s.view(), f);
    scenes.insert(scenes.end(), f.begin(), f.end());
    for (int k = 0; k < kSortingCount; ++k)
      for (Team t : {Team::Ours, Team::Theirs}) {
        sort_team(f, t, static_cast<Sorting>(k), order);
        for (int slot : order) orders.push_back(static_cast<float>(slot));
      }
    const int tu = target(rng);
    targets.push_back(static_cast<float>(tu));
    for (int k = 0; k < kSortingCount; ++k) targets.push_back(static_cast<float>(target_index(f, static_cast<Sorting>(k), tu)));
    if (i < dataset_rows) {
      KickDecision d;
      d.category = static_cast<KickCategory>(1 + i % 5);
      d.description = static_cast<KickDescription>(1 + i % 8);
      d.target_unum = tu;
      d.target = {ws.self.pos.x + 3, ws.self.pos.y - 1};
      d.first_kick_dir = -170 + i;
      d.first_kick_speed = 0.01 * i;
      testkit::Scenario truth = s;
      truth.source(WorldSource::Fullstate);
      const agent::DecisionInput in{ws, &truth.state(), 50.0};
      writer->on_kick(in, truth.state(), d);
      std::vector<float> row(kRowWidth);
      row[kMetaMatch] = 3;
      row[kMetaSide] = ws.self.side == Side::Right ? -1.0f : 1.0f;
      row[kMetaUnum] = static_cast<float>(ws.self.unum);
      row[kMetaCycle] = static_cast<float>(ws.time);
      row[kMetaPlayMode] = static_cast<float>(ws.play_mode);
      row[kMetaKickWorld] = 1;
      row[kMetaOurScore] = 0;
      row[kMetaTheirScore] = 0;
      row[kMetaUnplaced] = static_cast<float>(info.unplaced);
      std::copy(f.begin(), f.end(), row.begin() + kRowFeatureBegin);
      extract_labels(d, ws.self.unum, std::span<float>(row.data() + kRowLabelBegin, kLabelCount));
      expected.insert(expected.end(), row.begin(), row.end());
    }
  }
  writer->finish();
  writer.reset();
  if (!write_matrix(dir / "scenes.npy", scenes, kFeatureCount) || !write_matrix(dir / "orders.npy", orders, kSortingCount * 2 * kSlotsPerTeam) ||
      !write_matrix(dir / "targets.npy", targets, 1 + kSortingCount) || !write_matrix(dir / "expected.npy", expected, kRowWidth))
    return 1;
  // A player killed in the middle of writing a row.
  for (const auto& e : fs::directory_iterator(dir / "ds")) {
    const std::string name = e.path().filename().string();
    if (!name.ends_with(".npy") || name.ends_with(".truth.npy")) continue;
    std::ofstream out(e.path(), std::ios::binary | std::ios::app);
    const float part[5] = {1, 2, 3, 4, 5};
    out.write(reinterpret_cast<const char*>(part), sizeof part);
    break;
  }
  std::printf("%d scenes, %d dataset rows in %s\n", n, dataset_rows, dir.string().c_str());
  return 0;
}

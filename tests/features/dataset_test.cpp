// The dataset writer and reader: .npy batches, the header a killed writer leaves, torn rows,
// truth rows beside, schema.json refused when it differs.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <random>
#include <vector>

#include <fullback/dataset/dataset_reader.h>
#include <fullback/dataset/dataset_writer.h>
#include <fullback/dataset/npy_file.h>
#include <fullback/sdk/features/extractor.h>
#include <fullback/sdk/features/schema.h>
#include <fullback/testkit/scenario.h>

namespace {

using namespace fullback;
using namespace fullback::dataset;
using namespace fullback::features;
namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("fullback_dataset_test_" + std::to_string(::getpid()) + "_" +
                                        std::to_string(std::random_device{}()));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

TEST(Npy, HeaderIsFixedSizeAndRewrittenPerBatch) {
  TempDir t;
  EXPECT_EQ(npy_header(0, 967).size(), kNpyHeaderBytes);
  EXPECT_EQ(npy_header(123456789012, 99999).size(), kNpyHeaderBytes);
  NpyWriter w;
  ASSERT_TRUE(w.create(t.path / "a.npy", 3)) << w.error();
  const std::vector<float> batch{1, 2, 3, 4, 5, 6};
  ASSERT_TRUE(w.append(batch));
  ASSERT_TRUE(w.append(std::span<const float>(batch.data(), 3)));
  w.close();
  std::string err;
  auto info = read_npy_info(t.path / "a.npy", err);
  ASSERT_TRUE(info) << err;
  EXPECT_EQ(info->header_rows, 3);
  EXPECT_EQ(info->complete_rows, 3);
  EXPECT_EQ(info->columns, 3);
  EXPECT_EQ(info->torn_bytes, 0);
  NpyWriter again;
  EXPECT_FALSE(again.create(t.path / "a.npy", 3)) << "never overwrites";
  // A kill in the middle of a row: the partial row is counted, not read.
  {
    std::ofstream out(t.path / "a.npy", std::ios::binary | std::ios::app);
    const float half[2] = {7, 8};
    out.write(reinterpret_cast<const char*>(half), sizeof half);
  }
  info = read_npy_info(t.path / "a.npy", err);
  ASSERT_TRUE(info);
  EXPECT_EQ(info->complete_rows, 3);
  EXPECT_EQ(info->torn_bytes, 8);
}

// One player's writer fed kick decisions on constructed scenes.
struct Fed {
  TempDir t;
  fs::path dir = t.path;
  std::vector<testkit::Scenario> scenes;
  std::vector<KickDecision> decisions;
};

void feed(Fed& fed, int rows, int flush_rows, bool truth, bool finish) {
  WriterOptions o;
  o.dir = fed.dir;
  o.truth = truth;
  o.flush_rows = flush_rows;
  o.match = 17;
  o.team = "Us";
  o.slot_worlds[7] = "move=noisy kick=fullstate view=noisy";
  auto w = std::make_unique<DatasetWriter>(o, nullptr);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(-50, 50), uy(-33, 33);
  for (int i = 0; i < rows; ++i) {
    const Vec2 self{ux(rng), uy(rng)};
    testkit::Scenario s = testkit::Scenario{}.time(10 + i).self(7, self, 0.0).ball(self + Vec2{0.6, 0});
    s.teammate(9, {ux(rng), uy(rng)}).opponent(1, {50, 0}, true).opponent(4, {ux(rng), uy(rng)});
    s.raw_state().their_team_name.assign("Them");
    testkit::Scenario truth_scene = s;
    truth_scene.source(WorldSource::Fullstate);
    KickDecision d;
    d.category = i % 2 ? KickCategory::Pass : KickCategory::Dribble;
    d.description = i % 2 ? KickDescription::LeadPass : KickDescription::Dribble;
    d.target_unum = i % 2 ? 9 : 0;
    d.target = {static_cast<double>(i), -1.0};
    d.first_kick_speed = 1.5;
    const agent::DecisionInput in{s.state(), &truth_scene.state(), 50.0};
    w->on_kick(in, truth_scene.state(), d);
    fed.scenes.push_back(s);
    fed.decisions.push_back(d);
  }
  if (finish) w->finish();
  else ::_exit(0);  // killed (only ever in a child process): no destructor, no flush
}

// A player killed while playing: a child process feeds the rows and dies without running any
// destructor (what SIGKILL does), so its buffered rows are lost and only flushed batches remain.
void feed_and_die(Fed& fed, int rows, int flush_rows) {
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    feed(fed, rows, flush_rows, false, false);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
}

TEST(DatasetWriter, RowsHoldMetaFeaturesAndLabelsValueForValue) {
  Fed fed;
  feed(fed, 10, 4, true, true);
  const DatasetDir d(fed.t.path);
  ASSERT_EQ(d.files().size(), 1u);
  EXPECT_EQ(d.files()[0].path.filename(), "Us-m17-l-7.npy");
  EXPECT_EQ(d.files()[0].opponent, "Them");
  EXPECT_EQ(d.rows(), 10);
  std::vector<float> expect(kFeatureCount), labels(kLabelCount);
  int i = 0;
  d.for_each_row([&](const DatasetFile&, std::span<const float> r) {
    EXPECT_EQ(r[kMetaMatch], 17.0f);
    EXPECT_EQ(r[kMetaSide], 1.0f);
    EXPECT_EQ(r[kMetaUnum], 7.0f);
    EXPECT_EQ(r[kMetaCycle], static_cast<float>(10 + i));
    EXPECT_EQ(r[kMetaKickWorld], 1.0f);
    extract_features(fed.scenes[static_cast<std::size_t>(i)].view(), expect);
    for (int c = 0; c < kFeatureCount; ++c) {
      const float a = r[static_cast<std::size_t>(kRowFeatureBegin + c)], b = expect[static_cast<std::size_t>(c)];
      EXPECT_TRUE((std::isnan(a) && std::isnan(b)) || a == b) << dataset_schema().columns()[static_cast<std::size_t>(kRowFeatureBegin + c)].name;
    }
    extract_labels(fed.decisions[static_cast<std::size_t>(i)], 7, labels);
    for (int c = 0; c < kLabelCount; ++c) EXPECT_EQ(r[static_cast<std::size_t>(kRowLabelBegin + c)], labels[static_cast<std::size_t>(c)]);
    ++i;
  });
  EXPECT_EQ(i, 10);
  std::string err;
  const auto truth = read_npy_info(d.files()[0].truth, err);
  ASSERT_TRUE(truth) << err;
  EXPECT_EQ(truth->header_rows, 10);
  EXPECT_EQ(truth->columns, kFeatureCount);
}

TEST(DatasetWriter, AKilledPlayerLeavesItsFlushedBatchesReadable) {
  Fed fed;
  feed_and_die(fed, 10, 4);
  const DatasetDir d(fed.t.path);
  ASSERT_EQ(d.files().size(), 1u);
  EXPECT_EQ(d.rows(), 8) << "two batches of 4 written; the 2 buffered rows died with the player";
  EXPECT_EQ(d.files()[0].header_rows, 8);
}

TEST(DatasetDir, RefusesAnotherSchemaNamingTheField) {
  TempDir t;
  std::string j = dataset_schema().to_json();
  const std::string from = "\"name\": \"tm3.vx\"";
  const auto at = j.find(from);
  ASSERT_NE(at, std::string::npos);
  j.replace(at, from.size(), "\"name\": \"tm3.vx_renamed\"");
  std::ofstream(t.path / "schema.json") << j;
  try {
    const DatasetDir d(t.path);
    FAIL() << "accepted another schema";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("column 'tm3.vx'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ensure_schema_file(t.path), std::runtime_error);
  EXPECT_NE(schema_difference("{\n  \"format\": \"other\",\n", dataset_schema().to_json()).find("field 'format'"), std::string::npos);
  EXPECT_EQ(schema_difference(dataset_schema().to_json(), dataset_schema().to_json()), "");
}

TEST(DatasetWriter, NeverOverwritesAnEarlierRunsFile) {
  Fed fed;
  feed(fed, 3, 2, false, true);
  Fed again;
  again.dir = fed.dir;  // the same directory
  feed(again, 3, 2, false, true);
  const DatasetDir d(fed.t.path);
  EXPECT_EQ(d.files().size(), 2u);
  EXPECT_EQ(d.rows(), 6);
}

}  // namespace

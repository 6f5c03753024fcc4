// Belief logs as the recorder writes them, read back into the replay's columns.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <fullback/replay/belief_log.h>
#include <fullback/replay/column_codec.h>
#include <fullback/world/belief_recorder.h>

namespace fullback::replay {
namespace {

namespace fs = std::filesystem;

class BeliefLogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("replay_belief_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

WorldState right_player_world(int time) {
  WorldState w;
  w.time = time;
  w.self.side = Side::Right;
  w.self.unum = 4;
  w.self.pos = {10, 5};  // own-team frame: global (-10, -5)
  w.self.body = 0;
  w.self.view_width = ViewWidth::Wide;
  w.self.pos_count = 0;
  w.ball.pos = {1.5, -2};
  w.ball.pos_count = 3;
  w.player_count = 2;
  w.players[0].side = Side::Left;
  w.players[0].unum = 9;
  w.players[0].pos = {20, 1};
  w.players[0].pos_count = 1;
  w.players[1].side = Side::Right;
  w.players[1].unum = 0;
  w.players[1].pos = {-3, 4};
  w.players[1].pos_count = 6;
  return w;
}

TEST_F(BeliefLogTest, RecorderFileReadsBackIntoSlots) {
  world::BeliefRecorder rec;
  const std::string path = (dir_ / "Blue-4.belief").string();
  ASSERT_EQ(rec.open(path, Side::Right, 4, "Blue"), "");
  rec.record(right_player_world(100), 7);
  rec.record(right_player_world(101), 0);
  rec.close();

  ObserverBeliefs o;
  std::string error;
  ASSERT_TRUE(load_belief_file(path, o, error)) << error;
  EXPECT_EQ(o.id(), "r4");
  EXPECT_EQ(o.slot(), 14);
  EXPECT_EQ(o.team, "Blue");
  ASSERT_EQ(o.records, 2);
  EXPECT_EQ(o.skipped_lines, 0);
  const auto row = [&](int r, int c) { return o.values[static_cast<std::size_t>(r) * ObserverBeliefs::kColumns + c]; };
  using O = ObserverBeliefs;
  EXPECT_EQ(row(0, O::Time), 100);
  EXPECT_EQ(row(0, O::SelfX), -1000);
  EXPECT_EQ(row(0, O::SelfY), -500);
  EXPECT_EQ(std::abs(row(0, O::Body)), 1800);  // 0 + 180
  EXPECT_EQ(row(0, O::View), 180);
  EXPECT_EQ(row(0, O::BallX), -150);
  EXPECT_EQ(row(0, O::BallY), 200);
  EXPECT_EQ(row(0, O::BallCount), 3);
  EXPECT_EQ(row(0, O::Receiver), 7);
  EXPECT_EQ(row(1, O::Receiver), 0);
  const int l9 = O::slot_column(8);
  EXPECT_EQ(row(0, l9), -200);  // decimetres, global frame
  EXPECT_EQ(row(0, l9 + 1), -10);
  EXPECT_EQ(row(0, l9 + 2), 1);
  EXPECT_EQ(row(0, O::slot_column(0) + 2), -1);  // l1 is not in his world model
  ASSERT_EQ(o.anonymous_count.size(), 2u);
  EXPECT_EQ(o.anonymous_count[0], 1);
  EXPECT_EQ(o.anonymous[0].side, 1);
  EXPECT_EQ(o.anonymous[0].x, 30);
  EXPECT_EQ(o.anonymous[0].count, 6);

  // The page's encoding of an observer decodes to the same columns, then the lists.
  const auto bytes = encode_observer(o);
  std::size_t pos = 0;
  std::vector<std::int32_t> back;
  ASSERT_TRUE(decode_columns(bytes, pos, o.records, O::kColumns, back));
  EXPECT_EQ(back, o.values);
  std::int64_t n = 0;
  ASSERT_TRUE(decode_varint(bytes, pos, n));
  EXPECT_EQ(n, 1);
}

TEST_F(BeliefLogTest, BrokenLinesAreSkippedAndCounted) {
  const std::string path = (dir_ / "T-2.belief").string();
  {
    std::ofstream out(path);
    out << "fullback-belief 1 l 2 T\n"
        << "5 1 2 0 0 120 0 3 4 1 0 0\n"
        << "6 1 2 zero 0 120 0 3 4 1 0 0\n"       // not a number
        << "7 1 2 0 0 120 0 3 4 1 0 1 x9 1 1 1\n"  // bad side
        << "4 1 2 0 0 120 0 3 4 1 0 0\n"           // back in time
        << "8 1 2 0 0 120 0 3 4 1 0 1 l3 1 1";     // cut off: no count, no newline
  }
  ObserverBeliefs o;
  std::string error;
  ASSERT_TRUE(load_belief_file(path, o, error)) << error;
  EXPECT_EQ(o.records, 1);
  EXPECT_EQ(o.skipped_lines, 4);
}

TEST_F(BeliefLogTest, DirectoryWithAForeignFileWarnsAndKeepsTheRest) {
  {
    std::ofstream(dir_ / "A-1.belief") << "fullback-belief 1 l 1 A\n1 0 0 0 0 120 0 0 0 0 0 0\n";
    std::ofstream(dir_ / "junk.belief") << "hello\n";
    std::ofstream(dir_ / "notes.txt") << "ignored\n";
  }
  const BeliefSet set = load_belief_dir(dir_.string());
  ASSERT_EQ(set.observers.size(), 1u);
  EXPECT_EQ(set.observers[0].id(), "l1");
  ASSERT_EQ(set.warnings.size(), 1u);
  EXPECT_NE(set.warnings[0].find("junk.belief:1"), std::string::npos) << set.warnings[0];
  const BeliefSet none = load_belief_dir((dir_ / "missing").string());
  EXPECT_TRUE(none.observers.empty());
  ASSERT_FALSE(none.warnings.empty());
  EXPECT_NE(none.warnings[0].find("missing"), std::string::npos);
}

}  // namespace
}  // namespace fullback::replay

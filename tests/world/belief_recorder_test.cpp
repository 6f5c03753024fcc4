// The belief log: one line per cycle in the log's (global) frame, read back field by field.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fullback/world/belief_recorder.h>

namespace fullback::world {
namespace {

WorldState sample(Side side) {
  WorldState w;
  w.time = 123;
  w.self.side = side;
  w.self.unum = 7;
  w.self.pos = {10.5, -3.25};
  w.self.body = 30;
  w.self.neck = -45;
  w.self.view_width = ViewWidth::Narrow;
  w.self.pos_count = 0;
  w.ball.pos = {20, 5};
  w.ball.pos_count = 2;
  w.player_count = 2;
  w.players[0].side = Side::Left;
  w.players[0].unum = 9;
  w.players[0].pos = {1, 2};
  w.players[0].pos_count = 4;
  w.players[1].side = Side::Neutral;
  w.players[1].unum = 0;
  w.players[1].pos = {-30, 12.345};
  w.players[1].pos_count = 5000;  // beyond "never": written as 1000
  return w;
}

std::vector<std::string> fields(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string f; in >> f;) out.push_back(f);
  return out;
}

TEST(BeliefRecorder, LeftSideRecordIsTheOwnFrame) {
  char buf[BeliefRecorder::kMaxRecordBytes];
  const std::size_t n = BeliefRecorder::format_record(sample(Side::Left), 9, buf);
  const std::string line(buf, n);
  ASSERT_EQ(line.back(), '\n');
  const auto f = fields(line);
  const std::vector<std::string> want{"123", "10.50", "-3.25", "30.00", "-45.00", "60", "0", "20.00", "5.00", "2", "9",
                                      "2",   "l9",    "1.00",  "2.00",  "4",      "n0", "-30.00", "12.35", "1000"};
  EXPECT_EQ(f, want);
}

TEST(BeliefRecorder, RightSideIsMirroredIntoTheGlobalFrame) {
  char buf[BeliefRecorder::kMaxRecordBytes];
  const auto f = fields(std::string(buf, BeliefRecorder::format_record(sample(Side::Right), 0, buf)));
  ASSERT_EQ(f.size(), 20u);
  EXPECT_EQ(f[1], "-10.50");
  EXPECT_EQ(f[2], "3.25");
  EXPECT_EQ(f[3], "-150.00");  // 30 + 180, normalised
  EXPECT_EQ(f[4], "-45.00");   // relative to body: unchanged
  EXPECT_EQ(f[7], "-20.00");
  EXPECT_EQ(f[8], "-5.00");
  EXPECT_EQ(f[10], "0");
  EXPECT_EQ(f[13], "-1.00");
  EXPECT_EQ(f[14], "-2.00");
}

TEST(BeliefRecorder, LongestRecordFitsItsBound) {
  WorldState w = sample(Side::Right);
  w.time = 2000000000;
  w.player_count = kMaxPlayers;
  for (auto& p : w.players) {
    p.side = Side::Right;
    p.unum = 11;
    p.pos = {-1e9, -1e9};
    p.pos_count = kNeverSeen;
  }
  w.self.pos = {-1e9, -1e9};
  w.ball.pos = {-1e9, -1e9};
  w.ball.pos_count = kNeverSeen;
  std::vector<char> buf(BeliefRecorder::kMaxRecordBytes * 2, '\0');
  EXPECT_LE(BeliefRecorder::format_record(w, 11, buf.data()), BeliefRecorder::kMaxRecordBytes);
}

TEST(BeliefRecorder, FileHasHeaderAndOneLinePerRecordAcrossFlushes) {
  const auto path = std::filesystem::temp_directory_path() / ("belief_test_" + std::to_string(::getpid()) + ".belief");
  BeliefRecorder rec;
  ASSERT_EQ(rec.open(path.string(), Side::Right, 7, "Team_A"), "");
  WorldState w = sample(Side::Right);
  const int count = 1000;  // ~0.1 MB per 1000: forces at least one flush of the 256 KiB buffer at 3000
  for (int i = 0; i < 3 * count; ++i) {
    w.time = i;
    rec.record(w);
  }
  EXPECT_GE(rec.flushes(), 1);
  rec.close();
  std::ifstream in(path);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "fullback-belief 1 r 7 Team_A");
  int lines = 0, last = -1;
  while (std::getline(in, line)) {
    last = std::stoi(line);
    ++lines;
  }
  EXPECT_EQ(lines, 3 * count);
  EXPECT_EQ(last, 3 * count - 1);
  std::filesystem::remove(path);
}

TEST(BeliefRecorder, UnwritableDirectoryIsAnErrorNamingTheFile) {
  BeliefRecorder rec;
  const std::string err = rec.open("/nonexistent-dir/x.belief", Side::Left, 1, "T");
  EXPECT_NE(err.find("/nonexistent-dir/x.belief"), std::string::npos) << err;
  EXPECT_FALSE(rec.is_open());
  rec.record(sample(Side::Left));  // a closed recorder ignores records
}

}  // namespace
}  // namespace fullback::world

// The game-log reader streams: what it allocates does not grow with the log's length.
#include <fullback/match/shot_counter.h>
#include <fullback/test/counting_new.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fullback::match {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

long allocations_to_count(const std::string& path, int& shots) {
  const long before = test::thread_new_calls();
  const RcgShotReport r = count_shots(path);
  const long used = test::thread_new_calls() - before;
  EXPECT_TRUE(r.read.ok) << r.read.error;
  shots = r.shots.left().shots;
  return used;
}

TEST(RcgAllocations, DoNotGrowWithTheLogsLength) {
  const std::string piece = slurp(FULLBACK_MATCH_TEST_DATA "/rcssserver_shot.rcg");
  const std::size_t first_show = piece.find("(show ");
  ASSERT_NE(first_show, std::string::npos);
  const auto dir = std::filesystem::temp_directory_path();
  const std::string shortlog = (dir / "fullback_rcg_alloc_short.rcg").string();
  const std::string longlog = (dir / "fullback_rcg_alloc_long.rcg").string();
  {
    std::ofstream(shortlog, std::ios::binary) << piece;
    std::ofstream out(longlog, std::ios::binary);
    out << piece;
    for (int i = 0; i < 100; ++i) out << piece.substr(first_show);  // ~7 MB of shows
  }
  int short_shots = 0, long_shots = 0;
  const long short_allocs = allocations_to_count(shortlog, short_shots);
  const long long_allocs = allocations_to_count(longlog, long_shots);
  std::filesystem::remove(shortlog);
  std::filesystem::remove(longlog);
  EXPECT_EQ(short_shots, 1);
  EXPECT_GT(long_shots, 1);  // the repeated shows were read and counted
  EXPECT_EQ(long_allocs, short_allocs);
  EXPECT_LT(short_allocs, 20) << short_allocs;
}

}  // namespace
}  // namespace fullback::match

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

#include <gtest/gtest.h>

#include <fstream>

#include <fullback/sim/server/game_log.h>

#include "fixture_util.h"

namespace fullback::sim::server {
namespace {

class GameLogVersions : public ::testing::TestWithParam<int> {};

TEST_P(GameLogVersions, Layout) {
  const int version = GetParam();
  const std::string path = ::testing::TempDir() + "/sim_server_test" + std::to_string(version) + ".rcg";
  GameParams gp;
  gp.server.game_log_version = version;
  gp.type_count = 18;
  MatchState st;
  st.players[0].enabled = true;
  st.players[0].side = Side::Left;
  st.players[0].unum = 1;
  st.players[0].goalie = true;
  st.players[0].pos = {-50, 0};
  st.players[0].counts.kick = 3;
  st.time = 7;
  st.play_mode = PlayMode::PlayOn;
  st.score = {1, 0};
  {
    GameLog log;
    std::string error;
    ASSERT_TRUE(log.open(path, gp, 42, error)) << error;
    log.write_step(st, gp, "TeamA", "TeamB", nullptr);
    st.time = 8;
    log.write_step(st, gp, "TeamA", "TeamB", nullptr);
    log.write_msg(8, 1, "(referee play_on)");
  }
  std::ifstream f(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(f, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 1u + 2u + 18u + 2u + 2u + 1u);
  EXPECT_EQ(lines[0], version == 6 ? "ULG6" : "ULG5");
  EXPECT_EQ(lines[1].rfind("(server_param ", 0), 0u);
  EXPECT_EQ(testing::top_level_items(lines[1]).size(), 200u);
  EXPECT_EQ(lines[2].rfind("(player_param ", 0), 0u);
  EXPECT_EQ(lines[3].rfind("(player_type (id 0)", 0), 0u);
  EXPECT_EQ(lines[21], "(playmode 7 play_on)");
  EXPECT_EQ(lines[22], "(team 7 TeamA TeamB 1 0)");
  const std::string first = version == 6
      ? "(show 7 ((b) 0 0 0 0) ((l 1) 0 0x9 -50 0 0 0 0 0 (v h 120) (fp 0 0) (s 8000 1 1 130600) (c 3 0 0 0 0 0 0 0 0 0 0 0)) ((l 2) 0 0 -6 -37"
      : "(show 7 ((b) 0 0 0 0) ((l 1) 0 0x9 -50 0 0 0 0 0 (v h 120) (s 8000 1 1 130600) (c 3 0 0 0 0 0 0 0 0 0 0)) ((l 2) 0 0 -6 -37";
  EXPECT_EQ(lines[23].rfind(first, 0), 0u) << lines[23];
  const auto items = testing::top_level_items(lines[23]);
  EXPECT_EQ(items.size(), 23u);
  EXPECT_EQ(lines[24].rfind("(show 8 ", 0), 0u);
  EXPECT_EQ(lines[25], "(msg 8 1 \"(referee play_on)\")");
  std::string error;
  GameLog bad;
  EXPECT_FALSE(bad.open("/nonexistent-dir/x.rcg", gp, 1, error));
  EXPECT_NE(error.find("/nonexistent-dir/x.rcg"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Rcg, GameLogVersions, ::testing::Values(5, 6));

TEST(GameLog, PointingArmIsTheGlobalTarget) {
  GameParams gp;
  MatchState st;
  st.players[0].enabled = true;
  st.players[0].pos = {1, 2};
  st.players[0].arm_timer = 3;
  st.players[0].arm_target = {10.5, -4};
  TextBuffer out;
  GameLog::format_show(out, st, gp, nullptr, 6);
  EXPECT_NE(out.view().find("0 0 10.5 -4 (v h 120)"), std::string_view::npos) << out.view();
}

}  // namespace
}  // namespace fullback::sim::server

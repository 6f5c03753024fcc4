#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fullback/wm_accuracy/accuracy_summary.h>
#include <fullback/wm_accuracy/sent_commands.h>
#include <fullback/world/accuracy_recorder.h>

namespace fullback {
namespace {

TEST(Accuracy, ComparesSelfBallAndPlayers) {
  WorldState truth, wm;
  truth.self.pos = {0, 0};
  truth.self.body = 10;
  truth.ball.pos = {5, 0};
  truth.ball.pos_count = 0;
  truth.player_count = 2;
  truth.players[0].side = Side::Right;
  truth.players[0].unum = 4;
  truth.players[0].pos = {15, 0};
  truth.players[1].side = Side::Left;
  truth.players[1].unum = 2;
  truth.players[1].pos = {-30, 0};
  wm.self.pos = {0.1, 0};
  wm.self.body = 9;
  wm.ball.pos = {5, 0.5};
  wm.ball.pos_count = 1;
  wm.player_count = 1;
  wm.players[0].side = Side::Neutral;  // anonymous, matched by distance
  wm.players[0].pos = {15, 1};
  wm.players[0].pos_count = 0;
  std::array<world::AccuracyRow, 2 + kMaxPlayers + 1> rows{};
  const int n = world::compare_world_states(wm, truth, true, rows);
  ASSERT_EQ(n, 4);
  EXPECT_NEAR(rows[0].pos_err, 0.1, 1e-12);
  EXPECT_NEAR(rows[0].body_err, 1.0, 1e-12);
  EXPECT_NEAR(rows[1].pos_err, 0.5, 1e-12);
  EXPECT_NEAR(rows[1].true_dist, 5.0, 1e-12);
  EXPECT_NEAR(rows[2].pos_err, 1.0, 1e-12);
  EXPECT_NEAR(rows[2].true_dist, 15.0, 1e-12);
  EXPECT_LT(rows[3].pos_err, 0);  // no estimate

  std::ostringstream csv;
  world::AccuracyRecorder rec(csv);
  rec.record(wm, truth, true);
  EXPECT_NE(csv.str().find("time,kind,id,seen"), std::string::npos);
  EXPECT_NE(csv.str().find(",player,r4,1,0,15,"), std::string::npos);
}

TEST(Accuracy, PlayOnColumnRoundTripsAndOldFilesStillRead) {
  WorldState truth, wm;
  truth.play_mode = PlayMode::KickIn_l;
  truth.ball.pos = {5, 0};
  wm.ball.pos = {5, 1};
  wm.ball.pos_count = 3;
  std::array<world::AccuracyRow, 2 + kMaxPlayers + 1> rows{};
  ASSERT_EQ(world::compare_world_states(wm, truth, false, rows), 2);
  EXPECT_FALSE(rows[0].play_on);
  truth.play_mode = PlayMode::PlayOn;
  world::compare_world_states(wm, truth, false, rows);
  EXPECT_TRUE(rows[1].play_on);

  const std::string path = ::testing::TempDir() + "accuracy_play_on.csv";
  {
    std::ofstream f(path);
    world::AccuracyRecorder rec(f);
    truth.play_mode = PlayMode::KickIn_l;
    rec.record(wm, truth, false);
    truth.play_mode = PlayMode::PlayOn;
    rec.record(wm, truth, false);
    f << "7,ball,b,0,0,5,3,3,1,0,-1\n";  // a line of the 11-column layout: play_on unknown, kept
  }
  std::vector<world::AccuracyRow> read;
  std::string error;
  ASSERT_TRUE(wm_accuracy::read_accuracy_csv(path, read, error)) << error;
  ASSERT_EQ(read.size(), 5u);
  EXPECT_FALSE(read[0].play_on);
  EXPECT_FALSE(read[1].play_on);
  EXPECT_TRUE(read[2].play_on);
  EXPECT_TRUE(read[3].play_on);
  EXPECT_TRUE(read[4].play_on);
  EXPECT_EQ(read[4].time, 7);
  {
    std::ofstream f(path);
    f << "7,ball,b,0,0,5,3,3,1,0\n";
  }
  read.clear();
  EXPECT_FALSE(wm_accuracy::read_accuracy_csv(path, read, error));
  EXPECT_NE(error.find(":1: expected 11 or 12 fields"), std::string::npos) << error;
}

TEST(Accuracy, SummaryStatisticsAndBands) {
  const wm_accuracy::ErrorStats s = wm_accuracy::error_stats({1, 2, 3, 4, 100});
  EXPECT_EQ(s.n, 5u);
  EXPECT_NEAR(s.mean, 22.0, 1e-12);
  EXPECT_NEAR(s.median, 3.0, 1e-12);
  EXPECT_NEAR(s.p95, 80.8, 1e-9);
  EXPECT_EQ(wm_accuracy::distance_band(9.99), 0);
  EXPECT_EQ(wm_accuracy::distance_band(10), 1);
  EXPECT_EQ(wm_accuracy::distance_band(39), 2);
  EXPECT_EQ(wm_accuracy::distance_band(40), 3);
}

TEST(SentCommands, ParsesRecordedDatagrams) {
  CommandSet c;
  ASSERT_TRUE(wm_accuracy::parse_sent_commands("(dash 74.646 -45)(turn_neck 12)(attentionto our 9)(done)(say \"e0Z.M(q)s\")", c));
  const Dash* d = std::get_if<Dash>(&c.body);
  ASSERT_NE(d, nullptr);
  EXPECT_NEAR(d->power, 74.646, 1e-12);
  EXPECT_NEAR(d->dir, -45, 1e-12);
  ASSERT_TRUE(c.turn_neck.has_value());
  EXPECT_NEAR(c.turn_neck->moment, 12, 1e-12);
  CommandSet m;
  ASSERT_TRUE(wm_accuracy::parse_sent_commands("(move -15 10)(turn_neck 0)(change_view wide)(done)", m));
  ASSERT_NE(std::get_if<Move>(&m.body), nullptr);
  ASSERT_TRUE(m.change_view.has_value());
  EXPECT_EQ(m.change_view->width, ViewWidth::Wide);
  CommandSet bad;
  EXPECT_FALSE(wm_accuracy::parse_sent_commands("(dash 100", bad));
}

}  // namespace
}  // namespace fullback

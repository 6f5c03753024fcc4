#include <fullback/match/rcg_reader.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <vector>

namespace fullback::match {
namespace {

const std::string kData = FULLBACK_MATCH_TEST_DATA;

/// Records what the reader hands over.
struct Recorder : RcgHandler {
  RcgParams params;
  int params_seen = 0;
  std::map<int, RcgPlayerType> types;
  std::vector<std::pair<int, std::string>> modes;
  std::string left, right;
  int score_l = -1, score_r = -1;
  std::vector<RcgShow> shows;

  void on_server_param(const RcgParams& p) override {
    params = p;
    ++params_seen;
  }
  void on_player_type(int id, const RcgPlayerType& t) override { types[id] = t; }
  void on_playmode(int time, std::string_view mode) override { modes.emplace_back(time, std::string(mode)); }
  void on_team(int, std::string_view l, std::string_view r, int sl, int sr) override {
    left = l;
    right = r;
    score_l = sl;
    score_r = sr;
  }
  void on_show(const RcgShow& s) override { shows.push_back(s); }
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(RcgReader, ReadsATrimmedRcssserverLog) {
  Recorder rec;
  const RcgReadResult r = read_rcg(kData + "/rcssserver_shot.rcg", rec);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.stats.version, 6);
  EXPECT_EQ(r.stats.skipped, 0);
  EXPECT_EQ(r.stats.shows, 19);  // cycles 574..592
  ASSERT_EQ(rec.shows.size(), 19u);
  EXPECT_EQ(rec.params_seen, 1);
  EXPECT_DOUBLE_EQ(rec.params.ball_decay, 0.94);
  EXPECT_DOUBLE_EQ(rec.params.goal_width, 14.02);
  EXPECT_DOUBLE_EQ(rec.params.ball_size, 0.085);
  ASSERT_EQ(rec.types.size(), 18u);
  EXPECT_DOUBLE_EQ(rec.types.at(1).kickable_margin, 0.784307);
  EXPECT_EQ(rec.left, "Starter");
  EXPECT_EQ(rec.right, "Default");
  ASSERT_FALSE(rec.modes.empty());
  EXPECT_EQ(rec.modes.back().second, "play_on");

  // (show 581 ((b) 28.8166 5.1055 2.2544 -1.0001) ...): the ball just after l10's kick.
  const RcgShow& s = rec.shows.at(581 - 574);
  EXPECT_EQ(s.time, 581);
  EXPECT_DOUBLE_EQ(s.ball_x, 28.8166);
  EXPECT_DOUBLE_EQ(s.ball_vy, -1.0001);
  int present = 0;
  for (const RcgPlayer& p : s.players) present += p.present;
  EXPECT_EQ(present, 22);
  const RcgPlayer& goalie = s.players[RcgShow::slot(RcgSide::Left, 1)];
  EXPECT_EQ(goalie.state, 0x9u);  // written as 0x9
  const RcgPlayer& l10_before = rec.shows.at(580 - 574).players[RcgShow::slot(RcgSide::Left, 10)];
  const RcgPlayer& l10_after = s.players[RcgShow::slot(RcgSide::Left, 10)];
  EXPECT_EQ(l10_after.kick_count, l10_before.kick_count + 1);
}

TEST(RcgReader, ReadsATrimmedFullbackSimLog) {
  Recorder rec;
  const RcgReadResult r = read_rcg(kData + "/fullback_sim_goal.rcg", rec);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.stats.version, 6);
  EXPECT_EQ(r.stats.skipped, 0);
  EXPECT_EQ(r.stats.shows, 18);  // cycles 160..175, with 3 of the stopped shows at 173
  EXPECT_EQ(rec.left, "Default");
  EXPECT_EQ(rec.right, "Starter");
  EXPECT_EQ(rec.score_l, 1);
  bool goal = false;
  for (const auto& [t, m] : rec.modes) goal |= m == "goal_l" && t == 173;
  EXPECT_TRUE(goal);
  // (show 170 ...): l10 and r7 both kicked at cycle 169.
  const RcgShow& s169 = rec.shows.at(169 - 160);
  const RcgShow& s170 = rec.shows.at(170 - 160);
  ASSERT_EQ(s170.time, 170);
  EXPECT_EQ(s170.players[RcgShow::slot(RcgSide::Left, 10)].kick_count,
            s169.players[RcgShow::slot(RcgSide::Left, 10)].kick_count + 1);
  EXPECT_EQ(s170.players[RcgShow::slot(RcgSide::Right, 7)].kick_count,
            s169.players[RcgShow::slot(RcgSide::Right, 7)].kick_count + 1);
}

TEST(RcgReader, StreamsAFileTheSameAsText) {
  Recorder a, b;
  const RcgReadResult ra = read_rcg(kData + "/rcssserver_shot.rcg", a);
  const RcgReadResult rb = read_rcg_text(slurp(kData + "/rcssserver_shot.rcg"), b);
  EXPECT_EQ(ra.stats.lines, rb.stats.lines);
  ASSERT_EQ(a.shows.size(), b.shows.size());
  for (std::size_t i = 0; i < a.shows.size(); ++i) EXPECT_DOUBLE_EQ(a.shows[i].ball_x, b.shows[i].ball_x);
}

constexpr const char* kShow =
    "(show 7 ((b) 1 2 0.5 -0.5) ((l 1) 0 0x3 -50 0 0 0 0 0 (v h 90) (s 8000 1 1 130600) (c 3 0 0 0 0 0 0 0 0 0 0)) "
    "((r 11) 2 0x1 10 -5 0.1 0 45 0 3 4 (v l 180) (fp 0 0) (s 7000 0.9 1 100000) (f l 1) "
    "(c 4 1 2 0 1 0 0 0 5 1 0 0)))";

TEST(RcgReader, ParsesUlg5AndUlg6PlayerVariants) {
  Recorder rec;
  const RcgReadResult r = read_rcg_text(std::string("ULG5\n") + kShow + "\n", rec);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.stats.version, 5);
  EXPECT_EQ(r.stats.skipped, 0);
  ASSERT_EQ(rec.shows.size(), 1u);
  const RcgShow& s = rec.shows[0];
  EXPECT_EQ(s.time, 7);
  const RcgPlayer& l1 = s.players[RcgShow::slot(RcgSide::Left, 1)];
  const RcgPlayer& r11 = s.players[RcgShow::slot(RcgSide::Right, 11)];
  EXPECT_TRUE(l1.present);
  EXPECT_TRUE(r11.present);
  EXPECT_FALSE(s.players[RcgShow::slot(RcgSide::Left, 2)].present);
  EXPECT_EQ(l1.state, 3u);
  EXPECT_EQ(l1.kick_count, 3);
  EXPECT_EQ(r11.type, 2);
  EXPECT_DOUBLE_EQ(r11.x, 10);
  EXPECT_DOUBLE_EQ(r11.vx, 0.1);
  EXPECT_EQ(r11.kick_count, 4);
  EXPECT_EQ(r11.tackle_count, 5);
  // What a replay shows: body, neck, view and stamina.
  EXPECT_DOUBLE_EQ(r11.body, 45);
  EXPECT_DOUBLE_EQ(r11.neck, 0);
  EXPECT_DOUBLE_EQ(r11.view_width, 180);
  EXPECT_TRUE(r11.view_low);
  EXPECT_DOUBLE_EQ(r11.stamina, 7000);
  EXPECT_DOUBLE_EQ(l1.view_width, 90);
  EXPECT_FALSE(l1.view_low);
  EXPECT_DOUBLE_EQ(l1.stamina, 8000);
}

TEST(RcgReader, SkipsGarbageAndTruncatedLinesAndKeepsTheRest) {
  std::string text = "ULG6\r\n";
  text += "(server_param (ball_decay 0.5)(goal_width 10))\r\n";  // CRLF endings are fine
  text += "hello world\n";                                       // garbage
  text += "(show 3 ((b) 1 2 3\n";                                // cut off
  text += "(show x ((b) 1 2 3 4))\n";                            // bad time
  text += "(show 4 ((b) 1 2 3 4) ((l 12) 0 0x1 0 0 0 0 0 0 (c 0 0 0 0 0 0 0 0 0 0 0)))\n";  // unum 12
  text += "(show 5 ((b) 1 2 3 4) ((l 1) 0 0x1 0 0 0 0 0 0 (v h 90)))\n";  // no counters
  text += "(show 6 ((b) 1 2 nan 4))\n";
  text += "(playmode 9)\n";
  text += "(team 9 A)\n";
  text += "(player_type (kickable_margin 2))\n";                 // no id
  text += "(server_param (ball_decay 1.5))\n";                   // impossible decay
  text += "\x01\x02\xff\xfe (((((\n";
  text += kShow;
  text += "\n(playmode 12 play_on)\n";
  text += "(show 8 ((b) 0 0 0 0)";                               // the file ends mid-line
  Recorder rec;
  const RcgReadResult r = read_rcg_text(text, rec);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.stats.skipped, 12);
  ASSERT_EQ(rec.shows.size(), 1u);
  EXPECT_EQ(rec.shows[0].time, 7);
  EXPECT_EQ(rec.params_seen, 1);
  EXPECT_DOUBLE_EQ(rec.params.ball_decay, 0.5);
  ASSERT_EQ(rec.modes.size(), 1u);
  EXPECT_EQ(rec.modes[0].first, 12);
}

TEST(RcgReader, SkipsOverlongLines) {
  std::string text = "ULG6\n(msg 1 1 \"";
  text.append(RcgParser::kMaxLine + 10, 'x');
  text += "\")\n";
  text += kShow;
  text += "\n";
  Recorder rec;
  const RcgReadResult r = read_rcg_text(text, rec);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.stats.skipped, 1);
  EXPECT_EQ(r.stats.lines, 3);
  EXPECT_EQ(rec.shows.size(), 1u);
}

TEST(RcgReader, RejectsWhatIsNotATextGameLog) {
  Recorder rec;
  const RcgReadResult binary = read_rcg_text(std::string("ULG\x04\x00\x01", 6) + "\n" + kShow + "\n", rec);
  EXPECT_FALSE(binary.ok);
  EXPECT_NE(binary.error.find("ULG5/ULG6"), std::string::npos) << binary.error;
  EXPECT_TRUE(rec.shows.empty());  // nothing after a bad header is believed

  const RcgReadResult missing = read_rcg("/nonexistent/dir/match_0.rcg", rec);
  EXPECT_FALSE(missing.ok);
  EXPECT_NE(missing.error.find("/nonexistent/dir/match_0.rcg"), std::string::npos) << missing.error;
}

TEST(RcgReader, ATruncatedFileStillGivesItsCompleteLines) {
  const std::string full = slurp(kData + "/rcssserver_shot.rcg");
  const auto path = std::filesystem::temp_directory_path() / "fullback_rcg_truncated.rcg";
  {
    std::ofstream out(path, std::ios::binary);
    out << full.substr(0, full.size() - 1000);  // cut inside the last show
  }
  Recorder rec;
  const RcgReadResult r = read_rcg(path.string(), rec);
  std::filesystem::remove(path);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.stats.skipped, 1);
  EXPECT_EQ(rec.shows.size(), 18u);
}

TEST(RcgReader, SurvivesRandomCorruptionOfARealLog) {
  const std::string clean = slurp(kData + "/rcssserver_shot.rcg");
  std::mt19937 rng(12345);
  for (int round = 0; round < 200; ++round) {
    std::string text = clean;
    const int edits = 1 + round % 20;
    for (int e = 0; e < edits; ++e) {
      const std::size_t i = rng() % text.size();
      switch (rng() % 4) {
        case 0: text[i] = static_cast<char>(rng() % 256); break;
        case 1: text[i] = "()\n \"0x-e."[rng() % 10]; break;
        case 2: text.erase(i, 1 + rng() % 200); break;
        default: text.resize(std::min(text.size(), i + 1)); break;  // cut off
      }
      if (text.size() < 2) text = "ULG6\n";
    }
    Recorder rec;
    const RcgReadResult r = read_rcg_text(text, rec);
    if (!r.ok) continue;  // the header itself was hit
    EXPECT_LE(r.stats.shows + r.stats.skipped, r.stats.lines);
    EXPECT_EQ(static_cast<long>(rec.shows.size()), r.stats.shows);
    for (const RcgShow& s : rec.shows) EXPECT_TRUE(std::isfinite(s.ball_x) && std::isfinite(s.ball_vy));
  }
}

}  // namespace
}  // namespace fullback::match

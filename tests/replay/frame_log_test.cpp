// The replay's frames against the streaming .rcg reader: every show becomes one row, the
// encoding round-trips exactly, and a cut-off or broken log says where it stopped.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fullback/match/rcg_reader.h>
#include <fullback/replay/column_codec.h>
#include <fullback/replay/frame_log.h>

namespace fullback::replay {
namespace {

const std::string kLog = std::string(FULLBACK_MATCH_TEST_DATA) + "/rcssserver_shot.rcg";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Shows final : match::RcgHandler {
  std::vector<match::RcgShow> shows;
  void on_show(const match::RcgShow& s) override { shows.push_back(s); }
};

TEST(FrameLog, OneRowPerShowOfTheReader) {
  const FrameLog log = load_frame_log(kLog);
  ASSERT_TRUE(log.ok) << log.error;
  Shows ref;
  ASSERT_TRUE(match::read_rcg(kLog, ref).ok);
  ASSERT_EQ(log.frames, static_cast<int>(ref.shows.size()));
  ASSERT_EQ(log.values.size(), ref.shows.size() * FrameLog::kColumns);
  for (int f = 0; f < log.frames; ++f) {
    const match::RcgShow& s = ref.shows[static_cast<std::size_t>(f)];
    EXPECT_EQ(log.time(f), s.time);
    EXPECT_EQ(log.at(f, 1), std::lround(s.ball_x * 100));
    EXPECT_EQ(log.at(f, 2), std::lround(s.ball_y * 100));
    for (int slot = 0; slot < FrameLog::kSlots; ++slot) {
      const match::RcgPlayer& p = s.players[static_cast<std::size_t>(slot)];
      ASSERT_TRUE(p.present);
      EXPECT_EQ(log.at(f, FrameLog::column(slot, FrameLog::State)), static_cast<int>(p.state));
      EXPECT_EQ(log.at(f, FrameLog::column(slot, FrameLog::X)), std::lround(p.x * 100));
      EXPECT_EQ(log.at(f, FrameLog::column(slot, FrameLog::Y)), std::lround(p.y * 100));
      EXPECT_EQ(log.at(f, FrameLog::column(slot, FrameLog::Body)), std::lround(p.body * 10));
      EXPECT_EQ(log.at(f, FrameLog::column(slot, FrameLog::Neck)), std::lround(p.neck * 10));
      EXPECT_EQ(log.at(f, FrameLog::column(slot, FrameLog::View)), std::lround(p.view_width));
      EXPECT_EQ(log.at(f, FrameLog::column(slot, FrameLog::Stamina)), std::lround(p.stamina));
      EXPECT_EQ(log.at(f, FrameLog::column(slot, FrameLog::Type)), p.type);
    }
  }
}

TEST(FrameLog, KnownValuesOfTheFirstShow) {
  // (show 574 ((b) 22.8625 6.1137 ...) ((l 1) 0 0x9 -47.7221 1.8445 -0 -0 3.598 -0 (v h 120) ... (s 8000 ...
  const FrameLog log = load_frame_log(kLog);
  ASSERT_TRUE(log.ok) << log.error;
  EXPECT_EQ(log.time(0), 574);
  EXPECT_EQ(log.at(0, 1), 2286);
  EXPECT_EQ(log.at(0, 2), 611);
  const int l1 = match::RcgShow::slot(match::RcgSide::Left, 1);
  EXPECT_EQ(log.at(0, FrameLog::column(l1, FrameLog::State)), 0x9);
  EXPECT_EQ(log.at(0, FrameLog::column(l1, FrameLog::X)), -4772);
  EXPECT_EQ(log.at(0, FrameLog::column(l1, FrameLog::Body)), 36);
  EXPECT_EQ(log.at(0, FrameLog::column(l1, FrameLog::View)), 120);
  EXPECT_EQ(log.at(0, FrameLog::column(l1, FrameLog::Stamina)), 8000);
  EXPECT_EQ(log.last_time(), 592);
  EXPECT_FALSE(log.cut_off);
  EXPECT_EQ(log.stats.skipped, 0);
  ASSERT_FALSE(log.teams.empty());
  EXPECT_EQ(log.teams[0].left, "Starter");
  EXPECT_EQ(log.teams[0].frame, 0);
  EXPECT_FALSE(log.types.empty());
}

TEST(FrameLog, PlayModesStartAtTheFrameThatFollowsThem) {
  // fullback_sim_goal.rcg: (playmode 173 goal_l) comes before the first show of cycle 173.
  const FrameLog log = load_frame_log(std::string(FULLBACK_MATCH_TEST_DATA) + "/fullback_sim_goal.rcg");
  ASSERT_TRUE(log.ok) << log.error;
  const FrameLog::ModeEvent* goal = nullptr;
  for (const auto& m : log.modes)
    if (m.mode == "goal_l") goal = &m;
  ASSERT_NE(goal, nullptr);
  EXPECT_EQ(goal->time, 173);
  ASSERT_GT(goal->frame, 0);
  ASSERT_LT(goal->frame, log.frames);
  EXPECT_EQ(log.time(goal->frame), 173);
  EXPECT_EQ(log.time(goal->frame - 1), 172);
  EXPECT_EQ(log.teams.back().score_l, 1);
  EXPECT_GE(log.teams.back().frame, goal->frame);
}

TEST(ColumnCodec, FramesRoundTripThroughDeflateAndBase64) {
  const FrameLog log = load_frame_log(kLog);
  ASSERT_TRUE(log.ok);
  std::vector<std::uint8_t> raw;
  encode_columns(log.values, log.frames, FrameLog::kColumns, raw);
  const std::string text = base64_encode(deflate_bytes(raw));
  std::vector<std::uint8_t> packed, unpacked;
  ASSERT_TRUE(base64_decode(text, packed));
  ASSERT_TRUE(inflate_bytes(packed, unpacked));
  EXPECT_EQ(unpacked, raw);
  std::vector<std::int32_t> back;
  std::size_t pos = 0;
  ASSERT_TRUE(decode_columns(unpacked, pos, log.frames, FrameLog::kColumns, back));
  EXPECT_EQ(pos, unpacked.size());
  EXPECT_EQ(back, log.values);
  // Compact: the encoded frames are a small fraction of the text log.
  EXPECT_LT(text.size() * 10, slurp(kLog).size());
}

TEST(ColumnCodec, VarintsOfEveryMagnitudeAndSign) {
  std::vector<std::uint8_t> buf;
  const std::vector<std::int64_t> vals{0, 1, -1, 63, -64, 64, 1000000, -1000000, 2147483647LL, -2147483648LL};
  for (auto v : vals) encode_varint(v, buf);
  std::size_t pos = 0;
  for (auto v : vals) {
    std::int64_t got = 0;
    ASSERT_TRUE(decode_varint(buf, pos, got));
    EXPECT_EQ(got, v);
  }
  std::int64_t extra = 0;
  EXPECT_FALSE(decode_varint(buf, pos, extra));  // the end, not a crash
  std::vector<std::uint8_t> broken{0x80, 0x80};
  pos = 0;
  EXPECT_FALSE(decode_varint(broken, pos, extra));
  std::vector<std::uint8_t> out;
  EXPECT_FALSE(inflate_bytes({1, 2, 3, 4}, out));
  EXPECT_FALSE(base64_decode("ab$d", out));
}

TEST(FrameLog, ACutOffLogIsReplayedUpToWhereItStops) {
  const std::string text = slurp(kLog);
  // Cut in the middle of the last show line.
  const std::size_t last = text.rfind("(show ");
  ASSERT_NE(last, std::string::npos);
  const FrameLog log = load_frame_log_text(std::string_view(text).substr(0, last + 200));
  ASSERT_TRUE(log.ok) << log.error;
  EXPECT_TRUE(log.cut_off);
  EXPECT_EQ(log.frames, 18);
  EXPECT_EQ(log.last_time(), 591);
  EXPECT_EQ(log.stats.skipped, 1);
}

TEST(FrameLog, NotAGameLogIsAnErrorNamingTheFile) {
  const FrameLog missing = load_frame_log("/nonexistent/x.rcg");
  EXPECT_FALSE(missing.ok);
  EXPECT_NE(missing.error.find("/nonexistent/x.rcg"), std::string::npos) << missing.error;
  const FrameLog binary = load_frame_log_text("\x1f\x8b\x08 gzip bytes\n");
  EXPECT_FALSE(binary.ok);
  EXPECT_NE(binary.error.find("ULG"), std::string::npos) << binary.error;
  const FrameLog empty = load_frame_log_text("ULG6\n(playmode 1 play_on)\n");
  EXPECT_FALSE(empty.ok);
  EXPECT_NE(empty.error.find("no readable show"), std::string::npos) << empty.error;
}

}  // namespace
}  // namespace fullback::replay

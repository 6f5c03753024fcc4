// The page: self-contained (no network, no external script), its template markers filled,
// and a note where a cut-off log stops.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include <fullback/replay/replay_page.h>

namespace fullback::replay {
namespace {

const std::string kLog = std::string(FULLBACK_MATCH_TEST_DATA) + "/rcssserver_shot.rcg";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string page_of(const FrameLog& log, const BeliefSet* b = nullptr) {
  std::ostringstream out;
  write_replay_page(out, log, b, PageOptions{"", "x.rcg"});
  return out.str();
}

TEST(ReplayPage, SelfContainedWithEveryMarkerFilled) {
  const FrameLog log = load_frame_log(kLog);
  ASSERT_TRUE(log.ok) << log.error;
  const std::string page = page_of(log);
  EXPECT_EQ(page.find("@META@"), std::string::npos);
  EXPECT_EQ(page.find("@DATA@"), std::string::npos);
  EXPECT_EQ(page.find("@TITLE@"), std::string::npos);
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
  EXPECT_NE(page.find("<title>Starter 0 : 0 Default (x.rcg)</title>"), std::string::npos);
  EXPECT_NE(page.find("id=\"fb-frames\""), std::string::npos);
  EXPECT_NE(page.find("\"frames\": 19"), std::string::npos);
  EXPECT_NE(page.find("\"note\": \"\""), std::string::npos);
  EXPECT_EQ(page.find("id=\"fb-belief-"), std::string::npos);
}

TEST(ReplayPage, TeamNamesCannotCloseTheScript) {
  FrameLog log = load_frame_log(kLog);
  ASSERT_TRUE(log.ok);
  log.teams.back().left = "</script><b>";
  const std::string page = page_of(log);
  EXPECT_EQ(page.find("</script><b>"), std::string::npos);
  EXPECT_NE(page.find("\\u003c/script>"), std::string::npos);
}

TEST(ReplayPage, ACutOffLogGetsANoteWithTheLastCycle) {
  const std::string text = slurp(kLog);
  const FrameLog log = load_frame_log_text(std::string_view(text).substr(0, text.rfind("(show ") + 100));
  ASSERT_TRUE(log.ok);
  const std::string note = stop_note(log);
  EXPECT_NE(note.find("cut off"), std::string::npos) << note;
  EXPECT_NE(note.find("591"), std::string::npos) << note;
  EXPECT_NE(page_of(log).find("cut off"), std::string::npos);
}

}  // namespace
}  // namespace fullback::replay

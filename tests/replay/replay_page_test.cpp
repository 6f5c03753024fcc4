// The page: self-contained (no network, no external script), its template markers filled,
// and a note where a cut-off log stops.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <fullback/replay/match_replays.h>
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

namespace fullback::replay {
namespace {

TEST(MatchReplays, PageBesideTheLogAndGoalLinksToTheirCycles) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("match_replays_test_" + std::to_string(::getpid()));
  fs::create_directories(dir / "match_3");
  const MatchReplay ok = write_match_replay(3, fs::path(FULLBACK_MATCH_TEST_DATA) / "fullback_sim_goal.rcg",
                                            dir / "match_3" / "match_3.html");
  ASSERT_EQ(ok.error, "");
  EXPECT_TRUE(fs::exists(ok.page));
  ASSERT_EQ(ok.goals.size(), 1u);
  EXPECT_EQ(ok.goals[0].cycle, 173);
  EXPECT_EQ(ok.goals[0].side, 'l');
  const MatchReplay bad = write_match_replay(4, dir / "missing.rcg", dir / "match_4.html");
  EXPECT_TRUE(bad.page.empty());
  EXPECT_NE(bad.error.find("missing.rcg"), std::string::npos) << bad.error;
  std::ostringstream md;
  write_replay_links(md, {ok, bad}, dir);
  const std::string text = md.str();
  EXPECT_NE(text.find("- match 3: [replay](match_3/match_3.html), goals: [l 173](match_3/match_3.html#t=173)"),
            std::string::npos) << text;
  EXPECT_NE(text.find("- match 4: no replay ("), std::string::npos) << text;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fullback::replay

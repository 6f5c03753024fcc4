// Once warm, a world-model cycle (sense_body + see + hear + prepare_decision) allocates
// nothing: the binary links the counting global operator new (fullback_test_counting_new).
#include <gtest/gtest.h>

#include <fullback/wm_accuracy/transcript.h>
#include <fullback/world/fullstate_world_model.h>
#include <fullback/test/counting_new.h>
#include <fullback/world/world_model.h>
#include <fullback/world/belief_recorder.h>
#include <fullback/world/team_talk.h>

#include <filesystem>

namespace fullback {
namespace {

TEST(WorldAllocations, NoneOnceWarm) {
  std::string error;
  auto t = wm_accuracy::load_transcript(FULLBACK_WORLD_TEST_DATA "/synch_fullstate_l10_t0-399.txt", error);
  ASSERT_TRUE(t) << error;
  world::WorldModel wm(t->params);
  world::FullstateWorldModel fwm(t->params);
  wm.set_identity(t->side, t->unum, t->goalie, t->team_name);
  fwm.set_identity(t->side, t->unum, t->goalie, t->team_name);
  long during = 0;
  for (std::size_t i = 0; i < t->cycles.size(); ++i) {
    const auto& c = t->cycles[i];
    const long before = fullback::test::new_calls();
    for (const auto& m : c.type_changes) wm.update_change_player_type(m);
    wm.update_sense_body(c.sense_body, c.last_sent);
    if (c.has_see) wm.update_see(c.see);
    if (c.has_fullstate) fwm.update_fullstate(c.fullstate);
    for (const auto& h : c.hears) {
      wm.update_hear(h);
      fwm.update_hear(h);
    }
    // The team talk path too: a teammate's report of the true ball, merged, and our own say.
    if (fwm.has_data()) {
      protocol::TeamMessage m;
      m.ball = {fwm.state().ball.pos, fwm.state().ball.vel, static_cast<int>(i % 3), fwm.state().ball.pos};
      const protocol::TeamMessageText text = protocol::encode_team_message(m);
      protocol::HearMessage h;
      h.time = c.sense_body.time;
      h.sender = protocol::HearMessage::Sender::Teammate;
      h.unum = t->unum == 2 ? 3 : 2;
      h.text = text.view();
      wm.update_hear(h);
    }
    wm.prepare_decision();
    fwm.prepare_decision();
    CommandSet said;
    if (const auto text = world::compose_team_message(wm.state(), said)) said.say = Say{text->view()};
    said.attention = AttentionTo{true, world::attention_target(wm.state())};
    if (i >= 20) during += fullback::test::new_calls() - before;
  }
  EXPECT_EQ(during, 0);
  EXPECT_TRUE(wm.state().valid);
  EXPECT_GT(wm.heard_balls_used(), 0);
}

// Recording beliefs each cycle (--belief-log) allocates nothing once the file is open, flushes
// included.
TEST(WorldAllocations, BeliefRecordsNone) {
  const auto path = std::filesystem::temp_directory_path() / "world_alloc_test.belief";
  world::BeliefRecorder rec;
  ASSERT_EQ(rec.open(path.string(), Side::Left, 3, "T"), "");
  WorldState w;
  w.self.side = Side::Left;
  w.player_count = kMaxPlayers;
  const long before = fullback::test::new_calls();
  for (int i = 0; i < 2000; ++i) {
    w.time = i;
    rec.record(w, 0);
  }
  const long during = fullback::test::new_calls() - before;
  EXPECT_GE(rec.flushes(), 1);
  EXPECT_EQ(during, 0);
  rec.close();
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace fullback

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

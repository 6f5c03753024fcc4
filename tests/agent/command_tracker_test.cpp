#include <fullback/agent/command_tracker.h>

#include <gtest/gtest.h>

using namespace fullback;
using fullback::agent::CommandCounts;
using fullback::agent::CommandKind;
using fullback::agent::CommandTracker;

namespace {

CommandSet dash_and_neck() {
  CommandSet c;
  c.body = Dash{100, 0};
  c.turn_neck = TurnNeck{10};
  return c;
}

CommandCounts counts(int dash, int turn_neck) {
  CommandCounts c;
  c[CommandKind::Dash] = dash;
  c[CommandKind::TurnNeck] = turn_neck;
  return c;
}

}  // namespace

TEST(CommandTracker, CountsOfSenseBody) {
  protocol::SenseBodyMessage sb;
  sb.dash_count = 3;
  sb.turn_count = 4;
  sb.say_count = 5;
  sb.turn_neck_count = 6;
  sb.change_view_count = 7;
  sb.change_focus_count = 8;
  sb.tackle_count = 9;
  sb.kick_count = 100;  // not checked
  const CommandCounts c = agent::counts_of(sb);
  EXPECT_EQ(c[CommandKind::Dash], 3);
  EXPECT_EQ(c[CommandKind::Turn], 4);
  EXPECT_EQ(c[CommandKind::Say], 5);
  EXPECT_EQ(c[CommandKind::TurnNeck], 6);
  EXPECT_EQ(c[CommandKind::ChangeView], 7);
  EXPECT_EQ(c[CommandKind::ChangeFocus], 8);
  EXPECT_EQ(c[CommandKind::Tackle], 9);
}

TEST(CommandTracker, CountsOfCommandSet) {
  CommandSet c;
  c.body = Kick{50, 0};
  c.leg_dash_after_kick = BipedalDash{LegCommand{100, 0}, std::nullopt};
  c.change_view = ChangeView{};
  const CommandCounts n = agent::counts_of(c);
  EXPECT_EQ(n[CommandKind::Dash], 1);  // the leg dash after the kick
  EXPECT_EQ(n[CommandKind::Turn], 0);
  EXPECT_EQ(n[CommandKind::ChangeView], 1);
  CommandSet t;
  t.body = Tackle{0, std::nullopt};
  EXPECT_EQ(agent::counts_of(t)[CommandKind::Tackle], 1);
}

TEST(CommandTracker, StrictAllCounted) {
  CommandTracker t(true);
  EXPECT_EQ(t.on_sense_body(counts(0, 0)), 0);
  for (int i = 1; i <= 10; ++i) {
    t.on_sent(dash_and_neck());
    EXPECT_EQ(t.on_sense_body(counts(i, i)), 0);
  }
  EXPECT_EQ(t.lost(), 0);
}

TEST(CommandTracker, StrictDetectsEachLostCommandOnce) {
  CommandTracker t(true);
  t.on_sense_body(counts(0, 0));
  t.on_sent(dash_and_neck());
  EXPECT_EQ(t.on_sense_body(counts(1, 0)), 1);  // the turn_neck did not run
  EXPECT_EQ(t.lost(CommandKind::TurnNeck), 1);
  t.on_sent(dash_and_neck());
  EXPECT_EQ(t.on_sense_body(counts(2, 1)), 0);  // resynchronised: no double counting
  t.on_sent(dash_and_neck());
  EXPECT_EQ(t.on_sense_body(counts(2, 2)), 1);  // a dash lost
  EXPECT_EQ(t.lost(), 2);
  EXPECT_EQ(t.lost(CommandKind::Dash), 1);
}

TEST(CommandTracker, StartsFromTheServersCounts) {
  CommandTracker t(true);
  EXPECT_EQ(t.on_sense_body(counts(40, 12)), 0);  // after a reconnect
  t.on_sent(dash_and_neck());
  EXPECT_EQ(t.on_sense_body(counts(41, 13)), 0);
  EXPECT_EQ(t.lost(), 0);
}

TEST(CommandTracker, RealTimeToleratesOneLateStep) {
  CommandTracker t(false);
  t.on_sense_body(counts(0, 0));
  CommandSet dash;
  dash.body = Dash{100, 0};
  t.on_sent(dash);
  EXPECT_EQ(t.on_sense_body(counts(0, 0)), 0);  // landed after the step: counted next time
  EXPECT_EQ(t.on_sense_body(counts(1, 0)), 0);
  EXPECT_EQ(t.lost(), 0);
}

TEST(CommandTracker, RealTimeLossDetectedWhenTheShortfallPersists) {
  CommandTracker t(false);
  t.on_sense_body(counts(0, 0));
  CommandSet dash;
  dash.body = Dash{100, 0};
  t.on_sent(dash);
  EXPECT_EQ(t.on_sense_body(counts(0, 0)), 0);
  t.on_sent(dash);
  EXPECT_EQ(t.on_sense_body(counts(1, 0)), 1);  // two sent, one ran: one is lost for good
  t.on_sent(dash);
  EXPECT_EQ(t.on_sense_body(counts(2, 0)), 0);
  EXPECT_EQ(t.lost(), 1);
}

TEST(CommandTracker, ServerCountingMoreIsFollowed) {
  CommandTracker t(true);
  t.on_sense_body(counts(0, 0));
  EXPECT_EQ(t.on_sense_body(counts(2, 0)), 0);
  CommandSet dash;
  dash.body = Dash{100, 0};
  t.on_sent(dash);
  EXPECT_EQ(t.on_sense_body(counts(3, 0)), 0);
  EXPECT_EQ(t.lost(), 0);
}

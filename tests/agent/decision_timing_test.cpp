#include <fullback/agent/decision_timing.h>

#include <gtest/gtest.h>

using fullback::ViewWidth;
using fullback::agent::DecisionTiming;
using fullback::agent::DecisionTrigger;
using fullback::agent::TimingConfig;

namespace {

TimingConfig normal_mode() {
  TimingConfig c;
  c.synch_mode = false;
  return c;
}

}  // namespace

TEST(DecisionTiming, SynchModeDecidesOnThinkOnly) {
  TimingConfig c;
  c.synch_mode = true;
  DecisionTiming t(c);
  t.on_sense_body(1, ViewWidth::Normal, 0.0);
  EXPECT_FALSE(t.on_see(1, 1.0));          // a see never triggers in synch mode
  EXPECT_FALSE(t.deadline_ms().has_value());
  EXPECT_FALSE(t.deadline_reached(1000.0));
  EXPECT_TRUE(t.on_think(2.0));
  t.on_decided(2.5, DecisionTrigger::Think);
  EXPECT_FALSE(t.on_think(3.0));           // a second think in the same step: already answered
  t.on_sense_body(2, ViewWidth::Normal, 10.0);
  EXPECT_TRUE(t.on_think(11.0));
  t.on_decided(500.0, DecisionTrigger::Think);  // slow, but synch mode waits for us
  EXPECT_EQ(t.decisions(), 2);
  EXPECT_EQ(t.missed(), 0);
  EXPECT_EQ(t.late(), 0);
}

TEST(DecisionTiming, SynchModeCountsStepWithoutThinkAsMissed) {
  TimingConfig c;
  c.synch_mode = true;
  DecisionTiming t(c);
  t.on_sense_body(1, ViewWidth::Normal, 0.0);
  t.on_sense_body(2, ViewWidth::Normal, 10.0);   // no decision for step 1
  EXPECT_EQ(t.missed(), 1);
}

TEST(DecisionTiming, NormalModeDecidesWhenTheDueSeeArrives) {
  DecisionTiming t(normal_mode());
  t.on_sense_body(1, ViewWidth::Narrow, 100.0);
  EXPECT_TRUE(t.see_expected());
  ASSERT_TRUE(t.deadline_ms().has_value());
  EXPECT_GT(*t.deadline_ms(), 100.0);            // wait for the see
  EXPECT_FALSE(t.deadline_reached(101.0));
  EXPECT_TRUE(t.on_see(1, 103.0));
  t.on_decided(103.5, DecisionTrigger::See);
  EXPECT_FALSE(t.pending());
  EXPECT_FALSE(t.deadline_ms().has_value());
  EXPECT_EQ(t.late(), 0);
}

TEST(DecisionTiming, NormalModeNoSeeDueDecidesRightAfterSenseBody) {
  DecisionTiming t(normal_mode());
  // Anchor the see counter: a see with normal view comes every second step.
  t.on_sense_body(1, ViewWidth::Normal, 0.0);
  ASSERT_TRUE(t.on_see(1, 2.0));
  t.on_decided(2.0, DecisionTrigger::See);
  t.on_sense_body(2, ViewWidth::Normal, 100.0);
  EXPECT_FALSE(t.see_expected());
  ASSERT_TRUE(t.deadline_ms().has_value());
  EXPECT_DOUBLE_EQ(*t.deadline_ms(), 100.0);     // nothing to wait for
  EXPECT_TRUE(t.deadline_reached(100.0));
  t.on_decided(100.2, DecisionTrigger::Deadline);
  t.on_sense_body(3, ViewWidth::Normal, 200.0);
  EXPECT_TRUE(t.see_expected());                 // the counter reached the period again
  EXPECT_FALSE(t.deadline_reached(200.5));
  EXPECT_EQ(t.missed(), 0);
}

TEST(DecisionTiming, NormalModeSeeNotArrivingFallsBackToDeadline) {
  DecisionTiming t(normal_mode());
  t.on_sense_body(1, ViewWidth::Narrow, 0.0);
  ASSERT_TRUE(t.see_expected());
  const double d = *t.deadline_ms();
  EXPECT_FALSE(t.deadline_reached(d - 0.1));
  EXPECT_TRUE(t.deadline_reached(d));
  t.on_decided(d, DecisionTrigger::Deadline);
  EXPECT_EQ(t.decisions(), 1);
  // The see never came: the next step still expects one.
  t.on_sense_body(2, ViewWidth::Narrow, 100.0);
  EXPECT_TRUE(t.see_expected());
  EXPECT_EQ(t.missed(), 0);
}

TEST(DecisionTiming, LateSeeMakesTheWaitLonger) {
  DecisionTiming t(normal_mode());
  t.on_sense_body(1, ViewWidth::Narrow, 0.0);
  t.on_see(1, 3.0);
  t.on_decided(3.0, DecisionTrigger::See);
  t.on_sense_body(2, ViewWidth::Narrow, 100.0);
  const double wait_before = t.see_wait_ms();
  const double d = *t.deadline_ms();
  t.on_decided(d, DecisionTrigger::Deadline);
  // The see shows up after we gave up: it does not trigger a second decision.
  const double late_at = 100.0 + wait_before + 10.0;
  EXPECT_FALSE(t.on_see(2, late_at));
  EXPECT_EQ(t.late_sees(), 1);
  EXPECT_GT(t.see_wait_ms(), wait_before);
  EXPECT_GE(t.see_wait_ms(), late_at - 100.0);
  t.on_sense_body(3, ViewWidth::Narrow, 200.0);
  EXPECT_GE(*t.deadline_ms() - 200.0, late_at - 100.0);
}

TEST(DecisionTiming, WaitAdaptsDownToObservedDelays) {
  DecisionTiming t(normal_mode());
  for (int i = 1; i <= 50; ++i) {
    t.on_sense_body(i, ViewWidth::Narrow, i * 100.0);
    ASSERT_TRUE(t.on_see(i, i * 100.0 + 2.0));
    t.on_decided(i * 100.0 + 2.0, DecisionTrigger::See);
  }
  EXPECT_LT(t.see_wait_ms(), TimingConfig{}.initial_see_wait_ms);
  EXPECT_GE(t.see_wait_ms(), 2.0);
}

TEST(DecisionTiming, CounterFollowsViewWidthAndReanchorsOnSee) {
  DecisionTiming t(normal_mode());
  t.on_sense_body(1, ViewWidth::Wide, 0.0);
  t.on_see(1, 1.0);
  t.on_decided(1.0, DecisionTrigger::See);
  t.on_sense_body(2, ViewWidth::Wide, 100.0);
  EXPECT_FALSE(t.see_expected());
  t.on_decided(100.0, DecisionTrigger::Deadline);
  t.on_sense_body(3, ViewWidth::Wide, 200.0);
  EXPECT_FALSE(t.see_expected());
  // An unexpected see re-anchors the phase.
  EXPECT_TRUE(t.on_see(3, 201.0));
  EXPECT_EQ(t.unexpected_sees(), 1);
  t.on_decided(201.0, DecisionTrigger::See);
  t.on_sense_body(4, ViewWidth::Wide, 300.0);
  EXPECT_FALSE(t.see_expected());
  t.on_decided(300.0, DecisionTrigger::Deadline);
  t.on_sense_body(5, ViewWidth::Narrow, 400.0);  // narrowed: counter 2 >= period 1
  EXPECT_TRUE(t.see_expected());
}

TEST(DecisionTiming, MissedAndLateDecisions) {
  DecisionTiming t(normal_mode());
  t.on_sense_body(1, ViewWidth::Normal, 0.0);
  t.on_sense_body(2, ViewWidth::Normal, 100.0);  // step 1 had no decision
  EXPECT_EQ(t.missed(), 1);
  t.on_decided(95.0 + 100.0, DecisionTrigger::Deadline);  // 95 ms after sense_body: late
  EXPECT_EQ(t.late(), 1);
  t.on_sense_body(5, ViewWidth::Normal, 400.0);  // steps 3 and 4 never arrived
  EXPECT_EQ(t.missed(), 3);
  t.on_decided(401.0, DecisionTrigger::Deadline);
  t.on_decided(402.0, DecisionTrigger::Deadline);  // a second decision in a step is ignored
  EXPECT_EQ(t.decisions(), 2);
}

TEST(DecisionTiming, StoppedCycleStepsAreStepsToo) {
  DecisionTiming t(normal_mode());
  for (int i = 0; i < 5; ++i) {
    t.on_sense_body(0, ViewWidth::Normal, i * 100.0);  // before_kick_off: time frozen at 0
    t.on_decided(i * 100.0 + 1.0, DecisionTrigger::Deadline);
  }
  EXPECT_EQ(t.decisions(), 5);
  EXPECT_EQ(t.missed(), 0);
}

TEST(DecisionTiming, SeeBeforeTheFirstSenseBodyOnlyAnchors) {
  DecisionTiming t(normal_mode());
  EXPECT_FALSE(t.on_see(0, 0.0));
  EXPECT_FALSE(t.pending());
  t.on_sense_body(1, ViewWidth::Normal, 100.0);  // counter 1 < 2: no see due
  EXPECT_FALSE(t.see_expected());
  EXPECT_FALSE(t.on_see(0, 101.0));              // stale see of an older cycle
  EXPECT_TRUE(t.pending());
}

TEST(DecisionTiming, SwitchingToSynchModeKeepsTheCounts) {
  DecisionTiming t(normal_mode());
  t.on_sense_body(1, ViewWidth::Normal, 0.0);
  t.on_decided(1.0, DecisionTrigger::Deadline);
  t.set_synch_mode(true);
  EXPECT_TRUE(t.synch_mode());
  t.on_sense_body(2, ViewWidth::Normal, 100.0);
  EXPECT_FALSE(t.deadline_ms().has_value());  // now it waits for (think)
  EXPECT_TRUE(t.on_think(160.0));
  t.on_decided(161.0, DecisionTrigger::Think);
  EXPECT_EQ(t.decisions(), 2);
  EXPECT_EQ(t.missed(), 0);
}

TEST(DecisionTiming, SynchModeAnswerAfterTheServersPatienceIsLate) {
  TimingConfig c;
  c.synch_mode = true;
  DecisionTiming t(c);
  t.on_sense_body(1, ViewWidth::Normal, 0.0);
  ASSERT_TRUE(t.on_think(60.0));
  t.on_decided(60.0 + 1100.0, DecisionTrigger::Think);
  EXPECT_EQ(t.late(), 1);
  EXPECT_DOUBLE_EQ(t.last_decision_delay_ms(), 1100.0);
}

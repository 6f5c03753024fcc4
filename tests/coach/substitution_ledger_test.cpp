// The server's substitution limits as the coach keeps them (rcssserver 19 OnlineCoach rules).
#include <gtest/gtest.h>

#include <fullback/coach/substitution_ledger.h>

namespace fullback::coach {
namespace {

SubstitutionLedger ledger(int pt_max = 1, int subs_max = 3, bool allow_mult_default = false) {
  ServerParams sp;
  sp.half_time = 300;  // 3000 cycles
  sp.nr_normal_halfs = 2;
  sp.nr_extra_halfs = 0;
  PlayerParams pp;
  pp.pt_max = pt_max;
  pp.subs_max = subs_max;
  pp.allow_mult_default_type = allow_mult_default;
  SubstitutionLedger l;
  l.set_params(sp, pp, 18);
  for (int u = 1; u <= 11; ++u) l.set_present(u, true);
  return l;
}

TEST(SubstitutionLedger, BeforeKickOffAnyNumberOfChangesButPtMaxOnTheField) {
  auto l = ledger();
  for (int u = 1; u <= 11; ++u) {
    ASSERT_EQ(l.check(u, u, PlayMode::BeforeKickOff, 0), Refusal::None);
    l.on_type_changed(u, u, 0);
  }
  l.on_type_changed(5, 12, 0);  // changing again before kick-off costs nothing
  EXPECT_EQ(l.subs_used(), 0);
  EXPECT_EQ(l.check(2, 3, PlayMode::BeforeKickOff, 0), Refusal::MaxOnField);  // player 3 has type 3
  EXPECT_EQ(l.check(2, 5, PlayMode::BeforeKickOff, 0), Refusal::None);        // 5 left type 5
  EXPECT_EQ(l.check(3, 3, PlayMode::BeforeKickOff, 0), Refusal::None);        // his own type again
}

TEST(SubstitutionLedger, PlayersNeverChangedHoldNoTypeBeforeKickOff) {
  auto l = ledger();
  // Everybody starts as type 0, but until the kick-off assignment the server counts only the
  // players it changed: type 0 is still free for one of them.
  EXPECT_EQ(l.check(1, 0, PlayMode::BeforeKickOff, 0), Refusal::None);
  l.on_type_changed(1, 0, 0);
  EXPECT_EQ(l.check(2, 0, PlayMode::BeforeKickOff, 0), Refusal::MaxOnField);
  auto m = ledger(1, 3, true);  // allow_mult_default_type: type 0 for anyone
  m.on_type_changed(1, 0, 0);
  EXPECT_EQ(m.check(2, 0, PlayMode::BeforeKickOff, 0), Refusal::None);
}

TEST(SubstitutionLedger, AfterKickOffSubsMaxAndTypesUsedOnce) {
  auto l = ledger();
  for (int u = 1; u <= 11; ++u) l.on_type_changed(u, u - 1, 0);  // types 0..10
  l.on_time(1);
  ASSERT_TRUE(l.kicked_off());
  EXPECT_EQ(l.check(2, 11, PlayMode::PlayOn, 100), Refusal::PlayOn);
  EXPECT_EQ(l.check(2, 1, PlayMode::Goal_l, 100), Refusal::NoneLeftOfType);  // on the field at kick-off
  EXPECT_EQ(l.check(2, 18, PlayMode::Goal_l, 100), Refusal::OutOfRange);
  EXPECT_EQ(l.check(2, -1, PlayMode::Goal_l, 100), Refusal::OutOfRange);
  EXPECT_EQ(l.check(2, 11, PlayMode::Goal_l, 100), Refusal::None);
  l.on_type_changed(2, 11, 100);
  EXPECT_EQ(l.subs_used(), 1);
  // Type 1 left the field with player 2, but it was used in this game: still not available.
  EXPECT_EQ(l.check(3, 1, PlayMode::Goal_l, 100), Refusal::NoneLeftOfType);
  EXPECT_EQ(l.check(3, 11, PlayMode::Goal_l, 100), Refusal::NoneLeftOfType);
  l.on_type_changed(3, 12, 100);
  l.on_type_changed(4, 13, 100);
  EXPECT_EQ(l.subs_left(), 0);
  EXPECT_EQ(l.check(5, 14, PlayMode::Goal_l, 100), Refusal::NoSubsLeft);
}

TEST(SubstitutionLedger, KickOffAssignmentCountsAsUseNotAsSubstitution) {
  auto l = ledger();
  l.on_type_changed(1, 0, 0);
  // The server gives the others distinct types at the kick-off (time still 0) ...
  for (int u = 2; u <= 11; ++u) l.on_type_changed(u, u - 1, 0);
  l.on_time(1);
  EXPECT_EQ(l.subs_used(), 0);
  EXPECT_EQ(l.check(9, 8, PlayMode::Goal_r, 200), Refusal::NoneLeftOfType);
  EXPECT_EQ(l.check(9, 17, PlayMode::Goal_r, 200), Refusal::None);
}

TEST(SubstitutionLedger, AbsentPlayersAndTheEndOfTheGame) {
  auto l = ledger();
  l.set_present(7, false);
  EXPECT_EQ(l.check(7, 3, PlayMode::BeforeKickOff, 0), Refusal::NoSuchPlayer);
  EXPECT_EQ(l.check(0, 3, PlayMode::BeforeKickOff, 0), Refusal::NoSuchPlayer);
  EXPECT_EQ(l.check(12, 3, PlayMode::BeforeKickOff, 0), Refusal::NoSuchPlayer);
  l.on_time(1);
  EXPECT_EQ(l.check(2, 3, PlayMode::TimeOver, 6000), Refusal::TimeUp);
  EXPECT_EQ(l.check(2, 17, PlayMode::Goal_l, 5999), Refusal::None);
}

TEST(SubstitutionLedger, BudgetForListsExactlyTheAcceptedTypes) {
  auto l = ledger();
  for (int u = 1; u <= 11; ++u) l.on_type_changed(u, u + 6, 0);  // types 7..17
  l.on_time(1);
  const TypeBudget b = l.budget_for(4, PlayMode::Goal_l, 300);
  for (int t = 0; t < 18; ++t) EXPECT_EQ(b.available(t), t <= 6) << t;
  EXPECT_FALSE(l.budget_for(4, PlayMode::PlayOn, 300).available(0));
}

TEST(SubstitutionLedger, RepliesMapToRefusals) {
  EXPECT_EQ(refusal_from_reply("no_subs_left"), Refusal::NoSubsLeft);
  EXPECT_EQ(refusal_from_reply("max_of_that_type_on_field"), Refusal::MaxOnField);
  EXPECT_EQ(refusal_from_reply("no_left_of_that_type"), Refusal::NoneLeftOfType);
  EXPECT_EQ(refusal_from_reply("cannot_sub_while_playon"), Refusal::PlayOn);
  EXPECT_EQ(refusal_from_reply("eye"), Refusal::None);
  EXPECT_EQ(refusal_name(Refusal::NoSuchPlayer), "no_such_player");
}

TEST(SubstitutionLedger, BadNumbersAreIgnored) {
  auto l = ledger();
  l.on_type_changed(0, 3, 0);
  l.on_type_changed(12, 3, 0);
  l.on_type_changed(3, 99, 0);
  l.on_type_changed(3, -5, 0);
  EXPECT_FALSE(l.substituted(3));
  EXPECT_EQ(l.type_of(3), 0);
  EXPECT_EQ(l.type_of(0), -1);
}

}  // namespace
}  // namespace fullback::coach

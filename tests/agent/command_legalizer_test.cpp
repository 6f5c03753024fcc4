#include <fullback/agent/command_legalizer.h>

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

using namespace fullback;
using fullback::agent::LegalityContext;
using fullback::agent::legalize;

TEST(CommandLegalizer, ClipsArgumentsIntoRange) {
  CommandSet c;
  c.body = Dash{150, -250};
  c.turn_neck = TurnNeck{400};
  const auto r = legalize(c, LegalityContext{});
  const auto& d = std::get<Dash>(c.body);
  EXPECT_DOUBLE_EQ(d.power, 100);
  EXPECT_DOUBLE_EQ(d.dir, -180);
  EXPECT_DOUBLE_EQ(c.turn_neck->moment, 180);
  EXPECT_EQ(r.clipped, 3);
  EXPECT_EQ(r.dropped, 0);
}

TEST(CommandLegalizer, UsesServerLimits) {
  ServerParams sp;
  sp.min_dash_power = -100;
  LegalityContext ctx;
  ctx.limits = agent::limits_from(sp);
  CommandSet c;
  c.body = Dash{-80, 0};
  legalize(c, ctx);
  EXPECT_DOUBLE_EQ(std::get<Dash>(c.body).power, -80);
}

TEST(CommandLegalizer, DropsNonFiniteCommands) {
  CommandSet c;
  c.body = Turn{std::numeric_limits<double>::quiet_NaN()};
  c.turn_neck = TurnNeck{std::numeric_limits<double>::infinity()};
  const auto r = legalize(c, LegalityContext{});
  EXPECT_FALSE(c.has_body());
  EXPECT_FALSE(c.turn_neck);
  EXPECT_EQ(r.dropped, 2);
}

TEST(CommandLegalizer, LegDashOnlyAfterKickOrCatchInProtocol18Plus) {
  LegalityContext ctx;
  CommandSet kick;
  kick.body = Kick{50, 0};
  kick.leg_dash_after_kick = BipedalDash{LegCommand{100, 0}, LegCommand{50, 0}};
  legalize(kick, ctx);
  EXPECT_TRUE(kick.leg_dash_after_kick);

  CommandSet turn;
  turn.body = Turn{30};
  turn.leg_dash_after_kick = BipedalDash{LegCommand{100, 0}, std::nullopt};
  EXPECT_EQ(legalize(turn, ctx).dropped, 1);
  EXPECT_FALSE(turn.leg_dash_after_kick);     // a turn marks the legs: it would be ignored
  EXPECT_TRUE(std::holds_alternative<Turn>(turn.body));

  ctx.protocol_version = 17;
  CommandSet old = kick;
  legalize(old, ctx);
  EXPECT_FALSE(old.leg_dash_after_kick);
}

TEST(CommandLegalizer, LoneLegDashBecomesTheBodyCommand) {
  CommandSet c;
  c.leg_dash_after_kick = BipedalDash{std::nullopt, LegCommand{120, 0}};
  legalize(c, LegalityContext{});
  ASSERT_TRUE(std::holds_alternative<BipedalDash>(c.body));
  EXPECT_DOUBLE_EQ(std::get<BipedalDash>(c.body).right->power, 100);
  EXPECT_FALSE(c.leg_dash_after_kick);
}

TEST(CommandLegalizer, CatchIsForTheGoalieOnly) {
  LegalityContext ctx;
  CommandSet c;
  c.body = Catch{120};
  legalize(c, ctx);
  EXPECT_FALSE(c.has_body());
  ctx.goalie = true;
  c.body = Catch{120};
  legalize(c, ctx);
  ASSERT_TRUE(std::holds_alternative<Catch>(c.body));
  EXPECT_DOUBLE_EQ(std::get<Catch>(c.body).dir, 90);
}

TEST(CommandLegalizer, FrozenPlayerSendsNoBodyCommand) {
  LegalityContext ctx;
  ctx.frozen = true;
  CommandSet c;
  c.body = Dash{100, 0};
  c.turn_neck = TurnNeck{10};
  legalize(c, ctx);
  EXPECT_FALSE(c.has_body());
  EXPECT_TRUE(c.turn_neck);  // the neck still turns
}

TEST(CommandLegalizer, SayMustFitTheAlphabetAndLength) {
  EXPECT_TRUE(agent::sayable("ab(1).+*/?", 10));
  EXPECT_FALSE(agent::sayable("abcdefghijk", 10));
  EXPECT_FALSE(agent::sayable("a\"b", 10));
  EXPECT_FALSE(agent::sayable("", 10));
  CommandSet c;
  c.say = Say{FixedText<128>("hello world!")};
  legalize(c, LegalityContext{});
  EXPECT_FALSE(c.say);
}

TEST(CommandLegalizer, SynchSeeHasNoLowQuality) {
  CommandSet c;
  c.change_view = ChangeView{ViewWidth::Wide, ViewQuality::Low};
  legalize(c, LegalityContext{});
  ASSERT_TRUE(c.change_view);
  EXPECT_EQ(c.change_view->width, ViewWidth::Wide);
  EXPECT_FALSE(c.change_view->quality);
}

TEST(CommandLegalizer, PointtoAndAttention) {
  LegalityContext ctx;
  ctx.self_unum = 7;
  ctx.arm_movable = 3;
  CommandSet c;
  c.arm = PointTo{10, 20};
  c.attention = AttentionTo{true, 7};
  legalize(c, ctx);
  EXPECT_TRUE(std::holds_alternative<std::monostate>(c.arm));
  EXPECT_TRUE(std::holds_alternative<std::monostate>(c.attention));
  ctx.arm_movable = 0;
  c.arm = PointTo{10, 20};
  c.attention = AttentionTo{false, 7};
  legalize(c, ctx);
  EXPECT_TRUE(std::holds_alternative<PointTo>(c.arm));
  EXPECT_TRUE(std::holds_alternative<AttentionTo>(c.attention));
}

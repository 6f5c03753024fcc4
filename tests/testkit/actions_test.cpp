#include <gtest/gtest.h>

#include <fullback/sdk/actions.h>
#include <fullback/sdk/behaviours.h>
#include <fullback/testkit/scenario.h>

namespace {

using namespace fullback;
using testkit::Scenario;

TEST(Actions, FirstBodyCommandWins) {
  const auto s = Scenario{};
  const WorldView w = s.view();
  CommandSet out;
  Actions act(out, w);
  EXPECT_TRUE(act.dash(80));
  EXPECT_FALSE(act.turn(30));
  EXPECT_FALSE(act.kick(100, 0));
  ASSERT_TRUE(std::holds_alternative<Dash>(out.body));
  act.turn_neck(10);
  act.turn_neck(20);
  EXPECT_DOUBLE_EQ(out.turn_neck->moment, 20.0) << "non-body commands: last writer wins";
}

TEST(Actions, TurnToAccountsForInertia) {
  const auto s = Scenario{}.self(1, {0, 0}, 0.0, {0.2, 0});  // moving at 0.2 m/cycle
  const WorldView w = s.view();
  CommandSet out;
  Actions act(out, w);
  act.turn_to({0, 10});
  EXPECT_NEAR(std::get<Turn>(out.body).moment, 90.0 * (1 + 5.0 * 0.2), 1e-9);
}

TEST(Actions, KickToVelocityFromTheBallAtTheFeet) {
  // Ball straight ahead at the closest distance: full kick power rate 0.027 (less 25% of
  // the distance term is zero here), so speed 1.35 needs power 50.
  const double d = 0.3 + 0.085;
  const auto s = Scenario{}.self(1, {0, 0}, 0.0).ball({d, 0});
  const WorldView w = s.view();
  CommandSet out;
  Actions act(out, w);
  ASSERT_TRUE(act.kick_to({10, 0}, 1.35));
  EXPECT_NEAR(std::get<Kick>(out.body).power, 50.0, 1e-9);
  EXPECT_NEAR(std::get<Kick>(out.body).dir, 0.0, 1e-9);
}

TEST(Actions, ViewDecisionAccountsForThisCyclesTurn) {
  const auto s = Scenario{}.self(1, {0, 0}, 0.0).neck(0);
  const WorldView w = s.view();
  CommandSet out;
  Actions act(out, w);
  act.turn(30);  // standing still: the body turns 30
  ViewDecision d;
  d.width = ViewWidth::Wide;
  d.turn_neck = true;
  d.face_dir = 60;
  apply_view_decision(d, act);
  EXPECT_NEAR(out.turn_neck->moment, 30.0, 1e-9);
  EXPECT_EQ(out.change_view->width, ViewWidth::Wide);
}

TEST(KickDecision, Label) {
  KickDecision d;
  d.category = KickDecision::Category::Pass;
  d.target_unum = 7;
  d.description = KickDescription::ThroughPass;
  d.target = {20, -5};
  d.first_kick_dir = 12;
  d.first_kick_speed = 2.5;
  EXPECT_EQ(d.label(), "pass 7 (through pass) -> (20.0, -5.0) dir 12.0 speed 2.50");
}

TEST(KickDecision, DescriptionNamesRoundTripAndMapToTheirCategory) {
  for (int i = 0; i <= static_cast<int>(KickDescription::Clear); ++i) {
    const auto d = static_cast<KickDescription>(i);
    EXPECT_EQ(parse_kick_description(kick_description_name(d)), d) << i;
  }
  EXPECT_EQ(parse_kick_description("fallback clear"), std::nullopt);
  EXPECT_EQ(kick_description_category(KickDescription::Cross), KickCategory::Pass);
  EXPECT_EQ(kick_description_category(KickDescription::Hold), KickCategory::Hold);
  EXPECT_EQ(kick_description_category(KickDescription::Clear), KickCategory::Clear);
  KickDecision none;
  EXPECT_EQ(none.label(), "none -> (0.0, 0.0) dir 0.0 speed 0.00");
}

}  // namespace

// The tactical view plugin: which width, and where the face points.
#include <gtest/gtest.h>

#include <cmath>

#include <fullback/sdk/geom/angle.h>
#include <fullback/testkit/run_decision.h>

#include "view_staleness.h"

FULLBACK_DECLARE_PLUGIN(view, tactical);

namespace {

using namespace fullback;
using testkit::Scenario;

const PluginDescriptor& plugin() { return fullback_plugin_descriptor_view_tactical(); }

ViewDecision decide(const Scenario& s, const std::string& params = "") {
  const auto d = testkit::run_decision(plugin(), testkit::params_for(plugin(), params), s);
  EXPECT_TRUE(d.view.has_value());
  return *d.view;
}

double half_cone(ViewWidth w) { return visible_angle_deg(w) * 0.5; }

TEST(TacticalView, CloseBallStaysInANarrowView) {
  const auto s = Scenario{}.self(6, {0, 0}, 0.0).ball({5, 5}).teammate(7, {5.5, 5.5});
  const ViewDecision v = decide(s);
  EXPECT_EQ(v.width, ViewWidth::Narrow);
  ASSERT_TRUE(v.turn_neck);
  EXPECT_LE(angle_diff_deg(v.face_dir, 45.0), half_cone(ViewWidth::Narrow) - 10.0 + 1e-9);
}

TEST(TacticalView, StaleBallIsLookedFor) {
  // Ball 29 m away at -31 deg, unseen for 5 cycles; a teammate is on it (not ours to chase).
  const auto s = Scenario{}.self(6, {0, 0}, 0.0).neck(90).ball({25, -15}, {}, 5).teammate(7, {24.5, -15});
  const ViewDecision v = decide(s);
  EXPECT_EQ(v.width, ViewWidth::Normal);
  const double ball_dir = Vec2{25, -15}.dir_deg();
  EXPECT_LE(angle_diff_deg(v.face_dir, ball_dir), half_cone(ViewWidth::Normal) - 10.0 + 1e-9);
  // Seen this cycle, the same ball is not tracked: the plugin scans away from the face it has
  // (the map starts all stale, so any direction but the one just seen).
  const auto fresh = Scenario{}.self(6, {0, 0}, 0.0).neck(90).ball({25, -15}, {}, 0).teammate(7, {24.5, -15});
  const ViewDecision f = decide(fresh, "pitch_check = false");
  EXPECT_GT(angle_diff_deg(f.face_dir, 90.0), 45.0);
}

TEST(TacticalView, FastestToTheBallKeepsItInView) {
  // Ball 25 m away, rolling to us; no teammate near it: we will intercept, so keep it in view.
  const auto s = Scenario{}.self(6, {0, 0}, 0.0).neck(-90).ball({-5, 25}, {0, -1}).opponent(9, {-10, 34});
  const ViewDecision v = decide(s);
  const double ball_dir = Vec2{-5, 24}.dir_deg();
  // 102 deg: the neck reaches at most 90, so the ball sits near the cone's edge but inside it.
  EXPECT_LE(angle_diff_deg(v.face_dir, ball_dir), half_cone(v.width));
  // Not tracking the fastest: it scans instead.
  const ViewDecision off = decide(s, "track_fastest = false");
  EXPECT_GT(angle_diff_deg(off.face_dir, v.face_dir), 1.0);
}

/// One plugin object over three cycles: looking right (+90), then ahead (0), then it decides.
double third_face(double first_face) {
  const testkit::TestContext ctx;
  auto obj = testkit::create_plugin(plugin(), testkit::params_for(plugin(), "pitch_check = false"), ctx);
  const auto at = [&](int t, double neck) {
    return testkit::decide_once(*obj, Scenario{}.time(t).self(6, {0, 0}, 0.0).neck(neck).ball({30, 0}).teammate(7, {29.5, 0}));
  };
  at(1, first_face);
  at(2, 0.0);
  const auto d = at(3, 0.0);
  EXPECT_TRUE(d.view);
  return d.view->face_dir;
}

TEST(TacticalView, ScansTheLeastRecentlySeenSide) {
  EXPECT_LT(third_face(90.0), -45.0);   // the right was seen at cycle 1, ahead at 2: look left
  EXPECT_GT(third_face(-90.0), 45.0);   // and the other way round
}

TEST(TacticalView, WidthFollowsBallDistance) {
  EXPECT_EQ(decide(Scenario{}.self(6, {0, 0}).ball({45, 0}).teammate(9, {44, 0})).width, ViewWidth::Wide);
  EXPECT_EQ(decide(Scenario{}.self(6, {0, 0}).ball({30, 0}).teammate(9, {29, 0})).width, ViewWidth::Normal);
  EXPECT_EQ(decide(Scenario{}.self(6, {0, 0}).ball({12, 0}).teammate(9, {11.5, 0})).width, ViewWidth::Narrow);
  EXPECT_EQ(decide(Scenario{}.self(6, {0, 0}).ball({12, 0}).play_mode(PlayMode::BeforeKickOff)).width, ViewWidth::Wide);
  EXPECT_EQ(decide(Scenario{}.self(6, {0, 0}).ball({30, 0}).teammate(9, {29, 0}), "wide_dist = 25").width, ViewWidth::Wide);
}

TEST(TacticalView, LooksWhereOurKickSendsTheBall) {
  const testkit::TestContext ctx;
  auto obj = testkit::create_plugin(plugin(), testkit::params_for(plugin(), "feel_ball = false"), ctx);
  auto& view = dynamic_cast<ViewBehaviour&>(*obj);
  const auto s = Scenario{}.self(10, {0, 0}, 0.0).ball({0.6, 0}).teammate(11, {10, 20});
  CommandSet body;
  body.body = Kick{100, 80};  // kicks the ball to the left of the body, towards +y
  const ViewDecision v = view.decide(s.view(), body, nullptr);
  EXPECT_GT(v.face_dir, 45.0);
  const ViewDecision plain = view.decide(s.view(), CommandSet{}, nullptr);
  EXPECT_LT(angle_diff_deg(plain.face_dir, 0.0), 45.0);  // ball at the feet: tracked
}

// A kick that keeps the ball at the feet (holding it) needs no following: the ball is sensed
// anyway, so the holder scans. Near the touchline, facing it, that is the pitch side.
TEST(TacticalView, HoldingKickScansInsteadOfFollowingTheBall) {
  const testkit::TestContext ctx;
  auto obj = testkit::create_plugin(plugin(), {}, ctx);
  auto& view = dynamic_cast<ViewBehaviour&>(*obj);
  const auto s = Scenario{}.self(9, {8, -31}, -52.5).ball(Vec2{8, -31} + Vec2::polar(0.6, -52.5)).opponent(5, {16, -28});
  CommandSet hold;
  hold.body = Kick{5, 0};  // a nudge along the body: the ball stays within a metre or two
  const ViewDecision v = view.decide(s.view(), hold, nullptr);
  EXPECT_GT(angle_diff_deg(v.face_dir, -52.5), 45.0) << "face " << v.face_dir << ": looks at the pitch, not at the ball";
  auto off = testkit::create_plugin(plugin(), testkit::params_for(plugin(), "feel_ball = false"), ctx);
  const ViewDecision followed = dynamic_cast<ViewBehaviour&>(*off).decide(s.view(), hold, nullptr);
  EXPECT_LT(angle_diff_deg(followed.face_dir, -52.5), 45.0) << "without feel_ball the kicked ball is followed";
}

// The kick slot turned the neck towards its planned pass target: the view keeps it.
TEST(TacticalView, KeepsTheNeckTheKickSlotChose) {
  const testkit::TestContext ctx;
  const auto s = Scenario{}.self(10, {0, 0}, 0.0).ball({0.6, 0}).teammate(11, {10, 20});
  CommandSet cmds;
  cmds.body = Turn{10};
  cmds.turn_neck = TurnNeck{60};
  auto obj = testkit::create_plugin(plugin(), {}, ctx);
  const ViewDecision v = dynamic_cast<ViewBehaviour&>(*obj).decide(s.view(), cmds, nullptr);
  EXPECT_FALSE(v.turn_neck);
  auto off = testkit::create_plugin(plugin(), testkit::params_for(plugin(), "kick_neck = false"), ctx);
  EXPECT_TRUE(dynamic_cast<ViewBehaviour&>(*off).decide(s.view(), cmds, nullptr).turn_neck);
  // Not holding the ball (a neck from elsewhere): the view decides as usual.
  const auto far = Scenario{}.self(10, {0, 0}, 0.0).ball({8, 0}).teammate(11, {10, 20});
  EXPECT_TRUE(dynamic_cast<ViewBehaviour&>(*obj).decide(far.view(), cmds, nullptr).turn_neck);
}

// A ball within the visible distance is sensed whatever the face: the neck scans instead.
TEST(TacticalView, BallWithinTheVisibleDistanceFreesTheNeck) {
  // Self near the top touchline (+y off the pitch), ball 1.5 m towards the touchline.
  const auto s = Scenario{}.self(6, {0, 30}, 0.0).ball({0, 31.5}).opponent(9, {3, 31});
  const ViewDecision felt = decide(s);
  EXPECT_GT(angle_diff_deg(felt.face_dir, 90.0), 60.0) << "scans the pitch side";
  const ViewDecision tracked = decide(s, "feel_ball = false");
  EXPECT_LE(angle_diff_deg(tracked.face_dir, 90.0), half_cone(tracked.width));
}

// Holding the ball, the scan leans towards their goal.
TEST(TacticalView, HolderScansTowardsTheirGoal) {
  // Facing -y (just seen): behind (-180) and ahead (0) are equally stale and both in the neck's
  // reach; unweighted the scan takes the first (behind), the holder's weight turns it ahead.
  const auto s = Scenario{}.self(6, {0, 0}, -90.0).ball({0, -0.6}).opponent(9, {-20, 10});
  const ViewDecision plain = decide(s, "holder_scan_forward = 0");
  const ViewDecision ahead = decide(s);
  EXPECT_GT(angle_diff_deg(plain.face_dir, 0.0), 90.0);
  EXPECT_LT(angle_diff_deg(ahead.face_dir, 0.0), angle_diff_deg(plain.face_dir, 0.0) - 45.0);
}

TEST(TacticalView, StalenessMapAgesAndMarks) {
  view::StalenessMap m;
  m.mark_seen(0.0, 30.0);
  EXPECT_EQ(m.count_at(0.0), 0);
  EXPECT_EQ(m.count_at(90.0), 100);
  m.age();
  EXPECT_EQ(m.count_at(10.0), 1);
  EXPECT_EQ(view::StalenessMap::sector_of(180.0), view::StalenessMap::sector_of(-180.0));
  EXPECT_EQ(view::StalenessMap::sector_of(-177.0), 0);
}

void expect_param_error(const std::string& toml, const std::string& part) {
  const testkit::TestContext ctx;
  try {
    testkit::create_plugin(plugin(), testkit::params_for(plugin(), toml, "config/roles/mid.toml"), ctx);
    FAIL() << "expected ParamError for " << toml;
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(TacticalView, ParameterErrorsAreReported) {
  expect_param_error("near_dist = -3", "config/roles/mid.toml:1:13: key 'near_dist' for view plugin 'tactical'");
  expect_param_error("stale_count = 5\nlost_count = 4", "config/roles/mid.toml:2:14: key 'lost_count' for view plugin 'tactical' must be greater than stale_count");
  expect_param_error("narrow_dist = 30\nwide_dist = 20", "wide_dist for view plugin 'tactical' must not be below narrow_dist");
  expect_param_error("follow_kick = 1", "must be a bool");
  expect_param_error("neck_speed = 3", "unknown key 'neck_speed'");
}

}  // namespace

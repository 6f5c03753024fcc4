// The tactical view guided by a pass predictor (guide_predictor): the holder looks at the
// predicted receiver when he is stale, scans as usual when he is fresh, and a missing predictor is
// a load-time error. The predictor is the real dnn plugin on a hand-written weights file
// (tests/data/view/receiver_guide.v1.txt: receiver 9 for a holder at y = 0, 10 at y = 10).
#include <gtest/gtest.h>

#include <functional>
#include <memory>

#include <fullback/sdk/geom/angle.h>
#include <fullback/testkit/run_decision.h>

FULLBACK_DECLARE_PLUGIN(view, tactical);
FULLBACK_DECLARE_PLUGIN(predictor, dnn);

namespace {

using namespace fullback;
using testkit::Scenario;

const PluginDescriptor& view_plugin() { return fullback_plugin_descriptor_view_tactical(); }

struct Guided {
  testkit::TestContext ctx{"midfielder", 7};
  std::unique_ptr<Plugin> predictor;
  std::unique_ptr<Plugin> view;

  explicit Guided(const std::string& weights = "receiver_guide.v1.txt", const std::string& extra = "") {
    const PluginDescriptor& dnn = fullback_plugin_descriptor_predictor_dnn();
    predictor = testkit::create_plugin(
        dnn, testkit::params_for(dnn, "weights = \"" + weights + "\"", FULLBACK_VIEW_TEST_DATA "/predictors.toml"), ctx);
    ctx.add_predictor("receiver", dynamic_cast<const Predictor&>(*predictor));
    view = testkit::create_plugin(view_plugin(), testkit::params_for(view_plugin(), "guide_predictor = \"receiver\"\n" + extra), ctx);
  }
  ViewDecision decide(const Scenario& s, const KickDecision* kick = nullptr) {
    const auto d = testkit::decide_once(*view, s, kick);
    EXPECT_TRUE(d.view);
    return *d.view;
  }
};

ViewDecision plain(const Scenario& s, const KickDecision* kick = nullptr) {
  const testkit::TestContext ctx{"midfielder", 7};
  auto v = testkit::create_plugin(view_plugin(), {}, ctx);
  return *testkit::decide_once(*v, s, kick).view;
}

/// Holder 7 at (0, y) facing +x with the ball at its feet; 9 up the left, 10 ahead right.
Scenario holder(double y, int count9, int count10) {
  return Scenario{}
      .self(7, {0, y}, 0.0)
      .ball({0.5, y})
      .teammate(9, {15, y + 30}, {}, count9)
      .teammate(10, {25, y - 8}, {}, count10)
      .opponent(4, {6, y + 2});
}

bool sees(const ViewDecision& d, Vec2 self, Vec2 target) {
  const double half = visible_angle_deg(d.width) * 0.5;
  return d.turn_neck && std::fabs(angle_diff_deg(d.face_dir, (target - self).dir_deg())) < half;
}

TEST(GuidedView, StaleReceiverIsLookedAtThisCycle) {
  Guided g;
  const auto s = holder(0, 6, 0);
  const ViewDecision d = g.decide(s);
  EXPECT_TRUE(sees(d, {0, 0}, {15, 30})) << "face " << d.face_dir;
  EXPECT_EQ(d.width, ViewWidth::Narrow) << "the narrowest view that reaches him: a see next cycle";
  EXPECT_FALSE(sees(plain(s), {0, 0}, {15, 30})) << "unguided, the holder would not look there";
}

TEST(GuidedView, FreshReceiverLeavesTheNormalScan) {
  Guided g;
  const auto s = holder(0, 1, 0);
  const ViewDecision guided = g.decide(s);
  const ViewDecision unguided = plain(s);
  EXPECT_EQ(guided.width, unguided.width);
  EXPECT_DOUBLE_EQ(guided.face_dir, unguided.face_dir);
}

TEST(GuidedView, TheReceiverIsThePredictorsChoice) {
  // At y = 10 the net predicts 10: he is the stale one looked at, 9 (also stale) is not.
  Guided g;
  const auto s = holder(10, 6, 6);
  const ViewDecision d = g.decide(s);
  EXPECT_TRUE(sees(d, {0, 10}, {25, 2})) << "face " << d.face_dir;
  EXPECT_FALSE(sees(d, {0, 10}, {15, 40}));
}

TEST(GuidedView, StaleCountThresholdComesFromToml) {
  Guided strict("receiver_guide.v1.txt", "guide_stale_count = 8");
  const auto s = holder(0, 6, 0);
  EXPECT_DOUBLE_EQ(strict.decide(s).face_dir, plain(s).face_dir) << "6 cycles is not stale above 8";
}

TEST(GuidedView, NoGuidingWhenTheKickSlotShootsOrWithoutTheBall) {
  Guided g;
  const auto s = holder(0, 6, 0);
  KickDecision shot;
  shot.category = KickDecision::Category::Shoot;
  EXPECT_DOUBLE_EQ(g.decide(s, &shot).face_dir, plain(s, &shot).face_dir);
  Guided h;
  const auto away = Scenario{}.self(7, {0, 0}, 0.0).ball({8, 0}).teammate(9, {15, 30}, {}, 6);
  EXPECT_DOUBLE_EQ(h.decide(away).face_dir, plain(away).face_dir) << "not the holder";
}

std::string load_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const ParamError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(GuidedView, MissingPredictorIsALoadTimeError) {
  const testkit::TestContext empty{"midfielder", 7};
  const std::string msg = load_error([&] {
    testkit::create_plugin(view_plugin(), testkit::params_for(view_plugin(), "guide_predictor = \"receiver\""), empty);
  });
  EXPECT_NE(msg.find("guide_predictor"), std::string::npos) << msg;
  EXPECT_NE(msg.find("receiver"), std::string::npos) << msg;
  EXPECT_NE(msg.find(":1:"), std::string::npos) << "names the line: " << msg;

  const std::string no_head = load_error([] { Guided g("ball_x.v1.txt"); });
  EXPECT_NE(no_head.find("pass_unum"), std::string::npos) << no_head;
}

TEST(GuidedView, TheReceiverOutputComesFromToml) {
  // The test net has only pass_unum: asking for target_unum is a load-time error naming it.
  const std::string msg = load_error([] { Guided g("receiver_guide.v1.txt", "guide_output = \"target_unum\""); });
  EXPECT_NE(msg.find("target_unum"), std::string::npos) << msg;
  EXPECT_NE(msg.find("guide_predictor"), std::string::npos) << msg;
}

}  // namespace

#include <gtest/gtest.h>

#include <fullback/testkit/run_decision.h>

FULLBACK_DECLARE_PLUGIN(view, starter_view);

namespace {

using namespace fullback;
using testkit::Scenario;

const PluginDescriptor& plugin() { return fullback_plugin_descriptor_view_starter_view(); }

TEST(StarterView, LooksAtAVisibleBall) {
  // Ball 20 m away at 45 degrees; body at 0: the neck turns 45 degrees.
  const auto s = Scenario{}.self(5, {0, 0}, 0.0).ball({14.142, 14.142}, {}, 0);
  const auto d = testkit::run_decision(plugin(), {}, s);
  ASSERT_TRUE(d.view);
  EXPECT_EQ(d.view->width, ViewWidth::Normal);
  ASSERT_TRUE(d.commands.turn_neck);
  EXPECT_NEAR(d.commands.turn_neck->moment, 45.0, 0.1);
  EXPECT_FALSE(d.commands.change_view) << "already normal";
}

TEST(StarterView, NarrowsNearTheBall) {
  const auto s = Scenario{}.self(5, {0, 0}).ball({3, 0});
  const auto d = testkit::run_decision(plugin(), {}, s);
  ASSERT_TRUE(d.commands.change_view);
  EXPECT_EQ(d.commands.change_view->width, ViewWidth::Narrow);
}

TEST(StarterView, ScansWideWhenTheBallIsLost) {
  const auto s = Scenario{}.self(5, {0, 0}).ball({20, 0}, {}, 10).time(30);
  const auto d = testkit::run_decision(plugin(), {}, s);
  ASSERT_TRUE(d.view);
  EXPECT_EQ(d.view->width, ViewWidth::Wide);
  ASSERT_TRUE(d.commands.turn_neck);
  EXPECT_NEAR(std::fabs(d.commands.turn_neck->moment), 90.0, 1e-9);
}

// A predictor stub: the ball is expected at (0, -30).
class FixedBallPredictor : public Predictor {
 public:
  FixedBallPredictor() { spec_.output_size = 2; }
  const PredictorSpec& spec() const override { return spec_; }
  void predict(const WorldView&, std::span<double> out) const override { out[0] = 0; out[1] = -30; }

 private:
  PredictorSpec spec_;
};

TEST(StarterView, AsksItsPredictorWhereALostBallIs) {
  FixedBallPredictor pred;
  testkit::TestContext ctx("mid", 5);
  ctx.add_predictor("ball", pred);
  const auto params = testkit::params_for(plugin(), "ball_predictor = \"ball\"");
  const auto s = Scenario{}.self(5, {0, 0}).ball({20, 0}, {}, 10);
  const auto d = testkit::run_decision(plugin(), params, s, &ctx);
  ASSERT_TRUE(d.view);
  EXPECT_NEAR(d.view->face_dir, -90.0, 1e-9);
}

}  // namespace

#include <gtest/gtest.h>

#include <fullback/testkit/run_decision.h>

FULLBACK_DECLARE_PLUGIN(predictor, linear);

namespace {

using namespace fullback;
using testkit::Scenario;

const PluginDescriptor& plugin() { return fullback_plugin_descriptor_predictor_linear(); }

Params weights(const std::string& file) {
  return Params(std::map<std::string, ParamValue, std::less<>>{{"weights", ParamValue{file, SourcePos{"t.toml", 1, 1}}}},
                "predictor plugin 'linear'", SourcePos{"t.toml", 1, 1});
}

TEST(LinearPredictor, ModelAPredictsBallPositionNextCycle) {
  // ball_next_a: (x + vx, y + vy).
  const auto s = Scenario{}.ball({10, 5}, {1.0, -0.5});
  const auto d = testkit::run_decision(plugin(), weights(FULLBACK_TEST_DATA "/models/ball_next_a.txt"), s);
  ASSERT_EQ(d.prediction.size(), 2u);
  EXPECT_DOUBLE_EQ(d.prediction[0], 11.0);
  EXPECT_DOUBLE_EQ(d.prediction[1], 4.5);
}

TEST(LinearPredictor, BadWeightsFileIsAParamError) {
  const testkit::TestContext ctx;
  try {
    testkit::create_plugin(plugin(), weights(FULLBACK_TEST_DATA "/models/broken.txt"), ctx);
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3 has 6 numbers, expected 7"), std::string::npos) << e.what();
  }
  try {
    testkit::create_plugin(plugin(), weights("/nonexistent/w.txt"), ctx);
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open it"), std::string::npos) << e.what();
  }
}

}  // namespace

// The dnn predictor plugin on scenarios: a world state in, named outputs out; what it refuses
// when loading, and the world it reads.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <fullback/sdk/features/layout.h>
#include <fullback/sdk/features/schema.h>
#include <fullback/testkit/run_decision.h>

#include "test_data.h"

FULLBACK_DECLARE_PLUGIN(predictor, dnn);

namespace {

using namespace fullback;
using fullback::dnn::test::data;
using testkit::Scenario;

const PluginDescriptor& plugin() { return fullback_plugin_descriptor_predictor_dnn(); }

Params weights(const std::string& file) {
  return testkit::params_for(plugin(), "weights = \"" + file + "\"", "t.toml");
}

std::unique_ptr<Predictor> make(const std::string& file, const PluginContext& ctx) {
  auto p = testkit::create_plugin(plugin(), weights(file), ctx);
  return std::unique_ptr<Predictor>(dynamic_cast<Predictor*>(p.release()));
}

std::string load_error(const std::string& file) {
  const testkit::TestContext ctx;
  try {
    make(file, ctx);
  } catch (const ParamError& e) {
    return e.what();
  }
  return "";
}

// A file in the test's temporary directory.
std::string write_file(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("fullback_dnn_test_" + name);
  std::ofstream(path) << text;
  return path.string();
}

TEST(DnnPredictor, ReceiverNetNamesTheShirtNumber) {
  const testkit::TestContext ctx;
  const auto pred = make(data("receiver_6x16x13.v1.txt"), ctx);
  const PredictorOutput& unum = pred->require_output("target_unum", OutputKind::Probabilities, 11);
  const PredictorOutput& pos = pred->require_output("target_pos", OutputKind::Values, 2);
  ASSERT_EQ(pred->output_size(), 13u);

  // Ball ahead: shirt 9, p = e^5 / (e^5 + 10).
  auto d = testkit::decide_once(*pred, Scenario{}.self(7, {0, 0}).ball({10, 5}, {1, 0}));
  EXPECT_EQ(unum.argmax_label_int(d.prediction), 9);
  EXPECT_NEAR(unum.of(d.prediction)[8], std::exp(5.0) / (std::exp(5.0) + 10.0), 1e-6);
  double sum = 0;
  for (double p : unum.of(d.prediction)) sum += p;
  EXPECT_NEAR(sum, 1.0, 1e-6);
  EXPECT_NEAR(pos.of(d.prediction)[0], 20.0, 1e-5);
  EXPECT_NEAR(pos.of(d.prediction)[1], 5.0, 1e-5);
  EXPECT_EQ(pos.labels, (std::vector<std::string>{"x", "y"}));

  // Ball behind: shirt 2.
  d = testkit::decide_once(*pred, Scenario{}.self(7, {0, 0}).ball({-20, -3}));
  EXPECT_EQ(unum.argmax_label_int(d.prediction), 2);
  EXPECT_NEAR(pos.of(d.prediction)[0], -10.0, 1e-5);
}

TEST(DnnPredictor, BatchQueryEqualsSingleQueries) {
  const testkit::TestContext ctx;
  const auto pred = make(data("receiver_6x16x13.v1.txt"), ctx);
  std::vector<Scenario> scenarios;
  for (int i = 0; i < 40; ++i) scenarios.push_back(Scenario{}.self(7, {0, 0}).ball({i - 20.0, 0.5 * i}, {0.1 * i, 0}));
  std::vector<WorldView> views;
  for (const auto& s : scenarios) views.push_back(s.view());
  std::vector<double> batch(views.size() * pred->output_size()), one(pred->output_size());
  pred->predict_batch(views, batch);  // 40 > max_batch (32): two network calls
  for (std::size_t i = 0; i < views.size(); ++i) {
    pred->predict(views[i], one);
    for (std::size_t k = 0; k < one.size(); ++k) EXPECT_DOUBLE_EQ(batch[i * one.size() + k], one[k]) << i << " " << k;
  }
}

TEST(DnnPredictor, MissingOrMistypedOutputIsALoadTimeError) {
  const testkit::TestContext ctx;
  const auto pred = make(data("receiver_6x16x13.v1.txt"), ctx);
  const std::string model = "predictor dnn weights " + data("receiver_6x16x13.v1.txt");
  try {
    pred->require_output("category", OutputKind::Probabilities);
    FAIL();
  } catch (const PredictorError& e) {
    EXPECT_EQ(std::string(e.what()), model + " has no output 'category' (it has: target_unum, target_pos)");
  }
  try {
    pred->require_output("target_pos", OutputKind::Probabilities);
    FAIL();
  } catch (const PredictorError& e) {
    EXPECT_EQ(std::string(e.what()), model + ": output 'target_pos' holds values, not probabilities");
  }
  try {
    pred->require_output("target_unum", OutputKind::Probabilities, 12);
    FAIL();
  } catch (const PredictorError& e) {
    EXPECT_EQ(std::string(e.what()), model + ": output 'target_unum' has 11 values, expected 12");
  }
  try {
    ctx.require_predictor("receiver");
    FAIL();
  } catch (const PredictorError& e) {
    EXPECT_EQ(std::string(e.what()),
              "no predictor 'receiver' is configured for role 'test' (add a [predictors.receiver] table to the role file)");
  }
}

TEST(DnnPredictor, ReadsTheFilesWorldUnlessTheTomlSetsOne) {
  testkit::TestContext ctx;
  const auto pred = make(data("receiver_6x16x13.v1.txt"), ctx);
  EXPECT_EQ(pred->spec().world, WorldSource::Fullstate);
  EXPECT_EQ(pred->world(), WorldSource::Fullstate);
  const auto noisy = Scenario{}.self(7, {0, 0}).ball({-10, 0});                              // the caller's world
  const auto full = Scenario{}.source(WorldSource::Fullstate).self(7, {0, 0}).ball({10, 0});  // the truth
  const WorldView caller = noisy.view();
  // No fullstate from the host: the caller's view.
  EXPECT_EQ(world_for(ctx, *pred, caller).source(), WorldSource::Noisy);
  ctx.set_world(WorldSource::Fullstate, &full.state());
  const WorldView w = world_for(ctx, *pred, caller);
  EXPECT_EQ(w.source(), WorldSource::Fullstate);
  std::vector<double> out(pred->output_size());
  pred->predict(w, out);
  EXPECT_EQ(pred->require_output("target_unum", OutputKind::Probabilities).argmax_label_int(out), 9);  // from the FWM ball
  pred->set_world(WorldSource::Noisy);  // `world = "noisy"` in its TOML table
  EXPECT_EQ(world_for(ctx, *pred, caller).source(), WorldSource::Noisy);
}

TEST(DnnPredictor, CppDnnFilesLoadWithOneOutput) {
  // CppDNN's example has 5 inputs: not the basic input's 6.
  EXPECT_NE(load_error(data("cppdnn_simple_5x8x5x2.txt")).find("has 5 inputs, expected 6 (schema none: ball x, y, vx, vy, self x, y)"),
            std::string::npos)
      << load_error(data("cppdnn_simple_5x8x5x2.txt"));
  std::string six = "# Layer Numbers: 1\n# Layer Number: 0\nsoftmax\n2 6\n# W\n";
  for (int i = 0; i < 12; ++i) six += (i == 0 ? "1\n" : "0\n");
  six += "# B\n0\n0\n";
  const testkit::TestContext ctx;
  const auto pred = make(write_file("six.txt", six), ctx);
  const auto& out = pred->require_output("output", OutputKind::Probabilities, 2);
  const auto d = testkit::decide_once(*pred, Scenario{}.ball({1, 0}));
  EXPECT_NEAR(out.of(d.prediction)[0], std::exp(1.0) / (std::exp(1.0) + 1.0), 1e-6);
}

TEST(DnnPredictor, BadFilesAreParamErrorsNamingTheTomlAndTheFileLine) {
  std::string text = dnn::test::read_text(data("receiver_6x16x13.v1.txt"));
  text.replace(text.find("layer relu 16 6"), 15, "layer gelu 16 6");
  const std::string bad = write_file("gelu.txt", text);
  EXPECT_EQ(load_error(bad), "t.toml:1:11: weights for predictor plugin 'dnn': " + bad +
                                 ":11: unknown activation 'gelu' (expected linear, relu, elu, selu, tanh, sigmoid or softmax)");
  std::string hashed = dnn::test::read_text(data("receiver_6x16x13.v1.txt"));
  hashed.replace(hashed.find("\nschema none"), 12, "\nschema 0123456789abcdef");
  const std::string h = write_file("hashed.txt", hashed);
  EXPECT_EQ(load_error(h), "t.toml:1:11: weights for predictor plugin 'dnn': " + h +
                               ":4: schema 0123456789abcdef does not match the feature schema of this build, expected " +
                               features::dataset_schema().hash_hex() + " (the network was trained on other features)");
  EXPECT_NE(load_error("/nonexistent/w.txt").find("/nonexistent/w.txt: cannot open the network file"), std::string::npos);
}

// A network on the dataset's features: the schema's hash, its feature count, a sorting. Its
// one output copies the normalised ball x, so it shows what input the plugin computed.
TEST(DnnPredictor, SchemaFilesReadTheSdkFeatures) {
  const auto& schema = features::dataset_schema();
  const int ball_x = schema.index("ball_x");
  ASSERT_GE(ball_x, features::kRowFeatureBegin) << "the schema names the ball's x 'ball_x'";
  const int col = ball_x - features::kRowFeatureBegin;
  const std::size_t n = features::kFeatureCount;
  const auto net_text = [&](std::size_t inputs) {
    std::string t = "fullback-dnn 1\nschema " + schema.hash_hex() + "\nsorting unum\nworld fullstate\ninputs " +
                    std::to_string(inputs) + "\nnormalize";
    for (std::size_t i = 0; i < inputs; ++i) t += " 0";
    for (std::size_t i = 0; i < inputs; ++i) t += " 1";
    t += "\nlayers 1\nlayer linear 1 " + std::to_string(inputs) + "\n";
    for (std::size_t i = 0; i < inputs; ++i) t += (static_cast<int>(i) == col ? "1 " : "0 ");
    return t + "\n0\noutputs 1\noutput ball_x identity 0 1\nend\n";
  };
  const std::string text = net_text(n);
  const testkit::TestContext ctx;
  const auto pred = make(write_file("schema.txt", text), ctx);
  EXPECT_EQ(pred->spec().schema_hash, schema.hash());
  EXPECT_EQ(pred->spec().sorting, "unum");
  const auto s = Scenario{}.source(WorldSource::Fullstate).self(7, {0, 0}).ball({10, 5}).teammate(9, {20, 3}).opponent(4, {15, -2});
  const auto d = testkit::decide_once(*pred, s);
  const auto& c = schema.columns()[static_cast<std::size_t>(ball_x)];
  ASSERT_EQ(d.prediction.size(), 1u);
  EXPECT_NEAR(d.prediction[0], (10.0 - c.shift) * c.scale, 1e-4);

  // The same net with one input fewer is refused.
  const std::string short_file = write_file("short.txt", net_text(n - 1));
  EXPECT_NE(load_error(short_file).find(short_file + " has " + std::to_string(n - 1) + " inputs, expected " + std::to_string(n) +
                                        " (the feature schema's features)"),
            std::string::npos)
      << load_error(short_file);
}

}  // namespace

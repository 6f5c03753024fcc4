// Inference allocates nothing once loaded: the network on both kernels (single sample and a
// batch of 256), the evaluator, and the dnn predictor plugin's single and batch queries.
#include <gtest/gtest.h>

#include <fullback/dnn/model.h>
#include <fullback/test/counting_new.h>
#include <fullback/testkit/run_decision.h>

#include "test_data.h"

FULLBACK_DECLARE_PLUGIN(predictor, dnn);

namespace {

using namespace fullback;
using fullback::dnn::test::data;
using fullback::test::new_calls;

TEST(DnnAllocations, ForwardPassesAllocateNothing) {
  for (const char* net : {"unum_290x256x128x64x11.txt", "category_849x32x16x8x3.txt"}) {
    for (dnn::Kernel k : {dnn::Kernel::Generic, dnn::Kernel::Avx2Fma}) {
      dnn::Model m = dnn::load_model(data(net));
      if (!m.net.set_kernel(k)) continue;
      dnn::Workspace ws(m.net, 256);
      std::vector<float> in(256 * m.input_size(), 0.25f), out(256 * m.output_size());
      dnn::Evaluator ev(m, 256);
      m.net.forward({in.data(), m.input_size()}, {out.data(), m.output_size()}, ws);  // warm
      const long before = new_calls();
      for (int i = 0; i < 10; ++i) m.net.forward({in.data(), m.input_size()}, {out.data(), m.output_size()}, ws);
      m.net.forward_batch(in, 256, out, ws);
      m.net.forward_batch(in, 200, out, ws);
      ev.run(in, 256, out);
      const long calls = new_calls() - before;  // read before any EXPECT: a failure message allocates
      EXPECT_EQ(calls, 0) << net << " on " << dnn::kernel_name(k);
    }
  }
}

TEST(DnnAllocations, PredictorQueriesAllocateNothing) {
  const testkit::TestContext ctx;
  const auto params = Params::from_toml("weights = \"" + data("receiver_6x16x13.v1.txt") + "\"\nmax_batch = 4", "t.toml",
                                        "predictor plugin 'dnn'");
  auto plugin = testkit::create_plugin(fullback_plugin_descriptor_predictor_dnn(), params, ctx);
  const auto& pred = dynamic_cast<const Predictor&>(*plugin);
  const auto s = testkit::Scenario{}.self(7, {0, 0}).ball({10, 5}, {1.0, -0.5});
  const WorldView w = s.view();
  const std::vector<WorldView> worlds(10, w);  // more than max_batch: several network calls
  std::vector<double> out(pred.output_size()), many(worlds.size() * pred.output_size());
  pred.predict(w, out);
  const long before = new_calls();
  pred.predict(w, out);
  pred.predict_batch(worlds, many);
  const long calls = new_calls() - before;
  EXPECT_EQ(calls, 0);
  EXPECT_DOUBLE_EQ(many[9 * pred.output_size()], out[0]);
}

}  // namespace

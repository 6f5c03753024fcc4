// The fixture nets (CppDNN's example, and random nets of the paper's shapes, the 849-input one
// trimmed to its first units) against the outputs CppDNN itself computed, to 1e-5 relative,
// on both kernels, one sample at a time and as one batch.
#include <gtest/gtest.h>

#include <cmath>

#include <fullback/dnn/model.h>

#include "test_data.h"

namespace {

using namespace fullback::dnn;
using fullback::dnn::test::data;
using fullback::dnn::test::read_rows;

struct Fixture {
  const char* net;
  const char* inputs;
  const char* expected;
};

class FixtureNets : public ::testing::TestWithParam<std::tuple<Fixture, Kernel>> {};

void expect_close(const std::vector<float>& got, const std::vector<float>& want, std::size_t row) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i)
    EXPECT_LE(std::fabs(got[i] - want[i]), 1e-5 * std::fabs(want[i])) << "sample " << row << " output " << i << ": " << got[i]
                                                                       << " vs CppDNN " << want[i];
}

TEST_P(FixtureNets, MatchCppDnnOutputs) {
  const auto [f, kernel] = GetParam();
  if (!kernel_supported(kernel)) GTEST_SKIP() << "this CPU lacks " << kernel_name(kernel);
  Model m = load_model(data(f.net));
  ASSERT_TRUE(m.net.set_kernel(kernel));
  const auto inputs = read_rows(data(f.inputs));
  const auto expected = read_rows(data(f.expected));
  ASSERT_EQ(inputs.size(), 8u);
  ASSERT_EQ(expected.size(), inputs.size());
  Workspace ws(m.net, inputs.size());
  std::vector<float> out(m.output_size());
  std::vector<float> batch_in, batch_out(inputs.size() * m.output_size());
  for (std::size_t r = 0; r < inputs.size(); ++r) {
    ASSERT_EQ(inputs[r].size(), m.input_size());
    m.net.forward(inputs[r], out, ws);
    expect_close(out, expected[r], r);
    batch_in.insert(batch_in.end(), inputs[r].begin(), inputs[r].end());
  }
  m.net.forward_batch(batch_in, inputs.size(), batch_out, ws);
  for (std::size_t r = 0; r < inputs.size(); ++r)
    expect_close({batch_out.begin() + r * m.output_size(), batch_out.begin() + (r + 1) * m.output_size()}, expected[r], r);
}

INSTANTIATE_TEST_SUITE_P(
    Nets, FixtureNets,
    ::testing::Combine(::testing::Values(Fixture{"cppdnn_simple_5x8x5x2.txt", "inputs_5.txt", "cppdnn_simple_5x8x5x2.expected.txt"},
                                         Fixture{"simple_5x8x5x2.v1.txt", "inputs_5.txt", "cppdnn_simple_5x8x5x2.expected.txt"},
                                         Fixture{"unum_290x256x128x64x11.txt", "inputs_290.txt", "unum_290x256x128x64x11.expected.txt"},
                                         Fixture{"category_849x32x16x8x3.txt", "inputs_849.txt", "category_849x32x16x8x3.expected.txt"}),
                       ::testing::Values(Kernel::Generic, Kernel::Avx2Fma)),
    [](const auto& info) {
      std::string n = std::get<0>(info.param).net;
      n = n.substr(0, n.find('.'));
      return n + (std::get<0>(info.param).net[n.size() + 1] == 'v' ? "_v1_" : "_") +
             std::string(kernel_name(std::get<1>(info.param))).substr(0, 4);
    });

TEST(FixtureFormats, CppDnnFileHasOneOutputAndNoSchema) {
  const Model m = load_model(data("unum_290x256x128x64x11.txt"));
  EXPECT_EQ(m.format, ModelFormat::CppDnn);
  EXPECT_FALSE(m.schema_hash);
  ASSERT_EQ(m.outputs.size(), 1u);
  EXPECT_EQ(m.outputs[0].name, "output");
  EXPECT_EQ(m.outputs[0].size, 11u);
  ASSERT_EQ(m.net.layers().size(), 4u);
  EXPECT_EQ(m.net.layers()[0].in(), 290u);
  EXPECT_EQ(m.net.layers()[3].activation(), Activation::Softmax);
  // The reader transposes CppDNN's input-major weights: the file's second value is input 0's
  // weight to unit 1.
  EXPECT_FLOAT_EQ(m.net.layers()[0].weight(1, 0), 0.042472075f);
  EXPECT_FLOAT_EQ(m.net.layers()[0].weight(0, 1), 0.14875663f);
}

}  // namespace

// The runtime against a plain double-precision reference: every activation, both kernels,
// batch sizes that do and do not fill the kernels' blocks and the workspace.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <fullback/dnn/model.h>

namespace {

using namespace fullback::dnn;

struct RefLayer {
  Activation act;
  std::size_t out, in;
  std::vector<float> w, b;
};

std::vector<double> reference(const std::vector<RefLayer>& layers, std::vector<double> x) {
  for (const auto& l : layers) {
    std::vector<double> y(l.out);
    for (std::size_t o = 0; o < l.out; ++o) {
      double s = l.b[o];
      for (std::size_t i = 0; i < l.in; ++i) s += double(l.w[o * l.in + i]) * x[i];
      y[o] = s;
    }
    double mx = -INFINITY, sum = 0;
    for (double v : y) mx = std::max(mx, v);
    for (double& v : y) {
      switch (l.act) {
        case Activation::Linear: break;
        case Activation::Relu: v = std::max(v, 0.0); break;
        case Activation::Elu: v = v > 0 ? v : std::expm1(v); break;
        case Activation::Selu: v = 1.0507009873554805 * (v > 0 ? v : 1.6732632423543772 * std::expm1(v)); break;
        case Activation::Tanh: v = std::tanh(v); break;
        case Activation::Sigmoid: v = 1 / (1 + std::exp(-v)); break;
        case Activation::Softmax: v = std::exp(v - mx); sum += v; break;
      }
    }
    if (l.act == Activation::Softmax)
      for (double& v : y) v /= sum;
    x = std::move(y);
  }
  return x;
}

std::vector<RefLayer> random_layers(std::mt19937& rng, std::vector<std::size_t> sizes, std::vector<Activation> acts) {
  std::vector<RefLayer> ls;
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
    RefLayer r{acts[l], sizes[l + 1], sizes[l], {}, {}};
    std::normal_distribution<float> d(0.0f, std::sqrt(2.0f / float(sizes[l])));
    for (std::size_t i = 0; i < r.out * r.in; ++i) r.w.push_back(d(rng));
    for (std::size_t i = 0; i < r.out; ++i) r.b.push_back(0.1f * d(rng));
    ls.push_back(std::move(r));
  }
  return ls;
}

Network build(const std::vector<RefLayer>& ls) {
  std::vector<DenseLayer> layers;
  for (const auto& l : ls) layers.emplace_back(l.act, l.out, l.in, l.w, l.b);
  return Network(std::move(layers));
}

class Kernels : public ::testing::TestWithParam<Kernel> {};

TEST_P(Kernels, EveryActivationAndBatchSizeMatchesTheReference) {
  if (!kernel_supported(GetParam())) GTEST_SKIP() << "this CPU lacks " << kernel_name(GetParam());
  std::mt19937 rng(11);
  // Widths that are and are not multiples of the kernels' blocks (8 rows, 3 samples).
  const auto ls = random_layers(rng, {37, 64, 29, 17, 9, 13, 5, 7},
                                {Activation::Relu, Activation::Elu, Activation::Selu, Activation::Tanh, Activation::Sigmoid,
                                 Activation::Linear, Activation::Softmax});
  Network net = build(ls);
  ASSERT_TRUE(net.set_kernel(GetParam()));
  for (std::size_t batch : {1, 2, 3, 4, 5, 16, 17, 40}) {
    Workspace ws(net, 16);  // smaller than some batches: they run in chunks
    std::uniform_real_distribution<float> u(-2, 2);
    std::vector<float> in(batch * 37), out(batch * 7);
    for (float& v : in) v = u(rng);
    net.forward_batch(in, batch, out, ws);
    for (std::size_t s = 0; s < batch; ++s) {
      const auto want = reference(ls, std::vector<double>(in.begin() + s * 37, in.begin() + (s + 1) * 37));
      for (std::size_t k = 0; k < 7; ++k)
        EXPECT_NEAR(out[s * 7 + k], want[k], 1e-5 * std::fabs(want[k]) + 1e-6) << "batch " << batch << " sample " << s << " output " << k;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Both, Kernels, ::testing::Values(Kernel::Generic, Kernel::Avx2Fma),
                         [](const auto& info) { return std::string(info.param == Kernel::Generic ? "Generic" : "Avx2Fma"); });

TEST(Kernels, BothPathsAgreeOnTheSameNet) {
  if (!kernel_supported(Kernel::Avx2Fma)) GTEST_SKIP() << "this CPU lacks avx2-fma";
  std::mt19937 rng(3);
  const auto ls = random_layers(rng, {290, 256, 128, 64, 11},
                                {Activation::Relu, Activation::Relu, Activation::Relu, Activation::Softmax});
  Network a = build(ls), b = build(ls);
  ASSERT_TRUE(a.set_kernel(Kernel::Generic));
  ASSERT_TRUE(b.set_kernel(Kernel::Avx2Fma));
  Workspace wa(a, 256), wb(b, 256);
  std::vector<float> in(256 * 290), oa(256 * 11), ob(256 * 11);
  std::uniform_real_distribution<float> u(-1, 1);
  for (float& v : in) v = u(rng);
  a.forward_batch(in, 256, oa, wa);
  b.forward_batch(in, 256, ob, wb);
  for (std::size_t i = 0; i < oa.size(); ++i) EXPECT_NEAR(oa[i], ob[i], 1e-5 * std::fabs(oa[i]) + 1e-7) << i;
}

TEST(Activations, KerasSemanticsAndAStableSoftmax) {
  // One unit per activation, weight 1: the activation of the input itself.
  const auto single = [](Activation act, std::vector<float> x) {
    const std::size_t n = x.size();
    std::vector<float> w(n * n, 0.0f), b(n, 0.0f), out(n);
    for (std::size_t i = 0; i < n; ++i) w[i * n + i] = 1.0f;
    std::vector<DenseLayer> ls;
    ls.emplace_back(act, n, n, w, b);
    Network net(std::move(ls));
    Workspace ws(net);
    net.forward(x, out, ws);
    return out;
  };
  EXPECT_NEAR(single(Activation::Elu, {-1.0f})[0], -0.63212056f, 1e-6);  // Keras alpha 1 (CppDNN: -0.063)
  EXPECT_NEAR(single(Activation::Selu, {-1.0f})[0], -1.1113307f, 1e-6);
  EXPECT_NEAR(single(Activation::Selu, {2.0f})[0], 2.1014020f, 1e-6);
  EXPECT_NEAR(single(Activation::Tanh, {0.5f})[0], 0.46211716f, 1e-6);
  EXPECT_NEAR(single(Activation::Sigmoid, {-2.0f})[0], 0.11920292f, 1e-6);
  EXPECT_FLOAT_EQ(single(Activation::Relu, {-3.0f})[0], 0.0f);
  const auto sm = single(Activation::Softmax, {800.0f, 799.0f});  // CppDNN: NaN
  EXPECT_NEAR(sm[0], 0.73105858f, 1e-6);
  EXPECT_NEAR(sm[1], 0.26894142f, 1e-6);
}

TEST(Evaluator, NormalisesInputsAndAppliesSoftmaxPerOutput) {
  // 2 inputs -> 4 linear outputs (identity weights on the first two); two softmax heads.
  const std::string text =
      "fullback-dnn 1\nschema none\nsorting none\nworld fullstate\ninputs 2\n"
      "normalize 10 -5  0.5 2   # x' = (x - shift) * scale\n"
      "layers 1\nlayer linear 4 2\n1 0\n0 1\n1 0\n0 0\n0 0 0 0\n"
      "outputs 2\noutput a softmax 0 2 p q\noutput b identity 2 2\nend\n";
  const Model m = parse_model(text, "t.txt");
  EXPECT_EQ(m.world, fullback::WorldSource::Fullstate);
  Evaluator ev(m, 2);
  const std::vector<float> in{12.0f, -4.5f, 10.0f, -5.0f};  // normalised: (1, 1) and (0, 0)
  std::vector<float> out(8);
  ev.run(in, 2, out);
  EXPECT_NEAR(out[0], 0.5f, 1e-6);
  EXPECT_NEAR(out[1], 0.5f, 1e-6);
  EXPECT_NEAR(out[2], 1.0f, 1e-6);
  EXPECT_NEAR(out[3], 0.0f, 1e-6);
  EXPECT_NEAR(out[4] + out[5], 1.0f, 1e-6);
  EXPECT_NEAR(out[6], 0.0f, 1e-6);
  ASSERT_NE(m.find_output("a"), nullptr);
  EXPECT_EQ(m.find_output("a")->labels, (std::vector<std::string>{"p", "q"}));
  const std::string info = describe(m);
  EXPECT_NE(info.find("0: dense 2 -> 4 linear"), std::string::npos) << info;
  EXPECT_NE(info.find("a: softmax [0, 2) labels p q"), std::string::npos) << info;
}

}  // namespace

// Forward passes of the paper's two net shapes, one sample and batches of 16 and 256, on both
// kernels. The 290-256-128-64-11 net is the test fixture; the 849-512-256-128-3 one is built
// here with random weights of the fixture's shape (its file is too large for the repository;
// FULLBACK_DNN_BENCH_849=<file> reads a real one). "per_sample" is the time of one sample.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <map>
#include <random>
#include <string>

#include <fullback/dnn/model.h>

namespace {

using namespace fullback::dnn;

Network random_net(std::vector<std::size_t> sizes, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<DenseLayer> layers;
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
    std::normal_distribution<float> d(0.0f, std::sqrt(2.0f / float(sizes[l])));
    std::vector<float> w(sizes[l + 1] * sizes[l]), b(sizes[l + 1], 0.0f);
    for (float& x : w) x = d(rng);
    layers.emplace_back(l + 2 == sizes.size() ? Activation::Softmax : Activation::Relu, sizes[l + 1], sizes[l], w, b);
  }
  return Network(std::move(layers));
}

// The nets are loaded once; each benchmark sets the kernel it times.
Network& net(int which) {
  static Network n290 = load_model(FULLBACK_DNN_DATA "/unum_290x256x128x64x11.txt").net;
  static Network n849 = [] {
    if (const char* f = std::getenv("FULLBACK_DNN_BENCH_849")) return load_model(f).net;
    return random_net({849, 512, 256, 128, 3}, 7);
  }();
  return which == 290 ? n290 : n849;
}

void BM_Forward(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  const auto kernel = static_cast<Kernel>(state.range(1));
  const auto batch = static_cast<std::size_t>(state.range(2));
  Network& n = net(which);
  if (!n.set_kernel(kernel)) {
    state.SkipWithError("kernel not supported by this CPU");
    return;
  }
  Workspace ws(n, batch);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-1, 1);
  std::vector<float> in(batch * n.input_size()), out(batch * n.output_size());
  for (float& x : in) x = u(rng);
  for (auto _ : state) {
    n.forward_batch(in, batch, out, ws);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetLabel(std::string(kernel_name(kernel)));
  state.counters["per_sample"] = benchmark::Counter(static_cast<double>(batch),
                                                    benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void args(benchmark::internal::Benchmark* b) {
  b->ArgNames({"net", "kernel", "batch"});
  for (int which : {290, 849})
    for (int k : {static_cast<int>(Kernel::Generic), static_cast<int>(Kernel::Avx2Fma)})
      for (int batch : {1, 16, 256}) b->Args({which, k, batch});
}

}  // namespace

BENCHMARK(BM_Forward)->Apply(args)->Unit(benchmark::kMicrosecond);

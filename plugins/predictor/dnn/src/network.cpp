#include <fullback/dnn/network.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <new>
#include <stdexcept>

#include "kernels.h"

namespace fullback::dnn {

namespace {

constexpr std::size_t kAlign = 64;

std::size_t round8(std::size_t n) { return (n + 7) / 8 * 8; }

// Applies a layer's activation (other than ReLU, which the kernels fuse) to n values.
void activate(Activation act, float* v, std::size_t n) {
  Eigen::Map<Eigen::ArrayXf> a(v, static_cast<Eigen::Index>(n));
  switch (act) {
    case Activation::Linear:
    case Activation::Relu: return;
    case Activation::Elu: a = (a > 0.0f).select(a, a.expm1()); return;
    case Activation::Selu: {
      constexpr float kScale = 1.0507009873554805f, kAlpha = 1.6732632423543772f;
      a = kScale * (a > 0.0f).select(a, kAlpha * a.expm1());
      return;
    }
    case Activation::Tanh: a = a.tanh(); return;
    case Activation::Sigmoid: a = 1.0f / (1.0f + (-a).exp()); return;
    case Activation::Softmax: {
      a = (a - a.maxCoeff()).exp();
      a /= a.sum();
      return;
    }
  }
}

}  // namespace

std::string_view kernel_name(Kernel k) { return k == Kernel::Avx2Fma ? "avx2-fma" : "generic"; }

bool kernel_supported(Kernel k) {
  static const bool avx2 = detail::cpu_has_avx2_fma();  // a CPU property, computed once
  return k == Kernel::Generic || avx2;
}

Kernel best_kernel() { return kernel_supported(Kernel::Avx2Fma) ? Kernel::Avx2Fma : Kernel::Generic; }

AlignedFloats::AlignedFloats(std::size_t n) : n_(n) {
  const std::size_t bytes = (std::max<std::size_t>(n, 1) * sizeof(float) + kAlign - 1) / kAlign * kAlign;
  void* p = std::aligned_alloc(kAlign, bytes);
  if (!p) throw std::bad_alloc();
  std::memset(p, 0, bytes);
  p_.reset(static_cast<float*>(p));
}

void AlignedFloats::Free::operator()(float* p) const { std::free(p); }

DenseLayer::DenseLayer(Activation act, std::size_t out, std::size_t in, std::span<const float> weights,
                       std::span<const float> biases)
    : act_(act), out_(out), in_(in), out_stride_(round8(out)), in_stride_(round8(in)),
      w_(out_stride_ * in_stride_), b_(out_stride_), panels_(out_stride_ * in_stride_) {
  if (weights.size() != out * in || biases.size() != out)
    throw std::invalid_argument("DenseLayer: weights must hold out x in values and biases out");
  for (std::size_t o = 0; o < out; ++o) std::copy_n(weights.data() + o * in, in, w_.data() + o * in_stride_);
  std::copy(biases.begin(), biases.end(), b_.data());
  float* p = panels_.data();
  for (std::size_t ob = 0; ob < out_stride_; ob += 8)
    for (std::size_t kb = 0; kb < in_stride_; kb += 8)
      for (std::size_t r = 0; r < 8; ++r, p += 8) std::copy_n(w_.data() + (ob + r) * in_stride_ + kb, 8, p);
}

Workspace::Workspace(const Network& net, std::size_t max_batch)
    : max_batch_(std::max<std::size_t>(max_batch, 1)), stride_(net.max_stride()),
      a_(stride_ * max_batch_), b_(stride_ * max_batch_) {}

Network::Network(std::vector<DenseLayer> layers) : layers_(std::move(layers)), kernel_(best_kernel()) {
  for (const auto& l : layers_) max_stride_ = std::max({max_stride_, l.in_stride(), l.out_stride()});
}

std::size_t Network::multiply_adds() const {
  std::size_t n = 0;
  for (const auto& l : layers_) n += l.in() * l.out();
  return n;
}

bool Network::set_kernel(Kernel k) {
  if (!kernel_supported(k)) return false;
  kernel_ = k;
  return true;
}

void Network::run_chunk(const float* in, std::size_t batch, float* out, Workspace& ws) const {
  const std::size_t n_in = input_size(), in_ld = layers_.front().in_stride();
  float* x = ws.a_.data();
  float* y = ws.b_.data();
  for (std::size_t c = 0; c < batch; ++c) {
    float* col = x + c * in_ld;
    std::copy_n(in + c * n_in, n_in, col);
    std::fill(col + n_in, col + in_ld, 0.0f);  // the buffer may hold another layer's values
  }
  const auto dense = kernel_ == Kernel::Avx2Fma ? &detail::dense_avx2 : &detail::dense_generic;
  for (const DenseLayer& l : layers_) {
    const bool relu = l.activation() == Activation::Relu;
    dense(l, x, l.in_stride(), batch, y, l.out_stride(), relu);
    if (!relu && l.activation() != Activation::Linear)
      for (std::size_t c = 0; c < batch; ++c) activate(l.activation(), y + c * l.out_stride(), l.out());
    std::swap(x, y);
  }
  const DenseLayer& last = layers_.back();
  for (std::size_t c = 0; c < batch; ++c) std::copy_n(x + c * last.out_stride(), last.out(), out + c * last.out());
}

void Network::forward(std::span<const float> in, std::span<float> out, Workspace& ws) const {
  forward_batch(in, 1, out, ws);
}

void Network::forward_batch(std::span<const float> in, std::size_t batch, std::span<float> out, Workspace& ws) const {
  if (layers_.empty() || batch == 0) return;
  if (in.size() < batch * input_size() || out.size() < batch * output_size() || ws.stride_ < max_stride_)
    throw std::invalid_argument("Network::forward_batch: input, output or workspace too small");
  for (std::size_t done = 0; done < batch;) {
    const std::size_t n = std::min(ws.max_batch_, batch - done);
    run_chunk(in.data() + done * input_size(), n, out.data() + done * output_size(), ws);
    done += n;
  }
}

}  // namespace fullback::dnn

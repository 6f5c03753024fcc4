#pragma once
// A stack of dense layers, float32, evaluated one sample or a batch at a time (batch = columns:
// each sample's values are contiguous). Inference is const and allocates nothing: all scratch
// memory lives in a Workspace made once per user. The matrix kernels are chosen at run time:
// AVX2+FMA when the CPU has them, else a generic Eigen (SSE2) path; both give the same results
// to float rounding.
#include <cstddef>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include <fullback/dnn/activation.h>

namespace fullback::dnn {

enum class Kernel : std::uint8_t { Generic, Avx2Fma };
std::string_view kernel_name(Kernel k);  ///< "generic", "avx2-fma"
bool kernel_supported(Kernel k);          ///< by this CPU
Kernel best_kernel();                     ///< the fastest supported one

/// Floats aligned for vector loads, zero-filled.
class AlignedFloats {
 public:
  AlignedFloats() = default;
  explicit AlignedFloats(std::size_t n);
  float* data() { return p_.get(); }
  const float* data() const { return p_.get(); }
  std::size_t size() const { return n_; }

 private:
  struct Free { void operator()(float* p) const; };
  std::unique_ptr<float[], Free> p_;
  std::size_t n_ = 0;
};

/// y = activation(W x + b). W is stored row-major with every row padded with zeros to
/// `in_stride` (a multiple of 8) and `out_stride` rows (a multiple of 8; the extra rows are zero).
class DenseLayer {
 public:
  /// `weights` row-major out x in (unit 0's inputs first), `biases` out values.
  DenseLayer(Activation act, std::size_t out, std::size_t in, std::span<const float> weights, std::span<const float> biases);

  Activation activation() const { return act_; }
  std::size_t out() const { return out_; }
  std::size_t in() const { return in_; }
  std::size_t out_stride() const { return out_stride_; }
  std::size_t in_stride() const { return in_stride_; }
  float weight(std::size_t unit, std::size_t input) const { return w_.data()[unit * in_stride_ + input]; }
  float bias(std::size_t unit) const { return b_.data()[unit]; }
  const float* weights() const { return w_.data(); }  ///< out_stride x in_stride
  const float* biases() const { return b_.data(); }   ///< out_stride
  /// The weights again, in panels for the AVX2 kernel: for each block of 8 rows, for each block
  /// of 8 inputs, the 8 rows' 8 weights (64 floats), so a row block is read as one stream.
  const float* panels() const { return panels_.data(); }

 private:
  Activation act_;
  std::size_t out_, in_, out_stride_, in_stride_;
  AlignedFloats w_, b_, panels_;
};

class Network;

/// Scratch memory for one user of a Network, for batches of up to `max_batch` samples (larger
/// batches are run in chunks of that size).
class Workspace {
 public:
  Workspace(const Network& net, std::size_t max_batch = 1);
  std::size_t max_batch() const { return max_batch_; }

 private:
  friend class Network;
  std::size_t max_batch_, stride_;
  AlignedFloats a_, b_;
};

class Network {
 public:
  Network() = default;
  explicit Network(std::vector<DenseLayer> layers);  ///< layers must chain (checked by the loaders)

  const std::vector<DenseLayer>& layers() const { return layers_; }
  std::size_t input_size() const { return layers_.empty() ? 0 : layers_.front().in(); }
  std::size_t output_size() const { return layers_.empty() ? 0 : layers_.back().out(); }
  std::size_t max_stride() const { return max_stride_; }
  std::size_t multiply_adds() const;  ///< per sample

  Kernel kernel() const { return kernel_; }
  /// Chooses the kernel (tests and benchmarks compare both); false when the CPU lacks it.
  bool set_kernel(Kernel k);

  /// One sample: `in` holds input_size() values, `out` output_size().
  void forward(std::span<const float> in, std::span<float> out, Workspace& ws) const;
  /// `batch` samples: `in` holds batch rows of input_size() values, `out` batch rows of output_size().
  void forward_batch(std::span<const float> in, std::size_t batch, std::span<float> out, Workspace& ws) const;

 private:
  void run_chunk(const float* in, std::size_t batch, float* out, Workspace& ws) const;
  std::vector<DenseLayer> layers_;
  std::size_t max_stride_ = 0;
  Kernel kernel_ = Kernel::Generic;
};

}  // namespace fullback::dnn

// The portable kernel: Eigen's matrix products, vectorised for the baseline x86-64 (SSE2).
#include <Eigen/Dense>

#include "kernels.h"

namespace fullback::dnn::detail {

void dense_generic(const DenseLayer& l, const float* x, std::size_t ldx, std::size_t batch, float* y, std::size_t ldy,
                   bool relu) {
  using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const auto rows = static_cast<Eigen::Index>(l.out_stride());
  const auto cols = static_cast<Eigen::Index>(l.in_stride());
  const Eigen::Map<const RowMajor, Eigen::Unaligned, Eigen::OuterStride<>> w(l.weights(), rows, cols,
                                                                             Eigen::OuterStride<>(cols));
  const Eigen::Map<const Eigen::VectorXf> b(l.biases(), rows);
  // Column by column: a matrix-vector product needs no blocking buffers (GEMM's would
  // allocate beyond Eigen's stack limit for the large layers), and stays memory-bound anyway.
  for (std::size_t c = 0; c < batch; ++c) {
    const Eigen::Map<const Eigen::VectorXf> xc(x + c * ldx, cols);
    Eigen::Map<Eigen::VectorXf> yc(y + c * ldy, rows);
    yc.noalias() = w * xc;
    yc += b;
    if (relu) yc = yc.cwiseMax(0.0f);
  }
}

}  // namespace fullback::dnn::detail

#pragma once
// The dense-layer kernels: Y = W X + b (then ReLU when asked), X and Y column-major with the
// layer's padded strides. Internal to the runtime.
#include <cstddef>

#include <fullback/dnn/network.h>

namespace fullback::dnn::detail {

/// x: in_stride x batch (leading dimension ldx), y: out_stride x batch (ldy).
void dense_generic(const DenseLayer& l, const float* x, std::size_t ldx, std::size_t batch, float* y, std::size_t ldy,
                   bool relu);
void dense_avx2(const DenseLayer& l, const float* x, std::size_t ldx, std::size_t batch, float* y, std::size_t ldy,
                bool relu);
bool cpu_has_avx2_fma();

}  // namespace fullback::dnn::detail

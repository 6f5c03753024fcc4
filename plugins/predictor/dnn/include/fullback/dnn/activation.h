#pragma once
// The activations a dense layer may apply, with the names the weight files use (Keras's).
#include <cstdint>
#include <optional>
#include <string_view>

namespace fullback::dnn {

enum class Activation : std::uint8_t {
  Linear,
  Relu,
  Elu,      ///< alpha = 1, as Keras (CppDNN hard-codes 0.1)
  Selu,     ///< Keras's constants: scale 1.0507009873554805, alpha 1.6732632423543772
  Tanh,
  Sigmoid,
  Softmax,  ///< over the layer's units of one sample, shifted by their maximum (never overflows)
};

std::string_view activation_name(Activation a);
std::optional<Activation> parse_activation(std::string_view name);
/// "linear relu elu selu tanh sigmoid softmax", for error messages.
std::string_view activation_names();

}  // namespace fullback::dnn

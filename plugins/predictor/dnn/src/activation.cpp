#include <fullback/dnn/activation.h>

namespace fullback::dnn {

std::string_view activation_name(Activation a) {
  switch (a) {
    case Activation::Linear: return "linear";
    case Activation::Relu: return "relu";
    case Activation::Elu: return "elu";
    case Activation::Selu: return "selu";
    case Activation::Tanh: return "tanh";
    case Activation::Sigmoid: return "sigmoid";
    case Activation::Softmax: return "softmax";
  }
  return "?";
}

std::optional<Activation> parse_activation(std::string_view name) {
  for (Activation a : {Activation::Linear, Activation::Relu, Activation::Elu, Activation::Selu, Activation::Tanh,
                       Activation::Sigmoid, Activation::Softmax})
    if (activation_name(a) == name) return a;
  return std::nullopt;
}

std::string_view activation_names() { return "linear, relu, elu, selu, tanh, sigmoid or softmax"; }

}  // namespace fullback::dnn

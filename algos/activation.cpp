#include "algos/activation.h"

#include <stdexcept>
#include <string>

namespace codelevel {

Activation parse_activation(std::string_view name) {
  if (name == "tanh") return Activation::kTanh;
  if (name == "relu") return Activation::kRelu;
  throw std::invalid_argument("unknown activation '" + std::string(name) + "' (tanh, relu)");
}

}  // namespace codelevel

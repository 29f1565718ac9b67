#include "algos/activation.h"

namespace codelevel {

Activation parse_activation(std::string_view name) {
  return parse_option<Activation>("activation", name);
}

}  // namespace codelevel

// Hidden-layer activations of the MLPs (paper optimisation 8: tanh) and their derivatives.
#pragma once

#include <string_view>

#include "algos/config_options.h"
#include "algos/real.h"

namespace codelevel {

// Parses "tanh" / "relu"; throws InputError naming the value otherwise.
Activation parse_activation(std::string_view name);

// Applies the activation in place to every element of `x`.
// tanh in float uses Eigen's vectorised rational approximation (accurate to a few ulp, also near
// 0); in double, where Eigen's tanh is scalar, it is computed as 1 - 2/(exp(2x)+1), which Eigen
// vectorises.
template <typename Derived>
inline void apply_activation(Activation a, Eigen::MatrixBase<Derived>& x) {
  if (a == Activation::kTanh) {
    if constexpr (sizeof(Real) == 4) {
      x.array() = x.array().tanh();
    } else {
      x.array() = Real(1) - Real(2) / ((Real(2) * x.array()).exp() + Real(1));
    }
  } else {
    x.array() = x.array().max(Real(0));
  }
}

// Multiplies `d` in place by the activation derivative, expressed through the activation's
// output `h` (tanh' = 1 - h^2, relu' = [h > 0]).
template <typename DerivedD, typename DerivedH>
inline void multiply_activation_derivative(Activation a, Eigen::MatrixBase<DerivedD>& d,
                                           const Eigen::MatrixBase<DerivedH>& h) {
  if (a == Activation::kTanh) {
    d.array() *= Real(1) - h.array().square();
  } else {
    d.array() = (h.array() > Real(0)).select(d.array(), Real(0));
  }
}

}  // namespace codelevel

// Weight initialisation schemes of [M] models.py (paper optimisation 3: orthogonal init with
// layer scaling). Biases are always zero except for the (unused) `normal` scheme.
#pragma once

#include <string_view>

#include "algos/config_options.h"
#include "algos/mlp.h"
#include "algos/real.h"
#include "common/rng.h"

namespace codelevel {

// Parses "orthogonal" / "xavier" / "normal"; throws InputError naming the value otherwise.
InitScheme parse_init_scheme(std::string_view name);

// Gain of hidden layers under orthogonal init (sqrt 2).
inline constexpr Real kHiddenGain = 1.4142135623730951;
// Gain of the policy mean head under orthogonal init.
inline constexpr Real kPolicyHeadGain = 0.01;
// Gain of the value head under orthogonal init.
inline constexpr Real kValueHeadGain = 1.0;

// Fills `w` (rows = fan_out, cols = fan_in) with a semi-orthogonal matrix times `gain`: the
// factor of the thin SVD of a rows x cols standard-normal matrix (drawn row-major from `rng`)
// whose shape is rows x cols. Then W^T W = gain^2 I (rows >= cols) or W W^T = gain^2 I.
void orthogonal_fill(Eigen::Ref<Matrix> w, Real gain, Rng& rng);

// Fills `w` (fan_out x fan_in) with U(-b, b), b = gain * sqrt(6 / (fan_in + fan_out)), row-major.
void xavier_uniform_fill(Eigen::Ref<Matrix> w, Real gain, Rng& rng);

// Initialises all layers of `mlp` inside the flat array `params`. With kOrthogonal, hidden layers
// use `hidden_gain` and the last layer `output_gain`; biases are zeroed (except kNormal).
// Layers are drawn in order 0..L-1 from `rng`.
void initialize_mlp(const Mlp& mlp, Real* params, InitScheme scheme, Real hidden_gain,
                    Real output_gain, Rng& rng);

}  // namespace codelevel

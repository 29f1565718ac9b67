// The design study of the attribution tests: a 2^(4-1) fractional factorial over four of PPO's
// options on Hopper-v2, shared by the report's tests and the end-to-end run of the command.
#pragma once

#include <string>

namespace codelevel::report::testing {

// Study TOML "dsn": 2^(4-1), D = ABC, over clip_eps (A), value_clipping (B), reward_scaling (C),
// activation (D); `sets` is inserted before [design] (a `set = [...]` line or "").
inline std::string design_study_toml(int agents, int steps, const std::string& sets) {
  return "name = \"dsn\"\ndescription = \"design test\"\nreduced = true\nscore = \"final5\"\n"
         "agents = " +
         std::to_string(agents) + "\nsteps = " + std::to_string(steps) +
         "\nenvs = [\"Hopper-v2\"]\nalgos = [\"ppo\"]\n" + sets + R"([design]
kind = "fractional-factorial"
generators = ["D = ABC"]
[[design.factor]]
key = "clip_eps"
levels = [1e32, 0.2]
[[design.factor]]
key = "value_clipping"
levels = [false, true]
[[design.factor]]
key = "reward_scaling"
levels = ["none", "returns"]
[[design.factor]]
key = "activation"
levels = ["relu", "tanh"]
)";
}

}  // namespace codelevel::report::testing

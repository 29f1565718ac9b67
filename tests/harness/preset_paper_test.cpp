// The presets (reference/presets/*.toml) against the paper's appendix Tables 4-6
// (reference/paper/hyperparameters.toml): every printed cell is compared with the resolved
// configuration of its (algorithm, env). The differences that remain are the documented ones
// (the PPO-NoClip "State clipping" cells, see the table file's header); any other difference
// fails, and so does a documented one that disappears.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "algos/train_config.h"
#include "stats/paper_reference.h"

namespace codelevel {
namespace {

std::string text(const stats::HyperValue& v) {
  if (const auto* d = std::get_if<double>(&v)) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%g", *d);
    return buf;
  }
  if (const auto* s = std::get_if<std::string>(&v)) return "\"" + *s + "\"";
  std::string s = "[";
  for (double x : std::get<std::vector<double>>(v)) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%s%g", s.size() > 1 ? ", " : "", x);
    s += buf;
  }
  return s + "]";
}

// Whether the printed cell `v` describes the preset's clipping `c` (off: <= 0, or `active`
// false): "--" for off, [-c, c] for on.
bool clipping_matches(const stats::HyperValue& v, double c, bool active) {
  const bool off = !active || c <= 0;
  if (const auto* s = std::get_if<std::string>(&v)) return *s == "--" && off;
  if (const auto* r = std::get_if<std::vector<double>>(&v)) {
    return !off && r->size() == 2 && (*r)[0] == -c && (*r)[1] == c;
  }
  return false;
}

// "<env> <algo> <row>: paper <printed>, preset <value>" for every cell that differs.
std::vector<std::string> differences() {
  const stats::PaperHyperparameters paper = stats::load_paper_hyperparameters();
  std::vector<std::string> out;
  for (const auto& env : paper.envs) {
    for (const auto& algo : paper.algorithms) {
      const TrainConfig c = resolve_config(algo, env, {});
      const bool trpo = c.step == PolicyStep::kTrpo;
      for (const auto& row : paper.rows) {
        const stats::HyperValue& v = paper.at(env, algo, row.id);
        if (std::holds_alternative<std::string>(v) && std::get<std::string>(v) == "N/A") continue;
        bool same = false;
        std::string preset;
        auto number = [&](double x) {
          char buf[32];
          std::snprintf(buf, sizeof(buf), "%g", x);
          preset = buf;
          const auto* d = std::get_if<double>(&v);
          same = d != nullptr && *d == x;
        };
        auto list = [&](const std::vector<int>& x) {
          preset = "[";
          for (std::size_t i = 0; i < x.size(); ++i)
            preset += (i ? ", " : "") + std::to_string(x[i]);
          preset += "]";
          const auto* d = std::get_if<std::vector<double>>(&v);
          same = d != nullptr && d->size() == x.size();
          for (std::size_t i = 0; same && i < x.size(); ++i) same = (*d)[i] == x[i];
        };
        const std::string& id = row.id;
        if (id == "timesteps_per_iteration")
          number(c.steps_per_iteration);
        else if (id == "gamma")
          number(c.gamma);
        else if (id == "gae_lambda")
          number(c.lambda);
        else if (id == "value_lr")
          number(c.value_lr);
        else if (id == "value_epochs")
          number(c.value_epochs);
        else if (id == "policy_hidden_layers" || id == "value_hidden_layers")
          list(c.hidden_sizes);
        else if (id == "kl_constraint")
          number(trpo ? c.max_kl : NAN);
        else if (id == "fisher_fraction")
          number(trpo ? c.fisher_fraction : NAN);
        else if (id == "cg_steps")
          number(trpo ? c.cg_iterations : NAN);
        else if (id == "cg_damping")
          number(trpo ? c.cg_damping : NAN);
        else if (id == "backtracking_steps")
          number(trpo ? c.max_backtracks : NAN);
        else if (id == "policy_lr")
          number(trpo ? NAN : c.policy_lr);
        else if (id == "policy_epochs")
          number(trpo ? NAN : c.ppo_epochs);
        else if (id == "clip_eps")
          number(trpo ? NAN : c.clip_eps);
        else if (id == "entropy_coeff")
          number(c.entropy_coeff);
        else if (id == "grad_clip_norm")
          number(c.opt.gradient_clipping);
        else if (id == "reward_normalization") {
          preset = "\"" + std::string(option_name(c.opt.reward_scaling)) + "\"";
          same = text(v) == preset;
        } else if (id == "reward_clipping") {
          preset = std::to_string(c.opt.reward_clipping);
          same = clipping_matches(v, c.opt.reward_clipping,
                                  c.opt.reward_scaling != RewardScalingMode::kNone);
        } else if (id == "state_clipping") {
          preset = std::to_string(c.opt.observation_clipping);
          same = clipping_matches(v, c.opt.observation_clipping, c.opt.observation_normalization);
        } else {
          ADD_FAILURE() << "row '" << id << "' has no preset key";
        }
        if (!same)
          out.push_back(env + " " + algo + " " + id + ": paper " + text(v) + ", preset " + preset);
      }
    }
  }
  return out;
}

TEST(PresetPaper, PresetsEqualTheAppendixTablesButTheDocumentedCells) {
  const std::vector<std::string> documented = {
      "Walker2d-v2 ppo-noclip state_clipping: paper [-30, 30], preset -1.000000",
      "Hopper-v2 ppo-noclip state_clipping: paper [-2.5, 2.5], preset 10.000000",
  };
  EXPECT_EQ(differences(), documented);
}

}  // namespace
}  // namespace codelevel

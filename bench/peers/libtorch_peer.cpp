// libtorch (C++ PyTorch) peer of codelevel's PPO minibatch update, full PPO iteration and TRPO
// step: the same work as torch_peer.py (see its docstring for every setting), written as a C++
// researcher would write it with libtorch, so the per-op cost is the dispatcher's and not
// Python's. Hopper-v2 shapes (policy 11 -> 64 -> 64 -> 3 tanh with a state-independent log_std,
// value 11 -> 64 -> 64 -> 1), orthogonal init, 64-sample minibatches gathered from a 2048 batch,
// Adam eps 1e-5, one thread (torch::set_num_threads(1)).
// usage: codelevel_libtorch_peer [--dtype float32|float64] [--reps N]
// Prints one JSON object per measurement, with the keys of torch_peer.py: name, dtype, us_median
// (wall), cpu_us_median (process CPU time), us_all, cpu_us_all, torch, threads.
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <functional>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace {

constexpr int64_t kObs = 11, kAct = 3, kT = 2048, kMb = 64, kEpochs = 10, kParts = 32;
const double kLog2Pi = std::log(2.0 * M_PI);

// Linear(in, 64) - tanh - Linear(64, 64) - tanh - Linear(64, out), orthogonal init, zero biases.
torch::nn::Sequential mlp(int64_t out_dim, double head_gain) {
  torch::nn::Sequential net(torch::nn::Linear(kObs, 64), torch::nn::Tanh(),
                            torch::nn::Linear(64, 64), torch::nn::Tanh(),
                            torch::nn::Linear(64, out_dim));
  const double gains[] = {std::sqrt(2.0), std::sqrt(2.0), head_gain};
  const int layers[] = {0, 2, 4};
  torch::NoGradGuard no_grad;
  for (int i = 0; i < 3; ++i) {
    auto* lin = net[layers[i]]->as<torch::nn::Linear>();
    torch::nn::init::orthogonal_(lin->weight, gains[i]);
    torch::nn::init::zeros_(lin->bias);
  }
  return net;
}

// Gaussian policy: mean network and a state-independent log_std.
struct PolicyImpl : torch::nn::Module {
  PolicyImpl() {
    mean = register_module("mean", mlp(kAct, 0.01));
    log_std = register_parameter("log_std", torch::zeros({kAct}));
  }
  // (log-prob of `actions`, mean) at `obs`.
  std::pair<torch::Tensor, torch::Tensor> log_prob(const torch::Tensor& obs,
                                                   const torch::Tensor& actions) {
    torch::Tensor mu = mean->forward(obs);
    torch::Tensor z = (actions - mu) * torch::exp(-log_std);
    torch::Tensor lp = -(0.5 * (z * z).sum(-1) + log_std.sum() + 0.5 * kAct * kLog2Pi);
    return {lp, mu};
  }
  torch::nn::Sequential mean{nullptr};
  torch::Tensor log_std;
};
TORCH_MODULE(Policy);

// Flattened gradient of `y` with respect to `params`.
torch::Tensor flat_grad(const torch::Tensor& y, const std::vector<torch::Tensor>& params,
                        bool create_graph = false, bool retain_graph = false) {
  auto grads = torch::autograd::grad({y}, params, {}, retain_graph || create_graph, create_graph);
  std::vector<torch::Tensor> flat;
  for (auto& g : grads) flat.push_back(g.reshape(-1));
  return torch::cat(flat);
}

// Mean KL(N(mu0, exp(ls0)) || N(mu, exp(ls))) over the rows.
torch::Tensor mean_kl(const torch::Tensor& mu0, const torch::Tensor& ls0, const torch::Tensor& mu,
                      const torch::Tensor& ls) {
  return (ls - ls0 + (torch::exp(2 * ls0) + (mu0 - mu).pow(2)) / (2 * torch::exp(2 * ls)) - 0.5)
      .sum(-1)
      .mean();
}

// Optimizer::zero_grad(set_to_none = true) of later libtorch versions and of the Python peer:
// drops the gradients instead of zeroing them.
void drop_grads(torch::optim::Optimizer& opt) {
  for (auto& group : opt.param_groups()) {
    for (auto& p : group.params()) p.mutable_grad().reset();
  }
}

// Both networks, both Adams and a synthetic 2048-step rollout drawn from the policy.
struct Setup {
  explicit Setup(torch::Dtype dtype) {
    torch::manual_seed(0);
    policy->to(dtype);
    value->to(dtype);
    popt = std::make_unique<torch::optim::Adam>(policy->parameters(),
                                                torch::optim::AdamOptions(3e-4).eps(1e-5));
    vopt = std::make_unique<torch::optim::Adam>(value->parameters(),
                                                torch::optim::AdamOptions(2.5e-4).eps(1e-5));
    const auto opts = torch::TensorOptions().dtype(dtype);
    obs = torch::randn({kT, kObs}, opts);
    {
      torch::NoGradGuard no_grad;
      torch::Tensor mu = policy->mean->forward(obs);
      actions = mu + torch::randn({kT, kAct}, opts);
      old_log_probs = policy->log_prob(obs, actions).first;
      values = value->forward(obs).squeeze(-1);
    }
    advantages = torch::randn({kT}, opts);
    targets = values + advantages;
    not_done = torch::ones({kT}, opts);
    not_done.slice(0, 96, kT, 97).fill_(0.0);
  }

  // One value step on the rows `idx`: masked MSE, Adam.
  void value_step(const torch::Tensor& idx) {
    torch::Tensor v = value->forward(obs.index_select(0, idx)).squeeze(-1);
    torch::Tensor mask = not_done.index_select(0, idx);
    torch::Tensor loss = ((v - targets.index_select(0, idx)).pow(2) * mask).sum() / mask.sum();
    drop_grads(*vopt);
    loss.backward();
    vopt->step();
  }

  // One PPO policy step on the rows `idx`: clipped surrogate, Adam.
  void policy_step(const torch::Tensor& idx) {
    torch::Tensor adv = advantages.index_select(0, idx);
    adv = (adv - adv.mean()) / (adv.std() + 1e-8);
    torch::Tensor logp =
        policy->log_prob(obs.index_select(0, idx), actions.index_select(0, idx)).first;
    torch::Tensor ratio = torch::exp(logp - old_log_probs.index_select(0, idx));
    torch::Tensor surr = torch::min(ratio * adv, torch::clamp(ratio, 1 - clip, 1 + clip) * adv);
    torch::Tensor loss = -surr.mean();
    drop_grads(*popt);
    loss.backward();
    popt->step();
  }

  // 10 value epochs then 10 policy epochs of 32 minibatches of a fresh permutation each.
  void ppo_iteration() {
    for (int e = 0; e < kEpochs; ++e) {
      torch::Tensor perm = torch::randperm(kT);
      for (int j = 0; j < kParts; ++j) value_step(perm.slice(0, j * kMb, (j + 1) * kMb));
    }
    for (int e = 0; e < kEpochs; ++e) {
      torch::Tensor perm = torch::randperm(kT);
      for (int j = 0; j < kParts; ++j) policy_step(perm.slice(0, j * kMb, (j + 1) * kMb));
    }
  }

  Policy policy;
  torch::nn::Sequential value = mlp(1, 1.0);
  std::unique_ptr<torch::optim::Adam> popt, vopt;
  torch::Tensor obs, actions, old_log_probs, values, advantages, targets, not_done;
  double clip = 0.2;
};

// One TRPO step (torch_peer.py's trpo_step); returns the line-search tries.
int trpo_step(Policy& policy, const torch::Tensor& obs, const torch::Tensor& actions,
              const torch::Tensor& old_log_probs, const torch::Tensor& advantages) {
  constexpr double kMaxKl = 0.01, kDamping = 0.1, kFisherFrac = 0.1;
  constexpr int kCgIters = 10, kMaxBacktrack = 10;
  std::vector<torch::Tensor> params = policy->parameters();
  const int64_t n = obs.size(0);
  torch::Tensor adv = (advantages - advantages.mean()) / (advantages.std() + 1e-8);
  torch::Tensor logp = policy->log_prob(obs, actions).first;
  torch::Tensor surr = (torch::exp(logp - old_log_probs) * adv).mean();
  torch::Tensor g = flat_grad(surr, params);
  const double s0 = surr.item<double>();
  // Fisher-vector product: Hessian of mean KL(stopgrad(pi) || pi) on a subsample.
  const int64_t m = static_cast<int64_t>(kFisherFrac * static_cast<double>(n));
  torch::Tensor sel = torch::randperm(n).slice(0, 0, m);
  torch::Tensor sub = obs.index_select(0, sel);
  torch::Tensor mu = policy->mean->forward(sub);
  torch::Tensor log_std = policy->log_std;
  torch::Tensor kl = mean_kl(mu.detach(), log_std.detach(), mu, log_std);
  torch::Tensor grad_kl = flat_grad(kl, params, /*create_graph=*/true);
  auto fvp = [&](const torch::Tensor& v) {
    return flat_grad(grad_kl.dot(v), params, false, /*retain_graph=*/true) + kDamping * v;
  };
  torch::Tensor x = torch::zeros_like(g), r = g.clone(), p = g.clone();
  torch::Tensor rr = r.dot(r);
  for (int i = 0; i < kCgIters; ++i) {
    torch::Tensor ap = fvp(p);
    torch::Tensor alpha = rr / p.dot(ap);
    x += alpha * p;
    r -= alpha * ap;
    torch::Tensor rr_new = r.dot(r);
    p = r + (rr_new / rr) * p;
    rr = rr_new;
  }
  torch::Tensor shs = x.dot(fvp(x));
  torch::Tensor full = torch::sqrt(2 * kMaxKl / shs) * x;
  const double expected = g.dot(full).item<double>();
  torch::NoGradGuard no_grad;
  torch::Tensor theta0 = torch::nn::utils::parameters_to_vector(params).detach().clone();
  torch::Tensor ls0 = policy->log_std.detach().clone();
  torch::Tensor mean0 = policy->mean->forward(obs);
  int tries = 0;
  for (int i = 0; i < kMaxBacktrack; ++i) {
    const double scale = std::pow(2.0, -i);
    torch::nn::utils::vector_to_parameters(theta0 + scale * full, params);
    ++tries;
    auto [logp_new, mean_new] = policy->log_prob(obs, actions);
    const double s_new = (torch::exp(logp_new - old_log_probs) * adv).mean().item<double>();
    const double kl_full = mean_kl(mean0, ls0, mean_new, policy->log_std).item<double>();
    const double improve =
        (s_new > s0 && kl_full <= kMaxKl) ? s_new - s0 : -std::numeric_limits<double>::infinity();
    if (improve / (expected * scale) > 0.1 && improve > 0) return tries;
  }
  torch::nn::utils::vector_to_parameters(theta0, params);
  return tries;
}

// Process CPU time (s).
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Wall and CPU microseconds per call of `fn`, `reps` timed blocks of `inner` calls.
struct Samples {
  std::vector<double> wall, cpu;
};
Samples measure(const std::function<void()>& fn, int inner, int reps, int warmup) {
  for (int i = 0; i < warmup; ++i) fn();
  Samples s;
  for (int r = 0; r < reps; ++r) {
    const auto w0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    for (int i = 0; i < inner; ++i) fn();
    s.cpu.push_back((cpu_seconds() - c0) / inner * 1e6);
    s.wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count() /
                     inner * 1e6);
  }
  return s;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string json_list(const std::vector<double>& v) {
  std::ostringstream o;
  o.precision(17);
  o << "[";
  for (std::size_t i = 0; i < v.size(); ++i) o << (i ? ", " : "") << v[i];
  return o.str() + "]";
}

void print_row(const std::string& name, const std::string& dtype, const Samples& s,
               const std::string& extra) {
  std::ostringstream o;
  o.precision(17);
  o << "{\"name\": \"" << name << "\", \"dtype\": \"" << dtype
    << "\", \"us_median\": " << median(s.wall) << ", \"cpu_us_median\": " << median(s.cpu)
    << ", \"us_all\": " << json_list(s.wall) << ", \"cpu_us_all\": " << json_list(s.cpu)
    << ", \"torch\": \"" << TORCH_VERSION
    << " (libtorch)\", \"threads\": " << torch::get_num_threads() << extra << "}";
  std::cout << o.str() << std::endl;
}

}  // namespace

int main(int argc, char** argv) {
  std::string dtype_name = "float32";
  int reps = 3;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--dtype=", 0) == 0) {
      dtype_name = a.substr(8);
    } else if (a == "--dtype" && i + 1 < argc) {
      dtype_name = argv[++i];
    } else if (a.rfind("--reps=", 0) == 0) {
      reps = std::stoi(a.substr(7));
    } else if (a == "--reps" && i + 1 < argc) {
      reps = std::stoi(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: codelevel_libtorch_peer [--dtype float32|float64] [--reps N]\n");
      return 2;
    }
  }
  if ((dtype_name != "float32" && dtype_name != "float64") || reps < 1) {
    std::fprintf(stderr, "codelevel_libtorch_peer: --dtype float32|float64, --reps >= 1\n");
    return 2;
  }
  torch::set_num_threads(1);
  const torch::Dtype dtype = dtype_name == "float32" ? torch::kFloat32 : torch::kFloat64;

  Setup s(dtype);
  std::vector<torch::Tensor> parts;
  for (int j = 0; j < kParts; ++j) parts.push_back(torch::randperm(kT).slice(0, 0, kMb));
  std::size_t k = 0;
  const Samples mb = measure(
      [&] {
        s.value_step(parts[k % kParts]);
        s.policy_step(parts[k % kParts]);
        ++k;
      },
      500, reps, 100);
  print_row("ppo_minibatch_update", dtype_name, mb, "");

  print_row("ppo_iteration", dtype_name, measure([&] { s.ppo_iteration(); }, 1, reps, 1), "");

  Setup s2(dtype);
  torch::Tensor theta0;
  {
    torch::NoGradGuard no_grad;
    theta0 = torch::nn::utils::parameters_to_vector(s2.policy->parameters()).detach().clone();
  }
  std::vector<int> tries;
  const Samples trpo = measure(
      [&] {
        {
          torch::NoGradGuard no_grad;
          torch::nn::utils::vector_to_parameters(theta0, s2.policy->parameters());
        }
        tries.push_back(trpo_step(s2.policy, s2.obs, s2.actions, s2.old_log_probs, s2.advantages));
      },
      5, reps, 2);
  double mean_tries = 0;
  for (int t : tries) mean_tries += t;
  mean_tries /= static_cast<double>(tries.size());
  print_row("trpo_step", dtype_name, trpo,
            ", \"line_search_tries_mean\": " + std::to_string(mean_tries));
  return 0;
}

#include "algos/trainer.h"

#include <cmath>
#include <numeric>
#include <string>

#include "algos/checkpoint_io.h"
#include "algos/gae.h"
#include "algos/gradient_clipping.h"
#include "algos/trpo_step.h"

namespace codelevel {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

AdamConfig adam_config(double lr, double eps) {
  AdamConfig c;
  c.learning_rate = lr;
  c.eps = eps;
  return c;
}

void resize_batch(int obs_dim, int act_dim, int T, Matrix& obs, Matrix& actions) {
  obs.resize(obs_dim, T);
  actions.resize(act_dim, T);
}

// Start offsets of np.array_split(range(n), k): the first n % k parts get one extra element.
std::vector<int> split_offsets(int n, int k) {
  std::vector<int> off(k + 1, 0);
  const int base = n / k, extra = n % k;
  for (int i = 0; i < k; ++i) off[i + 1] = off[i] + base + (i < extra ? 1 : 0);
  return off;
}

}  // namespace

Trainer::Trainer(const TrainConfig& config, std::uint64_t seed)
    : config_(config),
      task_(make_task(config.env)),
      policy_(task_->info().obs_dim, task_->info().act_dim, config.hidden_sizes,
              config.opt.activation),
      value_(task_->info().obs_dim, config.hidden_sizes, config.opt.activation),
      obs_norm_(task_->info().obs_dim, config.opt.observation_normalization,
                config.opt.observation_clipping, config.welford_first_sample_quirk),
      reward_scaler_(config.opt.reward_scaling, config.gamma, config.opt.reward_clipping,
                     !config.reward_return_reset, config.welford_first_sample_quirk),
      ppo_loss_(PpoLossConfig{static_cast<Real>(config.clip_eps),
                              static_cast<Real>(config.entropy_coeff)}),
      value_loss_(ValueLossConfig{config.opt.value_clipping,
                                  static_cast<Real>(config.opt.value_clip_eps),
                                  config.value_clip_signed_max}),
      sampling_rng_(derive_seed(seed, "policy_sampling")),
      shuffle_rng_(derive_seed(seed, "minibatch_shuffle")),
      fisher_rng_(derive_seed(seed, "fisher_subsample")) {
  config_.validate();
  task_->seed(derive_seed(seed, "env_reset"));
  Rng init_rng(derive_seed(seed, "init"));
  const InitScheme scheme = config.opt.initialization;
  policy_.set_sigma_as_variance(config.sigma_as_variance);
  policy_.initialize(scheme, init_rng);
  value_.initialize(scheme, init_rng);
  policy_opt_ = Optimizer(config.policy_optimizer, policy_.num_params(),
                          adam_config(config.policy_lr, config.adam_eps));
  value_opt_ = Optimizer(OptimizerKind::kAdam, value_.num_params(),
                         adam_config(config.value_lr, config.adam_eps));
  const int obs_dim = task_->info().obs_dim, act_dim = task_->info().act_dim;
  const int T = config.steps_per_iteration;
  for (Batch* b : {&batch_, &heldout_}) resize_batch(obs_dim, act_dim, T, b->obs, b->actions);
  obs_.resize(obs_dim);
  raw_obs_.resize(obs_dim);
  action_.resize(act_dim);
  env_action_.resize(act_dim);
  grad_policy_.resize(policy_.num_params());
  grad_value_.resize(value_.num_params());
  order_.resize(T);
}

// Optimization 4 (lr annealing) is read here: lr_i = lr_0 (1 - i / iterations).
double Trainer::learning_rate_factor() const {
  if (!config_.opt.lr_annealing) return 1.0;
  return 1.0 - static_cast<double>(iteration_) / config_.iterations;
}

void Trainer::check_finite(const char* what, const Vector& v) const {
  if (!v.allFinite()) {
    throw DivergenceError(std::string("non-finite ") + what + " at iteration " +
                          std::to_string(iteration_));
  }
}

void Trainer::reset_env() {
  task_->reset();
  reward_scaler_.reset();
  auto o = task_->observation();
  raw_obs_ = Eigen::Map<const StatVector>(o.data(), static_cast<Eigen::Index>(o.size()));
  obs_norm_.filter(raw_obs_, obs_);
  episode_return_ = 0.0;
  episode_length_ = 0;
}

void Trainer::collect(Batch& b, std::vector<EpisodeRecord>* finished) {
  const int T = config_.steps_per_iteration;
  b.log_probs.resize(T);
  b.rewards.resize(T);
  b.not_done.resize(T);
  reset_env();
  for (int t = 0; t < T; ++t) {
    b.obs.col(t) = obs_;
    b.log_probs(t) = policy_.sample(obs_, sampling_rng_, action_);
    if (!action_.allFinite()) {
      throw DivergenceError("non-finite action at iteration " + std::to_string(iteration_));
    }
    b.actions.col(t) = action_;
    env_action_ = action_.cast<double>();
    const StepResult r =
        task_->step(std::span<const double>(env_action_.data(), env_action_.size()));
    episode_return_ += r.reward;
    ++episode_length_;
    b.rewards(t) = static_cast<Real>(reward_scaler_.scale(r.reward));
    const bool done = r.terminated || r.truncated;
    b.not_done(t) = done ? 0.0 : 1.0;
    if (done) {
      if (config_.push_terminal_observation) {
        auto o = task_->observation();
        raw_obs_ = Eigen::Map<const StatVector>(o.data(), static_cast<Eigen::Index>(o.size()));
        if (!raw_obs_.allFinite()) {
          throw DivergenceError("non-finite observation at iteration " +
                                std::to_string(iteration_));
        }
        obs_norm_.observe(raw_obs_);
      }
      if (finished != nullptr) {
        finished->push_back({iteration_, episode_length_, episode_return_, r.truncated});
      }
      reset_env();
    } else {
      auto o = task_->observation();
      raw_obs_ = Eigen::Map<const StatVector>(o.data(), static_cast<Eigen::Index>(o.size()));
      if (!raw_obs_.allFinite()) {
        throw DivergenceError("non-finite observation at iteration " + std::to_string(iteration_));
      }
      obs_norm_.filter(raw_obs_, obs_);
    }
  }
}

void Trainer::value_step(double lr, IterationMetrics& m) {
  value_opt_.set_learning_rate(lr);
  const int T = config_.steps_per_iteration, k = config_.num_minibatches;
  const auto off = split_offsets(T, k);
  double last_epoch_loss = 0.0;
  for (int e = 0; e < config_.value_epochs; ++e) {
    std::iota(order_.begin(), order_.end(), 0);
    shuffle_rng_.shuffle(order_);
    double sum = 0.0;
    for (int j = 0; j < k; ++j) {
      std::span<const int> idx(order_.data() + off[j], off[j + 1] - off[j]);
      const ValueLossResult r = value_loss_.evaluate(
          value_, batch_.obs, batch_.targets, batch_.values, batch_.not_done, idx, grad_value_);
      value_opt_.step(value_.params(), grad_value_);
      sum += r.loss;
    }
    last_epoch_loss = sum / k;
  }
  check_finite("value parameters", value_.params());
  m.value_loss = last_epoch_loss;
  m.value_lr = lr;
}

// Optimization 9 (global gradient clipping of the policy) is read here.
void Trainer::ppo_policy_step(double lr, IterationMetrics& m) {
  policy_opt_.set_learning_rate(lr);
  const int T = config_.steps_per_iteration, k = config_.num_minibatches;
  const auto off = split_offsets(T, k);
  const double max_norm = config_.opt.gradient_clipping;
  double last_epoch_loss = 0.0;
  for (int e = 0; e < config_.ppo_epochs; ++e) {
    std::iota(order_.begin(), order_.end(), 0);
    shuffle_rng_.shuffle(order_);
    double sum = 0.0;
    for (int j = 0; j < k; ++j) {
      std::span<const int> idx(order_.data() + off[j], off[j + 1] - off[j]);
      const PpoLossResult r =
          ppo_loss_.evaluate(policy_, batch_.obs, batch_.actions, batch_.log_probs,
                             batch_.advantages, idx, grad_policy_);
      if (max_norm > 0) clip_gradient_norm(grad_policy_, max_norm);
      policy_opt_.step(policy_.params(), grad_policy_);
      sum += r.loss;
    }
    last_epoch_loss = sum / k;
  }
  if (!std::isfinite(last_epoch_loss)) {
    throw DivergenceError("non-finite policy loss at iteration " + std::to_string(iteration_));
  }
  m.policy_loss = last_epoch_loss;
  m.policy_lr = lr;
}

void Trainer::trpo_policy_step(double kl_bound, IterationMetrics& m) {
  TrpoConfig tc;
  tc.max_kl = kl_bound;
  tc.damping = config_.cg_damping;
  tc.fisher_frac_samples = config_.fisher_fraction;
  tc.cg_steps = config_.cg_iterations;
  tc.max_backtrack = config_.max_backtracks;
  const TrpoResult r = trpo_step(policy_, batch_.obs, batch_.actions, batch_.log_probs,
                                 batch_.advantages, tc, fisher_rng_);
  if (!std::isfinite(r.surrogate_after)) {
    throw DivergenceError("non-finite TRPO surrogate at iteration " + std::to_string(iteration_));
  }
  m.policy_loss = -r.surrogate_after;
  m.kl_bound = kl_bound;
  m.trpo_accepted_step = r.accepted_step;
}

IterationMetrics Trainer::run_iteration() {
  IterationMetrics m;
  m.iteration = iteration_;
  auto t0 = Clock::now();
  std::vector<EpisodeRecord> finished;
  collect(batch_, &finished);
  env_steps_ += config_.steps_per_iteration;
  m.env_steps = env_steps_;
  m.seconds_rollout = seconds_since(t0);
  // [M] mean_reward: episodes finished in this batch; one finishing on the very last step is
  // left out unless it is the only one.
  if (finished.size() > 1 && batch_.not_done(config_.steps_per_iteration - 1) == 0.0) {
    finished.pop_back();
  }
  if (!finished.empty()) {
    double s = 0.0;
    for (const auto& e : finished) s += e.ret;
    m.mean_return = s / static_cast<double>(finished.size());
  }
  m.episodes = static_cast<int>(finished.size());
  episodes_.insert(episodes_.end(), finished.begin(), finished.end());
  t0 = Clock::now();
  value_.predict(batch_.obs, batch_.values);
  compute_gae(batch_.rewards, batch_.values, batch_.not_done, config_.gamma, config_.lambda,
              batch_.advantages, batch_.targets);
  check_finite("value predictions", batch_.values);
  check_finite("advantages", batch_.advantages);
  m.seconds_gae = seconds_since(t0);

  const bool diagnose =
      config_.diagnostics_every > 0 && iteration_ % config_.diagnostics_every == 0;
  Matrix old_mean, heldout_old_mean;
  Vector old_log_std;
  if (diagnose) {
    collect(heldout_, nullptr);  // same policy and env; updates normalizers ([M])
    policy_.compute_mean(batch_.obs, old_mean);
    policy_.compute_mean(heldout_.obs, heldout_old_mean);
    old_log_std = policy_.log_std();
  }

  const double factor = learning_rate_factor();
  t0 = Clock::now();
  value_step(config_.value_lr * factor, m);
  m.seconds_value = seconds_since(t0);

  t0 = Clock::now();
  if (config_.step == PolicyStep::kPpo) {
    ppo_policy_step(config_.policy_lr * factor, m);
  } else {
    double kl = config_.max_kl;
    if (config_.kl_schedule == KlSchedule::kLinear) {
      kl += (iteration_ + 1) * (config_.max_kl_final - config_.max_kl) / config_.iterations;
    }
    trpo_policy_step(kl, m);
  }
  m.seconds_policy = seconds_since(t0);
  check_finite("policy parameters", policy_.params());

  if (diagnose) {
    m.has_diagnostics = true;
    m.diagnostics.train = trust_region_stats(policy_, batch_.obs, batch_.actions, batch_.log_probs,
                                             old_mean, old_log_std);
    m.diagnostics.heldout = trust_region_stats(policy_, heldout_.obs, heldout_.actions,
                                               heldout_.log_probs, heldout_old_mean, old_log_std);
  }
  m.entropy = diag_gaussian_entropy(policy_.log_std());  // of the sampling distribution
  m.mean_std = policy_.log_std().array().exp().mean();
  ++iteration_;
  return m;
}

namespace {

// "CLDCPKT2"; version 2 stores sizeof(Real) after the magic.
constexpr std::uint64_t kCheckpointMagic = 0x32544B5043444C43ULL;

void put_rng(CheckpointWriter& w, const Rng& r) {
  for (auto word : r.state()) w.put(word);
}

void get_rng(CheckpointReader& r, Rng& rng) {
  Rng::State s;
  for (auto& word : s) word = r.get<std::uint64_t>();
  rng.set_state(s);
}

void put_stat(CheckpointWriter& w, const RunningStat& stat) {
  const RunningStatState s = stat.state();
  w.put<std::int64_t>(s.count);
  w.put_vector(s.mean);
  w.put_vector(s.sum_sq);
}

void get_stat(CheckpointReader& r, RunningStat& stat) {
  RunningStatState s;
  s.count = r.get<std::int64_t>();
  s.mean = r.get_vector<StatReal>(stat.dim());
  s.sum_sq = r.get_vector<StatReal>(stat.dim());
  stat.set_state(s);
}

void put_adam(CheckpointWriter& w, const Adam& a) {
  w.put_vector(a.first_moment());
  w.put_vector(a.second_moment());
  w.put<std::int64_t>(a.step_count());
}

void get_adam(CheckpointReader& r, Adam& a, int n) {
  Vector m = r.get_vector(n), v = r.get_vector(n);
  a.set_state(m, v, r.get<std::int64_t>());
}

}  // namespace

std::string Trainer::checkpoint() const {
  CheckpointWriter w;
  w.put(kCheckpointMagic);
  w.put<std::uint8_t>(sizeof(Real));
  w.put_string(config_hash(config_));
  w.put<std::int32_t>(iteration_);
  w.put<std::int64_t>(env_steps_);
  w.put_vector(policy_.params());
  w.put_vector(value_.params());
  put_adam(w, policy_opt_.adam());
  put_adam(w, value_opt_.adam());
  put_stat(w, obs_norm_.stat());
  put_stat(w, reward_scaler_.stat());
  w.put<double>(reward_scaler_.running_return());
  put_rng(w, sampling_rng_);
  put_rng(w, shuffle_rng_);
  put_rng(w, fisher_rng_);
  put_rng(w, task_->rng());
  w.put<std::int64_t>(static_cast<std::int64_t>(episodes_.size()));
  for (const auto& e : episodes_) {
    w.put<std::int32_t>(e.iteration);
    w.put<std::int32_t>(e.length);
    w.put<double>(e.ret);
    w.put<std::uint8_t>(e.truncated ? 1 : 0);
  }
  return w.bytes();
}

void Trainer::restore(const std::string& bytes) {
  CheckpointReader r(bytes);
  if (r.get<std::uint64_t>() != kCheckpointMagic) throw InputError("not a codelevel checkpoint");
  if (r.get<std::uint8_t>() != sizeof(Real)) {
    throw InputError(
        std::string("checkpoint was written by a build of another precision (this is ") +
        real_precision_name() + ")");
  }
  if (r.get_string() != config_hash(config_)) {
    throw InputError("checkpoint belongs to a different configuration");
  }
  iteration_ = r.get<std::int32_t>();
  env_steps_ = r.get<std::int64_t>();
  policy_.params() = r.get_vector(policy_.num_params());
  value_.params() = r.get_vector(value_.num_params());
  get_adam(r, policy_opt_.adam(), policy_.num_params());
  get_adam(r, value_opt_.adam(), value_.num_params());
  get_stat(r, obs_norm_.mutable_stat());
  get_stat(r, reward_scaler_.mutable_stat());
  reward_scaler_.set_running_return(r.get<double>());
  get_rng(r, sampling_rng_);
  get_rng(r, shuffle_rng_);
  get_rng(r, fisher_rng_);
  get_rng(r, task_->rng());
  const auto n = r.get<std::int64_t>();
  episodes_.clear();
  for (std::int64_t i = 0; i < n; ++i) {
    EpisodeRecord e;
    e.iteration = r.get<std::int32_t>();
    e.length = r.get<std::int32_t>();
    e.ret = r.get<double>();
    e.truncated = r.get<std::uint8_t>() != 0;
    episodes_.push_back(e);
  }
  if (!r.done()) throw InputError("checkpoint: trailing bytes");
}

}  // namespace codelevel

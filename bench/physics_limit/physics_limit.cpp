#include "bench/physics_limit/physics_limit.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "algos/trainer.h"
#include "common/error.h"
#include "common/fma_peak.h"
#include "common/rng.h"
#include "common/thread_cpu_time.h"
#include "envs/task.h"

namespace codelevel::bench {
namespace {

// Runs `f` once and returns its wall and CPU time.
template <typename F>
Timing timed(F&& f) {
  const auto w0 = std::chrono::steady_clock::now();
  const double c0 = thread_cpu_seconds();
  f();
  Timing t;
  t.cpu = thread_cpu_seconds() - c0;
  t.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  return t;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Uniform random action inside the control range.
void random_action(const TaskInfo& info, Rng& rng, std::vector<double>& a) {
  for (std::size_t i = 0; i < a.size(); ++i)
    a[i] = rng.uniform(info.action_low[i], info.action_high[i]);
}

// Task::step with uniform random actions, resetting when an episode ends; run() continues the
// same episode stream across calls.
class EnvPhysics {
 public:
  EnvPhysics(const std::string& env, std::uint64_t seed)
      : task_(make_task(env)), rng_(derive_seed(seed, "bench_actions")) {
    task_->seed(seed);
    action_.resize(task_->info().act_dim);
    task_->reset();
  }
  // Times `steps` more env steps.
  Timing run(std::int64_t steps) {
    return timed([&] {
      for (std::int64_t s = 0; s < steps; ++s) {
        random_action(task_->info(), rng_, action_);
        const StepResult r = task_->step(action_);
        sink_ += r.reward;
        if (r.terminated || r.truncated) task_->reset();
      }
    });
  }
  // Whether every reward so far was finite.
  bool finite() const { return std::isfinite(sink_); }

 private:
  std::unique_ptr<Task> task_;
  Rng rng_;
  std::vector<double> action_;
  double sink_ = 0.0;
};

// The bare physics of the same model (Task::bare_physics): frame_skip physics steps per env step,
// random control per env step, a reset every 1000 env steps.
class BareLoop {
 public:
  BareLoop(const std::string& env, std::uint64_t seed)
      : task_(make_task(env)),
        physics_(task_->bare_physics()),
        rng_(derive_seed(seed, "bench_actions")),
        action_(static_cast<std::size_t>(task_->info().act_dim)) {}
  // Times `steps` more env steps' worth of physics steps.
  Timing run(std::int64_t steps) {
    return timed([&] {
      for (std::int64_t s = 0; s < steps; ++s) {
        random_action(task_->info(), rng_, action_);
        physics_->step(action_);
        if (++done_ % 1000 == 0) physics_->reset();
      }
    });
  }

 private:
  std::unique_ptr<Task> task_;
  std::unique_ptr<BarePhysics> physics_;
  Rng rng_;
  std::vector<double> action_;
  std::int64_t done_ = 0;
};

RepeatTiming time_repeat(const TrainConfig& config, std::uint64_t seed,
                         std::uint64_t physics_seed) {
  Trainer trainer(config, seed);
  EnvPhysics physics(config.env, physics_seed);
  BareLoop bare(config.env, physics_seed);
  RepeatTiming r;
  auto add = [](Timing& sum, const Timing& t) {
    sum.wall += t.wall;
    sum.cpu += t.cpu;
  };
  while (!trainer.finished()) {
    IterationMetrics m;
    add(r.trainer, timed([&] { m = trainer.run_iteration(); }));
    const std::int64_t steps =
        static_cast<std::int64_t>(config.steps_per_iteration) * (m.has_diagnostics ? 2 : 1);
    add(r.physics, physics.run(steps));
    add(r.bare, bare.run(steps));
    r.simulated_steps += steps;
    r.rollout += m.seconds_rollout;
    r.gae += m.seconds_gae;
    r.value += m.seconds_value;
    r.policy += m.seconds_policy;
  }
  if (!physics.finite()) std::fprintf(stderr, "warning: non-finite reward sum\n");
  return r;
}

}  // namespace

double mlp_multiply_adds(int in, const std::vector<int>& hidden, int out) {
  std::vector<int> sizes{in};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(out);
  double macs = 0.0;
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
    const double layer = static_cast<double>(sizes[l]) * sizes[l + 1];
    macs += (l == 0 ? 2.0 : 3.0) * layer;
  }
  return macs;
}

PhysicsLimitResult run_physics_limit(
    const TrainConfig& config, int repeats, std::uint64_t seed,
    const std::function<void(int, const RepeatTiming&)>& on_repeat) {
  if (repeats < 1) throw InputError("--repeats must be >= 1");
  PhysicsLimitResult out;
  std::vector<double> tw, tc, pw, pc, bw, bc, rw, rc, roll, peaks;
  for (int r = 0; r < repeats; ++r) {
    RepeatTiming t = time_repeat(config, seed, seed + 1000 + r);
    t.fma_peak = measure_fma_peak();  // after each repeat, so the VM's speed phases average in
    tw.push_back(t.trainer.wall);
    tc.push_back(t.trainer.cpu);
    pw.push_back(t.physics.wall);
    pc.push_back(t.physics.cpu);
    bw.push_back(t.bare.wall);
    bc.push_back(t.bare.cpu);
    rw.push_back(t.trainer.wall / t.physics.wall);
    rc.push_back(t.trainer.cpu / t.physics.cpu);
    roll.push_back(t.rollout);
    peaks.push_back(t.fma_peak);
    out.repeats.push_back(t);
    on_repeat(r, t);
  }
  out.trainer_wall = median(tw);
  out.trainer_cpu = median(tc);
  out.physics_wall = median(pw);
  out.physics_cpu = median(pc);
  out.bare_wall = median(bw);
  out.bare_cpu = median(bc);
  out.ratio_wall = median(rw);
  out.ratio_cpu = median(rc);
  out.rollout = median(roll);
  out.fma_peak = median(peaks);
  // The rollout phase covers the training batches only; compare it per env step.
  out.train_share = static_cast<double>(config.iterations) * config.steps_per_iteration /
                    static_cast<double>(out.repeats.back().simulated_steps);
  if (config.step == PolicyStep::kPpo) {
    // The arithmetic of the PPO update (value epochs + policy epochs over every sample).
    const TaskInfo& info = task_info(config.env);
    out.update_multiply_adds =
        (config.value_epochs * mlp_multiply_adds(info.obs_dim, config.hidden_sizes, 1) +
         config.ppo_epochs * mlp_multiply_adds(info.obs_dim, config.hidden_sizes, info.act_dim)) *
        config.steps_per_iteration;
  }
  return out;
}

}  // namespace codelevel::bench

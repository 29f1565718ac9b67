// Env step per task next to the bare mj_step loop of the same compiled model. Both use uniform
// random actions inside the control range (a fresh draw per env step) and count items in env
// steps, so their items/s are directly comparable:
//   BM_EnvStep/<id>:    Task::step (frame_skip mj_step + reward, termination, observation), with
//                       Task::reset whenever the episode ends, as in a rollout;
//   BM_MjStepLoop/<id>: Task::bare_physics (frame_skip bare mj_step calls on a private mjData of
//                       the same mjModel), a reset every 1000 env steps (no termination logic).
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "bench/env_benchmarks.h"
#include "common/rng.h"
#include "envs/task.h"

namespace codelevel::bench {
namespace {

// Uniform random action inside [low, high] per component.
void random_action(const TaskInfo& info, Rng& rng, std::vector<double>& a) {
  for (std::size_t i = 0; i < a.size(); ++i)
    a[i] = rng.uniform(info.action_low[i], info.action_high[i]);
}

void BM_EnvStep(benchmark::State& state, const std::string& id) {
  auto task = make_task(id);
  task->seed(1);
  task->reset();
  Rng rng(2);
  std::vector<double> action(task->info().act_dim);
  double resets = 0;
  for (auto _ : state) {
    random_action(task->info(), rng, action);
    const StepResult r = task->step(action);
    if (r.terminated || r.truncated) {
      task->reset();
      resets += 1;
    }
    benchmark::DoNotOptimize(r.reward);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["episode_len"] = static_cast<double>(state.iterations()) / (resets + 1);
}

void BM_MjStepLoop(benchmark::State& state, const std::string& id) {
  auto task = make_task(id);
  const auto physics = task->bare_physics();
  Rng rng(2);
  std::vector<double> action(task->info().act_dim);
  int since_reset = 0;
  for (auto _ : state) {
    random_action(task->info(), rng, action);
    physics->step(action);
    if (++since_reset == 1000) {
      physics->reset();
      since_reset = 0;
    }
    benchmark::DoNotOptimize(physics->probe());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["frame_skip"] = physics->frame_skip();
}

}  // namespace

void register_env_benchmarks() {
  for (const std::string& id : task_ids()) {
    benchmark::RegisterBenchmark(("BM_EnvStep/" + id).c_str(), BM_EnvStep, id)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_MjStepLoop/" + id).c_str(), BM_MjStepLoop, id)
        ->Unit(benchmark::kMicrosecond);
  }
}

}  // namespace codelevel::bench

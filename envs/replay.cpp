#include "envs/replay.h"

#include <cstdio>

namespace codelevel {

std::vector<ReplayRow> replay_episode(Task& task, const ActionSequence& actions, int max_steps) {
  std::vector<ReplayRow> rows;
  task.reset();
  auto obs = task.observation();
  rows.push_back({0, StepResult{}, {obs.begin(), obs.end()}});
  for (int t = 0; t < max_steps; ++t) {
    auto a = actions.at(t);
    if (!a) break;
    StepResult r = task.step(*a);
    obs = task.observation();
    rows.push_back({t + 1, r, {obs.begin(), obs.end()}});
    if (r.terminated || r.truncated) break;
  }
  return rows;
}

void write_replay_csv(const TaskInfo& info, const std::vector<ReplayRow>& rows, std::ostream& out) {
  out << "step,reward";
  for (const auto& t : info.reward_terms) out << ',' << t;
  out << ",terminated,truncated";
  for (int i = 0; i < info.obs_dim; ++i) out << ",obs_" << i;
  out << '\n';
  char buf[32];
  auto num = [&](double v) {
    std::snprintf(buf, sizeof(buf), "%.17g", v);
    out << ',' << buf;
  };
  for (const auto& row : rows) {
    out << row.step;
    num(row.result.reward);
    for (std::size_t i = 0; i < info.reward_terms.size(); ++i) num(row.result.terms[i]);
    out << ',' << int(row.result.terminated) << ',' << int(row.result.truncated);
    for (double v : row.observation) num(v);
    out << '\n';
  }
}

}  // namespace codelevel

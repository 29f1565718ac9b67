// Steps one episode of a task under an open-loop action sequence, recording every step.
#pragma once

#include <ostream>
#include <vector>

#include "envs/action_sequence.h"
#include "envs/task.h"

namespace codelevel {

// One recorded env step (step 0 is the reset).
struct ReplayRow {
  int step = 0;                     // env steps taken (0 = reset observation)
  StepResult result;                // reward and flags (all zero for the reset row)
  std::vector<double> observation;  // observation after the step (obs_dim)
};

// Resets `task` and steps it until termination, truncation, `max_steps` or the end of `actions`.
std::vector<ReplayRow> replay_episode(Task& task, const ActionSequence& actions, int max_steps);

// Writes rows as CSV: step,reward,<terms>,terminated,truncated,obs_0..obs_{n-1} (17 digits).
void write_replay_csv(const TaskInfo& info, const std::vector<ReplayRow>& rows, std::ostream& out);

}  // namespace codelevel

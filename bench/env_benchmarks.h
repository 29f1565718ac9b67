// Registration of the per-task physics benchmarks (one pair per env id, known only at run time).
#pragma once

namespace codelevel::bench {

// Registers BM_EnvStep/<id> and BM_MjStepLoop/<id> for every id in task_ids().
void register_env_benchmarks();

}  // namespace codelevel::bench

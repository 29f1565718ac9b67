// Entry point of codelevel_bench: Google Benchmark's console table plus, unless the caller chose
// an output file, the same results as JSON in ./codelevel_bench.json.
#include <benchmark/benchmark.h>

#include <cstring>
#include <string>
#include <vector>

#include "algos/real.h"
#include "bench/env_benchmarks.h"
#include "common/allocator.h"

int main(int argc, char** argv) {
  codelevel::keep_large_allocations_on_heap();
  std::vector<char*> args(argv, argv + argc);
  bool has_out = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--benchmark_out=", 16) == 0) has_out = true;
  }
  std::string out_flag = "--benchmark_out=codelevel_bench.json";
  std::string format_flag = "--benchmark_out_format=json";
  if (!has_out) {
    args.push_back(out_flag.data());
    args.push_back(format_flag.data());
  }
  int n = static_cast<int>(args.size());
  args.push_back(nullptr);
  codelevel::bench::register_env_benchmarks();
  benchmark::AddCustomContext("precision", codelevel::real_precision_name());
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

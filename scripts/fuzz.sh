#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz, clang) in build-fuzz/ and runs each for SECONDS
# (default 600), one at a time, from its seed corpus tests/fuzz/corpus/<target>/ into a working
# corpus build-fuzz/fuzz-corpus/<target>/; crashing, slow or memory-hungry inputs are written to
# build-fuzz/fuzz-artifacts/<target>/. Usage: scripts/fuzz.sh [SECONDS] [TARGET...]
# (targets: csv_text study results_import foreign_runs actions data_file train_config).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(csv_text study results_import foreign_runs actions data_file train_config)
fi
if [ ! -f build-fuzz/CMakeCache.txt ]; then
  cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14 -DCODELEVEL_FUZZ=ON >/dev/null
fi
flock /tmp/codelevel-build.lock cmake --build build-fuzz -j"$(nproc)" \
  --target "${targets[@]/#/fuzz_}"
status=0
for t in "${targets[@]}"; do
  work=build-fuzz/fuzz-corpus/$t
  artifacts=build-fuzz/fuzz-artifacts/$t
  mkdir -p "$work" "$artifacts"
  echo "== fuzz_$t for ${seconds}s"
  nice -n 5 "build-fuzz/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -rss_limit_mb=1024 \
    -timeout=10 -max_len=65536 -len_control=0 -print_final_stats=1 -artifact_prefix="$artifacts/" \
    "$work" "tests/fuzz/corpus/$t" || status=1
done
exit $status

#!/usr/bin/env bash
# Measures the coverage of the table reports' intervals on the shipped Table 2 and Table 3 agents
# (bench/interval_coverage/interval_coverage.cpp) and prints the Markdown table of RESULTS.md.
# Usage: bench/interval_coverage/run.sh [DATASETS] [WORK_DIR] [OPTION...]   (from the repository
# root, after building the targets codelevel and codelevel_interval_coverage in build/); OPTIONs
# go to the benchmark, e.g. --only-sd for the cell sd rows alone.
set -euo pipefail
datasets="${1:-2000}"
work="${2:-$(mktemp -d /tmp/interval-coverage.XXXXXX)}"
mkdir -p "$work"
bench/interval_coverage/table_scores.sh "$work/store.db" "$work"
nice -n 5 build/bench/interval_coverage/codelevel_interval_coverage \
  --scores "table2=$work/table2/scores.csv" --scores "table3=$work/table3/scores.csv" \
  --datasets "$datasets" --resamples 1000 --bt-resamples 1000 --confidence 0.95 --seed 1 "${@:3}"

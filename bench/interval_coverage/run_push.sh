#!/usr/bin/env bash
# Measures the push study's interval coverage and verdict error rates on the shipped Table 2 and
# Table 3 agents (bench/interval_coverage/push_coverage.h) and prints the benchmark's Markdown
# tables. Usage: bench/interval_coverage/run_push.sh [DATASETS] [OTHER_AGENTS] [WORK_DIR]
# (from the repository root, after building the targets codelevel and codelevel_push_coverage in
# build/), e.g. run_push.sh 1000 16,32,80.
set -euo pipefail
datasets="${1:-1000}"
other="${2:-16,32,80}"
work="${3:-$(mktemp -d /tmp/push-coverage.XXXXXX)}"
mkdir -p "$work"
bench/interval_coverage/table_scores.sh "$work/store.db" "$work"
nice -n 5 build/bench/interval_coverage/codelevel_push_coverage \
  --scores "$work/table2/scores.csv" --scores "$work/table3/scores.csv" \
  --datasets "$datasets" --other-agents "$other" --resamples 1000 --confidence 0.95 \
  --alpha 0.05 --spread 2 --shifts 0.5,1 --seed 1

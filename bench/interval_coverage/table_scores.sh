#!/usr/bin/env bash
# The shipped Table 2 and Table 3 agents' final5 scores, the data every coverage benchmark here
# resamples: imports reference/results/tables into STORE (unless it exists) and writes
# WORK/table2/scores.csv and WORK/table3/scores.csv. Usage (from the repository root; run by
# run.sh, run_push.sh and run_added.sh): bench/interval_coverage/table_scores.sh STORE WORK
set -euo pipefail
store="$1"
work="$2"
if [[ ! -f "$store" ]]; then
  build/apps/codelevel import reference/results/tables --into "$store" >&2
fi
for study in table2 table3; do
  build/apps/codelevel export-scores --store "$store" --study "$study" --score final5 \
    --out "$work/$study" >&2
done

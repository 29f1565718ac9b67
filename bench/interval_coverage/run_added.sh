#!/usr/bin/env bash
# Measures the intervals added to the coverage benchmark after run.sh's table (RESULTS.md, "The
# remaining intervals"): the rliable aggregates and performance-profile bands as the reports
# print them now, the learning-curve bands and trust-region intervals of table2 and quick, and
# the attribution effect CIs; then the error rates of the verdicts against the paper and of the
# claims (RESULTS.md, "The verdicts' error rates"); then Figure 1's claim intervals and error rates
# (ablation_coverage.h).
# Usage: bench/interval_coverage/run_added.sh [WORK_DIR]   (from the repository root, after
# building the targets codelevel and codelevel_interval_coverage in build/).
set -euo pipefail
work="${1:-$(mktemp -d /tmp/interval-coverage-added.XXXXXX)}"
mkdir -p "$work"
bin=build/bench/interval_coverage/codelevel_interval_coverage
# Uncompressed copies of an export directory for the whole-run intervals.
unpack() {
  local from="$1" to="$2"
  mkdir -p "$to"
  cp "$from/runs.csv" "$from/study_runs.csv" "$to/"
  ln -sfn "$(realpath "$from/configs")" "$to/configs"
  for t in iterations diagnostics; do gzip -dc "$from/$t.csv.gz" >"$to/$t.csv"; done
}
for set in attribution ablation; do
  if [[ ! -f "$work/$set.db" ]]; then
    build/apps/codelevel import "reference/results/$set" --into "$work/$set.db" >&2
  fi
done
bench/interval_coverage/table_scores.sh "$work/tables.db" "$work"
build/apps/codelevel export-scores --store "$work/attribution.db" --study attribution \
  --score final5 --out "$work/attribution" >&2
build/apps/codelevel export-scores --store "$work/ablation.db" --study ablation --score max \
  --out "$work/ablation" >&2
unpack reference/results/tables "$work/runs-tables"
unpack reference/results/quick "$work/runs-quick"
scores=(--scores "table2=$work/table2/scores.csv" --scores "table3=$work/table3/scores.csv")
common=(--resamples 1000 --confidence 0.95 --seed 1)
# rliable aggregates and profile bands (500 data sets), table2 curves and trust regions (500).
nice -n 5 "$bin" "${scores[@]}" --only-added --random-scores reference/random-policy-scores.toml \
  --agg-datasets 500 --runs "table2=$work/runs-tables" --runs-datasets 500 "${common[@]}"
# quick's curves and trust regions (500 data sets).
nice -n 5 "$bin" --runs "quick=$work/runs-quick" --runs-datasets 500 "${common[@]}" | tail -n +3
# The attribution effect CIs (2000 simulated studies per task).
nice -n 5 "$bin" --attribution "$work/attribution/scores.csv" \
  --attribution-study reference/results/attribution/studies/attribution.toml \
  --attribution-datasets 2000 "${common[@]}" | tail -n +3
# The verdicts' error rates (2000 data sets each).
nice -n 5 "$bin" "${scores[@]}" --only-added --verdicts --verdict-datasets 2000 "${common[@]}" |
  tail -n +3
# Figure 1's claims (1000 data sets per pool, agents per cell and truth).
nice -n 5 "$bin" --ablation "$work/ablation/scores.csv" \
  --ablation-study reference/results/ablation/studies/ablation.toml --ablation-datasets 1000 \
  "${common[@]}" | tail -n +3

#!/usr/bin/env bash
# Learning-quality benchmark of issue 3: each preset at the paper's full budget (488 x 2048 steps)
# with SEEDS seeds, J runs in parallel; prints final5 and max per run and the per-cell means.
# usage: scripts/learning-benchmark.sh OUTDIR "algo:env ..." [SEEDS=4] [J=2] [BINARY]
set -euo pipefail
out=$1; cells=$2; seeds=${3:-4}; jobs=${4:-2}; bin=${5:-build/apps/codelevel}
mkdir -p "$out"
for cell in $cells; do
  for s in $(seq 0 $((seeds - 1))); do echo "$cell $s"; done
done | xargs -P "$jobs" -L 1 bash -c '
  algo=${0%%:*}; env=${0#*:}; seed=$1; dir='"$out"'/$algo-$env-$seed
  [ -f "$dir/summary.toml" ] && grep -q finished "$dir/summary.toml" && exit 0
  nice -n 5 '"$bin"' train --algo "$algo" --env "$env" --seed "$seed" --out "$dir" -q > "$dir.log" 2>&1 || echo "FAILED $dir"'
printf "%-12s %-12s %6s %10s %10s\n" algo env seeds final5 max
for cell in $cells; do
  algo=${cell%%:*}; env=${cell#*:}
  awk -v a="$algo" -v e="$env" '/^final5/ {f+=$3; n++} /^max/ {m+=$3} END {if (n) printf "%-12s %-12s %6d %10.1f %10.1f\n", a, e, n, f/n, m/n}' \
    "$out"/"$algo-$env"-*/summary.toml 2>/dev/null || true
done

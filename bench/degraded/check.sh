#!/usr/bin/env bash
# check.sh STORE OUTDIR: reproduce.sh's tail (the report, then scripts/reference-verdict.sh) for
# STORE, study quick, against the shipped reference imported into /tmp/degraded/quick-reference.db. Binary: /tmp/degraded/codelevel.
set -euo pipefail
cd /work/main
B=/tmp/degraded/codelevel
store=$1; out=$2; mkdir -p "$out"
ref_dir=reference/results/quick
refdb=/tmp/degraded/quick-reference.db
ref_flags=(--check --tolerance 0.15 --reference-store "$refdb")
set +e
/usr/bin/time -f "report wall %e s" $B report --store "$store" --study quick --format html,md --out "$out" \
  "${ref_flags[@]}" >"$out/check.txt" 2>&1
rc=$?
set -e
grep -v '^report: wrote' "$out/check.txt" || true
echo "report exit status: $rc"
case "$rc" in
  0 | 1 | 4 | 5) ;;
  *) exec ./scripts/check-verdict.sh "$rc" - - ;;
esac
ours=$($B version | awk '$1 == "numerics" {print $2}')
theirs=$(awk -F, 'NR == 2 {print $6}' "$ref_dir/runs.csv")
exec ./scripts/reference-verdict.sh "$store" quick "$refdb" "$rc" "$ours" "$theirs"

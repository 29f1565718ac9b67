#!/usr/bin/env bash
# The calibration benchmark of the main job's regression check (`report --check --tolerance 0.15
# --reference-store`, report/regression_check.h) on the shipped quick reference: false alarms by
# subset resampling at 2, 3, 4 and 8 agents per cell (subsets of the reference checked against
# it; the check leaves our runs out of its arm, so each is checked against the rest), and power
# against a synthetic shift of every cell's returns (no degraded study is trained here). Then one
# subset end to end through the CLI. Needs the build's codelevel and codelevel_check_calibration
# (cmake --build build --target codelevel codelevel_check_calibration) and sqlite3; extra
# arguments go to codelevel_check_calibration (--subsets N, --agents 2,4, --shift -0.1, --seed S).
# Results: BENCHMARKS.md, "Regression check calibration".
set -euo pipefail
cd "$(dirname "$0")/.."
B=${CODELEVEL_BUILD_DIR:-build}
for bin in "$B/apps/codelevel" "$B/bench/check_calibration/codelevel_check_calibration"; do
  if [ ! -x "$bin" ]; then
    echo "check-calibration: $bin is missing; build it: cmake --build $B --target codelevel codelevel_check_calibration" >&2
    exit 2
  fi
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$B/apps/codelevel" import reference/results/quick --into "$tmp/ref.db" >/dev/null
"$B/bench/check_calibration/codelevel_check_calibration" --store "$tmp/ref.db" "$@"

# End to end: the reference's replicates 0 and 1 alone, checked against the reference.
cp "$tmp/ref.db" "$tmp/two.db"
sqlite3 "$tmp/two.db" "DELETE FROM study_runs WHERE study = 'quick' AND replicate >= 2;"
set +e
"$B/apps/codelevel" report --store "$tmp/two.db" --study quick --check --tolerance 0.15 \
  --reference-store "$tmp/ref.db" >"$tmp/check.txt" 2>&1
rc=$?
set -e
echo
echo "end to end: the reference's replicates 0 and 1 checked against it with report --check: exit $rc: $(grep '^check:' "$tmp/check.txt")"

#!/usr/bin/env bash
# The main job: sets up (Debian packages), builds, runs the reduced `quick` study on all cores into
# results/quick.db (resumable: rerun to continue), writes a paper-style report to report-out/quick/
# and compares the run with the suite's shipped reference (reference/results/quick, the same
# protocol at up to 32 agents per cell): bit for bit where this build has the reference's numerics
# version (the same seeds give the same runs), otherwise with the report's powered regression
# check (scripts/reference-verdict.sh, then scripts/check-verdict.sh). The last line says whether this build reproduces the reference;
# a report that fails or crashes is an error, never a verdict.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target codelevel
B=./build/apps/codelevel
mkdir -p results report-out/quick
$B sweep --study quick --jobs "$(nproc)" --store results/quick.db

ref_dir=reference/results/quick
ref_flags=()
if [ -f "$ref_dir/runs.csv" ]; then
  rm -f results/quick-reference.db
  $B import "$ref_dir" --into results/quick-reference.db >/dev/null
  ref_flags=(--check --tolerance 0.15 --reference-store results/quick-reference.db)
fi
set +e
$B report --store results/quick.db --study quick --format html,md --out report-out/quick \
  "${ref_flags[@]}" >report-out/quick/check.txt 2>&1
rc=$?
set -e
grep -v '^report: wrote' report-out/quick/check.txt || true
echo "report: report-out/quick/ (open report.html)"
case "$rc" in
  0 | 1 | 4 | 5) ;;
  *) exec ./scripts/check-verdict.sh "$rc" - - ;;  # an error or a crash of the report
esac

if [ ${#ref_flags[@]} -eq 0 ]; then
  echo "reproduces the suite's reference: NOT CHECKED (no shipped reference in $ref_dir)"
  exit 0
fi
ours=$($B version | awk '$1 == "numerics" {print $2}')
theirs=$(awk -F, 'NR == 2 {print $6}' "$ref_dir/runs.csv")
exec ./scripts/reference-verdict.sh results/quick.db quick results/quick-reference.db "$rc" \
  "$ours" "$theirs"

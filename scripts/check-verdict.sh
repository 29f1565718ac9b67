#!/usr/bin/env bash
# The main job's statistical verdict (scripts/reproduce.sh) from the exit status of
# `codelevel report --check` against the shipped reference: prints the verdict line and exits with
# the job's status. Usage: check-verdict.sh REPORT_STATUS OUR_NUMERICS REFERENCE_NUMERICS.
#   0        YES (statistically): every cell consistent and the check powered (exit 0)
#   1        NO: a regression (exit 1)
#   4        INCONCLUSIVE: nothing inconsistent, but something underpowered (exit 0)
#   other    ERROR: the report failed or crashed (exit with its status)
set -euo pipefail
if [ $# -ne 3 ]; then
  echo "usage: check-verdict.sh REPORT_STATUS OUR_NUMERICS REFERENCE_NUMERICS" >&2
  exit 2
fi
rc=$1
ours=$2
theirs=$3
case "$rc" in
  0)
    echo "reproduces the suite's reference: YES (statistically): every cell is consistent with the reference and the check is adequately powered (numerics $ours, reference $theirs)"
    ;;
  1)
    echo "reproduces the suite's reference: NO: a regression against the reference (numerics $ours, reference $theirs); see report-out/quick/check.txt"
    exit 1
    ;;
  4)
    echo "reproduces the suite's reference: INCONCLUSIVE: this build computes other numbers ($ours; reference $theirs), so no run can be compared bit for bit, and nothing is inconsistent but these agents cannot detect a 15% difference with 80% power (at the check's family-wise level, Holm over its cells) in every cell; see report-out/quick/check.txt"
    ;;
  *)
    echo "reproduces the suite's reference: ERROR: report exited $rc; see report-out/quick/check.txt"
    if [[ "$rc" =~ ^[0-9]+$ ]] && [ "$rc" -gt 0 ] && [ "$rc" -lt 256 ]; then exit "$rc"; fi
    exit 2
    ;;
esac

#!/usr/bin/env bash
# The main job's last line (scripts/reproduce.sh; also bench/degraded/check.sh): bit for bit where
# the runs of STUDY in STORE are the reference's own runs (same configuration, seed and numerics
# version), otherwise the statistical verdict of scripts/check-verdict.sh from REPORT_STATUS.
#   YES          every finished run of the study is a finished run of the reference, and no
#                iteration differs in mean_return, episodes or env_steps (exit 0)
#   NO           an iteration of a shared run differs bit for bit (exit 1)
#   otherwise    check-verdict.sh REPORT_STATUS OUR_NUMERICS REFERENCE_NUMERICS
# Usage: reference-verdict.sh STORE STUDY REFERENCE_STORE REPORT_STATUS OUR_NUMERICS
#        REFERENCE_NUMERICS
set -euo pipefail
if [ $# -ne 6 ]; then
  echo "usage: reference-verdict.sh STORE STUDY REFERENCE_STORE REPORT_STATUS OUR_NUMERICS REFERENCE_NUMERICS" >&2
  exit 2
fi
store=$1
study=$2
refdb=$3
rc=$4
ours=$5
theirs=$6
here=$(dirname "$0")
for f in "$store" "$refdb"; do
  if [ ! -f "$f" ]; then
    echo "reproduces the suite's reference: ERROR: no store '$f'" >&2
    exit 2
  fi
done
case "$study" in
  *[!A-Za-z0-9_-]* | "")
    echo "reproduces the suite's reference: ERROR: study name '$study' is not a plain name" >&2
    exit 2
    ;;
esac
# Runs of this study that the reference also holds and how many of their iterations differ in any
# stored value. The reference is attached read-only through a URI.
read -r mine shared differing < <(sqlite3 -separator ' ' "file:$store?mode=ro" "
  ATTACH 'file:$refdb?mode=ro' AS ref;
  SELECT (SELECT count(*) FROM study_runs m JOIN runs r USING (run_id)
          WHERE m.study = '$study' AND r.status = 'finished'),
         (SELECT count(*) FROM study_runs m JOIN runs r USING (run_id) JOIN ref.runs f USING (run_id)
          WHERE m.study = '$study' AND r.status = 'finished' AND f.status = 'finished'),
         (SELECT count(*) FROM iterations i JOIN ref.iterations j USING (run_id, iteration)
          WHERE i.mean_return IS NOT j.mean_return OR i.episodes IS NOT j.episodes
             OR i.env_steps IS NOT j.env_steps);")
if [ "$differing" -gt 0 ]; then
  echo "reproduces the suite's reference: NO: $differing iterations of the $shared runs shared with the reference differ bit for bit although the numerics version ($ours) is the same"
  exit 1
elif [ "$shared" -gt 0 ] && [ "$shared" -eq "$mine" ]; then
  echo "reproduces the suite's reference: YES: all $shared runs are bit-identical to the shipped reference runs (numerics version $ours)"
else
  exec "$here/check-verdict.sh" "$rc" "$ours" "$theirs"
fi

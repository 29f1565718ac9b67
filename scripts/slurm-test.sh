#!/usr/bin/env bash
# End-to-end Slurm test on one node (toolchain.md §5): installs slurm-wlm + munge if missing,
# starts munged, slurmctld and slurmd in a scratch directory, runs a tiny study as an
# `sbatch --array` of 4 shards, merges the shard stores and checks that the merged store equals
# the same study run locally, run for run, bit for bit (`codelevel status --digest`). Stops the
# daemons it started. Prints PASS or FAIL; exit status 0 on PASS.
#
# usage: scripts/slurm-test.sh [path/to/codelevel]   (default: build/apps/codelevel)
# Needs root (package install, daemons run as root). Takes about 1 minute.
set -uo pipefail
cd "$(dirname "$0")/.."
BIN="$(realpath "${1:-build/apps/codelevel}")"
START=$(date +%s)
fail() { echo "slurm-test: FAIL: $*"; exit 1; }
[ -x "$BIN" ] || fail "codelevel binary '$BIN' not found (build it first or pass its path)"
[ "$(id -u)" = 0 ] || fail "must run as root (starts slurmctld/slurmd as root)"

if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null ||
   ! command -v sbatch >/dev/null || ! command -v munged >/dev/null; then
  echo "slurm-test: installing slurmctld slurmd slurm-client munge"
  (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
     slurmctld slurmd slurm-client munge >/dev/null) || fail "apt-get install failed"
fi

SLURM_DIR="$(mktemp -d /tmp/codelevel-slurm-XXXXXX)"
STARTED_MUNGE=0
cleanup() {
  for f in "$SLURM_DIR/slurmd.pid" "$SLURM_DIR/slurmctld.pid"; do
    [ -s "$f" ] && kill "$(cat "$f")" 2>/dev/null
  done
  if [ "$STARTED_MUNGE" = 1 ] && [ -s /run/munge/munged.pid ]; then
    kill "$(cat /run/munge/munged.pid)" 2>/dev/null
  fi
  sleep 1
  rm -rf "$SLURM_DIR"
}
trap cleanup EXIT

# munge: reuse a running munged, else start one.
if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
  [ -f /etc/munge/munge.key ] || { mkdir -p /etc/munge &&
    dd if=/dev/urandom of=/etc/munge/munge.key bs=1 count=1024 status=none &&
    chown munge:munge /etc/munge/munge.key && chmod 400 /etc/munge/munge.key; }
  mkdir -p /run/munge && chown munge:munge /run/munge && chmod 755 /run/munge
  runuser -u munge -- /usr/sbin/munged || fail "munged did not start"
  STARTED_MUNGE=1
  for _ in $(seq 50); do munge -n 2>/dev/null | unmunge >/dev/null 2>&1 && break; sleep 0.1; done
  munge -n | unmunge >/dev/null 2>&1 || fail "munge does not work"
fi

HOST="$(hostname -s)"
CPUS="$(nproc)"
# Private ports so a concurrent Slurm (or an earlier run) does not collide.
PORT=$((20000 + RANDOM % 20000))
mkdir -p "$SLURM_DIR"/{state,spool,out}
cat > "$SLURM_DIR/slurm.conf" <<CONF
ClusterName=codelevel
SlurmctldHost=$HOST
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0,sched_min_interval=100000
StateSaveLocation=$SLURM_DIR/state
SlurmdSpoolDir=$SLURM_DIR/spool
SlurmctldPidFile=$SLURM_DIR/slurmctld.pid
SlurmdPidFile=$SLURM_DIR/slurmd.pid
SlurmctldLogFile=$SLURM_DIR/slurmctld.log
SlurmdLogFile=$SLURM_DIR/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
SlurmctldPort=$PORT
SlurmdPort=$((PORT + 1))
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$HOST CPUs=$CPUS RealMemory=1000 State=UNKNOWN
PartitionName=debug Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$SLURM_DIR/slurm.conf"
slurmctld || fail "slurmctld did not start (see $SLURM_DIR/slurmctld.log)"
slurmd || fail "slurmd did not start"
for _ in $(seq 100); do sinfo -h -o %T 2>/dev/null | grep -q idle && break; sleep 0.1; done
sinfo -h -o %T | grep -q idle || { tail -5 "$SLURM_DIR"/*.log; fail "node not idle"; }

# A tiny study: 2 algorithms x 2 tasks x 2 agents = 8 runs, 4 iterations of 512 steps each.
cat > "$SLURM_DIR/slurm-tiny.toml" <<'TOML'
name = "slurm-tiny"
description = "tiny study for the Slurm end-to-end test"
reduced = true
agents = 2
steps = 2048
envs = ["Hopper-v2", "Walker2d-v2"]
algos = ["ppo", "trpo"]
set = ["steps_per_iteration=512", "num_minibatches=4", "ppo_epochs=2", "value_epochs=2", "diagnostics_every=2"]
TOML

"$BIN" slurm --study "$SLURM_DIR/slurm-tiny.toml" --shards 4 --dir "$SLURM_DIR/out" \
  --checkpoint-every 1 > "$SLURM_DIR/job.sbatch" || fail "codelevel slurm failed"
JOB="$(sbatch --parsable "$SLURM_DIR/job.sbatch")" || fail "sbatch failed"
JOB="${JOB%%;*}"
echo "slurm-test: submitted array job $JOB (4 shards)"
# Poll squeue (sbatch --wait backs off for tens of seconds).
for _ in $(seq 1500); do
  [ -z "$(squeue -h -j "$JOB" 2>/dev/null)" ] && break
  sleep 0.1
done
[ -z "$(squeue -h -j "$JOB" 2>/dev/null)" ] || fail "array job $JOB still queued/running after 150 s"

SHARDS=()
for k in 1 2 3 4; do
  s="$SLURM_DIR/out/shard-$k-of-4.db"
  [ -f "$s" ] || { cat "$SLURM_DIR"/out/slurm-*_"$k".out 2>/dev/null; fail "shard $k wrote no store"; }
  grep -q "0 failed, 0 interrupted" "$SLURM_DIR"/out/slurm-*_"$k".out ||
    { cat "$SLURM_DIR"/out/slurm-*_"$k".out; fail "shard $k did not finish cleanly"; }
  SHARDS+=("$s")
done
"$BIN" merge "${SHARDS[@]}" --into "$SLURM_DIR/merged.db" || fail "merge failed"
"$BIN" sweep --study "$SLURM_DIR/slurm-tiny.toml" --store "$SLURM_DIR/local.db" --jobs 2 -q \
  >/dev/null || fail "local sweep failed"
"$BIN" status --store "$SLURM_DIR/merged.db" --digest > "$SLURM_DIR/merged.txt"
"$BIN" status --store "$SLURM_DIR/local.db" --digest > "$SLURM_DIR/local.txt"
RUNS=$(wc -l < "$SLURM_DIR/local.txt")
[ "$RUNS" = 8 ] || fail "local store has $RUNS runs, expected 8"
grep -vq " finished " "$SLURM_DIR/merged.txt" && fail "merged store has unfinished runs"
diff "$SLURM_DIR/local.txt" "$SLURM_DIR/merged.txt" ||
  fail "merged shard stores differ from the local run"
echo "slurm-test: PASS: 8 runs in 4 Slurm array shards merged equal the local run bit for bit" \
  "($(( $(date +%s) - START )) s)"

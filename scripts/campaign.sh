#!/usr/bin/env bash
# The reproduction campaign (issues "The reproduction" and "The whole paper"): trains, at low
# priority and resumably, the quick reference (32 agents) and the union of table2 and table3 in
# milestones (16 agents per Hopper-v2/Walker2d-v2 cell and 8 per Humanoid-v2 cell, then 32 and
# 16, on to 80 and 32), with the attribution study's design points between milestones; then the
# trust-region study, Figure 1's ablation study, the terminal-observation push study and the
# Humanoid-v2 cells to 80 (the order is below). Cells shared by studies are trained once (runs
# are identified by their configuration). Rerun the script to resume; every finished run stays in the store, and a new
# machine starts by importing the shipped results (reference/results/) into a new store.
#
# Usage: scripts/campaign.sh [CODELEVEL_BINARY] [CAMPAIGN_DIR]
#   CODELEVEL_BINARY  default build/apps/codelevel
#   CAMPAIGN_DIR      default ../campaign (outside the repository): holds store.db, a frozen copy
#                     of the binary and of its data files, and the log
# Export the finished runs with scripts/export-results.sh before you stop.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/apps/codelevel}
dir=${2:-../campaign}
jobs=${CAMPAIGN_JOBS:-2}
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
# Freeze the binary and the data it reads (presets, models, studies) so that rebuilding or editing
# the working tree while the campaign runs cannot change what it computes.
commit=$("$bin" version | awk '$1 == "commit" {print $2}')
frozen="$dir/bin-$commit"
if [ ! -x "$frozen/codelevel" ]; then
  mkdir -p "$frozen/data"
  cp "$bin" "$frozen/codelevel"
  git archive HEAD reference envs | tar -x -C "$frozen/data"
fi
export CODELEVEL_DATA_DIR="$frozen/data"
# A new machine (or session) starts from the shipped results: import them once, so finished runs
# of the same numerics version are reused instead of retrained.
if [ ! -f "$dir/store.db" ]; then
  for shipped in reference/results/quick reference/results/tables reference/results/attribution \
    reference/results/ablation; do
    if [ -f "$shipped/runs.csv" ]; then
      "$frozen/codelevel" import "$shipped" --into "$dir/store.db" >>"$dir/campaign.log" 2>&1
    fi
  done
fi
run() {
  echo "== $(date -u +%FT%TZ) codelevel sweep $*" >>"$dir/campaign.log"
  nice -n 10 "$frozen/codelevel" sweep --jobs "$jobs" --store "$dir/store.db" \
    --progress-every 60 "$@" >>"$dir/campaign.log" 2>&1 || {
    rc=$?
    # 3 = some runs failed (diverged; recorded in the store): carry on. Anything else: stop.
    [ "$rc" -eq 3 ] || exit "$rc"
  }
}
for n in 8 16 32; do run --study quick --agents 32 --only-agents $n; done
# From milestone 4 on, Hopper-v2/Walker2d-v2 reach the paper's 80 agents before Humanoid-v2 goes
# past 24 (a Humanoid-v2 agent costs 4-6 times a Hopper-v2 one, and the registered contrast
# ppo-gain-below-paper-walker settles only at 80): "64 24" trains no Humanoid-v2 agent. Past 32,
# the five Humanoid-v2 cells go to 80 in steps of 16 agents, so that every cell grows evenly
# (one step costs about 9 CPU core-hours).
for milestone in "16 8" "32 16" "48 24" "64 24" "80 32"; do
  set -- $milestone
  for t in table2 table3; do run --study $t --only-envs Hopper-v2,Walker2d-v2 --only-agents "$1"; done
  # The attribution study (issue 14) runs beside the reproduction: after the first Hopper-v2 and
  # Walker2d-v2 milestone, its 128 Hopper-v2 design points (1 agent each), then its 128
  # Walker2d-v2 points (one sweep per task, so that Hopper-v2's finish first), both before the
  # first Humanoid-v2 milestone starts.
  if [ "$1" = 16 ]; then
    run --study attribution --only-envs Hopper-v2
    run --study attribution --only-envs Walker2d-v2
  fi
  for t in table2 table3; do run --study $t --only-envs Humanoid-v2 --only-agents "$2"; done
done
# Issue "The whole paper", in its order. Paper Figure 2 and its appendix figures (the trust-region
# study, Hopper-v2 included; 60 of its 90 runs are table2's), then Figure 1 on Walker2d-v2 (its
# claims registered in reference/studies/ablation.toml before its agents), then the
# terminal-observation push study's Humanoid-v2 cells at 16 agents, then the five Humanoid-v2
# cells of the tables to 48, 64 and 80 agents in steps of 16, then Figure 1 on Humanoid-v2, then
# the push study's Hopper-v2/Walker2d-v2 cells at 24 agents (its registration tests replicates
# 0-15, but TRPO Walker2d-v2's 0-7 are explain-trpo-walker's, already seen: it needs 8-23).
run --study trust-region
run --study ablation --only-envs Walker2d-v2
run --study push-terminal --only-envs Humanoid-v2 --only-agents 16
for n in 48 64 80; do
  for t in table2 table3; do run --study $t --only-envs Humanoid-v2 --only-agents "$n"; done
done
run --study ablation --only-envs Humanoid-v2
run --study push-terminal --only-envs Hopper-v2,Walker2d-v2 --only-agents 24
echo "== $(date -u +%FT%TZ) campaign complete" >>"$dir/campaign.log"

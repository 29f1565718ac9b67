#!/usr/bin/env bash
# Exports the campaign's finished runs (scripts/campaign.sh) into reference/results/ as text, to be
# committed: quick/ (the main job's reference distribution), tables/ (table2 + table3, the
# trust-region and push-terminal studies and the explain-* studies of their differences, their
# shared cells written once), attribution/ (the fractional-factorial study) and ablation/ (paper
# Figure 1), then regenerates their committed reports
# (scripts/regenerate-reports.sh).
# Safe while the campaign runs (the store is read, never written).
#
# Usage: scripts/export-results.sh [CODELEVEL_BINARY] [CAMPAIGN_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/apps/codelevel}
dir=${2:-../campaign}
store="$dir/store.db"
has_study() { "$bin" status --store "$store" --study "$1" >/dev/null 2>&1; }
if has_study quick; then
  "$bin" export --store "$store" --study quick --out reference/results/quick
fi
studies=()
# The tables and the targeted studies that explain their differences (reference/studies/explain-*).
explain=()
for f in reference/studies/explain-*.toml; do [ -f "$f" ] && explain+=("$(basename "$f" .toml)"); done
# The trust-region study (paper Figure 2) and the terminal-observation push study share most of
# their runs with the tables, so they travel with them.
for s in table2 table3 trust-region push-terminal "${explain[@]}"; do
  has_study "$s" && studies+=(--study "$s")
done
if [ ${#studies[@]} -gt 0 ]; then
  "$bin" export --store "$store" "${studies[@]}" --out reference/results/tables
  # Nothing finished yet (the first table runs are still training): ship nothing rather than an
  # empty directory the reports cannot be made from.
  if [ "$(wc -l <reference/results/tables/runs.csv)" -le 1 ]; then
    echo "no finished table2/table3 run yet: reference/results/tables not written"
    rm -rf reference/results/tables
  fi
fi
# The attribution study (issue 14), its design points on every task trained so far.
if has_study attribution; then
  "$bin" export --store "$store" --study attribution --out reference/results/attribution
  if [ "$(wc -l <reference/results/attribution/runs.csv)" -le 1 ]; then
    echo "no finished attribution run yet: reference/results/attribution not written"
    rm -rf reference/results/attribution
  fi
fi
# The ablation study (paper Figure 1), its cells on every task trained so far.
if has_study ablation; then
  "$bin" export --store "$store" --study ablation --out reference/results/ablation
  if [ "$(wc -l <reference/results/ablation/runs.csv)" -le 1 ]; then
    echo "no finished ablation run yet: reference/results/ablation not written"
    rm -rf reference/results/ablation
  fi
fi
./scripts/regenerate-reports.sh "$bin"
du -sh reference/results/* 2>/dev/null || true

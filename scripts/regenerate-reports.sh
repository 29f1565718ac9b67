#!/usr/bin/env bash
# Regenerates the committed reports of the shipped results: for every results directory in
# reference/results/ (quick/, tables/, attribution/, ablation/) and every study in it, imports
# the directory into a fresh temporary store and writes
# reference/results/<dir>/report/<study>/report.md (plus its figures) with `codelevel report`.
# tests/apps/shipped_reports_test.cpp checks that the committed report.md files are what this
# command produces from the committed results. It then rewrites the results block of README.md
# from them (scripts/readme-results.sh) and BENCHMARKS.md's reproduction block from the shipped
# results (scripts/benchmarks-reproduction.sh).
#
# Usage: scripts/regenerate-reports.sh [CODELEVEL_BINARY]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=$(realpath "${1:-build/apps/codelevel}")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for dir in reference/results/*/; do
  dir=${dir%/}
  [ -f "$dir/runs.csv" ] || continue
  rm -f "$tmp/results.db"
  "$bin" import "$dir" --into "$tmp/results.db" >/dev/null
  for f in "$dir"/studies/*.toml; do
    study=$(basename "$f" .toml)
    file=$(realpath "$f")
    out="$dir/report/$study"
    # Run inside the temporary directory with a relative --out, so the report names the store
    # "results.db" and its figures "out/figures" wherever the checkout lives.
    rm -rf "$tmp/out"
    (cd "$tmp" && "$bin" report --store results.db --study "$file" --format md --out out \
      --generator shipped-results >/dev/null)
    rm -rf "$out"
    mkdir -p "$(dirname "$out")"
    mv "$tmp/out" "$out"
    echo "wrote $out/report.md"
  done
done
# The README's results block is made from the reports just written.
./scripts/readme-results.sh
./scripts/benchmarks-reproduction.sh

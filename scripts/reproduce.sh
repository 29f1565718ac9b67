#!/usr/bin/env bash
# The main job: sets up (Debian packages), builds, runs the reduced `quick` study on all cores into
# results/quick.db (resumable: rerun to continue) and writes a paper-style report to report-out/quick/.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target codelevel
mkdir -p results
./build/apps/codelevel sweep --study quick --jobs "$(nproc)" --store results/quick.db
./build/apps/codelevel report --store results/quick.db --study quick --format html --out report-out/quick
./build/apps/codelevel report --store results/quick.db --study quick --format md --out report-out/quick
echo "report: report-out/quick/ (open report.html)"

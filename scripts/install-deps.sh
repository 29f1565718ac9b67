#!/usr/bin/env bash
# Installs codelevel's build and test dependencies from Debian bookworm (idempotent).
set -euo pipefail
pkgs=(cmake ninja-build g++ pkg-config
  libmujoco-dev libqhull-dev libgl-dev
  libeigen3-dev libboost-program-options-dev libboost-math-dev libboost-random-dev
  libfmt-dev zlib1g-dev libbenchmark-dev libgtest-dev libgmock-dev libsqlite3-dev libtomlplusplus-dev
  sqlite3 gnuplot-nox)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#pkgs[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"

#!/usr/bin/env bash
# Installs the optional peers of `codelevel bench peer` from Debian bookworm (idempotent):
#   libtorch-dev   libtorch 1.13.1 (C++): the build then compiles bench/peers/codelevel_libtorch_peer
#                  (rerun cmake and build; the main build never needs it);
#   python3-torch  PyTorch 1.13.1 for /usr/bin/python3: bench/peers/torch_peer.py;
#   libopenblas0-pthread  OpenBLAS as the libblas.so.3 both torch builds call (recommended by
#                  python3-torch; without it Debian's reference BLAS would slow the peers down).
# Neither is part of scripts/install-deps.sh: the tests and the main job do not need them.
set -euo pipefail
pkgs=(libtorch-dev python3-torch libopenblas0-pthread)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-peers: all ${#pkgs[@]} packages present"
else
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  echo "install-peers: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  echo "install-peers: done"
fi
echo "install-peers: now rebuild (cmake -S . -B build && cmake --build build) so that the libtorch peer is built"

#!/usr/bin/env bash
# Installs the Debian 12 packages rasp-dem needs, only those missing (idempotent).
set -euo pipefail
PKGS=(build-essential cmake pkg-config git libbullet-dev libeigen3-dev libassimp-dev libosmesa6-dev
      libyaml-cpp-dev nlohmann-json3-dev libcli11-dev doctest-dev ffmpeg libpng-dev python3 python3-matplotlib
      libopenmpi-dev openmpi-bin)
PKGS+=(libboost-math-dev)
# LIGGGHTS 3.8 (/usr/bin/liggghts): runs the decks of `sandbox export liggghts` and the parity tests
# (tests/test_liggghts_parity.cpp, docs/scale-out.md); bench/liggghts.sh uses it too.
PKGS+=(liggghts)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "[setup] installing: ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
# Another process may hold the dpkg lock (docs/physics.md, "The software stack"): wait for it.
$SUDO apt-get -o DPkg::Lock::Timeout=600 update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends "${missing[@]}"

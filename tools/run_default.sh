#!/usr/bin/env bash
# README command 1: install what is missing, build (Release) in build/, run the default scene into out/default.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup_deps.sh
tools/build.sh build Release
SCENE=${1:-scenes/drop_test.yaml}
OUT=${2:-out/default}
build/sandbox run "$SCENE" -o "$OUT"
echo "[default] outputs in $OUT (summary.json, particles_final.csv, particles.pvd for ParaView, tool_loads.csv)"

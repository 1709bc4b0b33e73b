#!/usr/bin/env bash
# Convergence study of the Dual-Rasp preview (docs/dual-rasp.md, "How far the prediction can be trusted"):
# the preview against one variant per numerical or modelling choice (scenes/convergence/README.md), every
# scene on the same bed realisations, in one `sandbox compare --beds N` (changes with Student-t intervals
# over the paired beds). Writes OUT/compare.md and compare.json and the summary table
# bench/results/DATE/convergence.md (DATE: the run's UTC date).
# Usage: bench/convergence.sh [--beds N] [-j J] [--factors "dt skin tray modulus_5e8"] [--out DIR]
#        (further factors: skin_fine, modulus_5e9)
# Cost on the 2-core machine (idle, -j 2): the preview is 41 s at 2 threads; dt50 and dt100 cost 2x and 4x,
# modulus_5e8 2.5x, modulus_5e9 6.3x, tray_wide 2.2x per bed, plus each new bed (74 s at 5e7 Pa, times the
# same factors). --reuse is always on: an interrupted study continues where it stopped.
set -euo pipefail
cd "$(dirname "$0")/.."
beds=3 jobs=2 factors="dt skin tray modulus_5e8" out=out/convergence
while [ $# -gt 0 ]; do
  case $1 in
    --beds) beds=$2; shift 2 ;;
    -j|--jobs) jobs=$2; shift 2 ;;
    --factors) factors=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) echo "bench/convergence.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
variants=()
for f in $factors; do
  case $f in
    dt) variants+=(scenes/convergence/dt50.yaml scenes/convergence/dt100.yaml) ;;
    skin) variants+=(scenes/convergence/skin_1mm.yaml) ;;
    skin_fine) variants+=(scenes/convergence/skin_0p25mm.yaml) ;;
    tray) variants+=(scenes/convergence/tray_wide.yaml) ;;
    modulus_5e8|modulus_5e9) variants+=(scenes/convergence/$f.yaml) ;;
    *) echo "bench/convergence.sh: unknown factor '$f' (dt, skin, skin_fine, tray, modulus_5e8, modulus_5e9)" >&2; exit 2 ;;
  esac
done
[ -x build/sandbox ] || { tools/setup_deps.sh; tools/build.sh build Release; }
# No camera, no VTK, no per-run plots: the study reads metrics only (the physics is the same).
build/sandbox compare scenes/dual_rasp_preview.yaml "${variants[@]}" -o "$out" --beds "$beds" -j "$jobs" --reuse \
  --set 'cameras=[]' --set output.vtk_interval=0 --set output.plots=false
dir=bench/results/$(date -u +%F)
mkdir -p "$dir"
python3 tools/convergence_table.py "$out/compare.json" > "$dir/convergence.md.tmp"
mv "$dir/convergence.md.tmp" "$dir/convergence.md"
echo "[convergence] table: $dir/convergence.md (full report: $out/compare.md)" >&2

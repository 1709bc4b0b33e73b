#!/usr/bin/env bash
# Makes the benchmark beds once and caches them in bench/cache/ (issues 2 and 7).
# Usage: bench/make_beds.sh [10k] [20k] [40k] [160k] [cutters]   (default: all)
#   10k, 20k, 40k: settled in our code (bench/bed*_settle.yaml: random fill, settling at dt = 5 us);
#   160k: the 40k bed tiled 2 x 2 in a tray twice as long and wide (bench/liggghts/beds.py tile);
#   cutters: the 40k bed without the spheres that overlap the two cutters of bench/cutters40k_run.yaml.
# A cached bed is remade when its recipe changed: bench/cache/NAME.csv.key holds the sha256 of the
# inputs it was made from (the settle scene, or the source bed and the cutter placement).
set -euo pipefail
cd "$(dirname "$0")/.."
PY=/usr/bin/python3   # Debian's python3 (python3-numpy), not a virtualenv's
mkdir -p bench/cache out/bench
beds=("$@"); [ ${#beds[@]} -gt 0 ] || beds=(10k 20k 40k 160k cutters)
key_ok() { [ -s "bench/cache/$1.csv" ] && [ -s "bench/cache/$1.csv.key" ] && [ "$(cat "bench/cache/$1.csv.key")" = "$2" ]; }
settled() {  # NAME -> bench/cache/bedNAME.csv from bench/bedNAME_settle.yaml
  local k=$1 key
  key=$(cat "bench/bed${k}_settle.yaml" | sha256sum | cut -c1-64)
  key_ok "bed$k" "$key" && return 0
  echo "[beds] settling the $k bed in our code (once; minutes)..." >&2
  build/sandbox run "bench/bed${k}_settle.yaml" -o "out/bench/settle$k" --quiet \
    || { echo "[beds] settling failed: out/bench/settle$k" >&2; exit 1; }
  cp "out/bench/settle$k/particles_final.csv" "bench/cache/bed$k.csv.tmp" && mv "bench/cache/bed$k.csv.tmp" "bench/cache/bed$k.csv"
  echo "$key" > "bench/cache/bed$k.csv.key"
}
for b in "${beds[@]}"; do
  case $b in
    10k|20k|40k) settled "$b" ;;
    160k)
      settled 40k
      key=$( (cat bench/cache/bed40k.csv.key; echo tile 2 2 0.07 0.05) | sha256sum | cut -c1-64)
      key_ok bed160k "$key" || {
        echo "[beds] tiling the 40k bed 2 x 2 -> 160k" >&2
        $PY bench/liggghts/beds.py tile bench/cache/bed40k.csv bench/cache/bed160k.csv --nx 2 --ny 2 --lx 0.07 --ly 0.05
        echo "$key" > bench/cache/bed160k.csv.key; } ;;
    cutters)
      settled 40k
      # the cutter axes: tooth tips 3.5 mm below the bed's top (mean of the highest 1 % of sphere tops)
      top=$($PY bench/liggghts/beds.py analyze bench/cache/bed40k.csv | $PY -c "import json,sys; print(json.load(sys.stdin)['top_height'])")
      zc=$($PY -c "print('%.6f' % ($top - 0.0035 + 0.022))")
      key=$( (cat bench/cache/bed40k.csv.key assets/cutter_default.stl; echo "cutters $zc") | sha256sum | cut -c1-64)
      key_ok bed40k_cutters "$key" || {
        echo "[beds] carving the cutters (axes at z = $zc m) out of the 40k bed" >&2
        $PY bench/liggghts/beds.py place-stl assets/cutter_default.stl bench/cache/cutter_left.stl --angle-deg 90 --position -0.012 -0.009 "$zc"
        $PY bench/liggghts/beds.py place-stl assets/cutter_default.stl bench/cache/cutter_right.stl --angle-deg -90 --position 0.012 0.009 "$zc"
        $PY bench/liggghts/beds.py carve bench/cache/bed40k.csv bench/cache/bed40k_cutters.csv \
          --stl bench/cache/cutter_left.stl --stl bench/cache/cutter_right.stl
        echo "$zc" > bench/cache/cutters_axis_z
        echo "$key" > bench/cache/bed40k_cutters.csv.key; } ;;
    *) echo "[beds] unknown bed '$b' (10k 20k 40k 160k cutters)" >&2; exit 2 ;;
  esac
done

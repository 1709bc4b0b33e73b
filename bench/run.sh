#!/usr/bin/env bash
# Benchmark of the step loop on settled beds of 20 000 and 40 000 1 mm spheres (issue 2).
# Usage: bench/run.sh [THREADS...]   (default: 1 2). Prints particle-steps/s and peak memory.
# Beds are generated once (a few minutes) and cached in bench/cache/ (bench/make_beds.sh).
# Then the cost of one neighbour-list build (build/rasp_bench neighbors).
# The side-by-side comparison with LIGGGHTS (issue 7) is bench/liggghts.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/sandbox ] || { tools/setup_deps.sh; tools/build.sh build Release; }
mkdir -p bench/cache out/bench
threads=("$@"); [ ${#threads[@]} -gt 0 ] || threads=(1 2)
field() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$1" "$2"; }
bench/make_beds.sh 20k 40k   # cached in bench/cache/, remade when the settle scene changes
for k in 20 40; do
  for t in "${threads[@]}"; do
    o=out/bench/run${k}k_t$t
    build/sandbox run bench/bed${k}k_run.yaml -o "$o" --quiet --set threads=$t
    printf "bed %2sk  threads %s  %.3e particle-steps/s  peak memory %s MiB  (%s steps, %s neighbour-list builds)\n" \
      "$k" "$t" "$(field $o/summary.json particle_steps_per_second)" "$(field $o/summary.json peak_memory_mib)" \
      "$(field $o/summary.json steps_this_run)" "$(field $o/summary.json neighbor_list_builds)"
  done
done
# One neighbour-list build on the 40k bed (what the cutter scenes pay about every second step).
[ -x build/rasp_bench ] || cmake --build build --target rasp_bench -j2
for t in "${threads[@]}"; do OMP_NUM_THREADS=$t build/rasp_bench neighbors bench/cache/bed40k.csv 40; done

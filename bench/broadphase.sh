#!/usr/bin/env bash
# Broadphase benchmark (docs/bullet.md): our neighbour list against Bullet's own broadphases, finding the
# sphere pairs within r_i + r_j + skin at every step, on one thread, fed the same positions: those of a
# real run of our engine on the settled 40k bed (bench/bed40k_run.yaml) and on the cutter scene
# (bench/cutters40k_run.yaml, cutter axes as bench/liggghts.sh places them).
# Usage: bench/broadphase.sh [REPEATS]   (default 3; methods alternate within a repeat; medians)
# Environment: BED_STEPS (default 1000: the bed rebuilds its list about every 200 steps),
# CUT_STEPS (default 400), KEEP=1 keeps the recordings (out/bench/broadphase/*.bin, 0.2 + 0.5 GB).
# Prints the table, and a scan of btDbvtBroadphase's leaf margin on the first 100 steps.
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=${1:-3}
BED_STEPS=${BED_STEPS:-1000}
CUT_STEPS=${CUT_STEPS:-400}
PY=/usr/bin/python3
if [ ! -x build/rasp_bench ] || [ bench/broadphase_bench.cpp -nt build/rasp_bench ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build --target rasp_bench -j2
fi
bench/make_beds.sh 40k cutters
d=out/bench/broadphase
mkdir -p "$d"
zc=$(cat bench/cache/cutters_axis_z)
build/rasp_bench broadphase record bench/bed40k_run.yaml "$BED_STEPS" "$d/bed40k.bin" | tee "$d/record_bed40k.txt"
build/rasp_bench broadphase record bench/cutters40k_run.yaml "$CUT_STEPS" "$d/cutters40k.bin" \
  "tools.5.position=[-0.012, -0.009, $zc]" "tools.6.position=[0.012, 0.009, $zc]" | tee "$d/record_cutters40k.txt"
skin=$(sed -n 's/.*skin \([0-9.e+-]*\) m.*/\1/p' "$d/record_bed40k.txt")
half=$($PY -c "print('%g' % (0.5 * $skin))")
quarter=$($PY -c "print('%g' % (0.25 * $skin))")
methods=(none list list-always "dbvt=$half" sap32)
cut -d' ' -f1-3 /proc/loadavg > "$d/load.txt"
: > "$d/results.txt"
for r in $(seq "$repeats"); do
  for scene in bed40k cutters40k; do
    # Rotate the order from one repeat to the next, so that no method always runs first.
    for k in $(seq 0 $((${#methods[@]} - 1))); do
      m=${methods[$(( (k + r) % ${#methods[@]} ))]}
      echo "scene=$scene repeat=$r $(build/rasp_bench broadphase replay "$d/$scene.bin" "$m")" | tee -a "$d/results.txt"
    done
  done
done
: > "$d/scan.txt"
for scene in bed40k cutters40k; do
  for m in dbvt "dbvt=$quarter" "dbvt=$half" "dbvt=$skin" dbvt-deferred="$half"; do
    echo "scene=$scene $(build/rasp_bench broadphase replay "$d/$scene.bin" "$m" 100)" | tee -a "$d/scan.txt"
  done
  echo "scene=$scene $(build/rasp_bench broadphase replay "$d/$scene.bin" list 100)" | tee -a "$d/scan.txt"
done
cut -d' ' -f1-3 /proc/loadavg >> "$d/load.txt"
[ "${KEEP:-0}" = 1 ] || rm -f "$d/bed40k.bin" "$d/cutters40k.bin"
$PY - "$d" <<'EOF'
import statistics, sys
d = sys.argv[1]
def rows(path):
    # key=value tokens; "method=dbvt=6.25e-05" splits at the first "=".
    return [dict(kv.split("=", 1) for kv in line.split() if "=" in kv) for line in open(path)]
res = rows(d + "/results.txt")
names = {"list": "ours: NeighborList, engine schedule (rebuild at skin/2)",
         "list-always": "ours: NeighborList::build every step"}
for scene in ("bed40k", "cutters40k"):
    rs = [r for r in res if r["scene"] == scene]
    base = statistics.median(float(r["peak_rss_mib"]) for r in rs if r["method"] == "none")
    ref = [r for r in rs if r["method"] == "list-always"][0]
    rec = open(d + "/record_%s.txt" % scene).read().strip()
    print("\n%s: %s particles, %s steps\n  %s" % (scene, ref["n"], ref["steps"], rec))
    print("| method | ms/step (median; min-max) | of which Bullet update / walk | particle-steps/s | peak memory MiB (above baseline) "
          "| setup s | pairs within r_i+r_j+skin per step | same pairs as a fresh build | contacts same | candidate pairs per step |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    seen = []
    for r in rs:
        if r["method"] != "none" and r["method"] not in seen: seen.append(r["method"])
    for m in seen:
        g = [r for r in rs if r["method"] == m]
        ms = [float(r["ms_per_step"]) for r in g]
        med = statistics.median(ms)
        mem = statistics.median(float(r["peak_rss_mib"]) for r in g)
        setup = statistics.median(float(r["setup_s"]) for r in g)
        same = "n/a (list of the last build)" if m == "list" else \
            ("yes" if all(r["skin_digest"] == ref["skin_digest"] for r in g) else "NO")
        contacts = "yes" if all(r["contact_digest"] == ref["contact_digest"] for r in g) else "NO"
        name = names.get(m, "Bullet " + ("btDbvtBroadphase, gDbvtMargin " + m.split("=")[1] + " m" if m.startswith("dbvt")
                                         else "bt32BitAxisSweep3" if m == "sap32" else m))
        extra = " (%s builds)" % g[0]["builds"] if "builds" in g[0] else ""
        split = "%.2f / %.2f" % (statistics.median(float(r["update_ms"]) for r in g),
                                 statistics.median(float(r["walk_ms"]) for r in g)) if "update_ms" in g[0] else ""
        print("| %s%s | %.2f (%.2f-%.2f) | %s | %.3g M | %.0f (+%.0f) | %.2f | %.0f | %s | %s | %.0f |" % (
            name, extra, med, min(ms), max(ms), split, float(ref["n"]) / med * 1e-3, mem, mem - base, setup,
            float(g[0]["skin_pairs_mean"]), same, contacts, float(g[0]["candidates_mean"])))
print("\nload averages (1, 5, 15 min) at the start and end: %s" % open(d + "/load.txt").read().strip().replace("\n", "; "))
print("\nbtDbvtBroadphase leaf margin (first 100 steps, one run each; 'list' for scale):")
print("| scene | method | ms/step | pairs in Bullet's cache per step | contacts same as list |")
print("|---|---|---|---|---|")
scan = rows(d + "/scan.txt")
for r in scan:
    lst = [s for s in scan if s["scene"] == r["scene"] and s["method"] == "list"][0]
    print("| %s | %s | %.2f | %.0f | %s |" % (r["scene"], r["method"], float(r["ms_per_step"]), float(r["candidates_mean"]),
                                             "yes" if r["contact_digest"] == lst["contact_digest"] else "NO"))
EOF

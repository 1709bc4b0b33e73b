#!/usr/bin/env bash
# Same results before and after a change: runs the reference cases with two builds of `sandbox` and
# compares what must not change.
#   bench/same_bits.sh OLD_SANDBOX NEW_SANDBOX [OUT]
# Cases: the 40k bed and the cutter scene (bench/bed40k_run.yaml, bench/cutters40k_run.yaml, 500 steps,
# 1 and 2 threads; beds made by bench/make_beds.sh), the drop test and the inclined plane
# (particles_final.csv and tool_loads.csv byte for byte, the measured e and mu), and every diagnose
# example of scenes/measurements/ (diagnosis.json values and diagnosis.md, wall times left out).
# Run it from a checkout of the NEW source: the scenes are read from here. Exit 0 when all agree.
set -uo pipefail
cd "$(dirname "$0")/.."
OLD=$(realpath "$1"); NEW=$(realpath "$2"); OUT=${3:-out/same_bits}
bench/make_beds.sh 40k cutters >&2 || exit 1
run_all() {  # SANDBOX DIR
  local S=$1 O=$2 t m n
  rm -rf "$O"; mkdir -p "$O"
  for t in 1 2; do
    "$S" run bench/bed40k_run.yaml -o "$O/bed40k_t$t" --quiet --set threads=$t --set time.duration=0.0025
    "$S" run bench/cutters40k_run.yaml -o "$O/cut40k_t$t" --quiet --set threads=$t --set time.duration=0.0025
  done
  "$S" run scenes/drop_test.yaml -o "$O/drop" --quiet
  "$S" run scenes/inclined_plane.yaml -o "$O/incline" --quiet
  for m in scenes/measurements/*.yaml; do
    grep -q "^kind:" "$m" || continue
    n=$(basename "$m" .yaml)
    "$S" diagnose "$m" -o "$O/diag_$n" --no-plots --quiet > "$O/diag_$n.log" 2>&1
  done
}
echo "[same-bits] running the old build ($OLD)" >&2; run_all "$OLD" "$OUT/old"
echo "[same-bits] running the new build ($NEW)" >&2; run_all "$NEW" "$OUT/new"
/usr/bin/python3 - "$OUT/old" "$OUT/new" <<'PY'
import filecmp, glob, json, os, sys
A, B = sys.argv[1], sys.argv[2]
bad = 0
def say(ok, what):
    global bad
    print(('same  ' if ok else 'DIFF  ') + what); bad |= not ok
for d in ('bed40k_t1', 'bed40k_t2', 'cut40k_t1', 'cut40k_t2', 'drop', 'incline'):
    for f in ('particles_final.csv', 'tool_loads.csv'):
        a, b = f'{A}/{d}/{f}', f'{B}/{d}/{f}'
        if os.path.exists(a): say(os.path.exists(b) and filecmp.cmp(a, b, shallow=False), f'{d}/{f}')
say(filecmp.cmp(f'{B}/bed40k_t1/particles_final.csv', f'{B}/bed40k_t2/particles_final.csv', shallow=False),
    'bed40k, new build: 1 thread = 2 threads')
for d in ('drop', 'incline'):
    say(json.load(open(f'{A}/{d}/summary.json')).get('experiment') == json.load(open(f'{B}/{d}/summary.json')).get('experiment'),
        f'{d}/summary.json experiment')
def strip(x, root):
    if isinstance(x, dict): return {k: strip(v, root) for k, v in x.items() if 'wall_time' not in k}
    if isinstance(x, list): return [strip(v, root) for v in x]
    if isinstance(x, str): return x.replace(root, '')
    return x
def text(p, root):
    return [l.replace(root, '') for l in open(p) if 'Wall time' not in l and 'wall_time' not in l] if os.path.exists(p) else None
for log in sorted(glob.glob(A + '/diag_*.log')):
    n = os.path.basename(log)[:-4]
    say(text(log, A) == text(f'{B}/{n}.log', B), f'{n}: verdict and messages')
    ja, jb = f'{A}/{n}/diagnosis.json', f'{B}/{n}/diagnosis.json'
    if os.path.exists(ja):
        say(os.path.exists(jb) and strip(json.load(open(ja)), A) == strip(json.load(open(jb)), B), f'{n}/diagnosis.json values')
        say(text(f'{A}/{n}/diagnosis.md', A) == text(f'{B}/{n}/diagnosis.md', B), f'{n}/diagnosis.md')
print('[same-bits] ' + ('all the same' if not bad else 'DIFFERENCES above'))
sys.exit(1 if bad else 0)
PY

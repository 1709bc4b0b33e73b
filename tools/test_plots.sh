#!/bin/bash
# Self-test of tools/plot_metrics.py and tools/plot_compare.py on synthetic data.
#
# usage: tools/test_plots.sh [--keep]
#   --keep  keep the temporary directory (its path is printed) to look at the PNGs.
#
# Builds seeded synthetic run directories (300 cuttings; speed ~ N(2, 0.5) m/s,
# elevation ~ N(70, 10) deg, azimuth around 178 deg so it wraps at +-180),
# runs both scripts and checks that every expected PNG exists, has the PNG
# signature and is larger than 10 kB. Also checks the error exit for a missing
# / broken metrics.json and that a metrics.json without optional parts does
# not crash. Exit status 0 = all passed.
set -u

PY=${PYTHON:-/usr/bin/python3}
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
KEEP=0
[ "${1:-}" = "--keep" ] && KEEP=1

TMP=$(mktemp -d "${TMPDIR:-/tmp}/rasp_plots.XXXXXX") || exit 1
if [ "$KEEP" = 1 ]; then
    echo "keeping $TMP"
else
    trap 'rm -rf "$TMP"' EXIT
fi

fail=0
err() { echo "FAIL: $*"; fail=1; }

# ---------------------------------------------------------------- synthetic data
"$PY" - "$TMP" <<'EOF' || { echo "FAIL: could not generate synthetic data"; exit 1; }
import csv, json, math, os, sys
import numpy as np

root = sys.argv[1]
MASS = 7.2e-4 / 230  # kg per cutting (1 mm sphere order of magnitude is irrelevant here)

def wrap180(a):
    return (np.asarray(a) + 180.0) % 360.0 - 180.0   # [-180, 180)

def stats(v, unit, bins, ranges, extra=None, rng=None, rv=None):
    # like sandbox/output/flow_metrics.cpp: speed binned over [min, max], elevation over [-90, 90],
    # azimuth (unwrapped) over centre +- 180; azimuth ranges evaluated on the wrapped angles rv
    counts, edges = np.histogram(v, bins=bins, range=rng)
    rv = v if rv is None else rv
    d = {"unit": unit, "n": int(v.size), "mean": float(v.mean()), "std": float(v.std(ddof=1)),
         "min": float(v.min()), "max": float(v.max()),
         "percentiles": {k: float(np.percentile(v, float(k))) for k in ("5", "25", "50", "75", "95")},
         "histogram": {"edges": edges.tolist(), "counts": counts.tolist()},
         "ranges": [{"lo": lo, "hi": hi, "fraction": float(np.mean((rv >= lo) & (rv <= hi)))}
                    for lo, hi in ranges]}
    if extra:
        d.update(extra)
    return d

def make(dirname, seed, n=300, sp=(2.0, 0.5), el=(70.0, 10.0), az=(178.0, 14.0), p_cup=0.31,
         full=True):
    rng = np.random.default_rng(seed)
    out = os.path.join(root, dirname)
    os.makedirs(out, exist_ok=True)
    speed = np.abs(rng.normal(*sp, n))
    elev = np.clip(rng.normal(*el, n), 0.0, 90.0)
    azim = wrap180(rng.normal(*az, n))
    # directions (frame: forward x, left y, up z)
    e, a = np.radians(elev), np.radians(azim)
    vx, vy, vz = speed * np.cos(e) * np.cos(a), speed * np.cos(e) * np.sin(a), speed * np.sin(e)
    t = np.sort(rng.uniform(0.0, 0.1, n))
    x = rng.normal(0.0, 0.004, n); y = rng.normal(0.0, 0.01, n); z = np.full(n, 0.005)
    mass = MASS * rng.uniform(0.8, 1.2, n)
    det = np.where(rng.uniform(size=n) < 0.7, "surface", "speed")
    u = rng.uniform(size=n)
    fate = np.where(u < p_cup, "cup", np.where(u < p_cup + 0.09, "flight",
                    np.where(u < 0.995, "bed", "lost")))
    with open(os.path.join(out, "metrics.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow("id,time,x,y,z,vx,vy,vz,speed,elevation_deg,azimuth_deg,mass,detected_by,fate".split(","))
        for i in range(n):
            w.writerow([i, "%.6g" % t[i], "%.6g" % x[i], "%.6g" % y[i], "%.6g" % z[i],
                        "%.6g" % vx[i], "%.6g" % vy[i], "%.6g" % vz[i], "%.6g" % speed[i],
                        "%.6g" % elev[i], "%.6g" % azim[i], "%.6g" % mass[i], det[i], fate[i]])
    cm = math.degrees(math.atan2(np.mean(np.sin(a)), np.mean(np.cos(a))))
    R = float(math.hypot(np.mean(np.sin(a)), np.mean(np.cos(a))))
    azu = cm + wrap180(azim - cm)
    cup_m = fate == "cup"
    meta = {
        "scene": "dual_rasp", "window": {"start": 0.0, "stop": 0.1},
        "frame": {"forward": [1, 0, 0], "up": [0, 0, 1], "left": [0, 1, 0]},
        "cuttings": {"count": n, "mass": float(mass.sum())},
        "metrics": {
            "speed": stats(speed, "m/s", 30, [(1.0, 2.0), (2.0, 3.0)]),
            "elevation": stats(elev, "deg", 36, [(60.0, 80.0)], rng=(-90.0, 90.0)),
            "azimuth": stats(azu, "deg", 72, [(150.0, 180.0)],
                             {"circular_mean": cm, "resultant_length": R, "unwrap_centre": cm},
                             rng=(cm - 180.0, cm + 180.0), rv=azim),
        },
        "capture": {"cup": "cup", "count_fraction": float(cup_m.mean()),
                    "mass_fraction": float(mass[cup_m].sum() / mass.sum()),
                    "in_cup": int(cup_m.sum()), "flight": int((fate == "flight").sum()),
                    "bed": int((fate == "bed").sum()), "lost": int((fate == "lost").sum()),
                    "entered_cup": int(cup_m.sum()) + 5},
    }
    if full:
        nb = int((fate == "bed").sum())
        pts = []
        while len(pts) < nb:   # landing points outside the cup footprint
            px, py = rng.normal(0.0, 0.045), rng.normal(0.0, 0.05)
            if not (-0.03 <= px <= 0.03 and -0.02 <= py <= 0.02):
                pts.append([px, py])
        meta["landing"] = {
            "ground_z": 0.0, "points": pts,
            "cup_footprint": {"min": [-0.03, -0.02], "max": [0.03, 0.02]},
            "cutters": [{"name": "cutter_left", "min": [-0.02, 0.004], "max": [0.02, 0.024]},
                        {"name": "cutter_right", "min": [-0.02, -0.024], "max": [0.02, -0.004]}]}
        # tool loads: 1 ms output interval, 0..120 ms
        tools = ["cutter_left", "cutter_right", "guide", "cup"]
        rows = []
        for k in range(1, 121):
            tt = k * 1e-3
            for j, tool in enumerate(tools):
                ramp = min(1.0, tt / 0.02)
                if tool.startswith("cutter"):
                    s = 1.0 if tool.endswith("left") else -1.0
                    f = ramp * np.array([0.8 + 0.1 * rng.normal(), s * 0.3 + 0.05 * rng.normal(),
                                         -1.2 + 0.1 * rng.normal()])
                    tq = ramp * np.array([0.002 * rng.normal(), s * 0.012 + 0.001 * rng.normal(),
                                          0.001 * rng.normal()])
                elif tool == "guide":
                    f = ramp * np.array([0.1, 0.0, -0.4]) + 0.03 * rng.normal(size=3)
                    tq = 0.0005 * rng.normal(size=3)
                else:
                    f = np.array([0.0, 0.0, -0.002 * tt / 0.1]); tq = np.zeros(3)
                rows.append([tt, tool, *f, *tq, 1000])
        with open(os.path.join(out, "tool_loads.csv"), "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow("time,tool,fx,fy,fz,tx,ty,tz,samples".split(","))
            for r in rows:
                w.writerow(["%.6f" % r[0], r[1]] + ["%.8g" % v for v in r[2:8]] + [r[8]])
        meta["loads"] = {"tools": {}, "arm_tools": ["cutter_left", "cutter_right", "guide"],
                         "arm_mean_force": [0.0, 0.0, 0.0]}
    with open(os.path.join(out, "metrics.json"), "w") as f:
        json.dump(meta, f, indent=1)
    return meta

A = make("A", 1)
make("B", 2, sp=(2.4, 0.6), el=(62.0, 12.0), az=(-175.0, 18.0), p_cup=0.42, full=False)
make("C", 3, sp=(1.7, 0.4), el=(75.0, 8.0), az=(170.0, 10.0), p_cup=0.22, full=False)

# compare.json with confidence intervals for the comparison output dir
cmp = os.path.join(root, "cmp")
os.makedirs(cmp, exist_ok=True)
designs = []
for lab, d in (("baseline", "A"), ("long teeth", "B"), ("slow", "C")):
    m = json.load(open(os.path.join(root, d, "metrics.json")))
    cf, mf = m["capture"]["count_fraction"], m["capture"]["mass_fraction"]
    designs.append({"label": lab, "capture": {"count_fraction": cf,
                    "count_fraction_ci": [cf - 0.05, cf + 0.055],
                    "mass_fraction_ci": [mf - 0.05, mf + 0.055]}})
json.dump({"designs": designs}, open(os.path.join(cmp, "compare.json"), "w"), indent=1)

# a metrics.json with the optional parts missing, and a broken one
os.makedirs(os.path.join(root, "minimal")); os.makedirs(os.path.join(root, "broken"))
os.makedirs(os.path.join(root, "empty"))
json.dump({"scene": "dual_rasp", "metrics": {"speed": A["metrics"]["speed"]}},
          open(os.path.join(root, "minimal", "metrics.json"), "w"))
open(os.path.join(root, "broken", "metrics.json"), "w").write("{ not json")
EOF

# ---------------------------------------------------------------- checks
check_png() {  # path
    local f=$1
    if [ ! -f "$f" ]; then err "$f not written"; return; fi
    local size sig
    size=$(stat -c %s "$f")
    sig=$(head -c 8 "$f" | od -An -tx1 | tr -d ' \n')
    [ "$sig" = "89504e470d0a1a0a" ] || err "$f has no PNG signature ($sig)"
    [ "$size" -gt 10240 ] || err "$f is only $size bytes"
    [ -z "$(ls "$(dirname "$f")" | grep '\.tmp\.png$')" ] || err "temporary file left in $(dirname "$f")"
}

echo "== plot_metrics.py on a full run directory"
"$PY" "$HERE/plot_metrics.py" "$TMP/A" --scene-name "dual_rasp (synthetic)" || err "plot_metrics.py exited $?"
for f in speed_hist elevation_hist azimuth_hist landing_map tool_loads; do
    check_png "$TMP/A/$f.png"
done

echo "== plot_compare.py on three designs (with compare.json)"
"$PY" "$HERE/plot_compare.py" "$TMP/cmp" baseline "$TMP/A" "long teeth" "$TMP/B" slow "$TMP/C" \
    || err "plot_compare.py exited $?"
for f in compare_speed compare_elevation compare_azimuth compare_capture; do
    check_png "$TMP/cmp/$f.png"
done

echo "== plot_compare.py on two designs, no compare.json"
"$PY" "$HERE/plot_compare.py" "$TMP/cmp2" A "$TMP/A" B "$TMP/B" || err "plot_compare.py (2 designs) exited $?"
for f in compare_speed compare_elevation compare_azimuth compare_capture; do
    check_png "$TMP/cmp2/$f.png"
done

echo "== plot_metrics.py on a metrics.json without optional parts (must skip, not crash)"
"$PY" "$HERE/plot_metrics.py" "$TMP/minimal" || err "plot_metrics.py on minimal metrics.json exited $?"
check_png "$TMP/minimal/speed_hist.png"

echo "== plot_sensitivity.py on a Morris sensitivity.json with a failed (null) entry"
mkdir -p "$TMP/sens"
cat > "$TMP/sens/sensitivity.json" <<'JSON'
{"method": "morris", "repeats": 2,
 "parameters": [{"name": "pt_restitution"}, {"name": "pt_friction"}, {"name": "pp_friction"}],
 "metrics": [{"name": "velocity"}, {"name": "elevation_dispersion"}],
 "index": {"name": "normalised mu*", "mean": [[1.0, 0.6], [0.4, null], [0.05, 0.1]],
           "std_over_repeats": [[0.1, 0.05], [0.02, null], [0.01, 0.02]]},
 "morris": {"trajectories": 5, "mu_star_mean": [[0.4, 7.9], [0.08, null], [0.01, 1.5]],
            "sigma_mean": [[0.05, 4.0], [0.1, null], [0.015, 1.3]]}}
JSON
"$PY" "$HERE/plot_sensitivity.py" "$TMP/sens" || err "plot_sensitivity.py exited $?"
check_png "$TMP/sens/sensitivity_heatmap.png"
check_png "$TMP/sens/sensitivity_morris.png"

echo "== error exits"
if "$PY" "$HERE/plot_metrics.py" "$TMP/empty" 2>"$TMP/err1.txt"; then
    err "plot_metrics.py exited 0 without metrics.json"
else
    grep -q "metrics.json" "$TMP/err1.txt" || err "no clear message for a missing metrics.json"
    sed 's/^/  /' "$TMP/err1.txt"
fi
if "$PY" "$HERE/plot_metrics.py" "$TMP/broken" 2>"$TMP/err2.txt"; then
    err "plot_metrics.py exited 0 on a broken metrics.json"
else
    grep -q "not valid JSON" "$TMP/err2.txt" || err "no clear message for a broken metrics.json"
    sed 's/^/  /' "$TMP/err2.txt"
fi
if "$PY" "$HERE/plot_compare.py" "$TMP/cmp3" A "$TMP/A" B "$TMP/empty" 2>"$TMP/err3.txt"; then
    err "plot_compare.py exited 0 with a design lacking metrics.csv"
else
    sed 's/^/  /' "$TMP/err3.txt"
fi

if [ "$fail" = 0 ]; then
    echo "PASS: all plot tests passed"
else
    echo "FAILED"
fi
exit "$fail"

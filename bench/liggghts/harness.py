#!/usr/bin/python3
"""Side-by-side benchmark of rasp-dem and LIGGGHTS 3.8 (issue 7); run through bench/liggghts.sh.

For every scene and thread count it runs ours, then LIGGGHTS, then ours ... (--repeats times each) on
the identical bed, the same number of steps at the same dt, and takes the medians. Speed is the step
loop's particle-steps per second: ours from summary.json (step_loop_wall_time_s, particle_steps_per_second),
LIGGGHTS from its log line "Loop time of X on P procs for M steps with K atoms" (M x N0 / X, N0 = atoms
read). Peak memory is the peak resident set of the process, by /usr/bin/time -f %M, for both codes; for
two MPI ranks the two ranks' peaks are added. The physics check compares one and the same analysis
(beds.py analyze) of both codes' final states, and for (b) the mean tool loads.
"""
import argparse
import json
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
PY = "/usr/bin/python3"
BEDS = os.path.join(ROOT, "bench", "liggghts", "beds.py")
DT = 5.0e-6

# name: (description, our scene, bed csv, half tray x, half tray y, steps, kind)
# steps: 24 M particle-steps per run on the beds (docs/performance.md, "The LIGGGHTS scenes"; use
# --steps-scale 2 on an idle machine, where two threads run faster); (b) costs about 3x more per
# particle-step in both codes (the turning meshes), so 300 steps (1.5 ms, a twentieth of a turn).
SCENES = {
    "a20k": ("(a) settled bed, 20 000", "bench/bed20k_run.yaml", "bench/cache/bed20k.csv", 0.025, 0.0175, 1200, "bed"),
    "a40k": ("(a) settled bed, 40 000; also (c) 40 000", "bench/bed40k_run.yaml", "bench/cache/bed40k.csv", 0.035, 0.025, 600, "bed"),
    "b40k": ("(b) 40 000 bed, two cutters at 2000 rpm plunging", "bench/cutters40k_run.yaml",
             "bench/cache/bed40k_cutters.csv", 0.035, 0.025, 300, "cutters"),
    "c10k": ("(c) settled bed, 10 000", "bench/bed10k_run.yaml", "bench/cache/bed10k.csv", 0.0175, 0.0125, 2400, "bed"),
    "c160k": ("(c) settled bed, 160 000 (40k tiled 2 x 2)", "bench/bed160k_run.yaml", "bench/cache/bed160k.csv", 0.07, 0.05, 150, "bed"),
}
REUSE = False  # --reuse: take a run folder's results instead of running it again (after an interruption)
CUTTERS = {"xL": -0.012, "yL": -0.009, "xR": 0.012, "yR": 0.009, "vz": -0.01}

# Physics-check tolerances (both codes start from the same bed; the contact models are the same
# equations, but the tangential and rolling histories start from zero and the round-off differs, so
# the trajectories part; what must agree is the state of the bed):
TOL = {
    "mean_z": 2.0e-5,               # m: 2 % of a sphere diameter
    "top_height": 1.0e-4,           # m: 10 % of a diameter (beds only: in (b) the top 1 % are cuttings in flight)
    "contacts_per_particle": 0.05,  # relative
    "kinetic_energy": 0.30,         # relative, unless both are below the settled-bed floor below
    "ke_floor_per_particle": 1.0e-11,  # J: the settling criterion of bench/bed*_settle.yaml
    "tool_load": 0.25,              # relative: mean axial torque and mean force magnitude of each cutter
}


def log(msg):
    print("[bench] " + msg, file=sys.stderr, flush=True)


def tail(path, n=25):
    try:
        with open(path, errors="replace") as f:
            return "".join(f.readlines()[-n:])
    except OSError:
        return "(no %s)" % path


def run(cmd, out_dir, name, env=None):
    """Runs cmd with stdout/stderr to out_dir/name.out; on failure prints the tail and exits."""
    path = os.path.join(out_dir, name + ".out")
    t0 = time.time()
    with open(path, "w") as f:
        rc = subprocess.call(cmd, stdout=f, stderr=subprocess.STDOUT, cwd=ROOT, env=env)
    if rc != 0:
        sys.stderr.write("[bench] FAILED (exit %d): %s\n[bench] log %s, last lines:\n%s\n" % (rc, " ".join(cmd), path, tail(path)))
        sys.exit(1)
    return time.time() - t0


def analyze(state):
    r = subprocess.run([PY, BEDS, "analyze", state], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("[bench] analysing %s failed:\n%s" % (state, r.stderr))
    return json.loads(r.stdout)


def read_rss_kib(path):
    with open(path) as f:
        v = [l.strip() for l in f if l.strip()]
    return int(v[-1])  # GNU time writes "Command exited with non-zero status" first on failure


def bed_box(hx, hy, kind):
    # the tray walls at +-hx, +-hy; the domain 1 mm wider; high enough for the cutters and the cuttings
    return [-hx - 1e-3, hx + 1e-3, -hy - 1e-3, hy + 1e-3, -1e-3, 0.08 if kind == "cutters" else 0.04]


def pinned_core(threads, rep):
    """The core a run is pinned to, or None. One-thread runs go to one core, the same for both codes of a repeat (taskset), alternating cores
    0 and 1 over the repeats: the two vCPUs of this VM do not run at the same speed (docs/performance.md,
    "How the figures are computed"), and an
    unpinned run lands on either, so a pair could compare one code on the fast core with the other on
    the slow one. Two threads/ranks use both cores, each code as it places them by default (OpenMP
    threads unbound; Open MPI binds its two ranks to one core each)."""
    if threads != 1 or (os.cpu_count() or 1) < 2:
        return None
    return rep % 2 if isinstance(rep, int) else 0  # the warm-up on core 0


def pin(threads, rep):
    c = pinned_core(threads, rep)
    return [] if c is None else ["taskset", "-c", str(c)]


def ours_cmd(scene, threads, d, zc, rep=0):
    desc, yaml, bed, hx, hy, steps, kind = SCENES[scene]
    cmd = pin(threads, rep) + ["/usr/bin/time", "-f", "%M", "-o", os.path.join(d, "rss_kib"), "build/sandbox", "run", yaml, "-o", d, "--quiet",
           "--set", "threads=%d" % threads, "--set", "time.duration=%.9g" % (steps * DT)]
    if kind == "cutters":
        cmd += ["--set", "tools.5.position=[%.9g, %.9g, %.9g]" % (CUTTERS["xL"], CUTTERS["yL"], zc),
                "--set", "tools.6.position=[%.9g, %.9g, %.9g]" % (CUTTERS["xR"], CUTTERS["yR"], zc)]
    return cmd


def side_by_side(scene, rep, out, zc):
    """Two one-thread runs of ours at the same time: what this machine's two cores give two independent
    processes at this moment (another tenant's load on a core shows here). Their summed rate over the
    one-thread median is the ceiling for two threads over one. Run k is pinned to core k."""
    steps = SCENES[scene][5]
    procs = []
    for k in (0, 1):
        d = os.path.join(out, "runs", "%s_side_by_side_%d_%d" % (scene, rep, k))
        shutil.rmtree(d, ignore_errors=True)
        os.makedirs(d)
        f = open(os.path.join(d, "sandbox.out"), "w")
        procs.append((subprocess.Popen(ours_cmd(scene, 1, d, zc, k), stdout=f, stderr=subprocess.STDOUT, cwd=ROOT,
                                       env=dict(os.environ, OMP_NUM_THREADS="1")), f, d))
    rates = []
    for p, f, d in procs:
        rc = p.wait()
        f.close()
        if rc != 0:
            sys.exit("[bench] side-by-side run failed (exit %d), log %s:\n%s" % (rc, os.path.join(d, "sandbox.out"), tail(os.path.join(d, "sandbox.out"))))
        s = json.load(open(os.path.join(d, "summary.json")))
        if s["steps_this_run"] != steps:
            sys.exit("[bench] %s: side-by-side run made %d steps, expected %d" % (d, s["steps_this_run"], steps))
        rates.append(s["particle_steps_per_second"])
    return {"code": "side_by_side", "scene": scene, "threads": 1, "rep": rep, "psps": rates}


def ours(scene, threads, rep, out, zc):
    desc, yaml, bed, hx, hy, steps, kind = SCENES[scene]
    d = os.path.join(out, "runs", "%s_t%d_ours_%s" % (scene, threads, rep))
    reuse = REUSE and os.path.exists(os.path.join(d, "summary.json")) and os.path.exists(os.path.join(d, "rss_kib"))
    if not reuse:
        shutil.rmtree(d, ignore_errors=True)
        os.makedirs(d)
    cmd = ours_cmd(scene, threads, d, zc, rep)
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    wall = run(cmd, d, "sandbox", env) if not reuse else None
    s = json.load(open(os.path.join(d, "summary.json")))
    if s["steps_this_run"] != steps:
        sys.exit("[bench] %s: our run made %d steps, expected %d (dt or duration mismatch)" % (d, s["steps_this_run"], steps))
    rec = {"code": "ours", "scene": scene, "threads": threads, "rep": rep, "core": pinned_core(threads, rep),
           "dir": os.path.relpath(d, ROOT),
           "particles": s["particles"], "steps": s["steps_this_run"], "loop_s": s["step_loop_wall_time_s"],
           "psps": s["particle_steps_per_second"], "wall_s": wall, "rss_kib": read_rss_kib(os.path.join(d, "rss_kib")),
           "summary_peak_memory_mib": s["peak_memory_mib"], "neighbor_list_builds": s["neighbor_list_builds"]}
    if rep == "warmup":  # not recorded: no analysis
        return rec
    rec["state"] = analyze(os.path.join(d, "particles_final.csv"))
    if kind == "cutters":
        rec["loads"] = our_loads(os.path.join(d, "tool_loads.csv"))
    return rec


def our_loads(path):
    rows = {}
    with open(path) as f:
        head = f.readline().strip().split(",")
        for l in f:
            v = dict(zip(head, l.strip().split(",")))
            rows[v["tool"]] = v  # one row per tool (load_interval longer than the run); keep the last
    out = {}
    for tool, key, axis in (("cutter_left", "L", (0, -1, 0)), ("cutter_right", "R", (0, 1, 0))):
        v = rows[tool]
        f = [float(v["fx"]), float(v["fy"]), float(v["fz"])]
        t = [float(v["tx"]), float(v["ty"]), float(v["tz"])]
        out[key] = {"force": f, "torque": t, "axial_torque": sum(a * b for a, b in zip(t, axis)),
                    "force_magnitude": math.sqrt(sum(c * c for c in f))}
    return out


def liggghts(scene, ranks, rep, out, zc, n0):
    desc, yaml, bed, hx, hy, steps, kind = SCENES[scene]
    d = os.path.join(out, "runs", "%s_t%d_liggghts_%s" % (scene, ranks, rep))
    reuse = REUSE and os.path.exists(os.path.join(d, "final.dump")) and "Loop time" in tail(os.path.join(d, "log.liggghts"), 40)
    if not reuse:
        shutil.rmtree(d, ignore_errors=True)
        os.makedirs(d)
    data = os.path.join(out, "data", scene + ".data")
    lg = os.path.join(d, "log.liggghts")
    v = {"dir": os.path.join(ROOT, "bench", "liggghts"), "data": data, "steps": steps, "dump": os.path.join(d, "final.dump"),
         "xlo": -hx, "xhi": hx, "ylo": -hy, "yhi": hy}
    infile = "bed.in"
    if kind == "cutters":
        infile = "cutters.in"
        v.update(CUTTERS)
        v.update({"zc": zc, "stlL": os.path.join(ROOT, "bench/cache/cutter_left.stl"),
                  "stlR": os.path.join(ROOT, "bench/cache/cutter_right.stl"), "loadsfile": os.path.join(d, "loads.txt")})
    args = ["-in", os.path.join(ROOT, "bench", "liggghts", infile), "-log", lg]
    for k, val in v.items():
        args += ["-var", k, "%.9g" % val if isinstance(val, float) else str(val)]
    env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    if ranks == 1:
        cmd = pin(1, rep) + ["/usr/bin/time", "-f", "%M", "-o", os.path.join(d, "rss_kib.0"), "liggghts"] + args
    else:
        # each rank measures its own peak RSS; the peaks are added (an upper bound of the joint peak)
        wrap = 'exec /usr/bin/time -f %M -o "$0/rss_kib.$OMPI_COMM_WORLD_RANK" liggghts "$@"'
        cmd = ["mpirun", "-np", str(ranks), "sh", "-c", wrap, d, *args]
    wall = run(cmd, d, "liggghts", env) if not reuse else None
    text = open(lg).read()
    m = re.findall(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", text)
    if not m:
        sys.exit("[bench] %s: no 'Loop time' line in the LIGGGHTS log; last lines:\n%s" % (lg, tail(lg)))
    loop, procs, msteps, natoms = float(m[-1][0]), int(m[-1][1]), int(m[-1][2]), int(m[-1][3])
    if msteps != steps or procs != ranks:
        sys.exit("[bench] %s: LIGGGHTS ran %d steps on %d procs, expected %d on %d" % (lg, msteps, procs, steps, ranks))
    rss = sum(read_rss_kib(os.path.join(d, "rss_kib.%d" % r)) for r in range(ranks))
    mem = re.findall(r"Memory usage per processor = ([0-9.]+) Mbytes", text)
    rec = {"code": "liggghts", "scene": scene, "threads": ranks, "rep": rep, "core": pinned_core(ranks, rep),
           "dir": os.path.relpath(d, ROOT),
           "particles": n0, "particles_at_end": natoms, "steps": msteps, "loop_s": loop, "psps": msteps * n0 / loop,
           "wall_s": wall, "rss_kib": rss, "log_memory_per_proc_mb": float(mem[-1]) if mem else None}
    nb = re.findall(r"Neighbor list builds = (\d+)", text)
    rec["neighbor_list_builds"] = int(nb[-1]) if nb else None
    if rep == "warmup":
        return rec
    rec["state"] = analyze(v["dump"])
    if kind == "cutters":
        rec["loads"] = liggghts_loads(v["loadsfile"])
    return rec


def liggghts_loads(path):
    rows = [l.split() for l in open(path) if l.strip() and not l.startswith("#")]
    x = [float(c) for c in rows[-1][1:]]
    out = {}
    for key, off, axis in (("L", 0, (0, -1, 0)), ("R", 6, (0, 1, 0))):
        f, t = x[off:off + 3], x[off + 3:off + 6]
        out[key] = {"force": f, "torque": t, "axial_torque": sum(a * b for a, b in zip(t, axis)),
                    "force_magnitude": math.sqrt(sum(c * c for c in f))}
    return out


def med(xs):
    return statistics.median(xs) if xs else float("nan")


def physics(recs_ours, recs_lig, kind):
    """Median of each quantity over a code's runs; pass/FAIL per quantity."""
    def q(recs):
        out = {}
        for k in ("mean_z", "top_height", "contacts_per_particle"):
            out[k] = med([r["state"][k] for r in recs])
        out["kinetic_energy"] = med([r["state"]["kinetic_energy_translational"] + r["state"]["kinetic_energy_rotational"] for r in recs])
        out["particles"] = recs[0]["state"]["particles"]
        if kind == "cutters":
            for c in ("L", "R"):
                out["axial_torque_" + c] = med([r["loads"][c]["axial_torque"] for r in recs])
                out["force_magnitude_" + c] = med([r["loads"][c]["force_magnitude"] for r in recs])
        return out
    a, b = q(recs_ours), q(recs_lig)
    checks = []
    def add(name, va, vb, ok, tol):
        checks.append({"quantity": name, "ours": va, "liggghts": vb, "tolerance": tol, "pass": bool(ok)})
    add("mean_z [m]", a["mean_z"], b["mean_z"], abs(a["mean_z"] - b["mean_z"]) <= TOL["mean_z"], "+-%.0e m" % TOL["mean_z"])
    if kind != "cutters":
        add("top_height [m]", a["top_height"], b["top_height"], abs(a["top_height"] - b["top_height"]) <= TOL["top_height"],
            "+-%.0e m" % TOL["top_height"])
    rel = lambda x, y: abs(x - y) / max(abs(x), abs(y), 1e-300)
    add("contacts_per_particle", a["contacts_per_particle"], b["contacts_per_particle"],
        rel(a["contacts_per_particle"], b["contacts_per_particle"]) <= TOL["contacts_per_particle"], "%d %%" % (100 * TOL["contacts_per_particle"]))
    floor = TOL["ke_floor_per_particle"] * a["particles"]
    add("kinetic_energy [J]", a["kinetic_energy"], b["kinetic_energy"],
        rel(a["kinetic_energy"], b["kinetic_energy"]) <= TOL["kinetic_energy"] or max(a["kinetic_energy"], b["kinetic_energy"]) < floor,
        "%d %% (or both < %.0e J/particle)" % (100 * TOL["kinetic_energy"], TOL["ke_floor_per_particle"]))
    if kind == "cutters":
        for c, name in (("L", "left"), ("R", "right")):
            for k, unit in (("axial_torque_", "N m"), ("force_magnitude_", "N")):
                add("%s cutter %s [%s]" % (name, k.rstrip("_").replace("_", " "), unit), a[k + c], b[k + c],
                    rel(a[k + c], b[k + c]) <= TOL["tool_load"], "%d %%" % (100 * TOL["tool_load"]))
    return checks


def fmt_rate(x):
    return "%.2f M" % (x / 1e6)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--threads", default="1 2")
    ap.add_argument("--scenes", default="a20k a40k b40k c10k c160k")
    ap.add_argument("--steps-scale", type=float, default=1.0, help="development only: fewer steps")
    ap.add_argument("--dual-rasp", action="store_true")
    ap.add_argument("--out", default="out/bench/liggghts", help="run folders, report.json and a copy of the report")
    ap.add_argument("--suffix", default="", help="the report is bench/results/DATE/liggghts-report-SUFFIX.md "
                    "(DATE: the run's start, UTC); without it liggghts-report.md, or -2, -3 ... if taken")
    ap.add_argument("--reuse", action="store_true", help="reuse complete run folders of an interrupted benchmark")
    ap.add_argument("--no-side-by-side", action="store_true", help="skip the two concurrent one-thread runs per repeat")
    o = ap.parse_args()
    global REUSE
    REUSE = o.reuse
    out = os.path.join(ROOT, o.out)
    os.makedirs(os.path.join(out, "data"), exist_ok=True)
    threads = [int(t) for t in o.threads.split()]
    scenes = o.scenes.split()
    for s in scenes:
        if s not in SCENES:
            sys.exit("[bench] unknown scene '%s' (%s)" % (s, " ".join(SCENES)))
    if o.steps_scale != 1.0:
        for k, v in list(SCENES.items()):
            SCENES[k] = v[:5] + (max(10, int(v[5] * o.steps_scale)),) + v[6:]
    zc = float(open(os.path.join(ROOT, "bench/cache/cutters_axis_z")).read()) if "b40k" in scenes else None

    uptimes = [open("/proc/loadavg").read().split()[:3]]
    t_start = time.time()
    o.report_path = report_path(o.suffix, t_start)
    recs = []
    n0 = {}
    for s in scenes:
        desc, yaml, bed, hx, hy, steps, kind = SCENES[s]
        data = os.path.join(out, "data", s + ".data")
        subprocess.check_call([PY, BEDS, "data", os.path.join(ROOT, bed), data, "--box", *map(str, bed_box(hx, hy, kind))])
        n0[s] = sum(1 for _ in open(os.path.join(ROOT, bed))) - 1
        if s == scenes[0] and not o.reuse:
            # One unrecorded run of each code first: the first runs after an idle spell came out slower
            # than the next ones, for either code (docs/performance.md, "How the figures are computed").
            log("%s  warm-up, not recorded: ours, then LIGGGHTS, one thread/rank" % s)
            ours(s, 1, "warmup", out, zc)
            liggghts(s, 1, "warmup", out, zc, n0[s])
        for t in threads:
            for rep in range(o.repeats):
                log("%s  %d thread(s)/rank(s)  repeat %d/%d: ours" % (s, t, rep + 1, o.repeats))
                recs.append(ours(s, t, rep, out, zc))
                recs[-1]["loadavg_after"] = open("/proc/loadavg").read().split()[:3]
                log("  ours %s particle-steps/s (loop %.1f s); LIGGGHTS..." % (fmt_rate(recs[-1]["psps"]), recs[-1]["loop_s"]))
                recs.append(liggghts(s, t, rep, out, zc, n0[s]))
                recs[-1]["loadavg_after"] = open("/proc/loadavg").read().split()[:3]
                log("  LIGGGHTS %s particle-steps/s (loop %.1f s)" % (fmt_rate(recs[-1]["psps"]), recs[-1]["loop_s"]))
                uptimes.append(open("/proc/loadavg").read().split()[:3])
        if 1 in threads and 2 in threads and not o.no_side_by_side:
            for rep in range(o.repeats):
                log("%s  two one-thread runs of ours side by side, repeat %d/%d" % (s, rep + 1, o.repeats))
                recs.append(side_by_side(s, rep, out, zc))
                log("  %s and %s particle-steps/s" % tuple(fmt_rate(x) for x in recs[-1]["psps"]))

    write_report(o, out, scenes, threads, recs, [], uptimes, t_start)
    dual = []
    if o.dual_rasp:
        for sc in ("scenes/dual_rasp.yaml", "scenes/dual_rasp_preview.yaml"):
            d = os.path.join(out, "dual_rasp", os.path.splitext(os.path.basename(sc))[0])
            shutil.rmtree(d, ignore_errors=True)
            os.makedirs(d)
            # untimed: make sure the bed scene it loads is cached (~/.cache/rasp-dem), as for a user's second run
            run(["build/sandbox", "run", sc, "-o", d + "_warmup", "--quiet", "--set", "time.duration=1.0e-5",
                 "--set", "metrics.window.stop=1.0e-5"], d, "warmup")
            shutil.rmtree(d + "_warmup", ignore_errors=True)
            log("timing %s (whole run, as `build/sandbox run %s`)..." % (sc, sc))
            wall = run(["build/sandbox", "run", sc, "-o", d, "--quiet"], d, "sandbox")
            s = json.load(open(os.path.join(d, "summary.json")))
            dual.append({"scene": sc, "wall_s": wall, "summary_wall_time_s": s["wall_time_s"], "step_loop_s": s["step_loop_wall_time_s"],
                         "particles": s["particles"], "steps": s["steps_this_run"], "threads": s["threads"],
                         "psps": s["particle_steps_per_second"], "peak_memory_mib": s["peak_memory_mib"]})
            uptimes.append(open("/proc/loadavg").read().split()[:3])

    write_report(o, out, scenes, threads, recs, dual, uptimes, t_start, final=True)


def report_path(suffix, t_start):
    """bench/results/DATE/liggghts-report[-SUFFIX].md, DATE the UTC date of the run's start. Without a
    suffix, the first free name of liggghts-report.md, liggghts-report-2.md, ...: a second run of the
    day does not overwrite the first one's report."""
    if suffix and not re.fullmatch(r"[A-Za-z0-9._-]+", suffix):
        sys.exit("[bench] --suffix '%s': letters, digits, '.', '_' and '-' only" % suffix)
    d = os.path.join(ROOT, "bench", "results", time.strftime("%Y-%m-%d", time.gmtime(t_start)))
    if suffix:
        return os.path.join(d, "liggghts-report-%s.md" % suffix)
    n = 1
    while os.path.exists(os.path.join(d, "liggghts-report%s.md" % ("-%d" % n if n > 1 else ""))):
        n += 1
    return os.path.join(d, "liggghts-report%s.md" % ("-%d" % n if n > 1 else ""))


def write_report(o, out, scenes, threads, recs, dual, uptimes, t_start, final=False):
    rows, checks = [], {}
    for s in scenes:
        kind = SCENES[s][6]
        for t in threads:
            a = [r for r in recs if r["scene"] == s and r["threads"] == t and r["code"] == "ours"]
            b = [r for r in recs if r["scene"] == s and r["threads"] == t and r["code"] == "liggghts"]
            pa, pb = med([r["psps"] for r in a]), med([r["psps"] for r in b])
            # Each repeat's ours / LIGGGHTS, the two runs made one after the other: the machine's drift
            # over minutes cancels within a pair (the ratio of the medians mixes repeats made minutes apart).
            byrep = {r["rep"]: r["psps"] for r in b}
            pairs = [r["psps"] / byrep[r["rep"]] for r in a if r["rep"] in byrep]
            rows.append({"scene": s, "threads": t, "particles": a[0]["particles"], "steps": a[0]["steps"],
                         "ours_psps": pa, "ours_psps_runs": [r["psps"] for r in a],
                         "liggghts_psps": pb, "liggghts_psps_runs": [r["psps"] for r in b], "ratio": pa / pb,
                         "pair_ratios": pairs, "pair_ratio_median": med(pairs),
                         "by_core": {str(c): {"ours": med([r["psps"] for r in a if r.get("core") == c]),
                                              "liggghts": med([r["psps"] for r in b if r.get("core") == c])}
                                     for c in sorted({r.get("core") for r in a if r.get("core") is not None})},
                         "ours_bytes_per_particle": med([r["rss_kib"] for r in a]) * 1024 / a[0]["particles"],
                         "liggghts_bytes_per_particle": med([r["rss_kib"] for r in b]) * 1024 / b[0]["particles"],
                         "ours_ns_per_particle_step": 1e9 / pa, "liggghts_ns_per_particle_step": 1e9 / pb})
        checks[s] = physics([r for r in recs if r["scene"] == s and r["code"] == "ours"],
                            [r for r in recs if r["scene"] == s and r["code"] == "liggghts"], kind)
    scaling = []
    if 1 in threads and 2 in threads:
        for s in scenes:
            r1 = next(r for r in rows if r["scene"] == s and r["threads"] == 1)
            r2 = next(r for r in rows if r["scene"] == s and r["threads"] == 2)
            sbs = [sum(r["psps"]) for r in recs if r["scene"] == s and r["code"] == "side_by_side"]
            scaling.append({"scene": s, "ours": r2["ours_psps"] / r1["ours_psps"], "liggghts": r2["liggghts_psps"] / r1["liggghts_psps"],
                            "side_by_side": med(sbs) / r1["ours_psps"] if sbs else None})
    # memory per particle from the slope of the scaling beds (removes the fixed cost of the process)
    slope = {}
    if "c10k" in scenes and "c160k" in scenes:
        for t in threads:
            lo = next(r for r in rows if r["scene"] == "c10k" and r["threads"] == t)
            hi = next(r for r in rows if r["scene"] == "c160k" and r["threads"] == t)
            for code in ("ours", "liggghts"):
                m_lo = lo[code + "_bytes_per_particle"] * lo["particles"]
                m_hi = hi[code + "_bytes_per_particle"] * hi["particles"]
                slope["%s_t%d" % (code, t)] = (m_hi - m_lo) / (hi["particles"] - lo["particles"])
    report = {"date_utc": time.strftime("%Y-%m-%d %H:%M:%S", time.gmtime(t_start)), "duration_s": time.time() - t_start,
              "repeats": o.repeats, "threads": threads, "reused_runs": o.reuse, "steps_scale": o.steps_scale, "cpu": cpu_name(), "nproc": os.cpu_count(),
              "load_averages_during_run": uptimes, "rows": rows, "scaling_2_over_1": scaling, "marginal_bytes_per_particle": slope,
              "physics_checks": checks, "tolerances": TOL, "dual_rasp": dual, "runs": recs}
    md = markdown(report, scenes)
    if o.reuse:
        md = md.replace("\n\nStep-loop", "\n\n(--reuse: run folders of an earlier, interrupted benchmark were reused; the load averages above are\nthose of this invocation, not of the reused runs.)\n\nStep-loop", 1)
    os.makedirs(os.path.dirname(o.report_path), exist_ok=True)
    for p, text in ((os.path.join(out, "report.json"), json.dumps(report, indent=2) + "\n"),
                    (os.path.join(out, "report.md"), md), (o.report_path, md)):
        with open(p + ".tmp", "w") as f:
            f.write(text)
        os.replace(p + ".tmp", p)
    if final:
        print(md)
    log("wrote %s (and %s/report.md, report.json) (%.0f s)" % (os.path.relpath(o.report_path, ROOT), o.out,
                                                              time.time() - t_start))


def cpu_name():
    try:
        for l in open("/proc/cpuinfo"):
            if l.startswith("model name"):
                return l.split(":", 1)[1].strip()
    except OSError:
        pass
    return "?"


def markdown(rep, scenes):
    L = ["# rasp-dem vs LIGGGHTS 3.8.0, side by side (issue 7)", "",
         "%s UTC, %s, %d cores; %d repeats, alternating ours / LIGGGHTS; medians. Load averages (1, 5, 15 min) "
         "during the run: %s." % (rep["date_utc"], rep["cpu"], rep["nproc"], rep["repeats"],
                                  ", ".join("/".join(u) for u in rep["load_averages_during_run"][::max(1, len(rep["load_averages_during_run"]) // 6)])),
         "", "Step-loop particle-steps/s (ours: summary.json; LIGGGHTS: its \"Loop time\" line), peak resident memory "
         "per particle (/usr/bin/time; two ranks: the sum of both ranks' peaks). Threads = OpenMP threads for ours, MPI ranks for LIGGGHTS.", "",
         "| scene | particles | steps | threads | ours | LIGGGHTS | ours / LIGGGHTS | per pair (median) | ours B/particle | LIGGGHTS B/particle |",
         "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rep["rows"]:
        L.append("| %s | %d | %d | %d | %s (%s) | %s (%s) | **%.2f** | %.2f (%s) | %.0f | %.0f |" % (
            SCENES[r["scene"]][0], r["particles"], r["steps"], r["threads"], fmt_rate(r["ours_psps"]),
            "–".join("%.2f" % (x / 1e6) for x in (min(r["ours_psps_runs"]), max(r["ours_psps_runs"]))),
            fmt_rate(r["liggghts_psps"]), "–".join("%.2f" % (x / 1e6) for x in (min(r["liggghts_psps_runs"]), max(r["liggghts_psps_runs"]))),
            r["ratio"], r["pair_ratio_median"],
            "–".join("%.2f" % x for x in (min(r["pair_ratios"]), max(r["pair_ratios"]))) if r["pair_ratios"] else "–",
            r["ours_bytes_per_particle"], r["liggghts_bytes_per_particle"]))
    L += ["", "(in brackets: the slowest and the fastest of the repeats. \"ours / LIGGGHTS\" is the ratio of the medians; "
          "\"per pair\" the median of each repeat's ratio, ours and LIGGGHTS run one after the other, in which the "
          "machine's drift over minutes cancels. The targets below are judged on both. One thread/rank: both codes "
          "of a repeat run on the same core (taskset), the repeats alternating cores 0 and 1.)", ""]
    core_rows = [r for r in rep["rows"] if r.get("by_core")]
    if core_rows:
        L += ["One thread/rank by core (medians of the repeats on that core):", "",
              "| scene | core | ours | LIGGGHTS | ours / LIGGGHTS |", "|---|---|---|---|---|"]
        for r in core_rows:
            for c, v in r["by_core"].items():
                L.append("| %s | %s | %s | %s | %.2f |" % (r["scene"], c, fmt_rate(v["ours"]), fmt_rate(v["liggghts"]), v["ours"] / v["liggghts"]))
        L.append("")
    if rep["scaling_2_over_1"]:
        L += ["Two threads (ranks) over one, medians. Last column: two one-thread runs of ours side by side, their summed "
              "rate over ours at one thread: what the machine's two cores gave two independent processes during this "
              "benchmark (2.00 on an idle machine; lower when another tenant loads a core).", "",
              "| scene | ours | LIGGGHTS | two one-thread runs side by side |", "|---|---|---|---|"]
        for s in rep["scaling_2_over_1"]:
            L.append("| %s | %.2f | %.2f | %s |" % (s["scene"], s["ours"], s["liggghts"],
                                                  "%.2f" % s["side_by_side"] if s.get("side_by_side") else "not run"))
        L.append("")
    cs = [r for r in rep["rows"] if r["scene"] in ("c10k", "a40k", "c160k")]
    if len({r["scene"] for r in cs}) > 1:
        L += ["Scaling (c): cost per particle-step, ns (flat = O(N)):", "", "| particles | threads | ours | LIGGGHTS |", "|---|---|---|---|"]
        for r in sorted(cs, key=lambda r: (r["threads"], r["particles"])):
            L.append("| %d | %d | %.0f | %.0f |" % (r["particles"], r["threads"], r["ours_ns_per_particle_step"], r["liggghts_ns_per_particle_step"]))
        L.append("")
    if rep["marginal_bytes_per_particle"]:
        L += ["Marginal memory (peak RSS of the 160k run minus the 10k run, per added particle): " +
              ", ".join("%s %.0f B" % (k.replace("_t", ", threads "), v) for k, v in rep["marginal_bytes_per_particle"].items()), ""]
    t = {r["scene"]: r for r in rep["rows"] if r["threads"] == 1}
    t2 = {r["scene"]: r for r in rep["rows"] if r["threads"] == 2}
    L += ["Targets of issue 7:", ""]
    for s in scenes:
        if s[0] not in "ab":  # the targets are for scenes (a) and (b)
            continue
        for tt, rr in ((1, t), (2, t2)):
            if s in rr:
                q, pq = rr[s]["ratio"], rr[s]["pair_ratio_median"]
                L.append("- %s, %d thread(s): ours / LIGGGHTS = %.2f, per pair %.2f (target >= 2): %s" % (
                    s, tt, q, pq, "met" if min(q, pq) >= 2 else ("met per pair only" if pq >= 2 else ("met on the medians only" if q >= 2 else "NOT met"))))
    for s in rep["scaling_2_over_1"]:
        if s["scene"][0] in "ab":
            L.append("- %s: ours 2 threads / 1 thread = %.2f (target >= 1.8): %s%s" % (
                s["scene"], s["ours"], "met" if s["ours"] >= 1.8 else "NOT met",
                " (two one-thread runs side by side: %.2f)" % s["side_by_side"] if s.get("side_by_side") else ""))
    L += ["", "Physics check (medians over each code's runs of the scene, both thread counts; the same analysis of "
          "both codes' final states):", "", "| scene | quantity | ours | LIGGGHTS | tolerance | |", "|---|---|---|---|---|---|"]
    for s in scenes:
        for c in rep["physics_checks"][s]:
            L.append("| %s | %s | %.6g | %.6g | %s | %s |" % (s, c["quantity"], c["ours"], c["liggghts"], c["tolerance"], "pass" if c["pass"] else "**FAIL**"))
    if rep["dual_rasp"]:
        L += ["", "Dual-Rasp scenes (ours only, whole runs):", "", "| scene | particles | steps | threads | wall time | step loop | particle-steps/s | peak memory |",
              "|---|---|---|---|---|---|---|---|"]
        for d in rep["dual_rasp"]:
            L.append("| %s | %d | %d | %d | %.1f s | %.1f s | %s | %d MiB |" % (d["scene"], d["particles"], d["steps"], d["threads"], d["wall_s"],
                                                                           d["step_loop_s"], fmt_rate(d["psps"]), d["peak_memory_mib"]))
    L.append("")
    return "\n".join(L)


if __name__ == "__main__":
    main()

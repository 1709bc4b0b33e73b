#!/usr/bin/python3
"""Compare the cutting metrics of several rasp-dem designs (run directories).

usage: tools/plot_compare.py OUT LABEL_A DIR_A LABEL_B DIR_B [LABEL_C DIR_C ...]

Reads DIR/metrics.csv of every design (required) and DIR/metrics.json
(optional: capture fractions, scene name, window) and writes into OUT
(created if needed):

  compare_speed.png, compare_elevation.png, compare_azimuth.png
      overlaid step histograms on common bins, in % of each design's
      cuttings, with a median marker per design; the azimuths of every design
      are unwrapped about the circular mean of the first design;
  compare_capture.png
      capture fraction by count and by mass per design, with error bars when
      OUT/compare.json gives designs[i].capture.count_fraction_ci = [lo, hi]
      (and/or mass_fraction_ci); designs[i] is matched by its "label" (or
      "name") if present, else by position.

Exit status: 0 on success, 2 on bad arguments or a missing/unreadable
metrics.csv. Uses only matplotlib (Agg), numpy and the standard library.
"""

import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_common import DPI, FIGSIZE, note, num, save_atomic, window_text, wrap_about  # noqa: E402,F401


COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2",
          "#17becf", "#7f7f7f", "#bcbd22"]

# key -> (CSV column, x label, number format, unit for the legend, title word)
QUANTITIES = {
    "speed": ("speed", "velocity magnitude [m/s]", "{:.2f}", " m/s", "velocity magnitude"),
    "elevation": ("elevation_deg", "elevation angle [deg]", "{:.1f}", "°", "elevation angle"),
    "azimuth": ("azimuth_deg", "azimuth angle [deg]", "{:.1f}", "°", "azimuth angle"),
}


class UsageError(Exception):
    pass


def circular_mean_deg(v):
    r = np.radians(v)
    return math.degrees(math.atan2(float(np.mean(np.sin(r))), float(np.mean(np.cos(r)))))


def load_design(label, d):
    path = os.path.join(d, "metrics.csv")
    if not os.path.isfile(path):
        raise UsageError("design '{}': {} not found".format(label, path))
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except (OSError, csv.Error, UnicodeDecodeError) as e:
        raise UsageError("design '{}': cannot read {}: {}".format(label, path, e))
    des = {"label": label, "dir": d, "n": len(rows)}
    for key, (col, *_rest) in QUANTITIES.items():
        vals = [num(r.get(col)) for r in rows]
        des[key] = np.array([v for v in vals if v is not None], dtype=float)
    fates = [(r.get("fate") or "").strip() for r in rows]
    masses = [num(r.get("mass")) for r in rows]
    des["fates"] = fates
    des["masses"] = masses

    meta = {}
    jpath = os.path.join(d, "metrics.json")
    if os.path.isfile(jpath):
        try:
            with open(jpath) as f:
                meta = json.load(f)
            if not isinstance(meta, dict):
                meta = {}
        except (OSError, ValueError) as e:
            note("design '{}': ignoring unreadable {}: {}".format(label, jpath, e))
            meta = {}
    des["meta"] = meta

    # capture: metrics.json if it has it, else from the CSV fates
    cap = meta.get("capture") if isinstance(meta.get("capture"), dict) else {}
    cf, mf = num(cap.get("count_fraction")), num(cap.get("mass_fraction"))
    n_cup = sum(1 for f in fates if f == "cup")
    if any(f == "unknown" for f in fates):  # footage (sandbox track): where cuttings went is not observed
        rows_known = False
    else:
        rows_known = True
    if cf is None and rows and rows_known:
        cf = n_cup / len(rows)
    if mf is None and rows and rows_known and all(m is not None for m in masses):
        tot = sum(masses)
        if tot > 0:
            mf = sum(m for m, f in zip(masses, fates) if f == "cup") / tot
    in_cup = cap.get("in_cup")
    des["in_cup"] = int(in_cup) if num(in_cup) is not None else n_cup
    des["count_total"] = int(meta["cuttings"]["count"]) if (
        isinstance(meta.get("cuttings"), dict) and num(meta["cuttings"].get("count")) is not None
    ) else len(rows)
    des["count_fraction"], des["mass_fraction"] = cf, mf
    return des


def common_edges(pooled, key):
    lo, hi = float(np.min(pooled)), float(np.max(pooled))
    if hi <= lo:
        return np.array([lo - 0.5, lo + 0.5])
    edges = np.histogram_bin_edges(pooled, bins="auto")
    nb = len(edges) - 1
    if nb > 50 or nb < 20:
        edges = np.linspace(lo, hi, min(max(nb, 20), 50) + 1)
    return edges


def plot_quantity(key, designs, out_dir, written, header):
    col, xlabel, fmt, unit, word = QUANTITIES[key]
    fname = "compare_{}.png".format(key)
    data = []
    for des in designs:
        v = des[key]
        if v.size == 0:
            note("design '{}' has no valid '{}' values; left out of {}".format(des["label"], col, fname))
            continue
        data.append((des, v))
    if not data:
        note("no design has '{}' values; skipping {}".format(col, fname))
        return
    centre = None
    if key == "azimuth":
        first = designs[0][key]
        if first.size == 0:
            first = data[0][1]
        centre = circular_mean_deg(first)
        data = [(des, wrap_about(v, centre)) for des, v in data]
        xlabel = "azimuth angle [deg], unwrapped about {:.1f}° (circular mean of '{}')".format(
            centre, designs[0]["label"] if designs[0][key].size else data[0][0]["label"])

    edges = common_edges(np.concatenate([v for _, v in data]), key)
    fig, ax = plt.subplots(figsize=FIGSIZE, constrained_layout=True)
    handles = []
    ymax = 0.0
    meds = []
    for i, (des, v) in enumerate(data):
        c = COLORS[designs.index(des) % len(COLORS)]
        counts, _ = np.histogram(v, bins=edges)
        pct = counts / v.size * 100.0
        ymax = max(ymax, float(pct.max()))
        ax.stairs(pct, edges, color=c, lw=2.0, zorder=3)
        ax.stairs(pct, edges, color=c, fill=True, alpha=0.07, zorder=2)
        med = float(np.median(v))
        meds.append((med, c))
        handles.append(Line2D([], [], color=c, lw=2.0,
                              label="{} (n = {:d}, median {}{})".format(des["label"], v.size,
                                                                         fmt.format(med), unit)))
    top = ymax * 1.35 if ymax > 0 else 1.0
    ax.set_ylim(0, top)
    for med, c in meds:
        ax.axvline(med, color=c, lw=1.4, ls="--", zorder=4)
        ax.plot([med], [1.0], marker="v", ms=11, color=c, mec="white", zorder=7,
                clip_on=False, transform=ax.get_xaxis_transform())
    handles.append(Line2D([], [], color="#444444", lw=1.4, ls="--", marker="v", ms=8,
                          label="median (per design)"))
    ax.legend(handles=handles, loc="best", framealpha=0.92).set_zorder(6)
    ax.set_xlim(edges[0] - 0.02 * (edges[-1] - edges[0]), edges[-1] + 0.02 * (edges[-1] - edges[0]))
    ax.set_xlabel(xlabel)
    ax.set_ylabel("cuttings [%]")
    ax.set_title("{} of cuttings by design".format(word) + header, pad=12)
    ax.grid(alpha=0.3, zorder=0)
    ax.set_axisbelow(True)
    save_atomic(fig, out_dir, fname, written)


def load_compare_json(out_dir):
    path = os.path.join(out_dir, "compare.json")
    if not os.path.isfile(path):
        return None
    try:
        with open(path) as f:
            cj = json.load(f)
    except (OSError, ValueError) as e:
        note("ignoring unreadable {}: {}".format(path, e))
        return None
    ds = cj.get("designs") if isinstance(cj, dict) else None
    return ds if isinstance(ds, list) else None


def ci_of(entry, key):
    if not isinstance(entry, dict):
        return None
    cap = entry.get("capture")
    if not isinstance(cap, dict):
        return None
    ci = cap.get(key)
    if not isinstance(ci, (list, tuple)) or len(ci) != 2:
        return None
    lo, hi = num(ci[0]), num(ci[1])
    if lo is None or hi is None:
        return None
    return (min(lo, hi), max(lo, hi))


def plot_capture(designs, out_dir, written, header):
    fname = "compare_capture.png"
    if all(d["count_fraction"] is None and d["mass_fraction"] is None for d in designs):
        note("no capture information for any design; skipping " + fname)
        return
    cj = load_compare_json(out_dir)
    entries = [None] * len(designs)
    if cj:
        by_label = {}
        for e in cj:
            if isinstance(e, dict):
                lab = e.get("label", e.get("name"))
                if lab is not None:
                    by_label[str(lab)] = e
        for i, d in enumerate(designs):
            if d["label"] in by_label:
                entries[i] = by_label[d["label"]]
            elif not by_label and i < len(cj):
                entries[i] = cj[i]
        if not any(entries):
            note("compare.json designs do not match the labels; no error bars")

    x = np.arange(len(designs))
    w = 0.38
    fig, ax = plt.subplots(figsize=FIGSIZE, constrained_layout=True)
    any_ci = False
    series = (("count_fraction", "by count", "#4c78a8", -w / 2, "count_fraction_ci"),
              ("mass_fraction", "by mass", "#f58518", w / 2, "mass_fraction_ci"))
    vmax = 0.0
    for key, lab, c, off, cikey in series:
        vals = np.array([d[key] * 100.0 if d[key] is not None else np.nan for d in designs])
        err = np.zeros((2, len(designs)))
        has = np.zeros(len(designs), dtype=bool)
        for i, e in enumerate(entries):
            ci = ci_of(e, cikey)
            if ci is not None and np.isfinite(vals[i]):
                err[0, i] = max(0.0, vals[i] - ci[0] * 100.0)
                err[1, i] = max(0.0, ci[1] * 100.0 - vals[i])
                has[i] = True
        any_ci |= bool(has.any())
        bars = ax.bar(x + off, np.nan_to_num(vals), width=w, color=c, label=lab, zorder=3,
                      edgecolor="white")
        if has.any():
            ax.errorbar((x + off)[has], vals[has], yerr=err[:, has], fmt="none", ecolor="#222222",
                        elinewidth=1.4, capsize=5, zorder=4)
        for i, b in enumerate(bars):
            if not np.isfinite(vals[i]):
                ax.text(b.get_x() + b.get_width() / 2, 0.5, "n/a", ha="center", va="bottom",
                        fontsize=9)
                continue
            ytxt = vals[i] + (err[1, i] if has[i] else 0.0)
            ax.text(b.get_x() + b.get_width() / 2, ytxt + 0.8, "{:.1f} %".format(vals[i]),
                    ha="center", va="bottom", fontsize=9.5, zorder=5)
            vmax = max(vmax, ytxt)
    ax.set_xticks(x)
    ax.set_xticklabels(["{}\n({:d} of {:d} in cup)".format(d["label"], d["in_cup"], d["count_total"])
                        for d in designs])
    ax.set_ylabel("captured in cup [%]")
    ax.set_ylim(0, max(10.0, vmax * 1.25 + 3))
    ax.set_xlabel("design")
    ttl = "capture fraction by design"
    if any_ci:
        ttl += " (error bars: confidence interval from compare.json)"
    ax.set_title(ttl + header)
    ax.legend(loc="upper left", framealpha=0.92)
    ax.grid(axis="y", alpha=0.3, zorder=0)
    ax.set_axisbelow(True)
    save_atomic(fig, out_dir, fname, written)


def main(argv):
    usage = "usage: plot_compare.py OUT LABEL_A DIR_A LABEL_B DIR_B [LABEL_C DIR_C ...]"
    if len(argv) >= 1 and argv[0] in ("-h", "--help"):
        print(usage)
        print(__doc__)
        return 0
    if len(argv) < 5 or (len(argv) - 1) % 2 != 0:
        print(usage, file=sys.stderr)
        print("error: need OUT followed by at least two LABEL DIR pairs", file=sys.stderr)
        return 2
    out_dir = argv[0]
    pairs = [(argv[i], argv[i + 1]) for i in range(1, len(argv), 2)]
    labels = [p[0] for p in pairs]
    if len(set(labels)) != len(labels):
        print("error: design labels must be distinct: " + ", ".join(labels), file=sys.stderr)
        return 2
    try:
        designs = [load_design(lab, d) for lab, d in pairs]
    except UsageError as e:
        print("error: " + str(e), file=sys.stderr)
        return 2
    try:
        os.makedirs(out_dir, exist_ok=True)
    except OSError as e:
        print("error: cannot create {}: {}".format(out_dir, e), file=sys.stderr)
        return 2

    meta0 = designs[0]["meta"]
    scenes = {str(d["meta"].get("scene")) for d in designs if d["meta"].get("scene")}
    parts = []
    if len(scenes) == 1:
        parts.append(scenes.pop())
    wins = {window_text(d["meta"]) for d in designs}
    if len(wins) == 1 and window_text(meta0):
        parts.append(window_text(meta0))
    header = ("\n" + ", ".join(parts)) if parts else ""

    written = []
    for key in QUANTITIES:
        plot_quantity(key, designs, out_dir, written, header)
    plot_capture(designs, out_dir, written, header)
    print("wrote {} file(s):".format(len(written)))
    for w in written:
        print("  " + w)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

#!/usr/bin/python3
"""Plots of a rasp-dem sensitivity sweep (sandbox sweep).

usage: tools/plot_sensitivity.py OUT

Reads OUT/sensitivity.json and writes into OUT:

  sensitivity_heatmap.png
      the parameters x metrics matrix of the sweep's index (index.mean: the
      normalised OAT relative range, the normalised Morris mu*, or the Sobol
      total index), annotated with the values (and +- the std over repeats
      when there are several repeats), in the style of the study's Table 2;
  sensitivity_morris.png   (method morris only)
      mu* against sigma for every metric, one panel per metric, a point per
      parameter: far right = influential, high = non-linear or interacting
      (Morris 1991; Campolongo et al. 2007).

Exit status: 0 on success, 2 on bad arguments or an unreadable
sensitivity.json. Uses only matplotlib (Agg), numpy and the standard library.
"""

import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_common import FIGSIZE, num, plt, save_atomic  # noqa: E402


def matrix(rows):
    return [[num(v) for v in row] for row in rows]


def heatmap(rep, out, written):
    params = [p["name"] for p in rep["parameters"]]
    metrics = [m["name"] for m in rep["metrics"]]
    mean = matrix(rep["index"]["mean"])
    std = matrix(rep["index"].get("std_over_repeats", []) or [[None] * len(metrics) for _ in params])
    data = [[(v if v is not None else math.nan) for v in row] for row in mean]
    fig, ax = plt.subplots(figsize=(max(5.5, 1.9 * len(metrics) + 3.0), max(3.0, 0.55 * len(params) + 1.8)))
    finite = [v for row in data for v in row if math.isfinite(v)]
    vmax = max(finite) if finite else 1.0
    im = ax.imshow(data, cmap="viridis", vmin=0.0, vmax=vmax if vmax > 0 else 1.0, aspect="auto")
    ax.set_xticks(range(len(metrics)))
    ax.set_xticklabels(metrics, rotation=20, ha="right")
    ax.set_yticks(range(len(params)))
    ax.set_yticklabels(params)
    for i in range(len(params)):
        for j in range(len(metrics)):
            v = mean[i][j]
            if v is None:
                txt = "n/a"
            else:
                txt = "{:.2f}".format(v)
                s = std[i][j] if i < len(std) and j < len(std[i]) else None
                if rep.get("repeats", 1) > 1 and s is not None:
                    txt += "\n±{:.2f}".format(s)
            light = v is not None and vmax > 0 and v / vmax < 0.6
            ax.text(j, i, txt, ha="center", va="center", fontsize=9, color="white" if light else "black")
    fig.colorbar(im, ax=ax, label=rep["index"]["name"])
    ax.set_title("Sensitivity ({}), {} repeat(s)".format(rep["method"], rep.get("repeats", 1)))
    fig.tight_layout()
    save_atomic(fig, out, "sensitivity_heatmap.png", written)


def morris_plot(rep, out, written):
    o = rep["morris"]
    params = [p["name"] for p in rep["parameters"]]
    metrics = [m["name"] for m in rep["metrics"]]
    mu_star, sigma = matrix(o["mu_star_mean"]), matrix(o["sigma_mean"])
    n = len(metrics)
    fig, axes = plt.subplots(1, n, figsize=(max(FIGSIZE[0], 4.2 * n), 4.4), squeeze=False)
    for j, name in enumerate(metrics):
        ax = axes[0][j]
        xs, ys = [], []
        for i, p in enumerate(params):
            x, y = mu_star[i][j], sigma[i][j]
            if x is None or y is None:
                continue
            xs.append(x)
            ys.append(y)
            ax.scatter([x], [y], s=30)
            ax.annotate(p, (x, y), textcoords="offset points", xytext=(4, 3), fontsize=8.5)
        top = max(xs + ys) if xs else 1.0
        ax.plot([0, top], [0, top], color="0.6", lw=0.8, ls="--", label="σ = μ*")
        ax.set_xlim(left=0)
        ax.set_ylim(bottom=0)
        ax.set_xlabel("μ* [{} per full range]".format(name))
        ax.set_ylabel("σ")
        ax.set_title(name)
        ax.legend(loc="upper left")
    fig.suptitle("Morris elementary effects, {} trajectories".format(o.get("trajectories", "?")))
    fig.tight_layout()
    save_atomic(fig, out, "sensitivity_morris.png", written)


def main(argv):
    if len(argv) != 2:
        sys.stderr.write(__doc__)
        return 2
    out = argv[1]
    try:
        with open(os.path.join(out, "sensitivity.json")) as f:
            rep = json.load(f)
    except (OSError, ValueError) as e:
        sys.stderr.write("plot_sensitivity.py: cannot read {}: {}\n".format(os.path.join(out, "sensitivity.json"), e))
        return 2
    written = []
    heatmap(rep, out, written)
    if rep.get("method") == "morris" and "morris" in rep:
        morris_plot(rep, out, written)
    for w in written:
        print("wrote " + w)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

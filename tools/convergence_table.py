#!/usr/bin/env python3
"""Summary table of a convergence study (bench/convergence.sh): for each quantity of compare.json's
"beds" block, the baseline's mean and bed-to-bed standard deviation and, per variant, the change with its
Student-t interval over the paired beds; bold where the interval excludes zero (the choice moves the
metric beyond its uncertainty). Usage: convergence_table.py OUT/compare.json > convergence.md"""
import json
import sys


def fmt(v, prec=3):
    if v is None:
        return "n/a"
    return f"{v:.{prec}g}"


def main(path):
    r = json.load(open(path))
    beds = r["beds"]
    qs = beds["quantities"]
    first = next(iter(qs.values()))
    labels = [d["label"] for d in first["designs"]]
    print(f"# Convergence study: {labels[0]} against {len(labels) - 1} variants on {beds['count']} beds\n")
    print(f"Source: `{path}`. Cells: change (variant − baseline, mean over the paired beds) and its 95 % "
          f"interval ({beds['interval']}); **bold**: the interval excludes 0. *bed/run*: the baseline's "
          f"standard deviation between beds over one run's bootstrap standard error.\n")
    print("| quantity | baseline (mean ± sd over beds) | bed/run | " + " | ".join(labels[1:]) + " |")
    print("|---|---|---|" + "---|" * (len(labels) - 1))
    moved = {l: [] for l in labels[1:]}
    for key, q in qs.items():
        sc = q.get("scale", 1.0)
        b = q["designs"][0]
        cells = []
        for k, d in enumerate(q["deltas"]):
            if "delta" not in d:
                cells.append("n/a")
                continue
            txt = f"{fmt(sc * d['delta'])} [{fmt(sc * d['delta_ci'][0])}, {fmt(sc * d['delta_ci'][1])}]"
            if d["resolved"]:
                txt = f"**{txt}**"
                moved[labels[k + 1]].append(q["title"])
            cells.append(txt)
        ratio = q.get("bed_sd_over_run_se")
        print(f"| {q['title']} | {fmt(sc * b['mean'])} ± {fmt(sc * b['sd_between_beds'], 2)} | "
              f"{fmt(ratio, 2) if ratio is not None else '—'} | " + " | ".join(cells) + " |")
    print("\nChoices that move a quantity beyond its interval:\n")
    for l, titles in moved.items():
        print(f"- **{l}**: " + (", ".join(titles) if titles else "none"))


if __name__ == "__main__":
    main(sys.argv[1])

#!/usr/bin/env python3
"""Plots of `sandbox diagnose` (docs/diagnose.md) from OUT/diagnosis.json and OUT/diagnosis_plot_data.json.

diagnosis_tracks.png      measured z(t) of every drop with the baseline and the extended model
diagnosis_residuals.png   data − model vs time, baseline and extended (held-out drops marked)
diagnosis_restitution.png apparent restitution per bounce vs impact speed (from parabolas fitted to the
                          measured flights) with the e(v) laws of the baseline and the restitution candidates
Kind incline (docs/diagnose.md, Kind incline):
diagnosis_incline.png     angles: measured angle vs body mass with the baseline and the extended model
                          (a cohesion shows as an angle that falls with the mass); slide: s(t) of every
                          trial (on the baseline's clock offset) with both models
diagnosis_residuals.png   data − model vs 1/(m g) for angles (cohesion adds μ F_c/(m g cos θ) to tan θ),
                          vs time for the slide (kinetic friction: a residual growing as t² after onset)
Kind flow_tracks:
diagnosis_tracks.png        measured flight paths (the two first measured axes) with both models
diagnosis_residuals.png     data − model vs time since the track's first sample, baseline and extended
diagnosis_deceleration.png  deceleration along the velocity after removing gravity, per track (a quadratic
                            fit per coordinate, at the track's middle) vs speed², with the drag of both models
Usage: plot_diagnose.py OUT
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_common import FIGSIZE, note, save_atomic  # noqa: E402


def flights(t, z, r):
    """Split a drop at its bounces (local minima near the plate) into flight segments."""
    idx = [i for i in range(1, len(z) - 1) if z[i] <= z[i - 1] and z[i] < z[i + 1] and z[i] < r + 2e-3]
    cuts = [0] + idx + [len(z)]
    return [(cuts[k], cuts[k + 1]) for k in range(len(cuts) - 1)]


def apparent_restitution(t, z, r, g):
    """(impact speed, e) per bounce: parabolas fitted to the flights on each side of a bounce."""
    out = []
    segs = flights(t, z, r)
    fits = []
    for a, b in segs:
        if b - a < 6:
            fits.append(None)
            continue
        fits.append(np.polyfit(t[a:b], z[a:b], 2))
    for k in range(len(segs) - 1):
        p, q = fits[k], fits[k + 1]
        if p is None or q is None:
            continue
        # impact where the falling parabola reaches z = r
        roots = np.roots([p[0], p[1], p[2] - r])
        roots = [x.real for x in roots if abs(x.imag) < 1e-12 and t[segs[k][0]] <= x.real <= t[segs[k + 1][0]] + 1e-3]
        if not roots:
            continue
        tb = max(roots)
        vin = -(2 * p[0] * tb + p[1])
        vout = 2 * q[0] * tb + q[1]
        if vin > 0:
            out.append((vin, vout / vin))
    return out


def plot_oblique(d, pd, out_dir, written, verdict, ext):
    """oblique_impact: each measured quantity against incidence, data vs baseline vs extended model."""
    cols = pd["columns"]
    fig, axs = plt.subplots(len(cols), 1, figsize=(FIGSIZE[0], FIGSIZE[1] * 0.8 * len(cols)), sharex=True,
                            squeeze=False)
    for ax, c in zip(axs[:, 0], cols):
        rows = [t for t in pd["trials"] if c in t["data"]]
        th = [t["incidence_deg"] for t in rows]
        ax.plot(th, [t["data"][c] for t in rows], "o", ms=4, color="C0", label="data")
        ax.plot(th, [t["baseline"][c] for t in rows], "s", ms=3, mfc="none", color="k", label="baseline")
        if ext != "baseline":
            ax.plot(th, [t["extended"][c] for t in rows], "x", ms=4, color="r", label=ext + " (fitted)")
        ax.set_ylabel(c)
        ax.legend(fontsize=7)
    axs[-1, 0].set_xlabel("incidence from the plate normal [deg]")
    axs[0, 0].set_title("oblique impacts: data vs models (verdict: %s)" % verdict)
    save_atomic(fig, out_dir, "diagnosis_oblique.png", written)


def plot_incline(d, pd, out_dir, written, verdict, ext):
    trials = pd["trials"]
    if not pd["slide"]:
        m = np.array([tr["mass_kg"] for tr in trials])
        a = np.array([tr["angle_deg"] for tr in trials])
        b = np.array([tr["baseline"][0] for tr in trials])
        e = np.array([tr["extended"][0] for tr in trials])
        held = np.array([tr["heldout"] for tr in trials])
        fig, ax = plt.subplots(figsize=FIGSIZE)
        ax.plot(1e6 * m[~held], a[~held], "o", label="data (fitted)")
        ax.plot(1e6 * m[held], a[held], "x", label="data (held out)")
        order = np.argsort(m)
        ax.plot(1e6 * m[order], b[order], "k-", label="baseline")
        if ext != "baseline":
            ax.plot(1e6 * m[order], e[order], "r--", label=ext + " (fitted)")
        ax.set_xlabel("body mass [mg]")
        ax.set_ylabel("incipient-motion angle [deg]")
        ax.set_title("incline angles: data vs baseline vs extended (verdict: %s)" % verdict)
        ax.legend()
        save_atomic(fig, out_dir, "diagnosis_incline.png", written)
        fig, axs = plt.subplots(2, 1, figsize=(FIGSIZE[0], FIGSIZE[1] * 1.3), sharex=True)
        x = 1.0 / (m * pd["gravity"])
        axs[0].plot(x, a - b, "o")
        axs[1].plot(x, a - e, "o")
        s = d["noise_deg"]
        for ax_ in axs:
            ax_.axhspan(-s, s, color="0.85", zorder=0)
            ax_.set_ylabel("residual [deg]")
        axs[0].set_title("data − baseline (grey: ±1σ); cohesion: residual ∝ 1/(m g)")
        axs[1].set_title("data − %s" % ext)
        axs[1].set_xlabel("1 / (m g) [1/N]")
        save_atomic(fig, out_dir, "diagnosis_residuals.png", written)
        return
    fig, ax = plt.subplots(figsize=FIGSIZE)
    for k, tr in enumerate(trials):
        t = np.array(tr["t"]) - tr["time_offset_baseline"]
        c = "C%d" % (k % 10)
        ax.plot(t, 1e3 * np.array(tr["s"]), ".", ms=2, color=c, label="data" if k == 0 else None)
        ax.plot(t, 1e3 * np.array(tr["baseline"]), "k-", lw=0.8, label="baseline" if k == 0 else None)
        if ext != "baseline":
            te = np.array(tr["t"]) - tr["time_offset_extended"]
            ax.plot(te, 1e3 * np.array(tr["extended"]), "r--", lw=0.8, label=ext + " (fitted)" if k == 0 else None)
    ax.set_xlabel("time since the tilt started (model clock) [s]")
    ax.set_ylabel("slide s [mm]")
    ax.set_title("incline slides: data vs baseline vs extended (verdict: %s)" % verdict)
    ax.legend()
    save_atomic(fig, out_dir, "diagnosis_incline.png", written)
    fig, axs = plt.subplots(2, 1, figsize=(FIGSIZE[0], FIGSIZE[1] * 1.3), sharex=True)
    for tr in trials:
        t = np.array(tr["t"]) - tr["time_offset_baseline"]
        s_ = np.array(tr["s"])
        style = "x" if tr["heldout"] else "."
        axs[0].plot(t, 1e6 * (s_ - np.array(tr["baseline"])), style, ms=2)
        axs[1].plot(t, 1e6 * (s_ - np.array(tr["extended"])), style, ms=2)
    s = 1e6 * d["noise_m"]
    for ax_ in axs:
        ax_.axhspan(-s, s, color="0.85", zorder=0)
        ax_.set_ylabel("residual [µm]")
    axs[0].set_title("data − baseline (grey: ±1σ); kinetic friction: grows as t² after the onset")
    axs[1].set_title("data − %s" % ext)
    axs[1].set_xlabel("time since the tilt started [s]")
    save_atomic(fig, out_dir, "diagnosis_residuals.png", written)

def flow_plots(d, pd, out_dir, written):
    verdict = d["verdict"]
    ext = d["gain"]["model"]
    tracks = pd["tracks"]
    names = pd["axis_names"]
    ia, ib = 0, len(names) - 1  # horizontal and vertical (x, z or in-plane horizontal, up)

    fig, ax = plt.subplots(figsize=FIGSIZE)
    for k, tr in enumerate(tracks):
        q, qb, qe = tr["q"], tr["q_baseline"], tr["q_extended"]
        ax.plot(1e3 * np.array(q[ia]), 1e3 * np.array(q[ib]), ".", ms=2, color="C%d" % (k % 10),
                label="data" if k == 0 else None)
        ax.plot(1e3 * np.array(qb[ia]), 1e3 * np.array(qb[ib]), "-", lw=0.6, color="k",
                label="baseline" if k == 0 else None)
        if ext != "baseline":
            ax.plot(1e3 * np.array(qe[ia]), 1e3 * np.array(qe[ib]), "--", lw=0.6, color="r",
                    label=ext + " (fitted)" if k == 0 else None)
    ax.set_xlabel("%s [mm]" % names[ia])
    ax.set_ylabel("%s [mm]" % names[ib])
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_title("flight tracks: data vs baseline vs extended model (verdict: %s)" % verdict)
    ax.legend()
    save_atomic(fig, out_dir, "diagnosis_tracks.png", written)

    fig, axs = plt.subplots(2, 1, figsize=(FIGSIZE[0], FIGSIZE[1] * 1.3), sharex=True)
    for k, tr in enumerate(tracks):
        t = np.array(tr["t"]) - tr["t"][0]
        style = "x" if tr["heldout"] else "."
        for a in range(len(names)):
            q = np.array(tr["q"][a])
            axs[0].plot(1e3 * t, 1e6 * (q - np.array(tr["q_baseline"][a])), style, ms=2, color="C%d" % a,
                        label=names[a] if k == 0 else None)
            axs[1].plot(1e3 * t, 1e6 * (q - np.array(tr["q_extended"][a])), style, ms=2, color="C%d" % a)
    s = 1e6 * d["noise_m"]
    for a in axs:
        a.axhspan(-s, s, color="0.85", zorder=0)
        a.set_ylabel("residual [µm]")
    axs[0].set_title("data − baseline (grey: ±1σ noise; x: held-out tracks)")
    axs[1].set_title("data − %s" % ext)
    axs[1].set_xlabel("time since the track's first sample [ms]")
    axs[0].legend(fontsize=7)
    save_atomic(fig, out_dir, "diagnosis_residuals.png", written)

    fig, ax = plt.subplots(figsize=FIGSIZE)
    g = np.array(pd["gravity_along_axes"])
    pts = []
    for tr in tracks:
        t = np.array(tr["t"]) - tr["t"][0]
        if len(t) < 10:  # a short track's acceleration is mostly noise
            continue
        tm = 0.5 * t[-1]
        v, acc = [], []
        for a in range(len(names)):
            c = np.polyfit(t - tm, np.array(tr["q"][a]), 2)
            v.append(c[1])
            acc.append(2 * c[0])
        v, acc = np.array(v), np.array(acc)
        sp = np.linalg.norm(v)
        if sp > 0:
            pts.append((sp * sp, -np.dot(acc - g, v) / sp))
    if pts:
        x, y = zip(*pts)
        ax.plot(x, y, "o", ms=3, label="data (quadratic fit per track of ≥ 10 samples)")
    vs = np.array(pd["curve_speeds"])
    ax.plot(vs ** 2, pd["deceleration_baseline"], "-", color="k", label="baseline")
    if ext != "baseline":
        ax.plot(vs ** 2, pd["deceleration_extended"], "--", color="r", label=ext + " (fitted)")
    ax.axhline(0, color="0.6", lw=0.5)
    ax.set_xlabel("speed² [m²/s²]")
    ax.set_ylabel("deceleration along v, gravity removed [m/s²]")
    ax.set_title("deceleration vs speed² (drag: rising, ≈ linear at high Re)")
    ax.legend()
    save_atomic(fig, out_dir, "diagnosis_deceleration.png", written)


def main(out_dir):
    with open(os.path.join(out_dir, "diagnosis.json")) as f:
        d = json.load(f)
    with open(os.path.join(out_dir, "diagnosis_plot_data.json")) as f:
        pd = json.load(f)
    written = []
    verdict = d["verdict"]
    ext = d["gain"]["model"]
    if d["kind"] in ("flow_tracks", "incline", "oblique_impact"):
        if d["kind"] == "flow_tracks":
            flow_plots(d, pd, out_dir, written)
        elif d["kind"] == "oblique_impact":
            plot_oblique(d, pd, out_dir, written, verdict, ext)
        else:
            plot_incline(d, pd, out_dir, written, verdict, ext)
        for w in written:
            note("wrote " + w)
        return
    drops = pd["drops"]

    fig, ax = plt.subplots(figsize=FIGSIZE)
    for k, dr in enumerate(drops):
        t = np.array(dr["t"])
        c = "C%d" % (k % 10)
        ax.plot(t, 1e3 * np.array(dr["z"]), ".", ms=2, color=c, label="data" if k == 0 else None)
        ax.plot(t, 1e3 * np.array(dr["z_baseline"]), "-", lw=0.8, color="k", label="baseline" if k == 0 else None)
        if ext != "baseline":
            ax.plot(t, 1e3 * np.array(dr["z_extended"]), "--", lw=0.8, color="r",
                    label=ext + " (fitted)" if k == 0 else None)
    ax.set_xlabel("time since release [s]")
    ax.set_ylabel("centre height z [mm]")
    ax.set_title("drops: data vs baseline vs extended model (verdict: %s)" % verdict)
    ax.legend()
    save_atomic(fig, out_dir, "diagnosis_tracks.png", written)

    fig, axs = plt.subplots(2, 1, figsize=(FIGSIZE[0], FIGSIZE[1] * 1.3), sharex=True)
    for k, dr in enumerate(drops):
        t = np.array(dr["t"])
        z = np.array(dr["z"])
        style = "x" if dr["heldout"] else "."
        axs[0].plot(t, 1e6 * (z - np.array(dr["z_baseline"])), style, ms=2, label="drop %s%s" % (dr["id"], " (held out)" if dr["heldout"] else ""))
        axs[1].plot(t, 1e6 * (z - np.array(dr["z_extended"])), style, ms=2)
    s = 1e6 * d["noise_m"]
    for a in axs:
        a.axhspan(-s, s, color="0.85", zorder=0)
        a.set_ylabel("residual [µm]")
    axs[0].set_title("data − baseline (grey: ±1σ noise)")
    axs[1].set_title("data − %s" % ext)
    axs[1].set_xlabel("time since release [s]")
    axs[0].legend(fontsize=7, ncol=2)
    save_atomic(fig, out_dir, "diagnosis_residuals.png", written)

    fig, ax = plt.subplots(figsize=FIGSIZE)
    r, g = pd["radius"], pd["gravity"]
    pts = []
    for dr in drops:
        pts += apparent_restitution(np.array(dr["t"]), np.array(dr["z"]), r, g)
    if pts:
        v, e = zip(*pts)
        ax.plot(v, e, "o", label="data (parabolas per flight)")
    vs = np.array(pd["law_speeds"])
    for law in pd["laws"]:
        ax.plot(vs, law["e"], "-", label=law["cause"])
    ax.set_xlabel("impact speed [m/s]")
    ax.set_ylabel("restitution e [-]")
    ax.set_title("restitution vs impact speed")
    ax.legend()
    save_atomic(fig, out_dir, "diagnosis_restitution.png", written)
    for w in written:
        note("wrote " + w)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_diagnose.py OUT")
    main(sys.argv[1])

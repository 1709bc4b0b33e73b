#!/usr/bin/python3
"""Beds and states for the side-by-side benchmark against LIGGGHTS (issue 7).

Both codes must start from the identical settled bed, so this tool converts our particle CSV
(particles_final.csv: id,x,y,z,vx,vy,vz,wx,wy,wz,radius, SI units) to a LIGGGHTS data file
(atom_style granular, with a Velocities section), derives the scaling beds, carves the cutter
pockets of scene (b), and measures a final state of either code with one and the same analysis.

Subcommands (all outputs are written to a temporary name and renamed):
  data   CSV DATA --box xlo xhi ylo yhi zlo zhi [--density 6000]   our CSV -> LIGGGHTS data file
  tile   CSV OUT --nx 2 --ny 2 --lx LX --ly LY                     copies side by side (160k bed)
  carve  CSV OUT --stl S1 [--stl S2 ...]                            drop particles that overlap a mesh
  place-stl IN_MM.stl OUT_M.stl --angle-deg A --position x y z      bake orientation + position (ASCII, m)
  analyze STATE [--density 6000]                                   JSON: KE, mean z, top height, contacts
STATE is our CSV or a LIGGGHTS `write_dump ... custom id x y z vx vy vz omegax omegay omegaz radius`.
Pure python3 + numpy (Debian python3-numpy).
"""
import argparse
import json
import math
import os
import struct
import sys

import numpy as np

CSV_HEADER = "id,x,y,z,vx,vy,vz,wx,wy,wz,radius"


def write_atomic(path, text):
    tmp = path + ".tmp%d" % os.getpid()
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def read_csv(path):
    with open(path) as f:
        head = f.readline().strip()
        if head != CSV_HEADER:
            sys.exit("%s:1: expected the header '%s', found '%s'" % (path, CSV_HEADER, head))
        a = np.loadtxt(f, delimiter=",", ndmin=2)
    if a.shape[1] != 11:
        sys.exit("%s: expected 11 columns, found %d" % (path, a.shape[1]))
    return a  # columns: id x y z vx vy vz wx wy wz radius


def csv_text(a):
    lines = [CSV_HEADER]
    for i, r in enumerate(a):
        lines.append("%d," % i + ",".join("%.17g" % v for v in r[1:]))
    return "\n".join(lines) + "\n"


def read_dump(path):
    """The last snapshot of a LIGGGHTS custom dump, as the CSV's columns (sorted by id)."""
    with open(path) as f:
        lines = f.read().splitlines()
    starts = [i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")]
    if not starts:
        sys.exit("%s: no 'ITEM: ATOMS' block (not a LIGGGHTS custom dump?)" % path)
    s = starts[-1]
    cols = lines[s].split()[2:]
    n = int(lines[s - 7]) if lines[s - 8].startswith("ITEM: NUMBER OF ATOMS") else None
    rows = lines[s + 1:] if n is None else lines[s + 1:s + 1 + n]
    d = np.array([[float(v) for v in l.split()] for l in rows if l.strip()])
    want = ["id", "x", "y", "z", "vx", "vy", "vz", "omegax", "omegay", "omegaz", "radius"]
    missing = [c for c in want if c not in cols]
    if missing:
        sys.exit("%s: dump lacks the columns %s" % (path, " ".join(missing)))
    a = d[:, [cols.index(c) for c in want]]
    return a[np.argsort(a[:, 0])]


def read_state(path):
    with open(path) as f:
        first = f.readline()
    return read_dump(path) if first.startswith("ITEM:") else read_csv(path)


def data_text(a, box, density):
    """LIGGGHTS data file: atom_style granular (id type diameter density x y z), then Velocities
    (id vx vy vz wx wy wz). Ids start at 1 (LIGGGHTS forbids 0); atom type 1 = particles, 2 = walls."""
    out = ["LIGGGHTS data file from a rasp-dem particle CSV (bench/liggghts/beds.py)", "",
           "%d atoms" % len(a), "2 atom types", "",
           "%.17g %.17g xlo xhi" % (box[0], box[1]), "%.17g %.17g ylo yhi" % (box[2], box[3]),
           "%.17g %.17g zlo zhi" % (box[4], box[5]), "", "Atoms", ""]
    for i, r in enumerate(a):
        out.append("%d 1 %.17g %.17g %.17g %.17g %.17g" % (i + 1, 2 * r[10], density, r[1], r[2], r[3]))
    out += ["", "Velocities", ""]
    for i, r in enumerate(a):
        out.append("%d %.17g %.17g %.17g %.17g %.17g %.17g" % (i + 1, r[4], r[5], r[6], r[7], r[8], r[9]))
    return "\n".join(out) + "\n"


def read_data(path):
    """Inverse of data_text (for the round-trip test): the CSV's columns."""
    with open(path) as f:
        lines = [l.strip() for l in f]
    n = int(next(l for l in lines if l.endswith(" atoms")).split()[0])
    ia, iv = lines.index("Atoms"), lines.index("Velocities")
    atoms = np.array([[float(v) for v in l.split()] for l in lines[ia + 2:ia + 2 + n]])
    vel = np.array([[float(v) for v in l.split()] for l in lines[iv + 2:iv + 2 + n]])
    a = np.zeros((n, 11))
    a[:, 0] = atoms[:, 0] - 1
    a[:, 1:4] = atoms[:, 4:7]
    a[:, 4:10] = vel[:, 1:7]
    a[:, 10] = atoms[:, 2] / 2
    return a


# --- STL -------------------------------------------------------------------------------------------
def read_stl(path):
    """Triangles (n, 3, 3) of a binary or ASCII STL."""
    with open(path, "rb") as f:
        b = f.read()
    if len(b) >= 84:
        n = struct.unpack("<I", b[80:84])[0]
        if len(b) == 84 + 50 * n:
            t = np.frombuffer(b[84:], dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]))
            return t["v"].astype(np.float64)
    v = [list(map(float, l.split()[1:4])) for l in b.decode().splitlines() if l.strip().startswith("vertex")]
    return np.array(v).reshape(-1, 3, 3)


def write_ascii_stl(path, tri, name):
    out = ["solid " + name]
    for t in tri:
        nrm = np.cross(t[1] - t[0], t[2] - t[0])
        l = np.linalg.norm(nrm)
        nrm = nrm / l if l > 0 else nrm
        out.append("  facet normal %.9e %.9e %.9e" % tuple(nrm))
        out.append("    outer loop")
        for p in t:
            out.append("      vertex %.12e %.12e %.12e" % tuple(p))
        out.append("    endloop")
        out.append("  endfacet")
    out.append("endsolid " + name)
    write_atomic(path, "\n".join(out) + "\n")


def rot_x(deg):
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def point_triangle_distance(p, tri):
    """Distances from the points p (m, 3) to each triangle of tri (n, 3, 3): (m, n). Ericson's
    closest-point regions, vectorised."""
    a, b, c = tri[None, :, 0], tri[None, :, 1], tri[None, :, 2]
    p = p[:, None, :]
    ab, ac, ap = b - a, c - a, p - a
    d1, d2 = (ab * ap).sum(-1), (ac * ap).sum(-1)
    bp = p - b
    d3, d4 = (ab * bp).sum(-1), (ac * bp).sum(-1)
    cp = p - c
    d5, d6 = (ab * cp).sum(-1), (ac * cp).sum(-1)
    va, vb, vc = d3 * d6 - d5 * d4, d5 * d2 - d1 * d6, d1 * d4 - d3 * d2
    with np.errstate(divide="ignore", invalid="ignore"):
        denom = va + vb + vc
        v = np.where(denom != 0, vb / denom, 0)
        w = np.where(denom != 0, vc / denom, 0)
        q = a + ab * v[..., None] + ac * w[..., None]  # interior
        # edges
        t_ab = np.clip(d1 / np.where(d1 - d3 != 0, d1 - d3, 1), 0, 1)
        t_ac = np.clip(d2 / np.where(d2 - d6 != 0, d2 - d6, 1), 0, 1)
        t_bc = np.clip((d4 - d3) / np.where((d4 - d3) + (d5 - d6) != 0, (d4 - d3) + (d5 - d6), 1), 0, 1)
    q_ab, q_ac, q_bc = a + ab * t_ab[..., None], a + ac * t_ac[..., None], b + (c - b) * t_bc[..., None]
    m_ab = (vc <= 0) & (d1 >= 0) & (d3 <= 0)
    m_ac = (vb <= 0) & (d2 >= 0) & (d6 <= 0)
    m_bc = (va <= 0) & ((d4 - d3) >= 0) & ((d5 - d6) >= 0)
    q = np.where(m_bc[..., None], q_bc, q)
    q = np.where(m_ac[..., None], q_ac, q)
    q = np.where(m_ab[..., None], q_ab, q)
    q = np.where(((d1 <= 0) & (d2 <= 0))[..., None], a, q)
    q = np.where(((d3 >= 0) & (d4 <= d3))[..., None], b, q)
    q = np.where(((d6 >= 0) & (d5 <= d6))[..., None], c, q)
    return np.linalg.norm(p - q, axis=-1)


def inside_mesh(p, tri, direction=(0.5773, 0.5774, 0.5775)):
    """Ray-parity inside test of a closed mesh (Moller-Trumbore), one ray per point."""
    d = np.array(direction) / np.linalg.norm(direction)
    e1, e2 = tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]
    h = np.cross(d, e2)
    det = (e1 * h).sum(-1)
    ok = np.abs(det) > 1e-18
    inv = np.where(ok, 1 / np.where(ok, det, 1), 0)
    res = np.zeros(len(p), dtype=bool)
    for i, pt in enumerate(p):
        s = pt - tri[:, 0]
        u = (s * h).sum(-1) * inv
        q = np.cross(s, e1)
        v = (q @ d) * inv
        t = (e2 * q).sum(-1) * inv
        hits = ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 0)
        res[i] = hits.sum() % 2 == 1
    return res


# --- analysis --------------------------------------------------------------------------------------
def contacts_per_particle(x, r):
    """Mean number of touching neighbours (centre distance < r_i + r_j) per particle, by a cell grid."""
    n = len(x)
    if n < 2:
        return 0.0
    h = 2 * r.max()
    lo = x.min(0)
    cell = np.floor((x - lo) / h).astype(np.int64)
    dims = cell.max(0) + 3
    key = ((cell[:, 0] + 1) * dims[1] + cell[:, 1] + 1) * dims[2] + cell[:, 2] + 1
    order = np.argsort(key)
    ks = key[order]
    count = 0
    for dx in (-1, 0, 1):
        for dy in (-1, 0, 1):
            for dz in (-1, 0, 1):
                nk = key + (dx * dims[1] + dy) * dims[2] + dz
                lo_i, hi_i = np.searchsorted(ks, nk, "left"), np.searchsorted(ks, nk, "right")
                m = hi_i - lo_i
                if m.max() == 0:
                    continue
                rep = np.repeat(np.arange(n), m)
                starts = np.repeat(lo_i, m)
                offs = np.arange(m.sum()) - np.repeat(np.cumsum(m) - m, m)
                j = order[starts + offs]
                keep = j > rep
                i2, j2 = rep[keep], j[keep]
                dist = np.linalg.norm(x[i2] - x[j2], axis=1)
                count += int((dist < r[i2] + r[j2]).sum())
    return 2.0 * count / n


def analyze(a, density):
    x, v, w, r = a[:, 1:4], a[:, 4:7], a[:, 7:10], a[:, 10]
    m = density * 4 / 3 * math.pi * r ** 3
    inertia = 0.4 * m * r ** 2
    top = np.sort(x[:, 2] + r)[-max(1, len(a) // 100):]  # the highest 1 % of sphere tops
    return {
        "particles": int(len(a)),
        "kinetic_energy_translational": float(0.5 * (m * (v ** 2).sum(1)).sum()),
        "kinetic_energy_rotational": float(0.5 * (inertia * (w ** 2).sum(1)).sum()),
        "mean_z": float(x[:, 2].mean()),
        "top_height": float(top.mean()),
        "contacts_per_particle": contacts_per_particle(x, r),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("data"); p.add_argument("csv"); p.add_argument("out")
    p.add_argument("--box", type=float, nargs=6, required=True); p.add_argument("--density", type=float, default=6000)
    p = sub.add_parser("tile"); p.add_argument("csv"); p.add_argument("out")
    p.add_argument("--nx", type=int, default=2); p.add_argument("--ny", type=int, default=2)
    p.add_argument("--lx", type=float, required=True); p.add_argument("--ly", type=float, required=True)
    p = sub.add_parser("carve"); p.add_argument("csv"); p.add_argument("out")
    p.add_argument("--stl", action="append", required=True)
    p = sub.add_parser("place-stl"); p.add_argument("stl"); p.add_argument("out")
    p.add_argument("--angle-deg", type=float, required=True); p.add_argument("--position", type=float, nargs=3, required=True)
    p.add_argument("--scale", type=float, default=1e-3)
    p = sub.add_parser("analyze"); p.add_argument("state"); p.add_argument("--density", type=float, default=6000)
    o = ap.parse_args()

    if o.cmd == "data":
        write_atomic(o.out, data_text(read_csv(o.csv), o.box, o.density))
    elif o.cmd == "tile":
        a = read_csv(o.csv)
        # the source bed is centred on x = y = 0 in an lx x ly tray; the copies fill an nx lx x ny ly tray
        parts = []
        for i in range(o.nx):
            for j in range(o.ny):
                b = a.copy()
                b[:, 1] += (i - (o.nx - 1) / 2) * o.lx
                b[:, 2] += (j - (o.ny - 1) / 2) * o.ly
                parts.append(b)
        write_atomic(o.out, csv_text(np.vstack(parts)))
    elif o.cmd == "carve":
        a = read_csv(o.csv)
        keep = np.ones(len(a), dtype=bool)
        for s in o.stl:
            tri = read_stl(s)
            lo, hi = tri.reshape(-1, 3).min(0), tri.reshape(-1, 3).max(0)
            near = np.where(np.all((a[:, 1:4] > lo - a[:, 10:11]) & (a[:, 1:4] < hi + a[:, 10:11]), axis=1))[0]
            for k in range(0, len(near), 64):
                idx = near[k:k + 64]
                d = point_triangle_distance(a[idx, 1:4], tri).min(1)
                touching = d < a[idx, 10]
                keep[idx[touching]] = False
                rest = idx[~touching]
                keep[rest[inside_mesh(a[rest, 1:4], tri)]] = False
        print("carve: %d of %d particles overlap the meshes and are removed" % ((~keep).sum(), len(a)), file=sys.stderr)
        write_atomic(o.out, csv_text(a[keep]))
    elif o.cmd == "place-stl":
        tri = read_stl(o.stl) * o.scale
        tri = tri @ rot_x(o.angle_deg).T + np.array(o.position)
        write_ascii_stl(o.out, tri, os.path.splitext(os.path.basename(o.out))[0])
    elif o.cmd == "analyze":
        print(json.dumps(analyze(read_state(o.state), o.density), indent=2))


if __name__ == "__main__":
    main()

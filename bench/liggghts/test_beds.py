#!/usr/bin/python3
"""Fast, LIGGGHTS-free self-test of bench/liggghts/beds.py and of the LIGGGHTS inputs (issue 7).

- our CSV -> LIGGGHTS data file -> back: every value round-trips exactly (%.17g), ids start at 1;
- a LIGGGHTS custom dump (last snapshot, columns in any order) reads as the CSV's columns;
- tile: 4 copies, shifted by the tray size; carve: spheres touching or inside a closed mesh go;
- place-stl: +90 deg about x takes the cutter's local z to world -y (as `orientation` in our scenes);
- analyze: contacts per particle and kinetic energy of a known configuration;
- bench/liggghts/common.in has the material values of bench/bed40k_run.yaml.
Exit status 0 = all passed. Runs in well under a second.
"""
import math
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import beds  # noqa: E402

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL: " + what)


def cube_stl(path, lo, hi):
    """A closed axis-aligned box as 12 triangles (binary STL)."""
    c = np.array([[lo[0] if i & 1 == 0 else hi[0], lo[1] if i & 2 == 0 else hi[1], lo[2] if i & 4 == 0 else hi[2]] for i in range(8)])
    faces = [(0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1), (2, 3, 7), (2, 7, 6), (0, 2, 6), (0, 6, 4), (1, 5, 7), (1, 7, 3)]
    import struct
    with open(path, "wb") as f:
        f.write(b"\0" * 80 + struct.pack("<I", len(faces)))
        for a, b, cc in faces:
            f.write(struct.pack("<12fH", 0, 0, 0, *c[a], *c[b], *c[cc], 0))


def main():
    tmp = tempfile.mkdtemp(prefix="rasp_beds_test.")
    rng = np.random.default_rng(7)
    a = np.zeros((5, 11))
    a[:, 0] = np.arange(5)
    a[:, 1:10] = rng.normal(size=(5, 9)) * 1e-3
    a[:, 10] = 5e-4 + rng.uniform(0, 1e-5, 5)
    csv = os.path.join(tmp, "a.csv")
    beds.write_atomic(csv, beds.csv_text(a))
    # round trip through the data file
    data = os.path.join(tmp, "a.data")
    subprocess.check_call([sys.executable, os.path.join(HERE, "beds.py"), "data", csv, data, "--box", "-0.01", "0.01", "-0.01", "0.01", "-0.01", "0.02"])
    back = beds.read_data(data)
    check(np.array_equal(back, beds.read_csv(csv)), "CSV -> data -> CSV round trip is exact")
    text = open(data).read()
    check("\n1 1 " in text and "\n0 " not in text.split("Atoms")[1], "atom ids start at 1, type 1")
    check("5 atoms" in text and "2 atom types" in text, "data header: 5 atoms, 2 atom types")
    # a dump with shuffled columns and two snapshots: the last one counts
    cols = ["radius", "id", "z", "y", "x", "omegaz", "omegay", "omegax", "vz", "vy", "vx"]
    idx = {"id": 0, "x": 1, "y": 2, "z": 3, "vx": 4, "vy": 5, "vz": 6, "omegax": 7, "omegay": 8, "omegaz": 9, "radius": 10}
    dump = os.path.join(tmp, "a.dump")
    with open(dump, "w") as f:
        for snap in (a * 0, a):
            f.write("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n5\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n")
            f.write("ITEM: ATOMS " + " ".join(cols) + "\n")
            for r in snap[::-1]:
                f.write(" ".join("%.17g" % (r[idx[c]] + (1 if c == "id" else 0)) for c in cols) + "\n")
    d = beds.read_dump(dump)
    check(np.allclose(d[:, 1:], a[:, 1:], rtol=0, atol=0) and np.array_equal(d[:, 0], a[:, 0] + 1), "dump: last snapshot, sorted by id")
    # tile
    t = os.path.join(tmp, "t.csv")
    subprocess.check_call([sys.executable, os.path.join(HERE, "beds.py"), "tile", csv, t, "--lx", "0.07", "--ly", "0.05"])
    tt = beds.read_csv(t)
    check(len(tt) == 20 and np.allclose(sorted(set(np.round(tt[:, 1] - np.tile(a[:, 1], 4), 9))), [-0.035, 0.035]), "tile: 4 copies shifted by +-lx/2")
    # carve: a 2 mm cube at the origin; one sphere inside, one touching its face, one clear of it
    stl = os.path.join(tmp, "cube.stl")
    cube_stl(stl, (-1e-3, -1e-3, -1e-3), (1e-3, 1e-3, 1e-3))
    c = np.zeros((3, 11))
    c[:, 0] = np.arange(3)
    c[:, 10] = 5e-4
    c[0, 1:4] = (0, 0, 0)            # inside
    c[1, 1:4] = (1.4e-3, 0, 0)       # 0.4 mm from the face: overlaps
    c[2, 1:4] = (1.6e-3, 0.2e-3, 0)  # 0.6 mm from the face: clear
    cc = os.path.join(tmp, "c.csv")
    beds.write_atomic(cc, beds.csv_text(c))
    out = os.path.join(tmp, "carved.csv")
    subprocess.check_call([sys.executable, os.path.join(HERE, "beds.py"), "carve", cc, out, "--stl", stl], stderr=subprocess.DEVNULL)
    k = beds.read_csv(out)
    check(len(k) == 1 and np.allclose(k[0, 1:4], c[2, 1:4]), "carve keeps only the sphere clear of the mesh")
    # place-stl: local z -> world -y for +90 deg about x, then the offset
    p = beds.rot_x(90) @ np.array([0, 0, 1.0])
    check(np.allclose(p, [0, -1, 0]), "rot_x(90) takes z to -y")
    # analyze: a chain of three touching spheres (2 contacts -> 4/3 per particle), one of them moving
    ch = np.zeros((3, 11))
    ch[:, 10] = 5e-4
    ch[:, 1] = [0, 0.999e-3, 1.998e-3]
    ch[1, 4] = 2.0
    s = beds.analyze(ch, 6000)
    m = 6000 * 4 / 3 * math.pi * 5e-4 ** 3
    check(abs(s["contacts_per_particle"] - 4 / 3) < 1e-12, "contacts per particle of a touching chain")
    check(abs(s["kinetic_energy_translational"] - 0.5 * m * 4) < 1e-18, "kinetic energy")
    # the LIGGGHTS material values are those of our bench scene
    y = open(os.path.join(HERE, "..", "bed40k_run.yaml")).read()
    ci = open(os.path.join(HERE, "common.in")).read()
    pp = re.search(r"pair: \[zirconia, zirconia\], restitution: ([\d.e-]+), friction: ([\d.e-]+), rolling_friction: ([\d.e-]+)", y).groups()
    pt = re.search(r"pair: \[zirconia, al6061\], restitution: ([\d.e-]+), friction: ([\d.e-]+), rolling_friction: ([\d.e-]+)", y).groups()
    for name, i in (("coefficientRestitution", 0), ("coefficientFriction", 1), ("coefficientRollingFriction", 2)):
        v = re.search(name + r" peratomtypepair 2 (\S+) (\S+) (\S+) (\S+)", ci).groups()
        check(float(v[0]) == float(pp[i]) and float(v[1]) == float(v[2]) == float(pt[i]), name + " matches bed40k_run.yaml")
    check(float(pp[1]) == 0.3 and float(pt[1]) == 0.154, "mu_pp = 0.3 and mu_pt = 0.154 (issue 7)")
    e = re.search(r"youngsModulus peratomtype (\S+) (\S+)", ci).groups()
    check(float(e[0]) == 5e7 and float(e[1]) == 6.89e10, "Young's moduli 5e7 / 6.89e10 Pa")
    print("beds.py self-test: %s" % ("all passed" if not failures else "%d FAILED" % len(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

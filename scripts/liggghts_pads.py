#!/usr/bin/env python3
"""Gives a LIGGGHTS rig input the pads of beltsim's rig, so that LIGGGHTS writes a pad recording
that `beltsim diagnose` reads: a recording from another DEM code (docs/diagnosis.md).

  make_rig.py OUTDIR 0.01 CYCLES MU_R MU_END 0.19   # one mesh per side
  liggghts_pads.py OUTDIR
  cd OUTDIR && liggghts -in in.rig                 # writes pads.csv
  beltsim diagnose CASE.prm --recording "left bottom=OUTDIR/pads.csv" ...

Each side's single mesh (wL00, wR00) becomes three meshes that move with it: the bottom pad
(5-60 mm up the side), the top pad (65-120 mm), both 55 mm wide and centred along the rig as
beltsim's pads (rig/rig_simulation.cc), and the rest of the side.  From the oscillation on, every
1 ms, pads.csv holds time [s] and each pad's normal force over its area [Pa], instantaneous (not
averaged over the millisecond as beltsim's pads are)."""
import math
import os
import re
import sys

BETA, LENGTH, BASE_HALF, WING, PAD = math.radians(35), 0.065, 0.11, 0.19, 0.055
PADS = {"b": (0.005, 0.060), "t": (0.065, 0.120)}  # bottom and top, along the side [m]
ACROSS = ((LENGTH - PAD) / 2, (LENGTH + PAD) / 2)  # a pad's extent along the rig [m]
NAMES = {("L", "b"): "left bottom", ("L", "t"): "left top", ("R", "b"): "right bottom",
         ("R", "t"): "right top"}


def point(side, s, y):
    sgn = -1 if side == "L" else 1
    return (sgn * (BASE_HALF + s * math.cos(BETA)), y, s * math.sin(BETA))


def write_stl(path, rectangles, side):
    """Rectangles (s0, s1, y0, y1) on a side as two triangles each."""
    with open(path, "w") as h:
        h.write("solid s\n")
        for s0, s1, y0, y1 in rectangles:
            a, b = point(side, s0, y0), point(side, s1, y0)
            c, e = point(side, s1, y1), point(side, s0, y1)
            for tri in ((a, b, c), (a, c, e)):
                h.write(" facet normal 0 0 0\n  outer loop\n")
                for v in tri:
                    h.write("   vertex %.9g %.9g %.9g\n" % v)
                h.write("  endloop\n endfacet\n")
        h.write("endsolid s\n")


def side_meshes(d, side):
    """Writes the side's pads and the rest; returns the mesh names."""
    cuts_s = sorted({0.0, WING} | {x for p in PADS.values() for x in p})
    cuts_y = [0.0, ACROSS[0], ACROSS[1], LENGTH]
    rest = []
    for s0, s1 in zip(cuts_s, cuts_s[1:]):
        for y0, y1 in zip(cuts_y, cuts_y[1:]):
            if (s0, s1) not in PADS.values() or (y0, y1) != ACROSS:
                rest.append((s0, s1, y0, y1))
    names = []
    for key, (s0, s1) in PADS.items():
        name = "p%s%s" % (side, key)
        write_stl(os.path.join(d, name + ".stl"), [(s0, s1) + ACROSS], side)
        names.append(name)
    write_stl(os.path.join(d, "w%s00.stl" % side), rest, side)  # replaces the whole side
    return names


def instrument(d):
    text = open(os.path.join(d, "in.rig")).read()
    if "meshes base wL00 wR00\n" not in text:
        sys.exit("%s/in.rig: expected make_rig.py's input with one mesh per side (strip 0.19)" % d)
    pads = {side: side_meshes(d, side) for side in ("L", "R")}
    out = []
    for line in text.split("\n"):
        m = re.match(r"fix (w[LR]00) all mesh/surface/stress (.*)", line)
        if m:
            out.append(line)
            out += ["fix %s all mesh/surface/stress %s" % (p, m.group(2).replace(m.group(1), p))
                    for p in pads[m.group(1)[1]]]
            continue
        if line.startswith("fix walls all wall/gran"):
            line = line.replace("n_meshes 3", "n_meshes 7").replace(
                "wL00 wR00", "wL00 wR00 " + " ".join(pads["L"] + pads["R"]))
        m = re.match(r"fix mv(w[LR]00) all move/mesh mesh \S+ (.*)", line)
        if m:
            out.append(line)
            out += ["fix mv%s all move/mesh mesh %s %s" % (p, p, m.group(2)) for p in pads[m.group(1)[1]]]
            continue
        if line.startswith("fix rec all print"):
            every = line.split()[4]
            columns = []
            for side in ("L", "R"):
                sgn = 1 if side == "L" else -1  # the side's inward normal (sgn sin b, 0, cos b)
                for key in PADS:
                    p = "p%s%s" % (side, key)
                    out.append("variable %s equal -(f_%s[1]*%.9f+f_%s[3]*%.9f)/%.9g" % (
                        p, p, sgn * math.sin(BETA), p, math.cos(BETA), PAD * PAD))
                    columns.append(p)
            title = "time [s]," + ",".join(NAMES[(c[1], c[2])] + " [Pa]" for c in columns)
            line = 'fix rec all print %s "${t},%s" file pads.csv screen no title "%s"' % (
                every, ",".join("${%s}" % c for c in columns), title)
        out.append(line)
    open(os.path.join(d, "in.rig"), "w").write("\n".join(out))
    print(d, "pads", " ".join(pads["L"] + pads["R"]))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    instrument(sys.argv[1])

#!/usr/bin/env python3
"""Instruments a LIGGGHTS rig input written by shared/bench/liggghts/make_rig.py for the junction
study (docs/validation.md, "The junction corner").

  liggghts_junction.py OUTDIR [--merge] [--static SECONDS] [--from-dump PATH]

Edits OUTDIR/in.rig in place (run make_rig.py into a scratch directory first):
- the first strip of each side (wL00, wR00) stays at the mean angle: a mesh moves rigidly, so a
  base merged with the first strips cannot oscillate them, and the separate-mesh control must
  keep them still as well for the two runs to differ in the mesh topology only;
- --merge: base, wL00 and wR00 become one mesh (corner.stl) sharing the junction edges;
- after the fill and settling it writes packing.dump (id type x y z radius vx vy vz, SI), the
  input of beltsim's `fill/method = dump`, then holds the sides still for --static seconds
  (default 0.4) before the oscillation;
- --from-dump: instead of the fill and settling, the particles of a packing.dump written by
  an earlier run (d and density as in in.rig), without their contact history, as beltsim's
  `fill/method = dump` starts;
- every 1 ms from then on it dumps each particle-mesh contact (mesh, triangle, particle, force)
  to contacts.txt, so that the strips are measured alike in either topology.

  liggghts_junction.py --profile OUTDIR [--static SECONDS] [--f 2.5]

prints JSON: the 5 mm strip pressures of both sides (mean of left and right) in the static hold
at 0.08-0.12 s (static_early) and 0.28-0.32 s (static) after its start, and in the open (phase 0.70-0.80) and closed (0.20-0.30) windows of the
oscillation without its first cycle, as analyse.py."""
import json
import math
import os
import re
import sys

BETA, LENGTH, STRIP, WING = math.radians(35), 0.065, 0.005, 0.19


def args():
    a = sys.argv[1:]
    opts = {"merge": "--merge" in a, "profile": "--profile" in a, "static": 0.4, "f": 2.5,
            "from-dump": None}
    for key in ("static", "f", "from-dump"):
        if "--" + key in a:
            v = a[a.index("--" + key) + 1]
            opts[key] = v if key == "from-dump" else float(v)
    paths = [x for i, x in enumerate(a) if not x.startswith("--") and
             (i == 0 or a[i - 1] not in ("--static", "--f", "--from-dump"))]
    if len(paths) != 1:
        sys.exit(__doc__)
    opts["dir"] = paths[0]
    return opts


def facets(path):
    text = open(path).read()
    return text[text.index("\n") + 1:text.rindex("endsolid")]


def instrument(o):
    d = o["dir"]
    lines = open(os.path.join(d, "in.rig")).read().split("\n")
    dt = float(next(l.split()[1] for l in lines if l.startswith("timestep")))
    corner = ("wL00", "wR00")
    out = []
    runs = 0
    dump = o["from-dump"]
    fill = ("fix pts ", "fix pdd ", "fix ins ", "unfix ins", "delete_atoms ")
    for line in lines:
        if re.match(r"fix mv(wL00|wR00) ", line):
            continue  # the first strips stay at the mean angle in both topologies
        if dump and (line.startswith(fill) or (line.startswith("run ") and runs < 2)):
            runs += line.startswith("run ")
            if runs == 2 and line.startswith("run "):
                out += dump_start(dump, lines) + hold(o, dt)
            continue
        if o["merge"]:
            if re.match(r"fix (wL00|wR00) all mesh", line) or re.match(r"variable (wL00|wR00) ", line):
                continue
            if line.startswith("fix base all mesh/surface/stress"):
                with open(os.path.join(d, "corner.stl"), "w") as h:
                    h.write("solid corner\n" + "".join(facets(os.path.join(d, n + ".stl"))
                                                       for n in ("base",) + corner) + "endsolid corner\n")
                line = "fix base all mesh/surface/stress file corner.stl type 2"
            if line.startswith("fix walls all wall/gran"):
                n = int(re.search(r"n_meshes (\d+)", line).group(1))
                line = re.sub(r"n_meshes \d+", "n_meshes %d" % (n - 2), line)
                line = line.replace(" wL00 ", " ").replace(" wR00 ", " ")
            if line.startswith("fix rec all print"):
                line = line.replace(" ${wL00}", "").replace(" ${wR00}", "")
                line = line.replace(" wL00", "").replace(" wR00", "")
        if line.startswith("fix ew0"):
            # contactPoint is not filled in by Debian's LIGGGHTS 3.8: strips go by mesh and triangle.
            out.append("compute cw all wall/gran/local id force")
        out.append(line)
        if line.startswith("run "):
            runs += 1
            if runs == 2:  # after the fill and its second settling
                out.append("write_dump all custom packing.dump id type x y z radius vx vy vz")
                out += hold(o, dt)
    open(os.path.join(d, "in.rig"), "w").write("\n".join(out))
    print(d, "merged" if o["merge"] else "separate", "static", o["static"], "s")


def hold(o, dt):
    """The contact dump from now on, and the sides held still for o["static"] seconds."""
    return ["dump dc all local %d contacts.txt c_cw[1] c_cw[2] c_cw[3] c_cw[4] c_cw[5] c_cw[6]" % round(1e-3 / dt), "run %d" % round(o["static"] / dt)]


def dump_start(path, lines):
    """Commands that add the particles of `path` in place of the fill."""
    step = open(path).read().split("ITEM: TIMESTEP\n")[-1].split()[0]
    density = re.search(r"density constant (\S+)", "\n".join(lines)).group(1)
    return ["read_dump %s %s x y z vx vy vz radius box no add yes" % (os.path.abspath(path), step),
            "set group all density %s" % density, "reset_timestep 0"]


def strip_of(meshes):
    """(mesh id, triangle) -> (strip, side sign) of a side contact, None on the base.  The mesh
    id is the position in fix wall/gran's list; the merged corner mesh holds the base's two
    triangles, then wL00's, then wR00's (corner.stl)."""
    merged = "wL00" not in meshes

    def lookup(mesh, tri):
        name = meshes[mesh]
        if name == "base":
            return (0, -1 if tri < 4 else 1) if merged and tri >= 2 else None
        return int(name[2:]), -1 if name[1] == "L" else 1
    return lookup


def profile(o):
    d = o["dir"]
    dt = None
    for l in open(os.path.join(d, "in.rig")):
        if l.startswith("timestep"):
            dt = float(l.split()[1])
    nstrip = int(round(WING / STRIP))
    walls = next(l for l in open(os.path.join(d, "in.rig")) if l.startswith("fix walls"))
    lookup = strip_of(walls.split(" meshes ")[1].split())
    frames = {}  # step -> per-strip force summed over both sides
    with open(os.path.join(d, "contacts.txt")) as h:
        step = None
        for line in h:
            if line.startswith("ITEM: TIMESTEP"):
                step = int(next(h))
                frames[step] = [0.0] * nstrip
                continue
            if line.startswith("ITEM") or step is None:
                continue
            v = line.split()
            if len(v) < 6:  # the box bounds
                continue
            hit = lookup(int(float(v[0])), int(float(v[1])))
            if hit is None:
                continue
            k, sgn = hit
            # The force on the particle along the side's nominal inward normal (-sgn sin b, cos b):
            # the compressive force on the strip.
            frames[step][k] += -sgn * math.sin(BETA) * float(v[3]) + math.cos(BETA) * float(v[5])
    steps = sorted(frames)
    t0 = steps[0] * dt
    hold_end = t0 + o["static"]
    area = 2 * STRIP * LENGTH  # both sides

    def mean(sel):
        rows = [frames[s] for s in steps if sel(s * dt)]
        if not rows:  # the run has not got there (yet)
            return None, 0
        return [round(sum(r[k] for r in rows) / len(rows) / area, 1) for k in range(26)], len(rows)

    def phase(t):
        return ((t - hold_end) * o["f"]) % 1.0

    osc = lambda t: t - hold_end >= 1.0 / o["f"] - 1e-9
    # The hold in beltsim's windows of a first cycle at stroke 0 (0.08-0.12 s and 0.28-0.32 s).
    hold = lambda lo, hi: lambda t: lo <= (t - t0) * o["f"] < hi and t < hold_end
    static_early, _ = mean(hold(0.20, 0.30))
    static, ns = mean(hold(0.70, 0.80))
    opened, no = mean(lambda t: osc(t) and 0.70 <= phase(t) < 0.80)
    closed, nc = mean(lambda t: osc(t) and 0.20 <= phase(t) < 0.30)
    print(json.dumps({"strip_m": STRIP, "static_5mm_Pa": static, "static_early_5mm_Pa": static_early, "open_5mm_Pa": opened,
                      "closed_5mm_Pa": closed, "samples": [ns, no, nc]}))


if __name__ == "__main__":
    opts = args()
    profile(opts) if opts["profile"] else instrument(opts)

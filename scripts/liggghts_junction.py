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
- every 1 ms from then on it dumps each particle-mesh contact (mesh, triangle, particle, force,
  contact point) to contacts.txt, so that strips are binned by contact point in either topology.

  liggghts_junction.py --profile OUTDIR [--static SECONDS] [--f 2.5]

prints JSON: the 5 mm strip pressures of both sides (mean of left and right) in the last 0.1 s of
the static hold, and in the open (phase 0.70-0.80) and closed (0.20-0.30) windows of the
oscillation without its first cycle, as analyse.py."""
import json
import math
import os
import re
import sys

BASE_HALF, BETA, LENGTH, STRIP, WING = 0.11, math.radians(35), 0.065, 0.005, 0.19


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
            out.append("compute cw all wall/gran/local id force contactPoint")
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
    return ["dump dc all local %d contacts.txt c_cw[1] c_cw[2] c_cw[3] c_cw[4] c_cw[5] c_cw[6] "
            "c_cw[7] c_cw[8] c_cw[9]" % round(1e-3 / dt), "run %d" % round(o["static"] / dt)]


def dump_start(path, lines):
    """Commands that add the particles of `path` in place of the fill."""
    step = open(path).read().split("ITEM: TIMESTEP\n")[-1].split()[0]
    density = re.search(r"density constant (\S+)", "\n".join(lines)).group(1)
    return ["read_dump %s %s x y z vx vy vz radius box no add yes" % (os.path.abspath(path), step),
            "set group all density %s" % density, "reset_timestep 0"]


def side_strip(px, pz):
    """Strip index and nominal inward normal (x, z) of a side contact point, None on the base."""
    if pz < 1e-5 or abs(px) < BASE_HALF:
        return None
    s = math.hypot(abs(px) - BASE_HALF, pz)
    sgn = -1 if px < 0 else 1
    return int(s / STRIP), (-sgn * math.sin(BETA), math.cos(BETA))


def profile(o):
    d = o["dir"]
    dt = None
    for l in open(os.path.join(d, "in.rig")):
        if l.startswith("timestep"):
            dt = float(l.split()[1])
    nstrip = int(round(WING / STRIP))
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
            if len(v) != 9:
                continue
            hit = side_strip(float(v[6]), float(v[8]))
            if hit is None or hit[0] >= nstrip:
                continue
            k, n = hit
            # the force on the particle; the wall takes its reaction, pressed outwards
            frames[step][k] += float(v[3]) * n[0] + float(v[5]) * n[1]
    steps = sorted(frames)
    t0 = steps[0] * dt
    hold_end = t0 + o["static"]
    area = 2 * STRIP * LENGTH  # both sides

    def mean(sel):
        rows = [frames[s] for s in steps if sel(s * dt)]
        return [round(sum(r[k] for r in rows) / len(rows) / area, 1) for k in range(26)], len(rows)

    def phase(t):
        return ((t - hold_end) * o["f"]) % 1.0

    osc = lambda t: t - hold_end >= 1.0 / o["f"] - 1e-9
    static, ns = mean(lambda t: hold_end - 0.1 - 1e-9 <= t < hold_end - 1e-9)
    opened, no = mean(lambda t: osc(t) and 0.70 <= phase(t) < 0.80)
    closed, nc = mean(lambda t: osc(t) and 0.20 <= phase(t) < 0.30)
    print(json.dumps({"strip_m": STRIP, "static_5mm_Pa": static, "open_5mm_Pa": opened,
                      "closed_5mm_Pa": closed, "samples": [ns, no, nc]}))


if __name__ == "__main__":
    opts = args()
    profile(opts) if opts["profile"] else instrument(opts)

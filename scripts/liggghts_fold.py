#!/usr/bin/env python3
"""The case of tests/dem/system/wall_contacts_test.cc (a frictionless 10 mm sphere pressed into the
rig's 145° fold by the body force -(a n_b + b n_s)) as a LIGGGHTS 3.8 input, to see which code
deviates from the statics (base carries m a, side m b).

  liggghts_fold.py OUTDIR [--merge] [a_over_g=2] [b_over_g=1]
  cd OUTDIR && liggghts -in in.fold      # prints "fold: base N side N expected N N"

Base y < 0 (normal +z) and side y > 0 at 35° meet along the x axis, each two squares along x split
diagonally (the sphere at x = 0 sits on their shared edges); --merge makes them one mesh."""
import math
import os
import sys

a = sys.argv[1:]
merge = "--merge" in a
a = [x for x in a if x != "--merge"]
out = a[0]
ka = float(a[1]) if len(a) > 1 else 2.0
kb = float(a[2]) if len(a) > 2 else 1.0
os.makedirs(out, exist_ok=True)
g0, r, rho, beta = 9.81, 5e-3, 2590.0, math.radians(35)
nb = (0.0, 0.0, 1.0)
ns = (0.0, -math.sin(beta), math.cos(beta))
up = (0.0, math.cos(beta), math.sin(beta))
load = [-(ka * nb[k] + kb * ns[k]) * g0 for k in range(3)]
gmag = math.sqrt(sum(x * x for x in load))
m = rho * 4.0 / 3.0 * math.pi * r ** 3


def face(away, flip):
    rows = [[(x + s * away[0], s * away[1], s * away[2]) for x in (-0.02, 0.0, 0.02)]
            for s in (0.0, 0.04)]
    tris = []
    for i in range(2):
        p, q, pp, qq = rows[0][i], rows[0][i + 1], rows[1][i], rows[1][i + 1]
        tris += [(p, qq, q), (p, pp, qq)] if flip else [(p, q, qq), (p, qq, pp)]
    return tris


def stl(name, tris):
    with open(os.path.join(out, name), "w") as h:
        h.write("solid s\n")
        for t in tris:
            h.write(" facet normal 0 0 0\n  outer loop\n")
            for v in t:
                h.write("   vertex %.12g %.12g %.12g\n" % v)
            h.write("  endloop\n endfacet\n")
        h.write("endsolid s\n")


base, side = face((0.0, -1.0, 0.0), True), face(up, False)
if merge:
    stl("fold.stl", base + side)
    meshes = "fix fold all mesh/surface/stress file fold.stl type 1\n"
    names = "fold"
else:
    stl("base.stl", base)
    stl("side.stl", side)
    meshes = ("fix base all mesh/surface/stress file base.stl type 1\n"
              "fix side all mesh/surface/stress file side.stl type 1\n")
    names = "base side"
c = r / (1.0 + math.cos(beta))
x0 = [c * (nb[k] + ns[k]) for k in range(3)]
n_meshes = len(names.split())
text = f"""# {__doc__.splitlines()[0]}
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
region reg block -0.03 0.03 -0.05 0.05 -0.01 0.05 units box
create_box 1 reg
neighbor 0.001 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 5.e7
fix m2 all property/global poissonsRatio peratomtype 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.1
fix m4 all property/global coefficientFriction peratomtypepair 1 0.0
pair_style gran model hertz tangential history
pair_coeff * *
timestep 1e-6
fix gravi all gravity {gmag:.12g} vector {load[0] / gmag:.12g} {load[1] / gmag:.12g} {load[2] / gmag:.12g}
{meshes}fix walls all wall/gran model hertz tangential history mesh n_meshes {n_meshes} meshes {names}
compute cw all wall/gran/local id force
create_atoms 1 single {x0[0]:.12g} {x0[1]:.12g} {x0[2]:.12g} units box
set atom 1 diameter {2 * r} density {rho}
fix integr all nve/sphere
run 100000
dump dc all local 1 contacts_fold.txt c_cw[1] c_cw[2] c_cw[3] c_cw[4] c_cw[5] c_cw[6]
run 0
"""
open(os.path.join(out, "in.fold"), "w").write(text)
# The contacts' forces on the particle, by face (triangles 0-3 of the base, 4-7 of the merged
# side; the separate side is mesh 1), along each face normal.
post = f"""import sys
nb, ns = {nb}, {ns}
base = side = 0.0
rows = [l.split() for l in open("contacts_fold.txt") if not l.startswith("ITEM")]
for v in (v for v in rows if len(v) == 6):
    mesh, tri, f = int(float(v[0])), int(float(v[1])), [float(x) for x in v[3:6]]
    on_side = mesh == 1 or tri >= 4
    n = ns if on_side else nb
    fn = sum(f[k] * n[k] for k in range(3))
    if on_side: side += fn
    else: base += fn
print("fold: base %.9g side %.9g expected %.9g %.9g" % (base, side, {m * ka * g0!r}, {m * kb * g0!r}))
"""
open(os.path.join(out, "forces.py"), "w").write(post)
print(out, "merged" if merge else "separate", "mass", m)

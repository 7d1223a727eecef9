"""ParaView (pvpython) reads a rig run's particles.pvd of one .pvtu per snapshot and one piece per
rank as one data set: at every snapshot each particle once (no halo copies, unique ids), the
radius of the material, and at the last one every particle of the run's summary.

  pvpython paraview_reads_rank_pieces.py RUN_DIR DIAMETER"""
import json
import sys

from paraview.simple import OpenDataFile, UpdatePipeline, servermanager
from vtk.util.numpy_support import vtk_to_numpy

run, diameter = sys.argv[1], float(sys.argv[2])
summary = json.load(open(run + "/summary.json"))
reader = OpenDataFile(run + "/particles.pvd")
times = list(reader.TimestepValues)
assert len(times) >= 2, "expected several snapshots, got %s" % times
for t in times:
    UpdatePipeline(time=t, proxy=reader)
    data = servermanager.Fetch(reader)
    n = data.GetNumberOfPoints()
    ids = vtk_to_numpy(data.GetPointData().GetArray("id [-]"))
    radius = vtk_to_numpy(data.GetPointData().GetArray("radius [m]"))
    assert n > 0 and len(set(ids.tolist())) == n, "t = %g: %d points, %d ids" % (t, n, len(set(ids)))
    assert abs(radius.min() - diameter / 2) < 1e-12 and abs(radius.max() - diameter / 2) < 1e-12
    print("t = %.3f s: %d particles, ids unique" % (t, n))
assert n == summary["particles_at_end"], "last snapshot %d, summary %d" % (n, summary["particles_at_end"])
print("ParaView reads the %d-rank pieces: %d particles at the end, as the summary" % (summary["ranks"], n))

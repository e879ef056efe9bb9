# SPDX-License-Identifier: BSD-3-Clause
"""pvbatch, on one rank or several (mpiexec ... pvbatch --mpi): the table-shading view with the
bunny split between the ranks by RedistributeDataSet, so that each rank table-shades its own
piece and IceT composites the pieces by depth. Writes PREFIX_elevation.png (the scene of
view_test.py, reflection model), PREFIX_msaa_elevation.png (the same with 4 samples) and
PREFIX_processid.png (colored by the rank that owns each
point); ParallelCheck.cmake compares them between runs."""
import os

from paraview import servermanager
from paraview.simple import ColorBy, CreateView, ProcessIdScalars, RedistributeDataSet

import tableshade_paraview as ts

args = ts.arguments("plugin", "bunny", "out", "prefix", view="RenderViewWithTableShading")

ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
print("ranks: %d" % ranks, flush=True)

# Loaded on every rank: in pvbatch the "remote" side is the whole MPI group.
ts.load_plugin(args.plugin, remote=True)

view = CreateView(args.view)
view.ViewSize = ts.SIZE
table_shading = args.view == "RenderViewWithTableShading"
if table_shading:
    view.SpecularModel = "Reflection"

# Normals and elevation first, on the whole mesh, so the seams between pieces carry the same
# normals as in one piece; then the cells are redistributed, each to one rank.
bunny = ts.bunny_pipeline(args.bunny)
split = RedistributeDataSet(Input=bunny)
pieces = ProcessIdScalars(Input=split)
sphere = ts.sphere_source()
display = ts.show_bunny(pieces, view)
ts.show_sphere(sphere, view)
ts.configure_view(view)

info = pieces.GetDataInformation()
ts.check(info.GetNumberOfCells() == 3674,
         "the pieces hold the bunny's 3674 triangles once (%d)" % info.GetNumberOfCells())
owners = pieces.GetPointDataInformation().GetArray("ProcessId").GetRange()
ts.check(owners == (0.0, ranks - 1.0), "the points are owned by ranks %g to %g" % owners)

ts.screenshot(view, os.path.join(args.out, args.prefix + "_elevation.png"))
if table_shading:
    ts.check(ts.table_shaded_pixels(view) > 1000, "rank 0 table-shaded its piece")
# The same multisampled (the view's MultiSamples): each rank antialiases its piece.
view.MultiSamples = 4
ts.screenshot(view, os.path.join(args.out, args.prefix + "_msaa_elevation.png"))
if table_shading:
    ts.check(ts.table_shaded_pixels(view) > 1000, "rank 0 table-shaded its piece multisampled")
view.MultiSamples = 0

ColorBy(display, ("POINTS", "ProcessId"))
lut = display.LookupTable
lut.RescaleTransferFunction(0.0, 1.0)
ts.screenshot(view, os.path.join(args.out, args.prefix + "_processid.png"))
print("parallel scene on %d rank(s) done" % ranks, flush=True)

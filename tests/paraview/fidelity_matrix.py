# SPDX-License-Identifier: BSD-3-Clause
"""pvbatch: issue 26's configuration matrix through ParaView. "Render View (Table Shading)" with
As VTK against ParaView's standard Render View of the same state, cell by cell: the settings
ParaView users change every day (projection, lights, FXAA, representations, imposters, axes
grids, polar axes, a low SpecularPower).

A cell outside SPEC's tolerance fails, unless it is a known gap (KNOWN_GAPS): then it is
measured and reported; a known gap that comes within the tolerance fails, so that the list
cannot go stale."""
import os

from paraview.simple import AddLight, CreateView
from vtkmodules.vtkRenderingCore import vtkMapper

import tableshade_paraview as ts

args = ts.arguments("plugin", "tableshade", "bunny", "out")

# SPEC: FXAA's edge decisions turn a 1/255 difference into up to about 21/255 at a few pixels.
FXAA_LIMITS = ["--max", "24", "--within1", "99.5"]

# None left: the last, SpecularPower 1 (13/255 on one pixel, where a light grazed the bunny),
# went with the G-buffer's normal kept on VTK's side of each light's terminator.
KNOWN_GAPS = {}

# ParaView offsets faces from lines and points (its coincident-topology default). VTK 9.2's
# imposter shaders then take the depth's slope from gl_FragDepth before writing it, which GLSL
# leaves undefined: on llvmpipe the standard view's tubes come out striped (215/255 against the
# table view), the same in every run. The G-buffer's copy writes gl_FragDepth first
# (PassGBuffer's ImpostersUnderACoincidentOffsetWriteTheDepthBeforeReadingIt); before it did,
# which sphere was in front changed from frame to frame. So the imposter cells run without the
# offsets, where VTK's own image is defined, and the ...ParaViewOffsets cells with them: there
# the table view is compared with that defined image (the offsets move the bunny's imposters as
# a whole) and renders three times more, every frame the same. The offsets are vtkMapper's
# process-wide settings, set here directly: the settings proxy would be saved into the user's
# ParaView settings file.
REFERENCE = {"PointsAsSpheresParaViewOffsets": "PointsAsSpheres",
             "LinesAsTubesParaViewOffsets": "LinesAsTubes"}
default_coincident = vtkMapper.GetResolveCoincidentTopology()

ts.load_plugin(args.plugin)
table = CreateView("RenderViewWithTableShading")
standard = CreateView("RenderView")
bunny = ts.bunny_pipeline(args.bunny)
sphere = ts.sphere_source()
displays = {}
for v in (table, standard):
    displays[v] = [ts.show_bunny(bunny, v), ts.show_sphere(sphere, v)]
    ts.configure_view(v)
table.SpecularModel = "As VTK"


def both(setter):
    for v in (table, standard):
        setter(v, displays[v])


def bunny_display(attribute, value):
    return lambda v, d: setattr(d[0], attribute, value)


def view_setting(attribute, value):
    return lambda v, d: setattr(v, attribute, value)


def data_axes_grid(v, d):
    d[0].DataAxesGrid.GridAxesVisibility = 1


def polar_axes(v, d):
    d[0].PolarAxes.Visibility = 1


def axes_grid(v, d):
    v.AxesGrid.Visibility = 1


headlights = {}


def no_coincident_offsets(v, d):
    vtkMapper.SetResolveCoincidentTopologyToOff()


def headlight_only(v, d):
    """ParaView's light kit off and one headlight on (an additional light), which VTK shades
    with its headlight path. The light stays: these cells come last."""
    v.UseLight = 0
    if v not in headlights:
        headlights[v] = AddLight(view=v)
        headlights[v].Coords = "Headlight"


spheres = [bunny_display("Representation", "Points"), bunny_display("PointSize", 8.0),
           bunny_display("RenderPointsAsSpheres", 1)]
tubes = [bunny_display("Representation", "Wireframe"), bunny_display("LineWidth", 4.0),
         bunny_display("RenderLinesAsTubes", 1)]

CELLS = [
    ("Base", []),
    ("ParallelProjection", [view_setting("CameraParallelProjection", 1),
                            view_setting("CameraParallelScale", 7.0)]),
    ("FXAA", [view_setting("UseFXAA", 1)]),
    ("SpecularPowerOne", [bunny_display("SpecularPower", 1.0)]),
    ("SurfaceWithEdges", [bunny_display("Representation", "Surface With Edges")]),
    ("Wireframe", [bunny_display("Representation", "Wireframe")]),
    ("Points", [bunny_display("Representation", "Points"), bunny_display("PointSize", 3.0)]),
    ("PointsAsSpheres", [no_coincident_offsets] + spheres),
    ("LinesAsTubes", [no_coincident_offsets] + tubes),
    ("PointsAsSpheresParaViewOffsets", spheres),
    ("LinesAsTubesParaViewOffsets", tubes),
    ("AxesGrid", [axes_grid]),
    ("DataAxesGrid", [data_axes_grid]),
    ("PolarAxes", [polar_axes]),
    ("HeadlightOnly", [headlight_only]),
    ("HeadlightParallel", [headlight_only, view_setting("CameraParallelProjection", 1),
                           view_setting("CameraParallelScale", 7.0)]),
]

base_state = {}


def value_of(proxy, name):
    """A property's value, copied: paraview.simple hands out live property objects."""
    value = getattr(proxy, name)
    if isinstance(value, (int, float, str)):
        return value
    values = [item for item in value]
    return values[0] if len(values) == 1 else values


def remember():
    """The settings the cells change, as configure_view and the displays left them."""
    for v in (table, standard):
        d = displays[v][0]
        base_state[v] = dict(
            view={name: value_of(v, name) for name in
                  ("CameraParallelProjection", "CameraParallelScale", "UseLight", "UseFXAA")},
            display={name: value_of(d, name) for name in
                     ("SpecularPower", "Representation", "PointSize", "LineWidth",
                      "RenderPointsAsSpheres", "RenderLinesAsTubes")})


def restore():
    for v in (table, standard):
        for name, value in base_state[v]["view"].items():
            setattr(v, name, value)
        for name, value in base_state[v]["display"].items():
            setattr(displays[v][0], name, value)
        v.AxesGrid.Visibility = 0
        vtkMapper.SetResolveCoincidentTopology(default_coincident)
        displays[v][0].DataAxesGrid.GridAxesVisibility = 0
        displays[v][0].PolarAxes.Visibility = 0


remember()
failures = []
for name, setters in CELLS:
    restore()
    for setter in setters:
        both(setter)
    a = os.path.join(args.out, name + "_table.png")
    b = os.path.join(args.out, name + "_standard.png")
    ts.screenshot(table, a)
    shaded = ts.table_shaded_pixels(table)
    if name in REFERENCE:
        with open(a, "rb") as f:
            first = f.read()
        for frame in range(1, 4):
            again = os.path.join(args.out, "%s_table_%d.png" % (name, frame))
            ts.screenshot(table, again)
            with open(again, "rb") as f:
                if f.read() != first:
                    failures.append("%s: the table view's frame %d differs from its first" %
                                    (name, frame))
    ts.screenshot(standard, b)
    limits = FXAA_LIMITS if table.UseFXAA else ts.SPEC_LIMITS
    if name in REFERENCE:
        b = os.path.join(args.out, REFERENCE[name] + "_standard.png")
    ok, worst, within = ts.diff(args.tableshade, a, b, limits=False)
    within_tolerance = worst <= int(limits[1]) and within >= float(limits[3])
    # The table view must have shaded: a cell it leaves wholly to VTK proves nothing.
    within_tolerance = within_tolerance and shaded > 1000
    print("fidelity %s: max %d/255, %.3f%% within 1/255, %d pixels table-shaded" %
          (name, worst, within, shaded), flush=True)
    if name in KNOWN_GAPS:
        if within_tolerance:
            failures.append("the known gap %s (%s) now meets the tolerance: take it off the list"
                            % (name, KNOWN_GAPS[name]))
        else:
            print("  known gap of issue 26: " + KNOWN_GAPS[name], flush=True)
    elif not within_tolerance:
        failures.append("%s: max %d/255, %.3f%% within 1/255, %d pixels table-shaded" %
                        (name, worst, within, shaded))

restore()
ts.check(not failures, "every cell within the tolerance or a known gap" +
         ("" if not failures else ": " + "; ".join(failures)))
print("fidelity matrix through ParaView: %d cells, %d known gaps" % (len(CELLS), len(KNOWN_GAPS)))

# SPDX-License-Identifier: BSD-3-Clause
"""pvbatch: the plugin's "Render View (Table Shading)" in one process.

Loads the plugin, creates the view, shows data/bunny.ply colored by an Elevation filter and a
sphere, and checks: the view and its properties; the screenshot against the committed
baselines; against ParaView's standard RenderView of the same state in the reflection model
(ParaView's light kit), also with the headlight and an additional light; that switching the
specular model, the table resolution and the switch re-renders with the change; and that
selection picks the same cells as in the standard view."""
import os

import numpy

from paraview import servermanager
from vtkmodules.vtkCommonCore import VTK_STRING
from paraview.simple import (AddLight, ClearSelection, CreateView, ExtractSelection,
                             Render, SelectSurfaceCells)

import tableshade_paraview as ts

args = ts.arguments("plugin", "tableshade", "bunny", "baselines", "out")


def out(name):
    return os.path.join(args.out, name)


def same(a, b, limits=True):
    return ts.diff(args.tableshade, a, b, limits)


# The plugin and its view.
ts.load_plugin(args.plugin)
prototype = servermanager.ProxyManager().SMProxyManager.GetPrototypeProxy(
    "views", "RenderViewWithTableShading")
ts.check(prototype is not None, "the plugin defines views/RenderViewWithTableShading")
ts.check(prototype.GetXMLLabel() == "Render View (Table Shading)",
         "its label is 'Render View (Table Shading)'")
view = CreateView("RenderViewWithTableShading")
ts.check(view.SMProxy.GetVTKClassName() == "vtkPVRenderViewWithTableShading",
         "the view is a vtkPVRenderViewWithTableShading")
for inherited in ("UseLight", "KeyLightIntensity", "AdditionalLights",
                  "CameraPosition", "Background"):
    ts.check(view.GetProperty(inherited) is not None,
             "it has RenderView's property " + inherited)
ts.check(view.TableShading == 1, "TableShading is on by default")
ts.check(view.SpecularModel == "Halfway", "the default specular model is Halfway")
ts.check(view.TableResolution == 1024, "the default table resolution is 1024")
ts.check(list(view.GetProperty("SpecularModel").Available) == ["Halfway", "Reflection", "As VTK"],
         "the specular model offers Halfway, Reflection and As VTK")

# The scene, in the table-shading view and in ParaView's standard view.
bunny = ts.bunny_pipeline(args.bunny)
sphere = ts.sphere_source()
standard = CreateView("RenderView")
displays = []
for v in (view, standard):
    displays += [ts.show_bunny(bunny, v), ts.show_sphere(sphere, v)]
    ts.configure_view(v)
table_displays = displays[:2]

view.SpecularModel = "Reflection"
ts.screenshot(view, out("table_reflection.png"))
shaded = ts.table_shaded_pixels(view)
ts.check(shaded > 10000, "the pass table-shaded %d pixels" % shaded)
ts.screenshot(standard, out("standard.png"))
ok, worst, within = same(out("table_reflection.png"), out("standard.png"))
ts.check(ok, "reflection model = ParaView's RenderView (light kit) within SPEC tolerance")
ok, _, _ = same(out("table_reflection.png"), os.path.join(args.baselines,
                                                          "paraview_reflection.png"))
ts.check(ok, "reflection model = data/baselines/paraview_reflection.png")
# As VTK chooses VTK's path for the light kit: the reflection model with a local viewer.
view.SpecularModel = "As VTK"
ts.screenshot(view, out("table_as_vtk.png"))
# Each comparison with ParaView's own view also requires that the pass did the shading: the
# same scene and camera cover the same pixels.
ts.check(ts.table_shaded_pixels(view) == shaded, "As VTK: the pass table-shaded the same pixels")
ok, _, _ = same(out("table_as_vtk.png"), out("standard.png"))
ts.check(ok, "As VTK = ParaView's RenderView (light kit) within SPEC tolerance")

# Halfway vs reflection: the same diffuse term, different highlights.
view.SpecularModel = "Halfway"
ts.screenshot(view, out("table_halfway.png"))
ok, _, _ = same(out("table_halfway.png"), os.path.join(args.baselines, "paraview_halfway.png"))
ts.check(ok, "halfway model = data/baselines/paraview_halfway.png")
ok, worst, within = same(out("table_halfway.png"), out("table_reflection.png"))
ts.check(not ok and worst >= 10,
         "switching the specular model re-renders: halfway and reflection differ (%d/255)" % worst)
# Without a specular term the two models give the same image, so where they differ is where
# one of them has a highlight.
speculars = [d.Specular for d in table_displays]
for d in table_displays:
    d.Specular = 0.0
ts.screenshot(view, out("table_halfway_nospecular.png"))
view.SpecularModel = "Reflection"
ts.screenshot(view, out("table_reflection_nospecular.png"))
ok, worst, _ = same(out("table_halfway_nospecular.png"), out("table_reflection_nospecular.png"),
                    limits=False)
ts.check(worst == 0, "without specular, halfway and reflection give the same image")
for d, specular in zip(table_displays, speculars):
    d.Specular = specular
view.SpecularModel = "Halfway"
halfway = ts.read_rgb(out("table_halfway.png"))
reflection = ts.read_rgb(out("table_reflection.png"))
diffuse_only = ts.read_rgb(out("table_halfway_nospecular.png"))
changed = abs(halfway - reflection).max(axis=2) > 2
highlight = (numpy.maximum(halfway, reflection) - diffuse_only).max(axis=2) > 0
ts.check(changed.sum() > 1000, "%d pixels change with the model" % changed.sum())
ts.check(not (changed & ~highlight).any(),
         "every pixel that changes has a highlight in one of the models")

# The table resolution reaches the pass. Its effect is not asserted: the resolution sets the
# octave form, which serves these powers (40 and 60) only on CPUs without AVX2.
view.TableResolution = 16
ts.screenshot(view, out("table_resolution16.png"))
view.UpdatePropertyInformation()
ts.check(view.GetProperty("TableResolutionInfo")[0] == 16,
         "the pass's table resolution is 16 (read back from the pass)")
ok, worst, _ = same(out("table_resolution16.png"), out("table_halfway.png"), limits=False)
print("  a 16-interval octave form moves the image by %d/255" % worst)
view.TableResolution = 1024
ts.screenshot(view, out("table_resolution1024.png"))
ok, worst, _ = same(out("table_resolution1024.png"), out("table_halfway.png"), limits=False)
ts.check(worst == 0, "back at 1024 intervals the image is the halfway image again")

# The switch: off, the view renders as ParaView's standard view.
view.TableShading = 0
ts.screenshot(view, out("table_off.png"))
ok, worst, _ = same(out("table_off.png"), out("standard.png"), limits=False)
ts.check(worst == 0, "TableShading off renders exactly as the standard RenderView")
ts.check(ts.table_shaded_pixels(view) == 0, "TableShading off shades no pixel")
view.TableShading = 1
ts.screenshot(view, out("table_on_again.png"))
ok, worst, _ = same(out("table_on_again.png"), out("table_halfway.png"), limits=False)
ts.check(worst == 0, "TableShading on again gives the halfway image again")

# FXAA is applied as in ParaView's Render View: edges change. Ambient occlusion and hidden
# line removal are not applied while table shading is on: a render with either on warns once,
# naming them, and again when they change; with the switch off nothing warns.
warnings = []


def on_warning(_object, _event, message):
    warnings.append(message)


on_warning.CallDataType = VTK_STRING
view.GetClientSideObject().AddObserver("WarningEvent", on_warning)
fxaa_before = view.UseFXAA
view.UseFXAA = 0
ts.screenshot(view, out("table_no_fxaa.png"))
view.UseFXAA = 1
ts.screenshot(view, out("table_fxaa.png"))
ok, worst, _ = same(out("table_fxaa.png"), out("table_no_fxaa.png"), limits=False)
ts.check(worst >= 20 and not warnings, "FXAA changes the edges (%d/255), without a warning" % worst)
view.UseAmbientOcclusion = 1
Render(view)
Render(view)
ts.check(len(warnings) == 1 and "Ambient Occlusion not applied while Table Shading is on" in
         warnings[0], "ambient occlusion on warns once that it is not applied: %s" % warnings)
view.HiddenLineRemoval = 1
Render(view)
ts.check(len(warnings) == 2 and "Ambient Occlusion, Hidden Line Removal not applied" in
         warnings[-1], "hidden line removal added warns again, naming both: %s" % warnings[-1:])
view.TableShading = 0
Render(view)
view.UseAmbientOcclusion = 0
view.HiddenLineRemoval = 0
view.TableShading = 1
Render(view)
ts.check(len(warnings) == 2, "no warning with the switch off, nor with the settings off")
view.UseFXAA = fxaa_before

# Multisampling, as a view's MultiSamples asks (RenderView's property): the pass antialiases the
# edges as ParaView's own view does, and covers the pixels its antialiased edges cover.
model_before = view.SpecularModel
view.SpecularModel = "As VTK"
for v in (view, standard):
    v.MultiSamples = 4
ts.screenshot(view, out("table_msaa.png"))
ts.screenshot(standard, out("standard_msaa.png"))
ok, worst, _ = same(out("table_msaa.png"), out("standard_msaa.png"))
ts.check(ok, "with 4 samples, As VTK = ParaView's RenderView within SPEC tolerance")
ok, worst, _ = same(out("table_msaa.png"), out("table_as_vtk.png"), limits=False)
ts.check(worst >= 20, "multisampling changes the edges (%d/255)" % worst)
ts.check(ts.table_shaded_pixels(view) > shaded,
         "with 4 samples the pass shaded the partly covered edge pixels too")
for v in (view, standard):
    v.MultiSamples = 0
view.SpecularModel = model_before

# ParaView's headlight and a positional scene light (a spot) shade through the pass as well.
view.SpecularModel = "Reflection"
for v in (view, standard):
    headlight = AddLight(view=v)
    headlight.Coords = "Headlight"
    headlight.Intensity = 0.35
    spot = AddLight(view=v)
    spot.Coords = "Scene"
    spot.Type = "Positional"
    spot.Position = [-6.0, 24.0, 16.0]
    spot.FocalPoint = [2.0, 4.4, 0.0]
    spot.ConeAngle = 25.0
    spot.DiffuseColor = [1.0, 0.9, 0.7]
    spot.Intensity = 0.6
ts.screenshot(view, out("table_lights.png"))
ts.check(ts.table_shaded_pixels(view) == shaded, "with more lights the pass shaded the same pixels")
ts.screenshot(standard, out("standard_lights.png"))
ok, worst, _ = same(out("table_lights.png"), out("table_reflection.png"), limits=False)
ts.check(worst >= 10, "the headlight and the spot change the table-shaded image (%d/255)" % worst)
ok, _, _ = same(out("table_lights.png"), out("standard_lights.png"))
ts.check(ok, "light kit + headlight + spot: table view = RenderView within SPEC tolerance")

# Selection: the same visible cells as in the standard view.
def selected_cells(v):
    ClearSelection(bunny)
    Render(v)
    SelectSurfaceCells(Rectangle=[0, 0, ts.SIZE[0] - 1, ts.SIZE[1] - 1], View=v)
    selection = bunny.SMProxy.GetSelectionInput(0)
    if selection is None:
        return 0
    extract = ExtractSelection(Input=bunny, Selection=servermanager._getPyProxy(selection))
    extract.UpdatePipeline()
    count = extract.GetDataInformation().GetNumberOfCells()
    ClearSelection(bunny)
    return count


in_table = selected_cells(view)
in_standard = selected_cells(standard)
ts.check(in_table > 1000 and in_table == in_standard,
         "selection in the table view picks the bunny's visible cells (%d, standard view %d)" %
         (in_table, in_standard))
print("view test passed", flush=True)

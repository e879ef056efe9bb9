# SPDX-License-Identifier: BSD-3-Clause
"""The pass from Python, as a VTK script uses it: the pass's image of a scene against VTK's own
(SPEC's tolerance: every channel within 2/255, at least 99.5% of the covered pixels within
1/255), the pass's figures, and a wrong argument raising TypeError. Exits 1 on a failure."""
import sys

import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL classes behind the factories)
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkWindowToImageFilter)

from tableshade import vtkTableShadingPass

failures = []


def check(condition, what):
    print(("ok: " if condition else "FAILED: ") + what, flush=True)
    if not condition:
        failures.append(what)


def sphere(center, radius, color):
    source = vtkSphereSource()
    source.SetCenter(center)
    source.SetRadius(radius)
    source.SetThetaResolution(48)
    source.SetPhiResolution(32)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(source.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(color)
    actor.GetProperty().SetSpecular(0.6)
    actor.GetProperty().SetSpecularPower(40.0)
    return actor


def grab(window):
    grabber = vtkWindowToImageFilter()
    grabber.SetInput(window)
    grabber.ReadFrontBufferOff()
    grabber.Update()
    return bytes(memoryview(grabber.GetOutput().GetPointData().GetScalars()))


renderer = vtkRenderer()
renderer.SetBackground(0.1, 0.2, 0.3)
renderer.AddActor(sphere((0.0, 0.0, 0.0), 1.0, (0.9, 0.6, 0.3)))
renderer.AddActor(sphere((1.1, 0.3, 0.6), 0.5, (0.2, 0.4, 0.9)))
window = vtkRenderWindow()
window.SetOffScreenRendering(1)
window.SetSize(320, 240)
window.AddRenderer(renderer)  # VTK's default window: multisampled
renderer.ResetCamera()

shading = vtkTableShadingPass()
shading.SetSpecularModelToAsVTK()  # VTK's look: its headlight path here
renderer.SetPass(shading)
window.Render()
shaded = grab(window)
covered = shading.GetLastCoveredPixels()
renderer.SetPass(None)
window.Render()
native = grab(window)

background = native[0:3]
worst = 0
compared = 0
within = 0
for i in range(0, len(native), 3):
    a, b = shaded[i:i + 3], native[i:i + 3]
    if a == background and b == background:
        continue
    difference = max(abs(x - y) for x, y in zip(a, b))
    worst = max(worst, difference)
    compared += 1
    within += difference <= 1
share = 100.0 * within / max(compared, 1)
print("pass against VTK: max %d/255, %.3f%% of %d covered pixels within 1/255"
      % (worst, share, compared))
check(compared > 10000 and worst <= 2 and share >= 99.5,
      "the pass's image is VTK's within SPEC's tolerance")
check(covered > 10000 and shading.GetLastLitPixels() == covered,
      "the pass table-shaded %d pixels, all lit" % covered)
check(len(shading.GetLastShadedRegion()) == 4 and shading.GetLastShadedRegion()[2] > 0,
      "GetLastShadedRegion() gives x, y, width, height: %s" % (shading.GetLastShadedRegion(),))
check(all(t >= 0.0 for t in (shading.GetLastGBufferTime(), shading.GetLastReadBackTime(),
                             shading.GetLastShadeTime(), shading.GetLastCompositeTime())),
      "the stage times are there")
check(shading.GetLastMultisamples() >= 0 and shading.GetLastReadBackBytes() > 0,
      "multisamples %d, %d bytes read back" % (shading.GetLastMultisamples(),
                                                shading.GetLastReadBackBytes()))

# Setters as VTK's: clamped, and a wrong type a TypeError, never a crash.
shading.SetTableResolution(1)
check(shading.GetTableResolution() == 16, "SetTableResolution(1) clamps to 16")
for call, argument in ((shading.SetTableResolution, "fine"),
                       (shading.SetSpecularModel, "halfway"),
                       (shading.SetDelegatePass, vtkSphereSource())):
    try:
        call(argument)
        check(False, "%s(%r) raises TypeError" % (call.__name__, argument))
    except TypeError as error:
        check(True, "%s(%r) raises TypeError: %s" % (call.__name__, type(argument).__name__,
                                                      error))
print(shading)  # PrintSelf through Python
sys.exit(1 if failures else 0)

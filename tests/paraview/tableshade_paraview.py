# SPDX-License-Identifier: BSD-3-Clause
"""Shared by the ParaView tests of the TableShading plugin: the scene, the view settings, the
screenshots and the image comparisons (through the project's `tableshade diff`)."""
import argparse
import os
import re
import subprocess
import sys

import paraview.simple
from paraview import servermanager
from paraview.simple import (Elevation, GenerateSurfaceNormals, LoadPlugin, PLYReader,
                             Render, SaveScreenshot, Show, Sphere, ColorBy)

SIZE = [480, 270]
BACKGROUND = [0.1, 0.12, 0.18]
BACKGROUND_ARG = ",".join(str(c) for c in BACKGROUND)
# SPEC's tolerance: every channel within 2/255, at least 99.5% of covered pixels within 1/255.
SPEC_LIMITS = ["--max", "2", "--within1", "99.5"]


def arguments(*required, **optional):
    """The script's command line: each name in `required` a required --name, each of `optional`
    a --name with that default; --out, if named, is made a directory."""
    parser = argparse.ArgumentParser()
    for name in required:
        parser.add_argument("--" + name, required=True)
    for name, default in optional.items():
        parser.add_argument("--" + name, default=default)
    parsed = parser.parse_args()
    if getattr(parsed, "out", None):
        os.makedirs(parsed.out, exist_ok=True)
    return parsed


def fail(message):
    print("FAILED: " + message, flush=True)
    sys.stderr.flush()
    # Not sys.exit: pvbatch 5.11 crashes while finalising after a SystemExit (with any view).
    os._exit(1)


def check(condition, message):
    if not condition:
        fail(message)
    print("ok: " + message, flush=True)


def load_plugin(path, remote=False):
    # No ns=globals(): the plugin adds a view, and views are created by name.
    LoadPlugin(path, remote=remote)


# paraview.simple resets the camera of the first view it renders, and only that one: off, so
# that every view keeps the camera set here.
paraview.simple._DisableFirstRenderCameraReset()


def configure_view(view):
    """Settings that make the image depend on the shading only: a fixed size, a plain
    background, no orientation axes, no FXAA (which IceT's path would not apply), and a fixed
    camera."""
    view.ViewSize = SIZE
    view.OrientationAxesVisibility = 0
    view.UseFXAA = 0
    view.UseColorPaletteForBackground = 0
    view.BackgroundColorMode = "Single Color"
    view.Background = BACKGROUND
    view.CameraPosition = [9.0, 9.5, 23.0]
    view.CameraFocalPoint = [2.2, 4.3, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraViewAngle = 30.0
    view.CameraParallelProjection = 0


def bunny_pipeline(bunny_path):
    """data/bunny.ply with point normals (the file has none; without them VTK shades flat,
    with derivatives in the fragment shader, and the pass has no normal to read), colored
    by an Elevation filter from its feet to its ears."""
    reader = PLYReader(FileNames=[bunny_path])
    normals = GenerateSurfaceNormals(Input=reader)
    normals.FeatureAngle = 60.0
    elevation = Elevation(Input=normals)
    elevation.LowPoint = [0.0, 0.0, 0.0]
    elevation.HighPoint = [0.0, 9.7, 0.0]
    return elevation


def sphere_source():
    return Sphere(Center=[7.5, 2.0, 0.0], Radius=2.0, ThetaResolution=64, PhiResolution=64)


def show_bunny(source, view, array="Elevation"):
    display = Show(source, view)
    ColorBy(display, ("POINTS", array))
    display.Specular = 0.6
    display.SpecularPower = 40.0
    display.SetScalarBarVisibility(view, False)
    return display


def show_sphere(source, view):
    display = Show(source, view)
    display.ColorArrayName = ["POINTS", ""]
    display.AmbientColor = [0.85, 0.55, 0.3]
    display.DiffuseColor = [0.85, 0.55, 0.3]
    display.Specular = 0.8
    display.SpecularPower = 60.0
    return display


def screenshot(view, path):
    Render(view)
    SaveScreenshot(path, view, ImageResolution=SIZE, TransparentBackground=0)
    check(os.path.isfile(path), "wrote " + path)


def table_shaded_pixels(view):
    proxy = view.SMProxy
    proxy.UpdatePropertyInformation()
    return servermanager.vtkSMPropertyHelper(proxy, "TableShadedPixels").GetAsInt()


def diff(tableshade, a, b, limits=True):
    """Runs `tableshade diff`; returns (passed, max difference in 1/255, % within 1/255)."""
    command = [tableshade, "diff", a, b, "--background", BACKGROUND_ARG]
    if limits:
        command += SPEC_LIMITS
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            universal_newlines=True, timeout=60)
    text = result.stdout.strip()
    print("  diff %s %s: %s" % (os.path.basename(a), os.path.basename(b), text), flush=True)
    match = re.search(r"max difference (\d+)/255, ([0-9.]+)% of", text)
    if result.returncode not in (0, 1) or match is None:
        fail("tableshade diff did not run: " + text)
    return result.returncode == 0, int(match.group(1)), float(match.group(2))


def read_rgb(path):
    """The PNG as a float array (height, width, 3) in 0..255."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader

    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars())
    return pixels.reshape(height, width, -1)[:, :, :3].astype("float64")


def numpy_background():
    """The background color as 8-bit values, the way the screenshots store it."""
    return [round(c * 255.0) for c in BACKGROUND]

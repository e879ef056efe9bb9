#!/usr/bin/env python3
"""tableshade diff --heatmap / --side-by-side: the pictures show where and how much two images
differ, are written whether or not the limits pass, and bad requests are one line.

usage: cli_diff_pictures.py TABLESHADE WORK_DIR"""
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pngtools  # noqa: E402

tableshade, work = sys.argv[1:3]
failures = []


def write_png(name, width, height, rgb):
    """rgb: rows top first, 3 bytes a pixel."""
    path = os.path.join(work, name)
    with open(path, "wb") as f:
        f.write(pngtools.encode(width, height, rgb))
    return path


read_png = pngtools.decode


def run(name, arguments, code):
    result = subprocess.run([tableshade] + arguments, cwd=work, timeout=60,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    error = result.stderr.decode("utf-8", "backslashreplace")
    print("%-32s exit %d: %s" % (name, result.returncode, (result.stdout + result.stderr).decode().strip()))
    if result.returncode != code:
        failures.append("%s: exit %d, expected %d: %s" % (name, result.returncode, code, error))
    return error


shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
width, height = 96, 40
reference = bytearray([100, 120, 140] * (width * height))
image = bytearray(reference)
# Three pixels differ by 1, 8 and 64 (top row first: row 10, columns 20, 40 and 60).
for column, step in ((20, 1), (40, 8), (60, 64)):
    image[3 * (10 * width + column)] += step
a = write_png("a.png", width, height, image)
b = write_png("b.png", width, height, reference)

# The limits fail (exit 1), and the pictures are written all the same.
run("diff with pictures", ["diff", a, b, "--max", "0", "--heatmap", "heat.png", "--side-by-side",
                           "sheet.png"], 1)
heat_w, heat_h, heat = read_png(os.path.join(work, "heat.png"))
if (heat_w, heat_h) != (width, height + 30):
    failures.append("heatmap is %dx%d, expected %dx%d" % (heat_w, heat_h, width, height + 30))
else:
    grey = heat[0][0:3]
    colors = [heat[10][3 * column:3 * column + 3] for column in (20, 40, 60)]
    print("equal pixels %s; differences of 1, 8, 64: %s" % (list(grey), [list(c) for c in colors]))
    # Equal pixels: the reference dimmed to grey. Differences: distinct colors from the scale's
    # dark end (1/255) to its bright end (64/255), brighter as they grow.
    if not (grey[0] == grey[1] == grey[2] and grey[0] < 100):
        failures.append("equal pixels are not a dimmed grey: %r" % list(grey))
    brightness = [sum(c) for c in colors]
    if len(set(colors)) != 3 or brightness != sorted(brightness) or colors[2] != bytes([253, 231, 37]):
        failures.append("difference colors do not follow the scale: %r" % [list(c) for c in colors])
    if any(heat[y][3 * x:3 * x + 3] != grey for y in range(height) for x in range(width)
           if (y, x) not in ((10, 20), (10, 40), (10, 60))):
        failures.append("pixels that do not differ are colored")
sheet_w, sheet_h, _ = read_png(os.path.join(work, "sheet.png"))
if (sheet_w, sheet_h) != (3 * width + 8, height + 30 + 14):
    failures.append("side by side is %dx%d" % (sheet_w, sheet_h))

# Bad requests: one line, exit 2, nothing written.
small = write_png("small.png", 8, 8, bytearray(3 * 64))
error = run("pictures of different sizes", ["diff", a, small, "--heatmap", "none.png"], 2)
if os.path.exists(os.path.join(work, "none.png")) or len(error.splitlines()) != 1:
    failures.append("different sizes: a picture was written, or more than one line")
before = open(a, "rb").read()
run("heatmap over an input", ["diff", a, b, "--heatmap", "a.png"], 2)
if open(a, "rb").read() != before:
    failures.append("the input was overwritten")
run("heatmap into a missing folder", ["diff", a, b, "--heatmap", "no/such/heat.png"], 2)

print("%d failed" % len(failures))
for failure in failures:
    print("FAILED: " + failure)
sys.exit(1 if failures else 0)

#!/usr/bin/env python3
"""The command line's second round of bad input (issue 30): image files that crashed or hung
`diff`, no X display, outputs that were lost or replaced a device, links. Each case must end
with one line on stderr and exit code 2, and leave every file it did not write as it was.

usage: cli_robustness.py TABLESHADE MESH WORK_DIR"""
import os
import re
import shutil
import stat
import struct
import subprocess
import sys
import threading
import time
import zlib

tableshade, mesh, work = sys.argv[1:4]
failures = []


def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def png(width, height, rows, color_type=2):
    header = struct.pack(">IIBBBBB", width, height, 8, color_type, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(rows))
            + chunk(b"IEND", b""))


def write(name, data):
    path = os.path.join(work, name)
    with open(path, "wb") as f:
        f.write(data)
    return path


def expect(name, arguments, pattern, env=None, code=2):
    """Runs the command; it must exit with `code` and print one stderr line matching `pattern`."""
    result = subprocess.run([tableshade] + arguments, cwd=work, env=env, timeout=60,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    error = result.stderr.decode("utf-8", "backslashreplace")
    lines = error.splitlines()
    ok = result.returncode == code and len(lines) == 1 and re.search(pattern, lines[0])
    print("%-28s exit %d: %s" % (name, result.returncode, error.strip()[:300]))
    if not ok:
        failures.append("%s: exit %d, stderr %r" % (name, result.returncode, error[:500]))


def digest(path):
    with open(path, "rb") as f:
        return f.read()


shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
good = write("good.png", png(4, 4, b"".join(b"\x00" + b"\x80" * 12 for _ in range(4))))
subprocess.run([tableshade, "render", "sphere:100", "--size", "64x48", "-o", "a.png"], cwd=work,
               check=True, stdout=subprocess.DEVNULL)
a = digest(os.path.join(work, "a.png"))

# diff: files libpng crashed, aborted or hung on.
write("truncated.png", a[:146])
flipped = bytearray(a)
flipped[20] ^= 1
write("ihdr-flipped.png", bytes(flipped))
write("huge.png", png(100000, 100000, b"\x00" * 10))
write("bad-zlib.png", b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 4, 4, 8, 2, 0, 0, 0))
      + chunk(b"IDAT", b"\x78\x9c\xff\xff\xff\xff") + chunk(b"IEND", b""))
write("bad-filter.png", png(4, 4, b"".join(b"\x07" + b"\x00" * 12 for _ in range(4))))
write("short-data.png", png(4, 4, b"\x00" * 13))
os.mkfifo(os.path.join(work, "pipe.png"))
os.mkdir(os.path.join(work, "folder.png"))
expect("diff truncated", ["diff", good, "truncated.png"], r"truncated PNG file")
expect("diff IHDR byte flipped", ["diff", good, "ihdr-flipped.png"], r"CRC error in its IHDR")
expect("diff 100000x100000", ["diff", good, "huge.png"], r"100000x100000 image, more than")
expect("diff corrupt zlib", ["diff", good, "bad-zlib.png"], r"image data is corrupt \(zlib")
expect("diff bad row filter", ["diff", good, "bad-filter.png"], r"unknown filter \(7\)")
expect("diff short image data", ["diff", good, "short-data.png"], r"holds 13 of the 52 bytes")
expect("diff a pipe", ["diff", good, "pipe.png"], r"not a regular file \(a pipe\)")
expect("diff a directory", ["diff", good, "folder.png"], r"it is a directory")

# No X server: one line naming DISPLAY.
no_display = dict(os.environ)
no_display.pop("DISPLAY", None)
expect("no DISPLAY", ["render", "sphere:100", "-o", "x.png"], r"DISPLAY is not set.*xvfb-run",
       env=no_display)
expect("DISPLAY of no server", ["render", "sphere:100", "-o", "x.png"],
       r"cannot connect to the X display ':97' \(DISPLAY\)", env=dict(os.environ, DISPLAY=":97"))

# Outputs: never the input, never a device or a lost file.
shutil.copy(mesh, os.path.join(work, "m.ply"))
os.symlink("m.ply", os.path.join(work, "link.ply"))
before = digest(os.path.join(work, "m.ply"))
expect("-o the input", ["render", "m.ply", "-o", "m.ply"], r"the output 'm.ply' is the input")
expect("-o a link to the input", ["render", "m.ply", "-o", "link.ply"], r"is the input 'm.ply'")
expect("input through a link", ["render", "link.ply", "-o", "m.ply"], r"is the input 'link.ply'")
if digest(os.path.join(work, "m.ply")) != before:
    failures.append("the mesh changed")
if os.geteuid() == 0:
    # A private device node (never a shared one): /dev/full's own numbers.
    node = os.path.join(work, "full")
    os.mknod(node, 0o600 | stat.S_IFCHR, os.makedev(1, 7))
    expect("-o a device", ["render", "sphere:100", "-o", "full"], r"not a regular file \(a device\)")
    if not stat.S_ISCHR(os.lstat(node).st_mode):
        failures.append("the device node is gone")
else:
    print("-o a device: skipped, not root (mknod)")
os.mkfifo(os.path.join(work, "out-pipe.png"))
expect("-o a pipe", ["render", "sphere:100", "-o", "out-pipe.png"], r"not a regular file \(a pipe\)")
# A write that fails half-way (a file size limit, as a full disk would) keeps the old file.
old = os.path.join(work, "a.png")
prlimit = shutil.which("prlimit")
if prlimit:
    result = subprocess.run([prlimit, "--fsize=2000", tableshade, "render", "sphere:100", "--size",
                             "200x200", "-o", "a.png"], cwd=work, timeout=60,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    lines = result.stderr.decode().splitlines()
    print("%-28s exit %d: %s" % ("write past a size limit", result.returncode, " | ".join(lines)))
    if result.returncode != 2 or len(lines) != 1 or "cannot write 'a.png'" not in lines[0]:
        failures.append("size limit: exit %d, %r" % (result.returncode, lines))
    if digest(old) != a:
        failures.append("the previous a.png was lost")
    failures.extend("left behind: " + n for n in os.listdir(work) if "tableshade-" in n)
# A link as -o is written through: the link stays, its target is the image.
os.symlink("target.png", os.path.join(work, "out-link.png"))
subprocess.run([tableshade, "render", "sphere:100", "--size", "32x32", "-o", "out-link.png"],
               cwd=work, check=True, stdout=subprocess.DEVNULL)
if not os.path.islink(os.path.join(work, "out-link.png")) or not os.path.isfile(
        os.path.join(work, "target.png")):
    failures.append("the output link was replaced")
# Loops of links, input and output.
os.symlink("loop-b.ply", os.path.join(work, "loop-a.ply"))
os.symlink("loop-a.ply", os.path.join(work, "loop-b.ply"))
expect("input link loop", ["render", "loop-a.ply", "-o", "x.png"], r"a loop of symbolic links")
expect("output link loop", ["render", "sphere:100", "-o", "loop-a.ply"], r"a loop of symbolic links")

# Messages never echo raw file bytes: a 300 KB first line with terminal escapes.
write("escapes.obj", b"v 0 0 0 \x1b[2J\x1b]0;title\x07" + b"x" * 300000 + b"\nf 1 1 1\n")
result = subprocess.run([tableshade, "render", "escapes.obj", "-o", "x.png"], cwd=work, timeout=60,
                        stdout=subprocess.PIPE, stderr=subprocess.PIPE)
print("%-28s exit %d: %s" % ("OBJ line of 300 KB", result.returncode, result.stderr[:200]))
if (result.returncode != 2 or len(result.stderr.splitlines()) != 1 or b"\x1b" in result.stderr
        or b"\x07" in result.stderr or len(result.stderr) > 1000):
    failures.append("escapes: exit %d, %d bytes on stderr" % (result.returncode, len(result.stderr)))
# A file name with escapes, quoted by the message: escaped there.
result = subprocess.run([tableshade, "render", "\x1b[2J\x1b]0;x\x07.ply", "-o", "x.png"], cwd=work,
                        timeout=60, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
print("%-28s exit %d: %s" % ("escapes in a file name", result.returncode, result.stderr.strip()))
if result.returncode != 2 or b"\x1b" in result.stderr or b"\\x1B[2J" not in result.stderr:
    failures.append("escapes in a file name: exit %d, %r" % (result.returncode, result.stderr))
# PNGs libpng stopped on although every chunk's CRC was right.
def raw_chunks(*parts):
    return b"\x89PNG\r\n\x1a\n" + b"".join(chunk(kind, data) for kind, data in parts)


header = struct.pack(">IIBBBBB", 4, 4, 8, 2, 0, 0, 0)
pixels = zlib.compress(b"".join(b"\x00" + b"\x80" * 12 for _ in range(4)))
write("idat-gap.png", raw_chunks((b"IHDR", header), (b"IDAT", pixels[:5]), (b"tEXt", b"a\0b"),
                                 (b"IDAT", pixels[5:]), (b"IEND", b"")))
write("critical.png", raw_chunks((b"IHDR", header), (b"ABCD", b"x"), (b"IDAT", pixels),
                                 (b"IEND", b"")))
write("two-ihdr.png", raw_chunks((b"IHDR", header), (b"IHDR", header), (b"IDAT", pixels),
                                 (b"IEND", b"")))
write("bad-type.png", raw_chunks((b"IHDR", header), (b"a\x1f(\x17", b""), (b"IDAT", pixels),
                                 (b"IEND", b"")))
expect("diff IDATs not consecutive", ["diff", good, "idat-gap.png"], r"IDAT chunks are not consecutive")
expect("diff unknown critical chunk", ["diff", good, "critical.png"], r"unknown critical chunk 'ABCD'")
expect("diff a second IHDR", ["diff", good, "two-ihdr.png"], r"a second IHDR chunk")
expect("diff a chunk type not letters", ["diff", good, "bad-type.png"], r"not four letters")
# A palette PNG is read as its colors.
palette = write("palette.png", raw_chunks(
    (b"IHDR", struct.pack(">IIBBBBB", 4, 4, 8, 3, 0, 0, 0)), (b"PLTE", b"\x80\x80\x80"),
    (b"IDAT", zlib.compress(b"\x00\x00\x00\x00\x00" * 4)), (b"IEND", b"")))
result = subprocess.run([tableshade, "diff", good, palette, "--max", "0"], cwd=work, timeout=60,
                        stdout=subprocess.PIPE, stderr=subprocess.PIPE)
print("%-28s exit %d: %s" % ("diff a palette PNG", result.returncode, result.stdout.strip()))
if result.returncode != 0 or result.stderr:
    failures.append("palette PNG: exit %d, %r" % (result.returncode, result.stderr))
# Two outputs that are one file.
expect("-o and --stats one file", ["render", "sphere:100", "-o", "same.png", "--stats", "./same.png"],
       r"the outputs 'same.png' and './same.png' are the same file")
expect("--heatmap and --side-by-side one file",
       ["diff", good, good, "--heatmap", "h.png", "--side-by-side", "h.png"], r"are the same file")
# Line breaks and terminal controls that are well-formed UTF-8 are escaped too.
result = subprocess.run([tableshade, "diff", good, "x\u0085y\u2028z\u202e.png"], cwd=work,
                        timeout=60, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
print("%-28s exit %d: %s" % ("C1 and separators in a name", result.returncode, result.stderr.strip()))
if (result.returncode != 2 or len(result.stderr.decode().splitlines()) != 1
        or "\\xC2\\x85" not in result.stderr.decode()):
    failures.append("C1 controls in a name: %r" % result.stderr)
# Valid meshes the first checks refused: a binary STL with a bogus triangle count (VTK trusts
# the length), a PLY whose first line has blanks and a carriage return.
triangle = struct.pack("<12fH", 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0)
for name, count in (("count0.stl", 0), ("count1.stl", 1)):
    write(name, b"\0" * 80 + struct.pack("<I", count) + triangle * 3)
    expect_renders = subprocess.run([tableshade, "render", name, "--size", "32x32", "-o", "x.png"],
                                    cwd=work, timeout=60, stdout=subprocess.PIPE,
                                    stderr=subprocess.PIPE)
    print("%-28s exit %d %s" % ("STL counting %d of 3" % count, expect_renders.returncode,
                                expect_renders.stderr.strip()))
    if expect_renders.returncode != 0:
        failures.append("%s: %r" % (name, expect_renders.stderr))
with open(mesh, "rb") as f:
    body = f.read()
write("blank-ply.ply", b"ply \t\r\n" + body[body.index(b"\n") + 1:])
result = subprocess.run([tableshade, "render", "blank-ply.ply", "--size", "32x32", "-o", "x.png"],
                        cwd=work, timeout=60, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
print("%-28s exit %d %s" % ("'ply \\t\\r' first line", result.returncode, result.stderr.strip()))
if result.returncode != 0:
    failures.append("a PLY first line with blanks: %r" % result.stderr)
# A binary PLY named .obj.
vertices = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
write("binary.obj", b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
      b"property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\n"
      b"end_header\n" + vertices + b"\x03" + struct.pack("<3i", 0, 1, 2))
expect("binary PLY named .obj", ["render", "binary.obj", "-o", "x.png"],
       r"not an OBJ file \(line \d+ holds binary data\)")
# 2 GB sparse files of zeros: refused from their first bytes, at once and in little memory.
for extension, pattern in [(".ply", "not a PLY file"), (".obj", "holds binary data"),
                           (".vtp", "not a VTK XML file"), (".vtk", "not a legacy VTK file"),
                           (".stl", "a binary STL of 42949671 triangles"), (".vtu", "not a VTK XML file")]:
    sparse = os.path.join(work, "sparse" + extension)
    with open(sparse, "wb") as f:
        f.truncate(2 << 30)
    started = time.monotonic()
    expect("2 GB of zeros " + extension, ["render", sparse, "-o", "x.png"], pattern)
    elapsed = time.monotonic() - started
    if elapsed > 10:
        failures.append("2 GB %s took %.1f s" % (extension, elapsed))
    os.remove(sparse)
# A mesh rewritten while it is read: each run renders, or says so on one line.
shutil.copy(mesh, os.path.join(work, "moving.ply"))
whole = digest(mesh)
stop = threading.Event()


def rewrite():
    flip = False
    while not stop.is_set():
        with open(os.path.join(work, "moving.ply"), "wb") as f:
            f.write(whole if flip else whole[: len(whole) // 3])
        flip = not flip
        time.sleep(0.002)


writer = threading.Thread(target=rewrite)
writer.start()
outcomes = {}
try:
    for run in range(25):
        result = subprocess.run([tableshade, "render", "moving.ply", "--size", "64x48", "-o",
                                 "moving.png"], cwd=work, timeout=60, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE)
        lines = result.stderr.decode("utf-8", "backslashreplace").splitlines()
        key = "exit %d: %s" % (result.returncode, lines[0][:120] if lines else "")
        outcomes[key] = outcomes.get(key, 0) + 1
        if not ((result.returncode == 0 and not lines) or (result.returncode == 2 and len(lines) == 1)):
            failures.append("rewritten mesh, run %d: exit %d, %r" % (run, result.returncode, lines))
finally:
    stop.set()
    writer.join()
for key, count in sorted(outcomes.items()):
    print("%-28s %2d runs, %s" % ("mesh rewritten meanwhile", count, key))

print("%d failed" % len(failures))
for failure in failures:
    print("FAILED: " + failure)
sys.exit(1 if failures else 0)

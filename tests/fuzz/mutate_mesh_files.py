#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Mutates small mesh files of every format the command line reads and renders each one.

    mutate_mesh_files.py TABLESHADE WORK_DIR [COUNT] [SEED]

Every mutant must render (exit 0) or be refused with one line (exit 2): a signal, an abort, a
hang (20 s) or any other exit fails the run, and the file is kept in WORK_DIR. The mutations
(bytes replaced, inserted, deleted, the file cut) follow SEED, so a run repeats exactly.
"""
import base64
import os
import random
import struct
import subprocess
import sys
import zlib


def seeds():
    vertices = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    ply_header = ("ply\n{format}\nelement vertex 3\nproperty float x\nproperty float y\n"
                  "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                  "end_header\n")
    return {
        "binary.ply": ply_header.format(format="format binary_little_endian 1.0").encode()
        + vertices + struct.pack("<B3i", 3, 0, 1, 2),
        "ascii.ply": (ply_header.format(format="format ascii 1.0")
                      + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").replace("\n", "\r\n").encode(),
        "legacy.vtk": b"# vtk DataFile Version 3.0\nok\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n"
        b"0 0 0 1 0 0 0 1 0 0 0 1\nPOLYGONS 2 8\n3 0 1 2\n3 0 2 3\nPOINT_DATA 4\n"
        b"SCALARS s float 1\nLOOKUP_TABLE default\n0 1 2 3\n",
        "grid.vtk": b"# vtk DataFile Version 3.0\nok\nASCII\nDATASET UNSTRUCTURED_GRID\n"
        b"POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n",
        "triangle.vtp": b'<?xml version="1.0"?>\n<VTKFile type="PolyData" version="0.1"><PolyData>'
        b'<Piece NumberOfPoints="3" NumberOfPolys="1"><Points><DataArray type="Float32" '
        b'NumberOfComponents="3" format="ascii">0 0 0 1 0 0 0 1 0</DataArray></Points><Polys>'
        b'<DataArray type="Int32" Name="connectivity" format="ascii">0 1 2</DataArray>'
        b'<DataArray type="Int32" Name="offsets" format="ascii">3</DataArray></Polys></Piece>'
        b"</PolyData></VTKFile>\n",
        "faces.obj": b"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 1\nf 1//1 2//1 3//1\nf 1 3 4\n",
        "ascii.stl": b"solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
        b"vertex 0 1 0\nendloop\nendfacet\nendsolid x\n",
        "binary.stl": b"x" * 80 + struct.pack("<I", 2) + b"".join(
            struct.pack("<12fH", 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, t, 0) for t in range(2)),
        "ascii51.vtk": b"# vtk DataFile Version 5.1\nok\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n"
        b"0 0 0 1 0 0 0 1 0 0 0 1\nPOLYGONS 3 6\nOFFSETS vtktypeint64\n0 3 6\n"
        b"CONNECTIVITY vtktypeint64\n0 1 2 0 2 3\n",
        "binary51.vtk": b"# vtk DataFile Version 5.1\nok\nBINARY\nDATASET POLYDATA\nPOINTS 4 float\n"
        + struct.pack(">12f", 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1)
        + b"\nPOLYGONS 3 6\nOFFSETS vtktypeint64\n" + struct.pack(">3q", 0, 3, 6)
        + b"\nCONNECTIVITY vtktypeint64\n" + struct.pack(">6q", 0, 1, 2, 0, 2, 3) + b"\n",
        "appended.vtp": appended_polydata(),
        "zlib.vtp": compressed_polydata(inline=False),
        "zlib_inline.vtp": compressed_polydata(inline=True),
        "polyhedron.vtu": grid_file("0 1 2 3 4 5 6 7", 42, CUBE_FACES),
        "lagrange.vtu": grid_file("0 1 2 3 4 5 6 7", 72, None),
    }


# A cube's eight points as one cell of `cell_type` (an ASCII unstructured grid); a polyhedron's
# face stream in `faces`.
CUBE_FACES = "6 4 0 3 2 1 4 4 5 6 7 4 0 1 5 4 4 1 2 6 5 4 2 3 7 6 4 3 0 4 7"


def grid_file(connectivity, cell_type, faces):
    count = len(connectivity.split())
    cells = ('<DataArray type="Int64" Name="connectivity" format="ascii">%s</DataArray>'
             '<DataArray type="Int64" Name="offsets" format="ascii">%d</DataArray>'
             '<DataArray type="UInt8" Name="types" format="ascii">%d</DataArray>'
             % (connectivity, count, cell_type))
    if faces:
        cells += ('<DataArray type="Int64" Name="faces" format="ascii">%s</DataArray>'
                  '<DataArray type="Int64" Name="faceoffsets" format="ascii">%d</DataArray>'
                  % (faces, len(faces.split())))
    return ('<?xml version="1.0"?>\n<VTKFile type="UnstructuredGrid" version="0.1">'
            '<UnstructuredGrid><Piece NumberOfPoints="8" NumberOfCells="1"><Points>'
            '<DataArray type="Float32" NumberOfComponents="3" format="ascii">'
            '0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1</DataArray></Points><Cells>%s'
            '</Cells></Piece></UnstructuredGrid></VTKFile>\n' % cells).encode()


# Two triangles in raw appended XML: each array a block of its byte count (UInt64) and values.
def appended_polydata():
    blocks = [struct.pack("<12f", 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1),
              struct.pack("<6q", 0, 1, 2, 0, 2, 3), struct.pack("<2q", 3, 6)]
    offsets, data = [], b""
    for block in blocks:
        offsets.append(len(data))
        data += struct.pack("<Q", len(block)) + block
    return ('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="1.0" header_type="UInt64">'
            '<PolyData><Piece NumberOfPoints="4" NumberOfPolys="2"><Points><DataArray '
            'type="Float32" NumberOfComponents="3" format="appended" offset="%d"/></Points><Polys>'
            '<DataArray type="Int64" Name="connectivity" format="appended" offset="%d"/>'
            '<DataArray type="Int64" Name="offsets" format="appended" offset="%d"/></Polys>'
            '</Piece></PolyData><AppendedData encoding="raw">\n_' % tuple(offsets)).encode() \
        + data + b"\n</AppendedData></VTKFile>\n"


# The same two triangles zlib-compressed (UInt32 headers): each array one block, its header
# (block count 1, block size, last block's size, compressed size) before it. Raw appended, or
# inline base64 with header and data encoded apart, as VTK writes them.
def compressed_polydata(inline):
    arrays = [struct.pack("<12f", 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1),
              struct.pack("<6q", 0, 1, 2, 0, 2, 3), struct.pack("<2q", 3, 6)]
    tags, data = [], b""
    for values in arrays:
        packed = zlib.compress(values)
        header = struct.pack("<4I", 1, 32768, len(values), len(packed))
        if inline:
            tags.append('format="binary">%s%s</DataArray>' % (
                base64.b64encode(header).decode(), base64.b64encode(packed).decode()))
        else:
            tags.append('format="appended" offset="%d"/>' % len(data))
            data += header + packed
    text = ('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="1.0" header_type="UInt32" '
            'compressor="vtkZLibDataCompressor"><PolyData><Piece NumberOfPoints="4" '
            'NumberOfPolys="2"><Points><DataArray type="Float32" NumberOfComponents="3" %s'
            '</Points><Polys><DataArray type="Int64" Name="connectivity" %s<DataArray '
            'type="Int64" Name="offsets" %s</Polys></Piece></PolyData>' % tuple(tags))
    if inline:
        return (text + "</VTKFile>\n").encode()
    return (text + '<AppendedData encoding="raw">\n_').encode() + data \
        + b"\n</AppendedData></VTKFile>\n"


INSERTS = [b"9", b"99999999", b"-1", b" ", b"\n", b"0", b"nan", b"1e30", b"4294967295", b"/"]


def mutate(data, rng):
    data = bytearray(data)
    for _ in range(rng.randint(1, 4)):
        op = rng.random()
        if op < 0.3 and len(data) > 1:
            del data[rng.randint(1, len(data) - 1):]
        elif op < 0.6 and data:
            data[rng.randrange(len(data))] = rng.randrange(256)
        elif op < 0.8:
            at = rng.randrange(len(data) + 1)
            data[at:at] = rng.choice(INSERTS)
        elif data:
            at = rng.randrange(len(data))
            del data[at:at + rng.randint(1, 8)]
    return bytes(data)


def main():
    tableshade, work = sys.argv[1], sys.argv[2]
    count = int(sys.argv[3]) if len(sys.argv) > 3 else 200
    rng = random.Random(int(sys.argv[4]) if len(sys.argv) > 4 else 1)
    os.makedirs(work, exist_ok=True)
    files = seeds()
    names = sorted(files)
    failures = 0
    for i in range(count):
        name = rng.choice(names)
        mutant = os.path.join(work, "mutant-" + name)
        with open(mutant, "wb") as out:
            out.write(mutate(files[name], rng))
        image = os.path.join(work, "mutant.png")
        try:
            result = subprocess.run([tableshade, "render", mutant, "--size", "48x48", "-o", image],
                                    capture_output=True, timeout=20)
            code = result.returncode
        except subprocess.TimeoutExpired:
            code = "a hang"
        if code not in (0, 2):
            failures += 1
            kept = os.path.join(work, "failed-%d-%s" % (i, name))
            os.replace(mutant, kept)
            print("%s: exit %s" % (kept, code))
        if os.path.exists(image):
            os.remove(image)
    print("%d mutants, %d failed" % (count, failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

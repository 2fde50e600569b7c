"""Write the small bad mesh files of this folder (run once; the files are committed).

    .venv/bin/python tests/bad_input/meshes/make_meshes.py

The mesh "far larger than the limit" is made at test time (tests/test_bad_meshes.py).
"""

from __future__ import annotations

import random
import struct
from pathlib import Path

HERE = Path(__file__).parent

PLY_HEAD = (
    "ply\nformat {fmt} 1.0\nelement vertex {nv}\nproperty float x\nproperty float y\n"
    "property float z\n{face}end_header\n"
)
FACE = "element face {nf}\nproperty list uchar int vertex_indices\n"

# a closed tetrahedron, wound outward
TET_V = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
TET_F = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
# a unit cube as 6 quads, wound outward
CUBE_V = [(x, y, z) for z in (0, 1) for y in (0, 1) for x in (0, 1)]
CUBE_Q = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]


def obj(vertices, faces, extra="") -> str:
    lines = ["# vislight bad-input corpus"]
    lines += [f"v {x} {y} {z}" for x, y, z in vertices]
    lines += ["f " + " ".join(str(i + 1) for i in f) for f in faces]
    return "\n".join(lines) + "\n" + extra


def stl_binary(triangles, promised=None) -> bytes:
    out = b"vislight bad-input corpus".ljust(80, b" ")
    out += struct.pack("<I", len(triangles) if promised is None else promised)
    for tri in triangles:
        out += struct.pack("<3f", 0, 0, 0)
        for p in tri:
            out += struct.pack("<3f", *p)
        out += b"\0\0"
    return out


def main() -> None:
    rnd = random.Random(8)
    files: dict[str, bytes | str] = {
        "empty.ply": b"",
        "truncated.ply": PLY_HEAD.format(fmt="ascii", nv=4, face=FACE.format(nf=4))
        + "0 0 0\n1 0 0\n0 1",
        "truncated_binary.ply": PLY_HEAD.format(
            fmt="binary_little_endian", nv=4, face=FACE.format(nf=4)
        ).encode() + struct.pack("<6f", 0, 0, 0, 1, 0, 0),
        "truncated.stl": stl_binary(
            [[TET_V[i] for i in f] for f in TET_F[:1]], promised=12
        ),
        "truncated_ascii.stl": "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
        "vertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nfacet normal 0 0 1\nouter loop\n",
        "noise.stl": bytes(rnd.randrange(256) for _ in range(300)),
        "noise.ply": bytes(rnd.randrange(256) for _ in range(300)),
        "noise.obj": bytes(rnd.randrange(256) for _ in range(300)),
        "noise.vtp": bytes(rnd.randrange(256) for _ in range(300)),
        "truncated.vtp": '<?xml version="1.0"?>\n<VTKFile type="PolyData" version="1.0">\n'
        '<PolyData><Piece NumberOfPoints="3" NumberOfPolys="1">\n<Points>'
        '<DataArray type="Float32" NumberOfComponents="3" format="ascii">0 0 0 1 0',
        "truncated.vtk": "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\n"
        "POINTS 3 float\n0 0 0 1 0 0\n",
        "not_a_mesh.ply": "hello, this is a text file and not a mesh\n",
        "nan_vertex.obj": obj([*TET_V[:3], ("nan", 0, 1)], TET_F),
        "point_cloud.ply": PLY_HEAD.format(fmt="ascii", nv=4, face="")
        + "".join(f"{x} {y} {z}\n" for x, y, z in TET_V),
        "lines_only.obj": obj(TET_V, []) + "l 1 2\nl 2 3\n",
        "bad_index.obj": obj(TET_V, [(0, 1, 8)]),
        "all_zero_area.obj": obj([(0, 0, 0), (1, 0, 0), (2, 0, 0), (3, 0, 0)],
                                 [(0, 1, 2), (1, 2, 3)]),
        "unknown_format.xyz": "0 0 0\n1 0 0\n0 1 0\n",
        # warning-but-render cases
        "zero_area_faces.obj": obj([*TET_V, (0.5, 0, 0)], [*TET_F, (0, 4, 1)]),
        "quads.obj": obj(CUBE_V, CUBE_Q),
        "inward.obj": obj(TET_V, [(a, c, b) for a, b, c in TET_F]),
    }
    for name, content in files.items():
        data = content.encode() if isinstance(content, str) else content
        (HERE / name).write_bytes(data)
        print(f"{name}: {len(data)} bytes")


if __name__ == "__main__":
    main()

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
        # every format's header checked before VTK allocates
        "huge_grid.vtk": "# vtk DataFile Version 3.0\nx\nASCII\nDATASET STRUCTURED_POINTS\n"
        "DIMENSIONS 3000 3000 3000\nSPACING 1 1 1\nORIGIN 0 0 0\n",
        "huge_rectilinear.vtk": "# vtk DataFile Version 3.0\nx\nASCII\nDATASET RECTILINEAR_GRID\n"
        "DIMENSIONS 5000 5000 1\nX_COORDINATES 5000 float\n0 1\n",
        "huge_points.vtk": "# vtk DataFile Version 3.0\nx\nBINARY\nDATASET POLYDATA\n"
        "POINTS 1000000000 float\n",
        "huge_polygons.vtk": "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\n"
        "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1000000000 4000000000\n3 0 1 2\n",
        "huge_point_data.vtk": "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\n"
        "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\n"
        "POINT_DATA 2000000000\nSCALARS s float 1\nLOOKUP_TABLE default\n0 0 0\n",
        "truncated_binary.vtk": b"# vtk DataFile Version 3.0\nx\nBINARY\nDATASET POLYDATA\n"
        b"POINTS 4 float\n" + struct.pack(">6f", 0, 0, 0, 1, 0, 0),
        "truncated_cells.vtk": "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\n"
        "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1",
        "truncated_grid.vtk": "# vtk DataFile Version 3.0\nx\nASCII\nDATASET STRUCTURED_GRID\n"
        "DIMENSIONS 2 2 2\nPOINTS 8 float\n0 0 0 1 0 0\n",
        "unknown_dataset.vtk": "# vtk DataFile Version 3.0\nx\nASCII\nDATASET TEAPOT\n\n",
        "not_vtk.vtk": "hello, this is a text file and not a mesh\n" * 3,
        "wrong_type.vtp": '<?xml version="1.0"?>\n<VTKFile type="UnstructuredGrid" version="1.0">\n'
        "<UnstructuredGrid></UnstructuredGrid></VTKFile>\n",
        "bad_count.vtp": '<?xml version="1.0"?>\n<VTKFile type="PolyData" version="1.0">\n'
        '<PolyData><Piece NumberOfPoints="many" NumberOfPolys="1"></Piece></PolyData>'
        "</VTKFile>\n",
        "huge_points.vtp": '<?xml version="1.0"?>\n<VTKFile type="PolyData" version="1.0">\n'
        '<PolyData><Piece NumberOfPoints="1000000000" NumberOfPolys="1"><Points>'
        '<DataArray type="Float32" NumberOfComponents="3" format="ascii">0 0 0</DataArray>'
        "</Points></Piece></PolyData></VTKFile>\n",
        "huge_points_compressed.vtp": '<?xml version="1.0"?>\n<VTKFile type="PolyData" '
        'version="1.0" compressor="vtkZLibDataCompressor">\n<PolyData><Piece '
        'NumberOfPoints="1000000000" NumberOfPolys="1"></Piece></PolyData></VTKFile>\n',
        "huge_polys.vtp": '<?xml version="1.0"?>\n<VTKFile type="PolyData" version="1.0" '
        'compressor="vtkZLibDataCompressor">\n<PolyData><Piece NumberOfPoints="3" '
        'NumberOfPolys="900000000"></Piece></PolyData></VTKFile>\n',
        "index_zero.obj": "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n",
        "index_zero_slashes.obj": "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 0/1\n",
        "overflow.obj": obj([(0, 0, 0), (1, 0, 0), ("1e39", 1, 0)], [(0, 1, 2)]),
        "overflow_ascii.stl": "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
        "vertex 1e50 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n",
        "overflow_double.ply": PLY_HEAD.replace("float", "double").format(
            fmt="binary_little_endian", nv=4, face=FACE.format(nf=4)).encode()
        + struct.pack("<12d", 0, 0, 0, 1e200, 0, 0, 0, 1, 0, 0, 0, 1)
        + b"".join(struct.pack("<B3i", 3, *f) for f in TET_F),
        "overflow_double_ascii.ply": PLY_HEAD.replace("float", "double").format(
            fmt="ascii", nv=4, face=FACE.format(nf=4))
        + "0 0 0\n1e200 0 0\n0 1 0\n0 0 1\n" + "".join(f"3 {a} {b} {c}\n" for a, b, c in TET_F),
        "huge_vertex_count.ply": PLY_HEAD.format(fmt="binary_little_endian", nv=10**9, face="")
        + "\0" * 12,
        # warning-but-render cases
        "zero_area_faces.obj": obj([*TET_V, (0.5, 0, 0)], [*TET_F, (0, 4, 1)]),
        "quads.obj": obj(CUBE_V, CUBE_Q),
        "inward.obj": obj(TET_V, [(a, c, b) for a, b, c in TET_F]),
    }
    for name, content in files.items():
        data = content.encode() if isinstance(content, str) else content
        (HERE / name).write_bytes(data)
        print(f"{name}: {len(data)} bytes")
    # a symlink loop (git keeps symlinks); a FIFO cannot be committed: tests make one
    for a, b in (("loop_a.ply", "loop_b.ply"), ("loop_b.ply", "loop_a.ply")):
        if not (HERE / a).is_symlink():
            (HERE / a).symlink_to(b)


if __name__ == "__main__":
    main()

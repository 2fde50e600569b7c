"""A scene object's triangles for ParaView: world-space pieces of a ``.pvtp`` file.

The points are written in world coordinates (the object's model matrix applied here, in
float64, as VTK applies the actor's matrix) and the normals in object space: the shader
replacements of :mod:`vislight.rendering.paraview_shaders` take them through the scene's own
normal matrix, as vislight's renderer does. The triangles are split into ``pieces``
compact blocks in space (a k-d tree over their centroids, :func:`spatial_pieces`), each
with only the points it uses, so that ``mpiexec -n K pvbatch`` reads one share per rank
(ParaView's parallel reader hands the pieces out) and IceT composites.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from vislight import _vtk as vtk
from vislight.core.atomic_write import write_bytes_atomic, write_text_atomic
from vislight.core.geometry import TriMesh


def world_points(mesh: TriMesh, world: np.ndarray) -> np.ndarray:
    """The mesh's points through the 4x4 model matrix ``world`` (float64)."""
    p = np.asarray(mesh.points, float)
    return p @ np.asarray(world, float)[:3, :3].T + np.asarray(world, float)[:3, 3]


def split_faces(n_faces: int, pieces: int) -> list[slice]:
    """``pieces`` contiguous runs of faces, as even as can be (never an empty one).

    Their count is the number of pieces written (:func:`spatial_pieces` makes as many).
    """
    pieces = max(1, min(int(pieces), n_faces))
    edges = np.linspace(0, n_faces, pieces + 1).round().astype(int)
    return [slice(a, b) for a, b in zip(edges[:-1], edges[1:])]


def face_centroids(points: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Each face's centroid (float64, one axis at a time: a third of the memory)."""
    out = np.empty((len(faces), 3))
    for axis in range(3):
        column = points[:, axis]
        out[:, axis] = (column[faces[:, 0]] + column[faces[:, 1]] + column[faces[:, 2]]) / 3.0
    return out


def spatial_pieces(centroids: np.ndarray, pieces: int) -> list[np.ndarray]:
    """The faces of each piece, split in space: a k-d tree over the faces' centroids.

    Each node cuts its faces at a plane across the longest axis of their centroids' box,
    between as many faces as there are pieces on each side, so the pieces are as even as
    :func:`split_faces`'s (never an empty one) and each is a compact block of the surface,
    whatever order the faces come in, as ParaView's own redistribution (the
    RedistributeDataSet filter, a k-d tree too) makes them. A piece's faces keep their
    order. The pieces come in the tree's order, so a rank that reads consecutive pieces
    holds a compact block too.

    Returns
    -------
    list of ndarray
        ``min(pieces, n)`` sorted arrays of face indices, together every face once.
    """
    n = len(centroids)
    pieces = max(1, min(int(pieces), n))
    out: list[np.ndarray] = []
    stack = [(np.arange(n), pieces)]
    while stack:  # depth first, left before right: the pieces in the tree's order
        idx, k = stack.pop()
        if k == 1:
            out.append(np.sort(idx))
            continue
        k_left = k // 2
        n_left = int(round(len(idx) * k_left / k))
        c = centroids[idx]
        axis = int(np.argmax(c.max(axis=0) - c.min(axis=0)))
        order = np.argpartition(c[:, axis], n_left)
        stack.append((idx[order[n_left:]], k - k_left))
        stack.append((idx[order[:n_left]], k_left))
    return out


def _piece_polydata(points, normals, faces) -> vtk.vtkPolyData:
    numpy_to_vtk, numpy_to_vtkIdTypeArray = vtk.numpy_to_vtk, vtk.numpy_to_vtkIdTypeArray
    used, local = np.unique(faces, return_inverse=True)
    local = local.reshape(faces.shape)
    poly = vtk.vtkPolyData()
    pts = vtk.vtkPoints()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(points[used], float), deep=True))
    poly.SetPoints(pts)
    offsets = np.arange(0, 3 * len(local) + 1, 3, dtype=np.int64)
    cells = vtk.vtkCellArray()
    cells.SetData(numpy_to_vtkIdTypeArray(offsets, deep=True),
                  numpy_to_vtkIdTypeArray(local.astype(np.int64).ravel(), deep=True))
    poly.SetPolys(cells)
    if normals is not None:
        arr = numpy_to_vtk(np.ascontiguousarray(normals[used], np.float32), deep=True)
        arr.SetName("Normals")
        poly.GetPointData().SetNormals(arr)
    return poly


def write_pieces(path: Path, mesh: TriMesh, world: np.ndarray, pieces: int = 2) -> Path:
    """Write ``path`` (``.pvtp``) and its pieces ``path.stem_K.vtp`` beside it.

    Returns
    -------
    Path
        ``path``.
    """
    path = Path(path)
    points = world_points(mesh, world)
    normals = None if mesh.normals is None else np.asarray(mesh.normals, np.float32)
    faces = np.asarray(mesh.faces, np.int64)
    sources = []
    for k, run in enumerate(spatial_pieces(face_centroids(points, faces), pieces)):
        name = f"{path.stem}_{k}.vtp"
        writer = vtk.vtkXMLPolyDataWriter()
        writer.SetInputData(_piece_polydata(points, normals, faces[run]))
        writer.SetDataModeToBinary()
        # VTK builds the file in memory and Python writes it: VTK's own file output aborts
        # the process (free(): invalid pointer) when the disk fills up under it
        writer.WriteToOutputStringOn()
        if not writer.Write():
            raise OSError(f"{path.parent / name}: VTK could not write it")
        # (binary mode writes base64 inside the XML: the string is ASCII)
        write_bytes_atomic(path.parent / name, writer.GetOutputString().encode("ascii"))
        sources.append(name)
    normals_xml = ('    <PPointData Normals="Normals">\n'
                   '      <PDataArray type="Float32" Name="Normals" NumberOfComponents="3"/>\n'
                   '    </PPointData>\n') if normals is not None else ""
    text = ('<?xml version="1.0"?>\n'
            '<VTKFile type="PPolyData" version="1.0" byte_order="LittleEndian" '
            'header_type="UInt64">\n'
            '  <PPolyData GhostLevel="0">\n'
            f'{normals_xml}'
            '    <PPoints>\n'
            '      <PDataArray type="Float64" NumberOfComponents="3"/>\n'
            '    </PPoints>\n'
            + "".join(f'    <Piece Source="{s}"/>\n' for s in sources)
            + '  </PPolyData>\n</VTKFile>\n')
    write_text_atomic(path, text)
    return path

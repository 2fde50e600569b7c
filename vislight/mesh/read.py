"""Reading users' mesh files (PLY, STL, OBJ, VTK/VTP) into triangle meshes.

A file goes through three gates: its header and size are checked by us
(:mod:`vislight.mesh.headers`), then a VTK reader reads it with VTK's own messages
silenced and its errors collected, then the triangles are checked and repaired
(:mod:`vislight.mesh.checks`). Every failure is a one-line
:class:`~vislight.core.errors.MeshError` naming the file; repairs (triangulated polygons,
dropped zero-area faces, flipped inward winding) are listed in ``mesh.info["warnings"]``.
"""

from __future__ import annotations

import contextlib
import os
from collections import OrderedDict
from pathlib import Path

import numpy as np

from vislight.core.errors import MeshError
from vislight.core.geometry import TriMesh
from vislight.mesh.checks import check_mesh
from vislight.mesh.headers import check_header

#: the most triangles a mesh file may have (a guard against loading a huge file by mistake);
#: the ``VISLIGHT_MAX_TRIANGLES`` environment variable overrides it
MAX_TRIANGLES = 5_000_000
SUFFIXES = (".ply", ".stl", ".obj", ".vtk", ".vtp")
#: the VTK reader class for each suffix
READERS = {
    ".ply": "vtkPLYReader",
    ".stl": "vtkSTLReader",
    ".obj": "vtkOBJReader",
    ".vtp": "vtkXMLPolyDataReader",
    ".vtk": "vtkGenericDataObjectReader",
}


def triangle_limit() -> int:
    """The configured triangle limit (``VISLIGHT_MAX_TRIANGLES`` or :data:`MAX_TRIANGLES`)."""
    text = os.environ.get("VISLIGHT_MAX_TRIANGLES", "")
    return int(text) if text.strip().isdigit() else MAX_TRIANGLES


def resolve_path(path: str, base_dir: Path | None) -> Path:
    """Resolve a mesh path relative to the scene file's folder."""
    p = Path(path).expanduser()
    if not p.is_absolute() and base_dir is not None:
        p = Path(base_dir) / p
    return p


def read_mesh(path: str | Path, max_triangles: int | None = None) -> TriMesh:
    """Read a mesh file and return its triangles, and its normals where the file has them.

    Reads are cached by (path, modification time, size), so checking a scene and then
    drawing it reads each file once. The returned mesh is a copy: changing it does not
    change the cache.

    Parameters
    ----------
    path : str or Path
        The mesh file.
    max_triangles : int, optional
        The most triangles allowed (default: :func:`triangle_limit`).

    Raises
    ------
    MeshError
        For a missing, unreadable, empty, truncated, non-finite or face-less mesh, or one
        over the limit.
    """
    path = Path(path)
    file = str(path)
    limit = triangle_limit() if max_triangles is None else int(max_triangles)
    if not path.exists():
        raise MeshError("no such file", file)
    if path.is_dir():
        raise MeshError("is a directory, expected a mesh file", file)
    if path.suffix.lower() not in SUFFIXES:
        raise MeshError(f"unknown mesh format {path.suffix!r}; expected one of {SUFFIXES}", file)
    st = path.stat()
    if st.st_size == 0:
        raise MeshError("the file is empty", file)
    key = (str(path.resolve()), file, st.st_mtime_ns, st.st_size, limit)
    mesh = _CACHE.get(key)
    if mesh is None:
        mesh = _read(*key)
        _remember(key, mesh)
    return TriMesh(
        mesh.points.copy(),
        mesh.faces.copy(),
        None if mesh.normals is None else mesh.normals.copy(),
        {**mesh.info, "warnings": list(mesh.info["warnings"])},
    )


#: meshes read, newest last, kept while their arrays total at most CACHE_BYTES
_CACHE: OrderedDict[tuple, TriMesh] = OrderedDict()
CACHE_BYTES = 256 * 2**20


def _nbytes(mesh: TriMesh) -> int:
    n = mesh.points.nbytes + mesh.faces.nbytes
    return n + (0 if mesh.normals is None else mesh.normals.nbytes)


def _remember(key: tuple, mesh: TriMesh) -> None:
    _CACHE[key] = mesh
    while len(_CACHE) > 1 and sum(_nbytes(m) for m in _CACHE.values()) > CACHE_BYTES:
        _CACHE.popitem(last=False)
    if _nbytes(mesh) > CACHE_BYTES:
        _CACHE.pop(key)


def _read(resolved: str, file: str, _mtime: int, _size: int, limit: int) -> TriMesh:
    try:
        data = Path(resolved).read_bytes()
    except OSError as exc:
        raise MeshError(f"cannot read ({exc.strerror})", file) from None
    suffix = Path(resolved).suffix.lower()
    check_header(data, suffix, file, limit)
    del data
    poly = _vtk_read(resolved, suffix, file)
    points, faces, normals, warnings = _triangles(poly, file)
    points, faces, normals, more = check_mesh(points, faces, normals, file, limit)
    info = {"shape": "mesh", "path": file, "warnings": warnings + more}
    return TriMesh(points, faces, normals, info)


@contextlib.contextmanager
def quiet_vtk():
    """Silence VTK's output window (warnings and errors printed to stderr) for a while."""
    from vislight import _vtk as vtk

    was = vtk.vtkObject.GetGlobalWarningDisplay()
    vtk.vtkObject.GlobalWarningDisplayOff()
    try:
        yield
    finally:
        vtk.vtkObject.SetGlobalWarningDisplay(was)


def _vtk_read(resolved: str, suffix: str, file: str):
    """Read with VTK, silenced; return a ``vtkPolyData`` of the surface."""
    from vislight import _vtk as vtk

    errors: list[str] = []

    def on_error(_obj, _event, message=""):
        errors.append(str(message).strip().splitlines()[-1] if message else "read error")

    on_error.CallDataType = vtk.VTK_STRING
    reader = getattr(vtk, READERS[suffix])()
    reader.SetFileName(resolved)
    reader.AddObserver(vtk.vtkCommand.ErrorEvent, on_error)
    with quiet_vtk():
        reader.Update()
        out = reader.GetOutputDataObject(0)
        if errors or out is None:
            raise MeshError(f"the reader failed: {errors[0] if errors else 'no output'}", file)
        if not isinstance(out, vtk.vtkPolyData):
            if not isinstance(out, vtk.vtkDataSet):
                raise MeshError(f"holds a {out.GetClassName()}, expected a surface mesh", file)
            surf = vtk.vtkDataSetSurfaceFilter()
            surf.SetInputData(out)
            surf.Update()
            out = surf.GetOutput()
    return out


def _triangles(poly, file: str):
    """Triangulate a ``vtkPolyData``; return points, faces, normals and warnings."""
    from vtkmodules.util.numpy_support import vtk_to_numpy

    from vislight import _vtk as vtk

    warnings: list[str] = []
    if poly.GetNumberOfPoints() == 0:
        raise MeshError("the mesh has no points", file)
    n_polys, n_strips = poly.GetNumberOfPolys(), poly.GetNumberOfStrips()
    if n_polys + n_strips == 0:
        raise MeshError("the mesh has no faces (a point cloud cannot be lit)", file)
    n = poly.GetNumberOfPoints()
    for cells in (poly.GetPolys(), poly.GetStrips()):
        ids = vtk_to_numpy(cells.GetConnectivityArray()) if cells.GetNumberOfCells() else None
        if ids is not None and len(ids) and (ids.min() < 0 or ids.max() >= n):
            raise MeshError(f"faces refer to vertices that do not exist (the file has {n})", file)
    if n_polys:
        offsets = vtk_to_numpy(poly.GetPolys().GetOffsetsArray())
        sides = np.diff(offsets)
        more, less = int(np.sum(sides > 3)), int(np.sum(sides < 3))
        if more:
            warnings.append(f"triangulated {more:,} polygons with more than 3 sides")
        if less:
            warnings.append(f"dropped {less:,} faces with fewer than 3 corners")
    tri = vtk.vtkTriangleFilter()
    tri.SetInputData(poly)
    tri.PassVertsOff()
    tri.PassLinesOff()
    with quiet_vtk():
        tri.Update()
    out = tri.GetOutput()
    if out.GetNumberOfPolys() == 0:
        raise MeshError("the mesh has no faces with 3 or more corners", file)
    cells = vtk_to_numpy(out.GetPolys().GetConnectivityArray()).astype(np.int64)
    points = vtk_to_numpy(out.GetPoints().GetData()).astype(float)
    normals = out.GetPointData().GetNormals()
    normals = None if normals is None else vtk_to_numpy(normals).astype(float)
    return points, cells.reshape(-1, 3), normals, warnings

"""Reading users' mesh files (PLY, STL, OBJ, VTK/VTP) into triangle meshes.

A file goes through three gates: its header and size are checked by us
(:mod:`vislight.mesh.headers`), then a VTK reader reads it with VTK's own messages
silenced and its errors collected, then the triangles are checked and repaired
(:mod:`vislight.mesh.checks`). Every failure is a one-line
:class:`~vislight.core.errors.MeshError` naming the file; repairs (triangulated polygons,
dropped zero-area faces, flipped inward winding) are listed in ``mesh.info["warnings"]``.
The file's named numeric point and cell arrays come in ``mesh.info["point_data"]`` and
``["cell_data"]`` (:data:`DATA_KEYS`): what a scene object's ``scalars`` colours by.
"""

from __future__ import annotations

import contextlib
import logging
import os
import re
import time
from collections import OrderedDict
from pathlib import Path

import numpy as np

from vislight.core.errors import MeshError, show
from vislight.core.geometry import TriMesh
from vislight.core.input_files import check_input_file, read_input_bytes
from vislight.mesh.checks import check_mesh_arrays
from vislight.mesh.headers import check_header

LOG = logging.getLogger(__name__)

#: the most triangles a mesh file may have (a guard against loading a huge file by mistake);
#: the ``VISLIGHT_MAX_TRIANGLES`` environment variable overrides it
MAX_TRIANGLES = 5_000_000
SUFFIXES = (".ply", ".stl", ".obj", ".vtk", ".vtp")
#: the largest mesh file read (5,000,000 triangles as ASCII PLY with doubles is about 400 MB)
MAX_MESH_BYTES = 2 << 30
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
    text = text.strip()
    return int(text) if text.isascii() and text.isdigit() else MAX_TRIANGLES  # ASCII only: "²"


def resolve_path(path: str, base_dir: Path | None) -> Path:
    """Resolve a mesh path relative to the scene file's folder (``~`` and ``~user`` expanded).

    Raises
    ------
    MeshError
        For ``~user`` of a user this machine does not know.
    """
    try:
        p = Path(path).expanduser()
    except RuntimeError:  # "Could not determine home directory"
        user = str(path).split("/", 1)[0]
        raise MeshError(f"{user}: no such user on this machine (the ~ of the path)",
                        str(path)) from None
    if not p.is_absolute() and base_dir is not None:
        p = Path(base_dir) / p
    return p


def file_normals_problem(mesh: TriMesh) -> str:
    """Why a mesh read from a file has no usable normals: none in it, or ones dropped.

    >>> file_normals_problem(TriMesh(np.zeros((3, 3)), np.array([[0, 1, 2]]), None,
    ...                      {"warnings": ["the file's normals hold NaN or Inf; ignored"]}))
    "the file's normals hold NaN or Inf"
    """
    for w in mesh.info.get("warnings", []):
        if w.startswith("the file's normals") and w.endswith("; ignored"):
            return w.removesuffix("; ignored")
    return "the mesh file has no normals"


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
    mesh, key = _read_cached(path, max_triangles)
    if key not in _CACHE:  # too big to keep: nobody else holds it, no copy needed
        return mesh
    return TriMesh(
        mesh.points.copy(),
        mesh.faces.copy(),
        None if mesh.normals is None else mesh.normals.copy(),
        {**mesh.info, "warnings": list(mesh.info["warnings"]),
         **{k: {name: a.copy() for name, a in mesh.info[k].items()} for k in DATA_KEYS}},
    )


def file_arrays(path: str | Path) -> dict[str, list[str]]:
    """The names of a mesh file's point and cell arrays (what ``scalars`` may name).

    Read as :func:`read_mesh` reads (and caches) the file, without copying its arrays; the
    names are kept too (a mesh too big for the cache is not read again for them).

    Raises
    ------
    MeshError
        As :func:`read_mesh`.
    """
    try:
        names = _NAMES.get(_cache_key(Path(path), None))
    except OSError:  # no such file ...: read_mesh's error
        names = None
    if names is None:
        mesh, key = _read_cached(path, None)
        names = _NAMES[key] = {k: list(mesh.info.get(k, {})) for k in DATA_KEYS}
        while len(_NAMES) > 64:
            del _NAMES[next(iter(_NAMES))]
    return {k: list(v) for k, v in names.items()}


#: the array names of the files :func:`file_arrays` was asked about, by cache key
_NAMES: dict[tuple, dict[str, list[str]]] = {}


def _cache_key(path: Path, max_triangles: int | None) -> tuple:
    limit = triangle_limit() if max_triangles is None else int(max_triangles)
    st = path.stat()
    return (str(path.resolve()), str(path), st.st_mtime_ns, st.st_size, limit)


def _read_cached(path: str | Path, max_triangles: int | None) -> tuple[TriMesh, tuple]:
    """The mesh of a file from the cache (read now if need be), and its cache key."""
    path = Path(path)
    file = str(path)
    limit = triangle_limit() if max_triangles is None else int(max_triangles)
    # a FIFO, a device, a folder, a symlink loop or a path too long: refused before any read
    check_input_file(path, "a mesh file", MAX_MESH_BYTES, MeshError)
    if path.suffix.lower() not in SUFFIXES:
        raise MeshError(f"unknown mesh format {show(path.suffix, 40)!r}; expected one of "
                        f"{SUFFIXES}", file)
    st = path.stat()
    if st.st_size == 0:
        raise MeshError("the file is empty", file)
    key = _cache_key(path, limit)
    mesh = _CACHE.get(key)
    if mesh is None:
        t0 = time.perf_counter()
        mesh = _read(*key)
        LOG.info("read %s: %s triangles, %s vertices%s (%.0f ms)", file, f"{len(mesh.faces):,}",
                 f"{len(mesh.points):,}", ", with normals" if mesh.normals is not None else "",
                 1e3 * (time.perf_counter() - t0))
        _remember(key, mesh)
    return mesh, key


#: the keys of ``TriMesh.info`` that hold a file's data arrays (name -> numpy array): one
#: row per point, one row per face (following the triangulation and the faces dropped)
DATA_KEYS = ("point_data", "cell_data")

#: meshes read, newest last, kept while their arrays total at most CACHE_BYTES
_CACHE: OrderedDict[tuple, TriMesh] = OrderedDict()
CACHE_BYTES = 256 * 2**20


def _nbytes(mesh: TriMesh) -> int:
    n = mesh.points.nbytes + mesh.faces.nbytes
    n += sum(a.nbytes for k in DATA_KEYS for a in mesh.info.get(k, {}).values())
    return n + (0 if mesh.normals is None else mesh.normals.nbytes)


def _remember(key: tuple, mesh: TriMesh) -> None:
    _CACHE[key] = mesh
    while len(_CACHE) > 1 and sum(_nbytes(m) for m in _CACHE.values()) > CACHE_BYTES:
        _CACHE.popitem(last=False)
    if _nbytes(mesh) > CACHE_BYTES:
        _CACHE.pop(key)


def _read(resolved: str, file: str, _mtime: int, _size: int, limit: int) -> TriMesh:
    # opened without blocking and checked again: a name that became a FIFO since the stat
    data = read_input_bytes(resolved, "a mesh file", MAX_MESH_BYTES, MeshError, file)
    suffix = Path(resolved).suffix.lower()
    header = check_header(data, suffix, file, limit)
    _check_float32_range(data, suffix, header, file)
    fast = _binary_ply_triangles(data) if suffix == ".ply" else None
    if fast is not None:  # the common big file: read with numpy, as VTK would read it
        points, faces = fast
        normals, warnings = None, []
        point_data: dict[str, np.ndarray] = {}  # x, y, z only: no other property
        cell_data: dict[str, np.ndarray] = {}
        del fast, data
    else:
        if suffix == ".ply":  # VTK trusts the body's counts and indices: walk them first
            from vislight.mesh.ply_body import check_ply_body

            check_ply_body(data, file)
        elif suffix == ".vtk":  # the same for a legacy file's cell arrays
            from vislight.mesh.vtk_body import check_legacy_cells

            check_legacy_cells(data, file)
        del data
        poly = _vtk_read(resolved, suffix, file)
        points, faces, normals, warnings, point_data, cell_data = _triangles(poly, file)
        del poly  # VTK's copy of the arrays: freed before the checks allocate theirs
    try:
        points, faces, normals, more, cell_data = check_mesh_arrays(
            points, faces, normals, file, limit, cell_data)
    except MeshError as exc:
        if "NaN or Inf" in exc.message and _overflowed(resolved, suffix, header):
            n = int(np.sum(~np.all(np.isfinite(points), axis=1)))
            raise MeshError(f"{n:,} vertices have finite coordinates beyond float32's range "
                            "(|x| > 3.4e38): VTK reads them as float32, where they overflow "
                            "to Inf; scale the mesh down", file) from None
        raise
    if header.coord_type == "double":
        big = float(np.max(np.abs(points))) if len(points) else 0.0
        if big > 1e12:
            more.append(f"coordinates up to {big:.3g}: float32 on the GPU loses precision "
                        "far from the origin")
    info = {"shape": "mesh", "path": file, "warnings": warnings + more,
            "point_data": point_data, "cell_data": cell_data}
    return TriMesh(points, faces, normals, info)


#: an exponent a float32 cannot hold (|x| >= 1e39), in a text file's numbers
_HUGE_EXPONENT = re.compile(rb"\d\.?\d*[eE]\+?0*(?:39|[4-9]\d|[1-9]\d{2,})(?!\d)")
FLOAT32_MAX = float(np.finfo(np.float32).max)


def _check_float32_range(data: bytes, suffix: str, header, file: str) -> None:
    """Refuse finite coordinates beyond float32's range, which VTK's readers overflow to Inf.

    Binary PLY of doubles: its vertex block read with numpy. Text formats: a number with an
    exponent of 39 or more.
    """
    binary = header.format.startswith("stl-binary") or (
        suffix == ".ply" and b"binary_" in data[:200]) or (
        suffix == ".vtk" and b"BINARY" in data[:300].upper())
    if suffix == ".ply" and binary and header.coord_type == "double":
        with np.errstate(all="ignore"):
            xyz = _ply_vertex_block(data)
            if xyz is None:
                return
            finite = np.isfinite(xyz)
            big = finite & (np.abs(xyz) > FLOAT32_MAX)
        if np.any(big):
            n = int(np.sum(np.any(big, axis=1)))
            raise MeshError(f"{n:,} vertices have coordinates beyond float32's range "
                            f"(|x| > 3.4e38, up to {np.max(np.abs(xyz[finite])):.3g}); VTK "
                            "and the GPU hold float32, where they overflow; scale the mesh "
                            "down", file)
    elif not binary and suffix != ".vtp":
        m = _HUGE_EXPONENT.search(data)
        if m:
            line = data.count(b"\n", 0, m.start()) + 1
            raise MeshError(f"line {line}: {m.group().decode()} is beyond float32's range "
                            "(|x| > 3.4e38); VTK and the GPU hold float32, where it overflows; "
                            "scale the mesh down", file)


def _overflowed(resolved: str, suffix: str, header) -> bool:
    """True when a file whose reader gave NaN/Inf holds only finite numbers: it overflowed.

    Text formats: no ``nan``/``inf`` word in the file. Binary PLY of doubles: the vertex
    block read with numpy is finite. Only called on the error path (it reads the file again).
    """
    data = Path(resolved).read_bytes()
    if suffix == ".ply" and header.coord_type == "double" and b"binary_" in data[:200]:
        vertex = _ply_vertex_block(data)
        return vertex is not None and bool(np.all(np.isfinite(vertex)))
    if b"\x00" in data[:4096] and suffix != ".obj":
        return False  # other binary files: the NaN/Inf may be in the file
    return re.search(rb"(?i)(?<![a-z])[+-]?(nan|inf)", data) is None


#: the PLY names of the scalar types :func:`_binary_ply_triangles` reads
_PLY_FLOAT = ("float", "float32")
_PLY_COUNT = ("uchar", "uint8")
_PLY_INDEX = ("int", "int32")


def _binary_ply_triangles(data: bytes) -> tuple[np.ndarray, np.ndarray] | None:
    """Points and triangles of the commonest big PLY, read with numpy; else ``None``.

    The layout read: binary (either byte order), a ``vertex`` element of float ``x y z``
    only, then a ``face`` element of one ``list uchar int vertex_indices`` property, every
    face a triangle, and exactly the bytes that promises. That is what VTK's reader gives
    for such a file (float32 points, the indices as written; the indices are checked by
    :func:`~vislight.mesh.checks.check_mesh` either way), several times faster. Anything
    else (ASCII, doubles, normals or colours, polygons, other elements, no vertices or no
    faces, trailing bytes) returns ``None``: VTK reads it and :func:`_triangles` converts.
    Called after :func:`~vislight.mesh.headers.check_header` has accepted the header.
    """
    from vislight.mesh.headers import MAX_HEADER

    end = re.search(rb"end_header\r?\n", data[:MAX_HEADER])
    if end is None:
        return None
    try:
        lines = data[:end.start()].decode("ascii").splitlines()
    except UnicodeDecodeError:
        return None
    fmt, elements = None, []
    for line in lines[1:]:
        w = line.split()
        if not w or w[0] in ("comment", "obj_info"):
            continue
        if w[0] == "format" and len(w) == 3:
            fmt = w[1]
        elif w[0] == "element" and len(w) == 3 and w[2].isdigit():
            elements.append((w[1], int(w[2]), []))
        elif w[0] == "property" and elements:
            elements[-1][2].append(tuple(w[1:]))
        else:
            return None
    if fmt not in ("binary_little_endian", "binary_big_endian"):
        return None
    if [e[0] for e in elements] != ["vertex", "face"]:
        return None
    (_, nv, vprops), (_, nf, fprops) = elements
    if [p[1:] for p in vprops] != [("x",), ("y",), ("z",)] or any(
            p[0] not in _PLY_FLOAT for p in vprops):
        return None
    if len(fprops) != 1 or len(fprops[0]) != 4 or fprops[0][0] != "list" or (
            fprops[0][1] not in _PLY_COUNT or fprops[0][2] not in _PLY_INDEX
            or fprops[0][3] not in ("vertex_indices", "vertex_index")):
        return None
    if nv == 0 or nf == 0 or len(data) - end.end() != 12 * nv + 13 * nf:
        return None
    order = "<" if fmt == "binary_little_endian" else ">"
    xyz = np.frombuffer(data, f"{order}f4", count=3 * nv, offset=end.end())
    rows = np.frombuffer(data, np.dtype([("n", "u1"), ("i", f"{order}i4", (3,))]), count=nf,
                         offset=end.end() + 12 * nv)
    if np.any(rows["n"] != 3):
        return None
    return xyz.astype(np.float64).reshape(nv, 3), rows["i"].astype(np.int64)


def _ply_vertex_block(data: bytes):
    """The x, y, z of a binary PLY whose first element is the vertex list of scalars."""
    from vislight.mesh.headers import PLY_SIZES

    end = re.search(rb"end_header\r?\n", data)
    head = data[: end.start()].decode("ascii").splitlines()
    order = "<" if "binary_little_endian" in data[:200].decode("ascii", "replace") else ">"
    codes = {1: "i1", 2: "i2", 4: "f4", 8: "f8"}
    fields, n, in_vertex = [], 0, False
    for line in head:
        w = line.split()
        if w[:1] == ["element"]:
            if in_vertex:
                break
            in_vertex = w[1] == "vertex"
            if not in_vertex:
                return None
            n = int(w[2])
        elif in_vertex and w[:1] == ["property"]:
            if w[1] == "list":
                return None
            code = codes[PLY_SIZES[w[1]]]
            if w[1] in ("int", "uint", "int32", "uint32"):
                code = "i4"
            fields.append((w[2], order + code))
    rows = np.frombuffer(data, np.dtype(fields), count=n, offset=end.end())
    return np.stack([rows["x"], rows["y"], rows["z"]], -1).astype(float)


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
    # a legacy file's every SCALARS, VECTORS ... array, not only the first of each kind
    for kind in ("Scalars", "Vectors", "Normals", "Tensors", "ColorScalars", "TCoords", "Fields"):
        getattr(reader, f"ReadAll{kind}On", lambda: None)()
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


def _data_arrays(attributes, rows: slice, skip=None) -> dict[str, np.ndarray]:
    """The named numeric arrays of VTK point or cell data, as numpy copies.

    ``rows``: the rows kept (a polydata's cell data holds its vertices and lines first);
    ``skip``: an array left out (the normals, kept as the mesh's normals). String arrays and
    unnamed ones are left out; an array with one component is 1-D.
    """
    from vtkmodules.util.numpy_support import vtk_to_numpy

    out: dict[str, np.ndarray] = {}
    for i in range(attributes.GetNumberOfArrays()):
        array = attributes.GetArray(i)  # None for a string or other non-numeric array
        if array is None or array is skip or not array.GetName():
            continue
        values = vtk_to_numpy(array)[rows]
        out[array.GetName()] = np.array(values, copy=True)
    return out


def point_and_cell_data(poly, n_faces: int, first: int = 0,
                        skip=None) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    """A polydata's point arrays and the cell arrays of ``n_faces`` cells from ``first``."""
    return (_data_arrays(poly.GetPointData(), slice(None), skip),
            _data_arrays(poly.GetCellData(), slice(first, first + n_faces)))


def _triangles(poly, file: str):
    """Triangulate a ``vtkPolyData``.

    Returns points, faces, normals, warnings, and the point and cell arrays (name ->
    numpy array; the cell arrays one row per face returned, following the triangulation).
    """
    from vtkmodules.util.numpy_support import vtk_to_numpy

    from vislight import _vtk as vtk

    warnings: list[str] = []
    if poly.GetNumberOfPoints() == 0:
        raise MeshError("the mesh has no points", file)
    n_polys, n_strips = poly.GetNumberOfPolys(), poly.GetNumberOfStrips()
    if n_polys + n_strips == 0:
        raise MeshError("the mesh has no faces (a point cloud cannot be lit)", file)
    n = poly.GetNumberOfPoints()
    more = less = 0
    if n_polys:
        offsets = vtk_to_numpy(poly.GetPolys().GetOffsetsArray())
        sides = np.diff(offsets)
        more, less = int(np.sum(sides > 3)), int(np.sum(sides < 3))
        if more:
            warnings.append(f"triangulated {more:,} polygons with more than 3 sides")
        if less:
            warnings.append(f"dropped {less:,} faces with fewer than 3 corners")
    if n_polys and not n_strips and not more and not less:  # all triangles already: the
        # indices are checked by check_mesh, VTK's triangle filter is not needed
        cells = vtk_to_numpy(poly.GetPolys().GetConnectivityArray()).astype(np.int64)
        points = vtk_to_numpy(poly.GetPoints().GetData()).astype(float)
        normals = poly.GetPointData().GetNormals()
        # a polydata's cells are its vertices, then lines, then polygons: the polygons'
        # rows of the cell data start after the others
        data = point_and_cell_data(poly, n_polys, poly.GetNumberOfVerts()
                                   + poly.GetNumberOfLines(), normals)
        normals = None if normals is None else vtk_to_numpy(normals).astype(float)
        return points, cells.reshape(-1, 3), normals, warnings, *data
    for cells in (poly.GetPolys(), poly.GetStrips()):  # before the filter walks them
        ids = vtk_to_numpy(cells.GetConnectivityArray()) if cells.GetNumberOfCells() else None
        if ids is not None and len(ids) and (ids.min() < 0 or ids.max() >= n):
            raise MeshError(f"faces refer to vertices that do not exist (the file has {n})", file)
    # the filter passes the point data, and each cell's data to the triangles made of it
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
    data = point_and_cell_data(out, out.GetNumberOfPolys(), 0, normals)
    normals = None if normals is None else vtk_to_numpy(normals).astype(float)
    return points, cells.reshape(-1, 3), normals, warnings, *data

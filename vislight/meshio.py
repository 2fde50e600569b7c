"""Reading users' mesh files (PLY, STL, OBJ, VTK/VTP) into triangle meshes.

Reading goes through pyvista; every failure becomes a one-line
:class:`~vislight.errors.MeshError` naming the file.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from vislight.errors import MeshError
from vislight.geometry import TriMesh

#: the most triangles a mesh file may have (a guard against loading a huge file by mistake)
MAX_TRIANGLES = 5_000_000
SUFFIXES = (".ply", ".stl", ".obj", ".vtk", ".vtp")


def resolve_path(path: str, base_dir: Path | None) -> Path:
    """Resolve a mesh path relative to the scene file's folder."""
    p = Path(path).expanduser()
    if not p.is_absolute() and base_dir is not None:
        p = Path(base_dir) / p
    return p


def read_mesh(path: str | Path, max_triangles: int = MAX_TRIANGLES) -> TriMesh:
    """Read a mesh file and return its triangles, and its normals where the file has them.

    Raises
    ------
    MeshError
        For a missing, unreadable, empty or non-finite mesh, or one over ``max_triangles``.
    """
    import pyvista as pv  # the only VTK use of this module: reading files

    path = Path(path)
    file = str(path)
    if not path.exists():
        raise MeshError("no such file", file)
    if path.suffix.lower() not in SUFFIXES:
        raise MeshError(f"unknown mesh format {path.suffix!r}; expected one of {SUFFIXES}", file)
    if path.stat().st_size == 0:
        raise MeshError("the file is empty", file)
    try:
        data = pv.read(file)
    except Exception as exc:  # readers raise many kinds of errors
        raise MeshError(f"cannot read the mesh ({type(exc).__name__}: {exc})".strip(), file) from None
    if isinstance(data, pv.MultiBlock):
        data = data.combine()
    try:
        surf = data.extract_surface() if not isinstance(data, pv.PolyData) else data
        if surf.n_points == 0:
            raise MeshError("the mesh has no points", file)
        if surf.n_cells == 0 or surf.n_faces_strict == 0:
            raise MeshError("the mesh has no faces (a point cloud cannot be lit)", file)
        tri = surf.triangulate()
    except MeshError:
        raise
    except Exception as exc:
        raise MeshError(f"cannot use the mesh ({exc})", file) from None
    if tri.n_cells > max_triangles:
        raise MeshError(
            f"{tri.n_cells:,} triangles is more than the limit of {max_triangles:,}", file
        )
    faces = tri.regular_faces if tri.n_cells else np.empty((0, 3), int)
    points = np.asarray(tri.points, dtype=float)
    if not np.all(np.isfinite(points)):
        bad = int(np.sum(~np.all(np.isfinite(points), axis=1)))
        raise MeshError(f"{bad} vertices hold NaN or Inf coordinates", file)
    normals = None
    if "Normals" in tri.point_data:
        normals = np.asarray(tri.point_data["Normals"], dtype=float)
    elif tri.point_data.active_normals is not None:
        normals = np.asarray(tri.point_data.active_normals, dtype=float)
    return TriMesh(points, np.asarray(faces, dtype=np.int64), normals, {"shape": "mesh", "path": file})

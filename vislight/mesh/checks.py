"""Checks and repairs of a triangle mesh read from a user's file (numpy only).

Decisions, per problem:

- no points, no faces (a point cloud), NaN/Inf coordinates, face indices out of range,
  every face of zero area, more triangles than the limit: an error;
- some faces of zero area: dropped, with a warning;
- a closed mesh wound inward (negative signed volume): faces flipped, with a warning;
- normals in the file of the wrong count or holding NaN/Inf: ignored, with a warning.
"""

from __future__ import annotations

import numpy as np

from vislight.core.errors import MeshError
from vislight.core.geometry import bounds

#: a face whose area is below this fraction of the squared bounding-box diagonal is zero
ZERO_AREA = 1e-14


#: faces handled at once by the chunked loops (cache-sized gathers, small temporaries)
CHUNK = 1 << 18


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    out = np.empty_like(a)
    out[:, 0] = a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1]
    out[:, 1] = a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2]
    out[:, 2] = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    return out


def face_vectors(points: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(p1 - p0) x (p2 - p0)`` per face (twice the area, along the normal), in chunks.

    Also returns ``p0 . ((p1 - p0) x (p2 - p0))`` per face, which equals
    ``p0 . (p1 x p2)``: six times the signed volume of the tetrahedron with the origin,
    so the enclosed volume comes without gathering the points again.
    """
    out = np.empty((len(faces), 3))
    vol6 = np.empty(len(faces))
    for i in range(0, len(faces), CHUNK):
        f = faces[i:i + CHUNK]
        p0 = points[f[:, 0]]
        fv = _cross(points[f[:, 1]] - p0, points[f[:, 2]] - p0)
        out[i:i + CHUNK] = fv
        vol6[i:i + CHUNK] = np.einsum("ij,ij->i", p0, fv)
    return out, vol6


def signed_volume(points: np.ndarray, faces: np.ndarray) -> float:
    """Signed volume enclosed by a closed triangle mesh (positive when wound outward)."""
    total = 0.0
    for i in range(0, len(faces), CHUNK):
        f = faces[i:i + CHUNK]
        p0 = points[f[:, 0]]
        total += float(np.einsum("ij,ij->", p0, _cross(points[f[:, 1]], points[f[:, 2]])))
    return total / 6.0


def is_closed(faces: np.ndarray) -> bool:
    """True when every edge is shared by exactly two faces (a closed surface).

    One sort of the edges as single int64 keys (``lo * n + hi``): sorted, a closed mesh's
    keys come in pairs, equal within each pair and different from the next pair.
    """
    faces = np.asarray(faces)
    if len(faces) == 0:
        return False
    n = int(faces.max()) + 1
    m = len(faces)
    keys = np.empty(faces.size, np.int64)
    for j in range(3):  # one column at a time, into its own block: no big temporaries
        lo, hi = faces[:, j], faces[:, (j + 1) % 3]
        np.multiply(np.minimum(lo, hi), n, out=keys[j * m:(j + 1) * m], dtype=np.int64)
        keys[j * m:(j + 1) * m] += np.maximum(lo, hi)
    keys.sort(kind="stable")  # a merge sort: fast on the runs a file's faces come in
    if len(keys) % 2:
        return False
    first, second = keys[0::2], keys[1::2]
    return bool(np.array_equal(first, second) and np.all(second[:-1] != first[1:]))


def check_mesh(
    points: np.ndarray,
    faces: np.ndarray,
    normals: np.ndarray | None,
    file: str,
    max_triangles: int,
) -> tuple[np.ndarray, np.ndarray, np.ndarray | None, list[str]]:
    """Validate and repair a triangle mesh.

    Parameters
    ----------
    points : ndarray, shape (N, 3)
    faces : ndarray, shape (M, 3)
        Triangles (already triangulated).
    normals : ndarray or None
        Point normals from the file.
    file : str
        The file name, for errors.
    max_triangles : int
        The most triangles allowed.

    Returns
    -------
    points, faces, normals, warnings
        The repaired mesh and what was done to it (one sentence each).

    Raises
    ------
    MeshError
        For problems that cannot be repaired (see the module docstring).
    """
    return check_mesh_arrays(points, faces, normals, file, max_triangles)[:4]


def check_mesh_arrays(
    points: np.ndarray,
    faces: np.ndarray,
    normals: np.ndarray | None,
    file: str,
    max_triangles: int,
    cell_data: dict[str, np.ndarray] | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray | None, list[str], dict[str, np.ndarray]]:
    """:func:`check_mesh`, with the file's cell arrays following the faces kept.

    ``cell_data``: name -> an array with one row per face of ``faces``. The points are
    never dropped or re-ordered (point arrays need no help); the faces of zero area are
    dropped, and their rows with them. Returns the cell arrays after the four values of
    :func:`check_mesh`.
    """
    with np.errstate(all="ignore"):  # huge coordinates: the results are checked below
        return _check_mesh(points, faces, normals, file, max_triangles, cell_data or {})


def _check_mesh(points, faces, normals, file, max_triangles, cell_data):
    warnings: list[str] = []
    points = np.asarray(points, dtype=float).reshape(-1, 3)
    faces = np.asarray(faces, dtype=np.int64).reshape(-1, 3)
    if len(points) == 0:
        raise MeshError("the mesh has no points", file)
    if len(faces) == 0:
        raise MeshError("the mesh has no faces (a point cloud cannot be lit)", file)
    if len(faces) > max_triangles:
        raise MeshError(
            f"{len(faces):,} triangles is more than the limit of {max_triangles:,} "
            "(VISLIGHT_MAX_TRIANGLES)",
            file,
        )
    finite = np.all(np.isfinite(points), axis=1)
    if not np.all(finite):
        raise MeshError(f"{int(np.sum(~finite))} vertices hold NaN or Inf coordinates", file)
    if faces.min() < 0 or faces.max() >= len(points):
        bad = int(np.sum(np.any((faces < 0) | (faces >= len(points)), axis=1)))
        raise MeshError(
            f"{bad} faces refer to vertices that do not exist (the file has {len(points)})", file
        )
    low, high = bounds(points)
    extent = float(np.linalg.norm(high - low))
    fv, vol6 = face_vectors(points, faces)
    area2 = np.sqrt(np.einsum("ij,ij->i", fv, fv))
    zero = area2 <= ZERO_AREA * max(extent, 1e-300) ** 2
    if np.all(zero):
        raise MeshError(f"all {len(faces):,} faces have zero area (nothing to light)", file)
    if np.any(zero):
        warnings.append(f"dropped {int(zero.sum()):,} of {len(faces):,} faces with zero area")
        faces = faces[~zero]
        fv, vol6 = fv[~zero], vol6[~zero]
        cell_data = {name: values[~zero] for name, values in cell_data.items()}
    if normals is not None:
        normals = np.asarray(normals, dtype=float)
        if normals.shape != points.shape:
            warnings.append(
                f"the file's normals ({len(normals)}) do not match its points ({len(points)}); "
                "ignored"
            )
            normals = None
        elif not np.all(np.isfinite(normals)):
            warnings.append("the file's normals hold NaN or Inf; ignored")
            normals = None
    # six times the signed volume; the closedness sort only where its answer is used
    if np.sum(vol6) < 0 and is_closed(faces):
        faces = faces[:, [0, 2, 1]]
        warnings.append("the faces are wound inward (negative signed volume); flipped outward")
        if normals is not None:
            corner = normals[faces[:, 0]]
            if np.einsum("ij,ij->", fv, corner) > 0:  # they follow the inward winding
                normals = -normals
                warnings.append("the file's normals pointed inward too; flipped")
    return points, faces, normals, warnings, cell_data

"""Normals computed from the faces (numpy only).

Face normals by the cross product of two edges; vertex normals as the area-weighted
(the un-normalised cross products summed) or angle-weighted average of the faces around
each vertex.
"""

from __future__ import annotations

import numpy as np

from vislight.transforms import unit


def face_normals(points: np.ndarray, faces: np.ndarray, normalize: bool = True) -> np.ndarray:
    """Face normals ``(e1 x e2)``; un-normalised their length is twice the face area."""
    p = points[faces]
    n = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    return unit(n) if normalize else n


def vertex_normals(points: np.ndarray, faces: np.ndarray, weighting: str = "area") -> np.ndarray:
    """Vertex normals averaged from the faces around each vertex.

    Parameters
    ----------
    weighting : {"area", "angle"}
        ``"area"`` weights each face by its area, ``"angle"`` by the corner angle at the
        vertex (Thürmer and Wüthrich), which does not depend on how the faces are split.

    Returns
    -------
    ndarray
        Unit normals; vertices in no face (or only in degenerate faces) get zero.
    """
    fn = face_normals(points, faces, normalize=False)
    acc = np.zeros_like(points, dtype=float)
    if weighting == "area":
        for k in range(3):
            np.add.at(acc, faces[:, k], fn)
    elif weighting == "angle":
        un = unit(fn)
        p = points[faces]
        for k in range(3):
            a = p[:, (k + 1) % 3] - p[:, k]
            b = p[:, (k + 2) % 3] - p[:, k]
            ang = np.arctan2(np.linalg.norm(np.cross(a, b), axis=1), np.sum(a * b, axis=1))
            np.add.at(acc, faces[:, k], un * ang[:, None])
    else:
        raise ValueError(f"unknown weighting {weighting!r}; expected 'area' or 'angle'")
    return unit(acc)

"""The exact normals of a transformed surface: the one definition every measurement uses.

Built without the inverse transpose, so that it can judge it: take two tangents ``t1, t2``
of the object's surface at a point (perpendicular to its exact object-space normal ``n``),
move them with the model matrix like any other vector, and cross them:
``sign(det M) * (M t1) x (M t2)`` is perpendicular to the transformed surface and points
outward (the sign undoes a mirror's flip).

Examples
--------
>>> import numpy as np
>>> m = np.diag([1.0, 1.0, 3.0, 1.0])
>>> n = np.array([[0.0, 0.6, 0.8]])
>>> np.round(exact_world_normals(m, n), 4)  # the inverse transpose's direction: (0, 0.6, 0.8/3)
array([[0.    , 0.9138, 0.4061]])
"""

from __future__ import annotations

import numpy as np

from vislight.core.transforms import check_finite, orientation, unit


def tangents(normals: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit tangents per normal, with ``t1 x t2 = n`` for unit ``n``.

    Zero normals give zero tangents.
    """
    n = unit(np.asarray(normals, dtype=float))
    # the coordinate axis least aligned with n is never parallel to it
    axis = np.zeros_like(n)
    axis[np.arange(len(n)), np.argmin(np.abs(n), axis=1)] = 1.0
    t1 = unit(np.cross(n, axis))
    t2 = np.cross(n, t1)
    return t1, t2


def exact_world_normals(m: np.ndarray, object_normals: np.ndarray) -> np.ndarray:
    """Unit outward normals of the transformed surface, from transformed tangents.

    Where the matrix collapses the tangent plane (a flattened object's rim) or the object
    normal is zero (a cone apex with ``apex = "zero"``) the result is the zero vector.
    """
    a = np.asarray(m, dtype=float)[:3, :3]
    check_finite(a)
    t1, t2 = tangents(object_normals)
    n = np.cross(t1 @ a.T, t2 @ a.T) * orientation(a)
    scale = max(float(np.abs(a).max()), 1e-300) ** 2
    length = np.linalg.norm(n, axis=1)
    n[length <= 1e-12 * scale] = 0.0
    return unit(n)

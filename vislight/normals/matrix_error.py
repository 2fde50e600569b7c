"""How wrong each normal matrix is on a transformed object, per vertex (numpy only).

The exact normal of the transformed surface is built without the inverse transpose: take
two tangents ``t1, t2`` of the object's surface at a vertex (perpendicular to its exact
object-space normal ``n``), move them with the model matrix like any other vector, and
cross them: ``sign(det M) * (M t1) x (M t2)`` is perpendicular to the transformed surface
and points outward (the sign undoes a mirror's flip). Each normal matrix of
:data:`~vislight.core.transforms.NORMAL_MATRIX_MODES` is then measured against that direction:

- ``"model"`` (the lecture's naive ``mat3(M)``) is exact only for a scaled orthogonal M;
- ``"inverse-transpose"`` agrees to rounding (``(M t1) x (M t2) = cof(M) (t1 x t2)``);
- ``"inverse-transpose-unnormalized"`` has the same *direction*, so the same angle error;
  what it gets wrong is the *length* ``|inv(M).T n| != 1``, which scales ``n . l``: see
  :attr:`NormalError.intensity`.

The object-space normal that goes through the matrix is the mesh's own (analytic or
computed), so for ``normals = "computed"`` the error includes the vertex-normal error.

Examples
--------
>>> from vislight.scene import Scene
>>> from vislight.core.geometry import build
>>> scene = Scene(objects=[{"shape": "sphere", "transform": {"scale": [1, 1, 3]}}])
>>> obj = scene.objects[0]
>>> mesh = build(obj, 16)
>>> round(float(angle_errors(obj, mesh, "model").max()), 1)
53.1
>>> float(angle_errors(obj, mesh, "inverse-transpose").max()) < 1e-9
True
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vislight.core.geometry import TriMesh, build
from vislight.core.transforms import (
    NORMAL_MATRIX_MODES,
    angle_between_deg,
    normal_matrix,
    object_matrix,
    unit,
)
from vislight.normals.exact import exact_world_normals, tangents  # noqa: F401 (re-exported)


def analytic_object_normals(obj, mesh: TriMesh, resolution: int | None = None) -> np.ndarray:
    """The exact object-space unit normals of ``obj``'s surface at the mesh vertices.

    Sphere, torus and plane: from the vertex positions. Cylinder and cone (whose rims and
    apex carry several normals on one position): the geometry module's analytic normals
    (the mesh's own when ``normals = "analytic"``, else a rebuild at ``resolution``, or the
    object's resolution). A triangle mesh file has no analytic surface: its own normals
    stand for it, so only the normal matrix is measured.
    """
    p = np.asarray(mesh.points, dtype=float)
    if obj.shape == "sphere":
        return unit(p)
    if obj.shape == "torus":
        ring = np.zeros_like(p)
        ring[:, :2] = unit(p[:, :2]) * obj.radius
        return unit(p - ring)
    if obj.shape == "plane":
        return np.tile([0.0, 0.0, 1.0], (len(p), 1))
    if obj.shape == "mesh" or obj.normals == "analytic":
        if mesh.normals is None:
            raise ValueError("the mesh has no normals to measure")
        return unit(np.asarray(mesh.normals, dtype=float))
    res = resolution if resolution is not None else obj.resolution
    if res == "auto":
        raise ValueError('resolution = "auto": pass the resolution the mesh was built with')
    ref = build(obj, int(res))
    if ref.points.shape != p.shape or not np.allclose(ref.points, p):
        raise ValueError("the mesh does not match the object's tessellation at that resolution")
    return unit(ref.normals)


@dataclass(frozen=True)
class NormalError:
    """The error of one normal matrix on one object, per vertex and summarised."""

    mode: str
    angle: np.ndarray
    """(N,) degrees between the transformed mesh normal and the exact normal (0 where
    undefined, see ``valid``)."""
    valid: np.ndarray
    """(N,) bool: the exact normal and the transformed one are both defined."""
    length: np.ndarray
    """(N,) ``|N n|``: the length the normal matrix gives a unit mesh normal."""
    intensity: np.ndarray
    """(N,) relative error of ``n . l`` from that length: ``|length - 1|`` for the
    unnormalised mode, 0 for the modes the renderer re-normalises."""

    @property
    def mean(self) -> float:
        """Mean angle error over the valid vertices, degrees."""
        return float(self.angle[self.valid].mean()) if self.valid.any() else 0.0

    @property
    def max(self) -> float:
        """Largest angle error, degrees."""
        return float(self.angle[self.valid].max()) if self.valid.any() else 0.0

    @property
    def max_intensity(self) -> float:
        """Largest relative ``n . l`` error from the normal's length."""
        return float(self.intensity[self.valid].max()) if self.valid.any() else 0.0


def normal_error(obj, mesh: TriMesh, mode: str = "model", matrix: np.ndarray | None = None,
                 resolution: int | None = None) -> NormalError:
    """Measure one normal matrix on one object.

    Parameters
    ----------
    obj : SceneObject
        The object (its shape, and its transform unless ``matrix`` is given).
    mesh : TriMesh
        Its object-space mesh (what the renderer draws).
    mode : str
        One of :data:`~vislight.core.transforms.NORMAL_MATRIX_MODES`.
    matrix : ndarray, optional
        A 4x4 model matrix to use instead of the object's.
    resolution : int, optional
        The mesh's resolution, for cylinders and cones with computed normals.
    """
    if mode not in NORMAL_MATRIX_MODES:
        raise ValueError(f"unknown normal matrix mode {mode!r}; expected {NORMAL_MATRIX_MODES}")
    m = object_matrix(obj) if matrix is None else np.asarray(matrix, dtype=float)
    exact = exact_world_normals(m, analytic_object_normals(obj, mesh, resolution))
    n_mesh = unit(np.asarray(mesh.normals, dtype=float))
    got = n_mesh @ normal_matrix(m, mode).T
    length = np.linalg.norm(got, axis=1)
    valid = (np.linalg.norm(exact, axis=1) > 0) & (length > 0)
    angle = np.where(valid, angle_between_deg(got, exact), 0.0)
    if mode == "inverse-transpose-unnormalized":
        intensity = np.where(valid, np.abs(length - 1.0), 0.0)
    else:
        intensity = np.zeros(len(length))
    return NormalError(mode, angle, valid, length, intensity)


def angle_errors(obj, mesh: TriMesh, mode: str = "model") -> np.ndarray:
    """Per-vertex angle error (degrees) of normal matrix ``mode`` on ``obj``'s mesh.

    The simple entry point for colouring normals by their error: ``(N,)`` float64, 0 where
    the exact normal is undefined (never NaN). See :func:`normal_error` for the rest.
    """
    return normal_error(obj, mesh, mode).angle


def naive_error_bound_deg(m: np.ndarray) -> float:
    """The largest angle between ``M n`` and ``inv(M).T n`` over all unit ``n``, degrees.

    For singular values ``s1 >= s3`` of M the worst normal gives
    ``arctan((s1/s3 - s3/s1) / 2)``: 0 exactly for a scaled orthogonal matrix.
    """
    s = np.linalg.svd(np.asarray(m, dtype=float)[:3, :3], compute_uv=False)
    if s[-1] <= 0:
        return 90.0
    k = float(s[0] / s[-1])
    return float(np.degrees(np.arctan((k - 1.0 / k) / 2.0)))

"""Model matrices and the matrices that transform normals (numpy only).

The lecture's last slide: an orthogonal matrix may transform normals, a non-orthogonal one
(non-uniform scaling, shear) may not; normals need the inverse transpose. The cofactor
matrix ``cof(M) = det(M) * inv(M).T`` gives the same directions without dividing by
``det(M)``, so the normal matrix stays defined as an object is flattened.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vislight.core.errors import VislightError

#: every normal matrix :func:`normal_matrix` builds (the third is the transform lab's)
NORMAL_MATRIX_MODES = ("inverse-transpose", "model", "inverse-transpose-unnormalized")
#: the ones a scene can choose (``[shading].normal_matrix``)
SCENE_NORMAL_MATRIX_MODES = NORMAL_MATRIX_MODES[:2]


def rotation_xyz(degrees: np.ndarray | list[float]) -> np.ndarray:
    """Return the 3x3 rotation about x, then y, then z (``Rz @ Ry @ Rx``)."""
    ax, ay, az = np.radians(np.asarray(degrees, dtype=float))
    cx, sx, cy, sy, cz, sz = np.cos(ax), np.sin(ax), np.cos(ay), np.sin(ay), np.cos(az), np.sin(az)
    rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return rz @ ry @ rx


def shear_matrix(shear: np.ndarray | list[float]) -> np.ndarray:
    """Return the 3x3 shear ``x += xy*y + xz*z, y += yz*z`` for ``shear = (xy, xz, yz)``."""
    xy, xz, yz = (float(v) for v in shear)
    return np.array([[1.0, xy, xz], [0.0, 1.0, yz], [0.0, 0.0, 1.0]])


def compose(
    scale=(1.0, 1.0, 1.0),
    shear=(0.0, 0.0, 0.0),
    rotate=(0.0, 0.0, 0.0),
    translate=(0.0, 0.0, 0.0),
) -> np.ndarray:
    """Return the 4x4 ``M = T * R * H * S``: scale, then shear, rotate, translate.

    Examples
    --------
    >>> float(compose(scale=(1, 1, 3))[2, 2])
    3.0
    """
    m = np.eye(4)
    with np.errstate(over="ignore", invalid="ignore"):  # absurd values: checked by the caller
        m[:3, :3] = rotation_xyz(rotate) @ shear_matrix(shear) @ np.diag(np.asarray(scale, float))
    m[:3, 3] = np.asarray(translate, dtype=float)
    return m


def transform_matrix(transform) -> np.ndarray:
    """Return the 4x4 matrix of a scene ``[objects.transform]`` table."""
    if transform.matrix is not None:
        return np.asarray(transform.matrix, dtype=float)
    return compose(transform.scale, transform.shear, transform.rotate, transform.translate)


def object_matrix(obj) -> np.ndarray:
    """Return the object's full model matrix: its transform, then a move to ``center``."""
    m = transform_matrix(obj.transform)
    t = np.eye(4)
    t[:3, 3] = obj.center
    return t @ m


def cofactor(a: np.ndarray) -> np.ndarray:
    """Return the cofactor matrix of a 3x3 matrix (``det(a) * inv(a).T`` when invertible).

    Its columns are cross products of the columns of ``a``, so it is exact and defined for
    singular matrices too.
    """
    c0, c1, c2 = a[:, 0], a[:, 1], a[:, 2]
    return np.stack([np.cross(c1, c2), np.cross(c2, c0), np.cross(c0, c1)], axis=1)


@dataclass(frozen=True)
class MatrixReport:
    """What a model matrix does to shapes and normals."""

    det: float
    condition: float
    rank: int
    orthogonal: bool
    """A rotation or mirror, possibly times a uniform scale: normals survive ``M``."""
    mirrors: bool
    flattens: bool

    def summary(self) -> str:
        """Return a one-line description."""
        kind = []
        if self.orthogonal:
            kind.append("orthogonal (up to a uniform scale)")
        if self.mirrors:
            kind.append("mirrors")
        if self.flattens:
            kind.append(f"flattens (rank {self.rank})")
        if not kind:
            kind.append("non-orthogonal: normals need the inverse transpose")
        return f"det {self.det:.4g}, condition {self.condition:.3g}, " + ", ".join(kind)


def analyze(m: np.ndarray) -> MatrixReport:
    """Report det, condition number, rank and kind of the 3x3 part of ``m``."""
    a = np.asarray(m, dtype=float)[:3, :3]
    check_finite(a)
    s = np.linalg.svd(a, compute_uv=False)
    smax = float(s[0])
    tol = max(smax, 1e-300) * 1e-12
    rank = int(np.sum(s > tol))
    det = float(np.linalg.det(a))
    cond = float(smax / s[-1]) if s[-1] > tol else float("inf")
    ortho = bool(rank == 3 and (s[0] - s[-1]) <= 1e-9 * s[0])
    return MatrixReport(det, cond, rank, ortho, det < 0 and rank == 3, rank < 3)


def check_finite(a: np.ndarray, what: str = "matrix") -> None:
    """Raise a clear error if the matrix holds NaN or Inf."""
    if not np.all(np.isfinite(a)):
        raise VislightError(f"the {what} holds NaN or Inf; expected finite numbers")


def check_renderable(m: np.ndarray) -> MatrixReport:
    """Accept a model matrix that can be drawn and lit (rank 3, or rank 2: a flat shape).

    Raises
    ------
    VislightError
        On NaN/Inf, rank 1 or 0 (a line or a point has no normal), or a projective last row.
    """
    m = np.asarray(m, dtype=float)
    check_finite(m)
    if m.shape == (4, 4) and not np.allclose(m[3], [0, 0, 0, 1]):
        raise VislightError("the last row must be [0, 0, 0, 1] (no projective transforms)")
    rep = analyze(m)
    if rep.rank < 2:
        raise VislightError(
            f"the matrix has rank {rep.rank}: it squashes the object to a "
            f"{'line' if rep.rank == 1 else 'point'}, which has no normal to light"
        )
    return rep


def normal_matrix(m: np.ndarray, mode: str = "inverse-transpose") -> np.ndarray:
    """Return the 3x3 matrix that maps object-space normals to world space.

    Parameters
    ----------
    m : ndarray
        The 4x4 (or 3x3) model matrix.
    mode : {"inverse-transpose", "model", "inverse-transpose-unnormalized"}
        ``"inverse-transpose"``: ``inv(M).T``, computed as ``cof(M) / det(M)``; when M is
        singular or nearly so (``|det| <= 1e-12 * max|M_ij|**3``, a flattened object) the
        cofactor matrix scaled to unit (Frobenius) norm and to the sign of ``det``, which
        keeps the directions and their outward orientation (so a mirrored, nearly flat
        object still has outward normals). ``"model"``: the naive ``mat3(M)``, as the
        lecture's shader does. ``"inverse-transpose-unnormalized"`` is the same matrix as
        ``"inverse-transpose"``; the name says the caller skips re-normalisation (the
        renderer then lights with ``|inv(M).T n| != 1``).

    Raises
    ------
    VislightError
        On NaN or Inf, or when the cofactor matrix is zero (rank < 2).

    Examples
    --------
    >>> import numpy as np
    >>> round(float(normal_matrix(np.diag([1.0, 1.0, 3.0]))[2, 2]), 12)
    0.333333333333
    """
    a = np.asarray(m, dtype=float)[:3, :3]
    if mode not in NORMAL_MATRIX_MODES:
        raise ValueError(f"unknown normal matrix mode {mode!r}; expected {NORMAL_MATRIX_MODES}")
    check_finite(a)
    if mode == "model":
        return a.copy()
    cof = cofactor(a)
    det = float(np.linalg.det(a))
    scale = float(np.abs(a).max()) or 1.0
    if abs(det) > 1e-12 * scale**3:
        return cof / det
    norm = float(np.linalg.norm(cof))
    if norm == 0.0 or not np.isfinite(norm):
        raise VislightError("the matrix has rank < 2: no normal direction survives it")
    return cof * (orientation(a) / norm)


def orientation(m: np.ndarray) -> float:
    """Return -1.0 when the 3x3 part of ``m`` mirrors (``det < 0``), else 1.0.

    The renderer flips its front-face test with this sign (a mirror reverses the triangle
    winding) and :func:`normal_matrix` keeps it for nearly singular matrices, so both
    agree on which side is outside.
    """
    return -1.0 if float(np.linalg.det(np.asarray(m, dtype=float)[:3, :3])) < 0.0 else 1.0


def transform_points(m: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Apply a 4x4 affine matrix to ``(N, 3)`` points."""
    m = np.asarray(m, dtype=float)
    return points @ m[:3, :3].T + m[:3, 3]


def transform_normals(
    m: np.ndarray, normals: np.ndarray, mode: str = "inverse-transpose", normalize: bool = True
) -> np.ndarray:
    """Transform ``(N, 3)`` normals by the normal matrix of ``mode``, re-normalised."""
    out = normals @ normal_matrix(m, mode).T
    if normalize:
        out = unit(out)
    return out


def unit(v: np.ndarray) -> np.ndarray:
    """Normalise vectors along the last axis; zero vectors stay zero (never NaN)."""
    v = np.asarray(v)
    if v.ndim and v.shape[-1] == 3 and v.dtype.kind == "f":
        # 3-vectors: the same sum of squares, ((x^2 + y^2) + z^2), as np.linalg.norm gives
        # bit for bit, without its reduction over a short axis (5x faster for 5M rows)
        x, y, z = v[..., 0], v[..., 1], v[..., 2]
        s = x * x
        s += y * y
        s += z * z
        n = (np.sqrt(s, out=s) if v.ndim > 1 else np.sqrt(s))[..., None]  # (one vector: a scalar)
    else:
        n = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.divide(v, n, out=np.zeros_like(v, dtype=float), where=n > 0)


def angle_between_deg(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Angle in degrees between vector rows (robust near 0 and 180 degrees)."""
    au, bu = unit(a), unit(b)
    cross = np.linalg.norm(np.cross(au, bu), axis=-1)
    dot = np.sum(au * bu, axis=-1)
    return np.degrees(np.arctan2(cross, dot))

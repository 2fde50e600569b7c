"""A ray against a triangle mesh: the nearest intersection, the one the eye sees.

The probe asks which surface point a pixel shows. That is the intersection of the pixel's
ray with the triangles nearest to the eye. VTK's ``vtkCellPicker`` does not always answer
that: among the cells the ray meets it keeps the one whose parametric coordinates are
"most inside" before it compares depths, so where the ray runs along an edge or through a
vertex (every hit is on a border: inside by 0 or outside by round-off, ~1e-17) a far
triangle can win over a near one by round-off alone (the back of a sphere through its
front pole). Here depth decides first; how far inside a triangle the hit is only breaks
ties between hits at the same depth (the triangles that share the edge or vertex).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: a hit this far outside a triangle (in barycentric weight) still counts: a ray along a
#: shared edge or through a shared vertex meets the neighbours, never the gap between them
EDGE_TOL = 1e-9

#: hits whose ray parameters differ by less than this (relative) are at the same depth
DEPTH_TOL = 1e-9


@dataclass(frozen=True)
class RayHit:
    """The nearest intersection of a ray with a mesh."""

    t: float
    """The ray parameter: the point is ``origin + t * direction``."""
    face: int
    """The triangle's index in ``faces``."""
    weights: np.ndarray
    """Barycentric weights of the point in the triangle's three vertices (sum 1, >= 0)."""
    point: np.ndarray
    """The point, ``weights @ points[faces[face]]`` (on the triangle)."""


class Triangles:
    """Triangles prepared for many rays: their bounding balls (float64).

    Parameters
    ----------
    points : array_like (n, 3)
        The mesh's vertices.
    faces : array_like (m, 3)
        Vertex indices of the triangles.
    """

    def __init__(self, points, faces):
        self.points = np.asarray(points, float)
        self.faces = np.asarray(faces, np.int64).reshape(-1, 3)
        a, b, c = (self.points[self.faces[:, i]] for i in range(3))
        # a ball around each triangle: a ray that meets the triangle passes through it
        self.centre = (a + b + c) / 3.0
        r2 = [np.einsum("ij,ij->i", p - self.centre, p - self.centre) for p in (a, b, c)]
        self.radius = np.sqrt(np.maximum(np.maximum(r2[0], r2[1]), r2[2]))

    def __len__(self) -> int:
        return len(self.faces)

    def nearest_hit(self, origin, direction, t_min: float = 0.0,
                    t_max: float = np.inf) -> RayHit | None:
        """The ray's nearest hit: see :func:`nearest_hit`."""
        o = np.asarray(origin, float)
        d = np.asarray(direction, float)
        dn = np.linalg.norm(d)
        if len(self) == 0 or dn == 0.0:
            return None
        # only the triangles whose ball the ray's line passes through (exact: a hit point
        # is inside the ball), then Moller-Trumbore on those
        to_c = self.centre - o
        ww = np.einsum("ij,ij->i", to_c, to_c)
        along = to_c @ (d / dn)
        off2 = ww - along * along  # squared distance of the centre from the ray's line
        near = np.flatnonzero(off2 <= (self.radius * (1.0 + 1e-9)) ** 2 + 1e-12 * ww)
        if len(near) == 0:
            return None
        corners = self.points[self.faces[near]]
        a, e1, e2 = corners[:, 0], corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]
        pv = np.cross(d, e2)
        det = np.einsum("ij,ij->i", e1, pv)
        # edge-on (the ray in the triangle's plane) and degenerate triangles: no hit
        scale = np.linalg.norm(e1, axis=1) * np.linalg.norm(e2, axis=1) * dn
        ok = np.abs(det) > 1e-14 * np.maximum(scale, np.finfo(float).tiny)
        inv = np.zeros_like(det)
        inv[ok] = 1.0 / det[ok]
        s = o - a
        u = np.einsum("ij,ij->i", s, pv) * inv
        q = np.cross(s, e1)
        v = (q @ d) * inv
        t = np.einsum("ij,ij->i", e2, q) * inv
        inside = np.minimum(np.minimum(u, v), 1.0 - u - v)  # < 0: outside by that much
        ok &= (inside >= -EDGE_TOL) & (t >= t_min) & (t <= t_max)
        if not ok.any():
            return None
        idx = np.flatnonzero(ok)
        t_near = t[idx].min()
        same = idx[t[idx] <= t_near + DEPTH_TOL * max(1.0, abs(t_near))]
        k = int(same[np.argmax(inside[same])])
        w = np.clip([1.0 - u[k] - v[k], u[k], v[k]], 0.0, None)
        w = w / w.sum()
        return RayHit(float(t[k]), int(near[k]), w, w @ corners[k])


def nearest_hit(origin, direction, points, faces, t_min: float = 0.0,
                t_max: float = np.inf) -> RayHit | None:
    """The intersection of a ray with triangles nearest to the ray's origin.

    Möller-Trumbore in float64 against every triangle at once (those whose bounding ball
    the ray misses skipped first). Of the hits with ``t_min <= t <= t_max`` the smallest
    ``t`` wins; hits at the same depth (within :data:`DEPTH_TOL`: a ray along a shared
    edge, through a shared vertex, or coincident triangles) go to the triangle the point
    is deepest inside. For many rays against one mesh, build :class:`Triangles` once.

    Parameters
    ----------
    origin, direction : array_like (3,)
        The ray ``origin + t * direction`` (``direction`` need not be a unit vector; ``t``
        is in its units).
    points : array_like (n, 3)
        The mesh's vertices.
    faces : array_like (m, 3)
        Vertex indices of the triangles.
    t_min, t_max : float
        The part of the ray that counts (a pick ray: 0 at the near clipping plane, 1 at
        the far one).

    Returns
    -------
    RayHit or None
        None when the ray misses every triangle (edge-on triangles are never hit).

    >>> pts = [[-1, -1, 0], [1, -1, 0], [0, 1, 0], [-1, -1, -2], [1, -1, -2], [0, 1, -2]]
    >>> hit = nearest_hit([0, 0, 5], [0, 0, -1], pts, [[3, 4, 5], [0, 1, 2]])
    >>> hit.face, float(hit.t), hit.point.tolist()
    (1, 5.0, [0.0, 0.0, 0.0])
    >>> nearest_hit([5, 0, 5], [0, 0, -1], pts, [[0, 1, 2]]) is None
    True
    """
    return Triangles(points, faces).nearest_hit(origin, direction, t_min, t_max)

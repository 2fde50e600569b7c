"""Normals: computed from the faces, exact on the analytic surfaces (numpy only).

Computed normals follow the lecture's recipe, the cross product of two edges per face,
then averaged per vertex: area-weighted (the un-normalised cross products summed) or
angle-weighted (each face by its corner angle at the vertex). :func:`compute_normals` also
welds coincident vertices first (a UV seam is not an edge of the surface) and splits
vertices at sharp edges, where the faces on the two sides meet at more than a feature
angle, so each side keeps its own normal.

Exact normals come from the analytic surfaces: :class:`Surface` evaluates the outward
unit normal at any point of a sphere, cylinder, cone, torus or plane (object space; the
shapes of :mod:`vislight.core.geometry`), and its parametric form gives finite-difference
normals, an independent check of the normals "by symmetry" that the builders store.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vislight.core.geometry import PART_BOTTOM, PART_SURFACE, PART_TOP, TriMesh
from vislight.core.transforms import unit


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross product of ``(N, 3)`` arrays (several times faster than ``np.cross``)."""
    out = np.empty(np.broadcast_shapes(a.shape, b.shape), dtype=np.result_type(a, b, np.float32))
    out[..., 0] = a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1]
    out[..., 1] = a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2]
    out[..., 2] = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    return out


def face_normals(points: np.ndarray, faces: np.ndarray, normalize: bool = True) -> np.ndarray:
    """Face normals ``(e1 x e2)``; un-normalised their length is twice the face area."""
    points = np.asarray(points, float)
    faces = np.asarray(faces)
    p0 = points[faces[:, 0]]
    n = cross(points[faces[:, 1]] - p0, points[faces[:, 2]] - p0)
    return unit(n) if normalize else n


def corner_weights(points: np.ndarray, faces: np.ndarray, weighting: str = "area") -> np.ndarray:
    """The contribution of each face corner to its vertex normal, shape ``(M, 3, 3)``.

    ``"area"``: the face's un-normalised normal (twice its area) at each corner;
    ``"angle"``: the unit face normal times the corner angle.
    """
    fn = face_normals(points, faces, normalize=False)
    if weighting == "area":
        return np.repeat(fn[:, None, :], 3, axis=1)
    if weighting != "angle":
        raise ValueError(f"unknown weighting {weighting!r}; expected 'area' or 'angle'")
    un = unit(fn)
    p = points[faces]
    out = np.empty((len(faces), 3, 3))
    for k in range(3):
        a = p[:, (k + 1) % 3] - p[:, k]
        b = p[:, (k + 2) % 3] - p[:, k]
        ang = np.arctan2(np.linalg.norm(np.cross(a, b), axis=1), np.sum(a * b, axis=1))
        out[:, k] = un * ang[:, None]
    return out


def _accumulate(index: np.ndarray, values: np.ndarray, n: int) -> np.ndarray:
    """Sum ``values (K, 3)`` into ``n`` rows by ``index`` (bincount: much faster than add.at)."""
    return np.stack([np.bincount(index, values[:, j], minlength=n) for j in range(3)], -1)


def vertex_normals(points: np.ndarray, faces: np.ndarray, weighting: str = "area") -> np.ndarray:
    """Vertex normals averaged from the faces around each vertex (no welding, no splitting).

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
    faces = np.asarray(faces)
    if weighting == "area":  # the same face vector at all three corners: no (M, 3, 3) array
        fn = face_normals(points, faces, normalize=False)
        acc = sum(_accumulate(faces[:, k], fn, len(points)) for k in range(3))
    else:
        w = corner_weights(points, faces, weighting)
        acc = _accumulate(faces.ravel(), w.reshape(-1, 3), len(points))
    return unit(acc)


def weld(points: np.ndarray, tolerance: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Merge vertices closer than ``tolerance`` (default 1e-9 of the bounding box diagonal).

    Returns
    -------
    first : ndarray
        For each welded vertex, the index of one original vertex at its position.
    inverse : ndarray
        For each original vertex, its welded index.
    """
    points = np.asarray(points, float)
    if len(points) == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    if tolerance is None:
        diag = float(np.linalg.norm(points.max(0) - points.min(0)))
        tolerance = max(diag, 1e-300) * 1e-9
    key = np.round((points - points.min(0)) / tolerance).astype(np.int64)
    # rows in lexicographic order (x, then y, then z), ties in index order: the same groups
    # and order as np.unique(key, axis=0), several times faster than its structured sort
    order = np.lexsort((key[:, 2], key[:, 1], key[:, 0]))
    ks = key[order]
    start = np.ones(len(order), bool)
    start[1:] = np.any(ks[1:] != ks[:-1], axis=1)
    first = order[start]
    inverse = np.empty(len(order), np.int64)
    inverse[order] = np.cumsum(start) - 1
    return first, inverse


def _components(n: int, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Connected components of ``n`` nodes joined by edges ``a[i] - b[i]``: a label per node.

    Hooking and pointer jumping: each round, the root of every edge's larger label hooks to
    its smaller one, then pointers jump until each node holds its root. Edges whose ends
    already share a root are dropped (they stay settled), and the jumps only visit the
    nodes that still move, so a pole's long fan does not cost passes over the whole mesh.
    """
    lab = np.arange(n)
    while len(a):
        la, lb = lab[a], lab[b]
        open_ = la != lb
        if not open_.any():
            break
        a, b, la, lb = a[open_], b[open_], la[open_], lb[open_]
        np.minimum.at(lab, np.maximum(la, lb), np.minimum(la, lb))
        moving = np.flatnonzero(lab != lab[lab])
        while len(moving):
            lab[moving] = lab[lab[moving]]
            moving = moving[lab[moving] != lab[lab[moving]]]
    return lab


def edge_pairs(faces: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Interior edges shared by exactly two faces.

    Returns
    -------
    f : ndarray, shape (E, 2)
        The two faces of each edge.
    k : ndarray, shape (E, 2)
        The corner of each face where the edge starts (it runs from corner k to k+1).
    same_direction : ndarray of bool, shape (E,)
        True where both faces run the edge the same way: their windings disagree.
    """
    faces = np.asarray(faces)
    a = faces.ravel()
    b = faces[:, [1, 2, 0]].ravel()
    n = int(faces.max()) + 1 if faces.size else 1
    key = np.minimum(a, b).astype(np.int64) * n + np.maximum(a, b)
    order = np.argsort(key)
    key_s = key[order]
    start = np.ones(len(order), bool)
    start[1:] = key_s[1:] != key_s[:-1]
    gid = np.cumsum(start) - 1
    size = np.bincount(gid)
    two = size[gid] == 2
    first = start & two
    i0 = order[first]
    i1 = order[np.flatnonzero(first) + 1]
    f = np.stack([i0 // 3, i1 // 3], 1)
    k = np.stack([i0 % 3, i1 % 3], 1)
    same = a[i0] == a[i1]
    return f, k, same


def compute_normals(
    mesh: TriMesh,
    weighting: str = "area",
    feature_angle: float | None = 30.0,
    weld_vertices: bool = True,
) -> TriMesh:
    """Normals from the faces, with vertices split at sharp edges.

    Parameters
    ----------
    mesh : TriMesh
        Points and faces (its normals are ignored).
    weighting : {"area", "angle"}
        How the faces around a vertex are weighted.
    feature_angle : float or None
        Faces sharing an edge whose normals differ by more than this (degrees) do not
        share vertex normals there: the vertex is split. ``None`` (or 180) splits nothing.
        Edges of more than two faces, and edges where the windings of the two faces
        disagree, are always split.
    weld_vertices : bool
        Merge coincident vertices first, so seams of the tessellation (a sphere's
        ``theta = 0 = 2 pi`` column, a cylinder's rims) are judged by the angle alone.

    Returns
    -------
    TriMesh
        A new mesh (more vertices where split, fewer where welded) with unit normals;
        ``info["source"]`` gives, per new vertex, an original vertex at the same position.

    Examples
    --------
    >>> from vislight.core.geometry import cylinder
    >>> c = cylinder(resolution=8)  # 45 degrees between side faces, 90 at the rims
    >>> sharp, smooth = compute_normals(c, feature_angle=60), compute_normals(c, feature_angle=None)
    >>> c.n_points, sharp.n_points, smooth.n_points
    (54, 50, 34)
    """
    points = np.asarray(mesh.points, float)
    faces = np.asarray(mesh.faces, np.int64)
    if weld_vertices:
        first, inverse = weld(points)
        src = first
        faces_w = inverse[faces]
    else:
        src = np.arange(len(points))
        faces_w = faces
    pts_w = points[src]
    # area weighting: each corner adds its face's un-normalised normal; no (M, 3, 3) array
    fn_raw = face_normals(pts_w, faces_w, normalize=False)
    w = corner_weights(pts_w, faces_w, weighting) if weighting != "area" else None
    info = {**{k: v for k, v in mesh.info.items() if k not in ("part", "uv")},
            "normals": "computed", "weighting": weighting, "feature_angle": feature_angle}
    if feature_angle is None or feature_angle >= 180.0:
        feature_angle = 180.0
    corners = len(faces_w) * 3
    f, k, same = edge_pairs(faces_w)
    if feature_angle >= 180.0:
        smooth = ~same
    else:
        fn = unit(fn_raw)
        cosang = np.einsum("ij,ij->i", fn[f[:, 0]], fn[f[:, 1]])
        del fn
        smooth = (cosang >= np.cos(np.radians(feature_angle)) - 1e-12) & ~same
        del cosang
    f, k = f[smooth], k[smooth]
    del smooth, same
    # the edge runs k -> k+1 in face 0 and k' -> k'+1 in face 1, opposite ways: corner k of
    # face 0 is the vertex at corner k'+1 of face 1, and the other way round
    ca = np.concatenate([f[:, 0] * 3 + k[:, 0], f[:, 0] * 3 + (k[:, 0] + 1) % 3])
    cb = np.concatenate([f[:, 1] * 3 + (k[:, 1] + 1) % 3, f[:, 1] * 3 + k[:, 1]])
    del f, k
    lab = _components(corners, ca, cb)
    del ca, cb
    # each label is the smallest corner of its component, which holds it itself: the roots,
    # ascending, are np.unique(lab) and its first occurrences; no sort needed
    rep = np.flatnonzero(lab == np.arange(corners))
    relabel = np.empty(corners, np.int64)
    relabel[rep] = np.arange(len(rep))
    inv = relabel[lab]
    del lab, relabel
    corner_vertex = faces_w.ravel()
    new_pts = pts_w[corner_vertex[rep]]
    if w is None:
        corner_label = inv.reshape(-1, 3)
        acc = sum(_accumulate(corner_label[:, j], fn_raw, len(rep)) for j in range(3))
    else:
        acc = _accumulate(inv, w.reshape(-1, 3), len(rep))
    normals = unit(acc)
    info["source"] = src[corner_vertex[rep]]
    return TriMesh(new_pts, inv.reshape(-1, 3).astype(np.int64), normals, info)


# -- the analytic surfaces ---------------------------------------------------------------


@dataclass(frozen=True)
class Surface:
    """An analytic surface in object space, as :mod:`vislight.core.geometry` tessellates it.

    Parameters
    ----------
    shape : {"sphere", "cylinder", "cone", "torus", "plane"}
    radius, height, tube_radius : float
        As in the scene's ``[[objects]]``.
    size : tuple of float
        The plane's size.
    """

    shape: str
    radius: float = 0.5
    height: float = 1.0
    tube_radius: float = 0.15
    size: tuple = (1.0, 1.0)

    ANALYTIC = ("sphere", "cylinder", "cone", "torus", "plane")

    @classmethod
    def of(cls, obj) -> Surface | None:
        """The analytic surface of a scene object, or None for a mesh file."""
        if obj.shape not in cls.ANALYTIC:
            return None
        return cls(obj.shape, float(obj.radius), float(obj.height), float(obj.tube_radius),
                   tuple(float(x) for x in obj.size))

    @property
    def scale(self) -> float:
        """A length of the order of the object's size (for tolerances)."""
        return max(self.radius, self.height, self.tube_radius, *self.size, 1e-300)

    # -- parametric form -------------------------------------------------------------
    def point(self, part: int, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """The surface point of ``part`` (a ``PART_*`` code) at parameters ``(u, v)``.

        Parameters are those of ``TriMesh.info["uv"]``: sphere ``(theta, phi)``;
        cylinder side ``(theta, z)``, cone side ``(theta, t)`` with ``t`` 0 at the base
        and 1 at the apex; caps and the cone's base ``(rho, theta)``; torus
        ``(u around the axis, v around the tube)``; plane ``(x, y)``.
        """
        u, v = np.asarray(u, float), np.asarray(v, float)
        r, h = self.radius, self.height
        if part in (PART_TOP, PART_BOTTOM):
            z = h / 2 if part == PART_TOP else -h / 2
            return np.stack([u * np.cos(v), u * np.sin(v), np.full_like(u, z)], -1)
        if self.shape == "sphere":
            return r * np.stack([np.sin(v) * np.cos(u), np.sin(v) * np.sin(u), np.cos(v)], -1)
        if self.shape == "cylinder":
            return np.stack([r * np.cos(u), r * np.sin(u), v], -1)
        if self.shape == "cone":
            rr = r * (1.0 - v)
            return np.stack([rr * np.cos(u), rr * np.sin(u), -h / 2 + h * v], -1)
        if self.shape == "torus":
            rr = r + self.tube_radius * np.cos(v)
            return np.stack([rr * np.cos(u), rr * np.sin(u), self.tube_radius * np.sin(v)], -1)
        if self.shape == "plane":
            return np.stack([u, v, np.zeros_like(u)], -1)
        raise ValueError(f"no parametric form for {self.shape!r}")

    def orientation(self, part: int) -> float:
        """+1 where ``dP/du x dP/dv`` points outward for this parametrisation, else -1.

        The sphere's ``(theta, phi)`` runs from the north pole down, so its cross product
        points in; the bottom cap's ``(rho, theta)`` gives +z, its outside is -z.
        """
        if part == PART_BOTTOM or (self.shape == "sphere" and part == PART_SURFACE):
            return -1.0
        return 1.0

    def finite_difference_normals(self, part: int, u: np.ndarray, v: np.ndarray,
                                  step: float = 1e-6) -> np.ndarray:
        """Unit normals ``dP/du x dP/dv`` by central differences of :meth:`point`.

        Zero where the parametrisation is singular (the sphere's poles, a cone's apex, a
        cap's centre).
        """
        u, v = np.asarray(u, float), np.asarray(v, float)
        du = (self.point(part, u + step, v) - self.point(part, u - step, v)) / (2 * step)
        dv = (self.point(part, u, v + step) - self.point(part, u, v - step)) / (2 * step)
        n = np.cross(du, dv) * self.orientation(part)
        length = np.linalg.norm(n, axis=-1)
        scale = np.linalg.norm(du, axis=-1) * np.linalg.norm(dv, axis=-1)
        n[length <= 1e-6 * np.maximum(scale, 1e-300)] = 0.0
        n[scale <= 1e-12 * self.scale**2] = 0.0
        return unit(n)

    # -- exact normals at points -----------------------------------------------------
    def exact_normals(self, points: np.ndarray, near: np.ndarray | None = None,
                      tolerance: float = 1e-6) -> tuple[np.ndarray, np.ndarray]:
        """The exact outward unit normal at (or next to) each point, object space.

        Parameters
        ----------
        points : ndarray, shape (N, 3)
            Points on (or close to) the surface.
        near : ndarray, shape (N, 3), optional
            A normal to choose by where a point lies on two pieces (a cylinder's rim is on
            the side and on a cap): the piece whose normal is closest to it wins. Without
            it, the side wins.
        tolerance : float
            Relative to the object's size: how close counts as "on" a piece.

        Returns
        -------
        normals : ndarray, shape (N, 3)
        defined : ndarray of bool, shape (N,)
            False where the surface has no normal (a cone's apex).
        """
        p = np.asarray(points, float)
        n = len(p)
        tol = tolerance * self.scale
        defined = np.ones(n, bool)
        x, y, z = p[:, 0], p[:, 1], p[:, 2]
        rho = np.hypot(x, y)
        radial = unit(np.stack([x, y, np.zeros(n)], -1))
        if self.shape == "sphere":
            out = unit(p)
            defined = np.linalg.norm(p, axis=1) > tol
            return out, defined
        if self.shape == "plane":
            return np.tile([0.0, 0.0, 1.0], (n, 1)), defined
        if self.shape == "torus":
            out = unit(p - self.radius * radial)
            return out, defined & (np.linalg.norm(out, axis=1) > 0)
        r, h = self.radius, self.height
        big = np.full(n, np.inf)
        if self.shape == "cylinder":
            side_n = radial
            d_side = np.where(np.abs(z) <= h / 2 + tol, np.abs(rho - r), big)
            d_top = np.where(rho <= r + tol, np.abs(z - h / 2), big)
            d_bot = np.where(rho <= r + tol, np.abs(z + h / 2), big)
        elif self.shape == "cone":
            slant = float(np.hypot(r, h)) or 1.0
            side_n = unit(radial * (h / slant) + np.array([0.0, 0.0, r / slant]))
            d_side = np.abs(h * (rho - r) + r * (z + h / 2)) / slant
            d_top = big
            d_bot = np.where(rho <= r + tol, np.abs(z + h / 2), big)
            apex = np.linalg.norm(p - np.array([0.0, 0.0, h / 2]), axis=1) <= tol
            defined &= ~apex
        else:
            raise ValueError(f"no exact normals for {self.shape!r}")
        cands = np.stack([side_n, np.tile([0.0, 0.0, 1.0], (n, 1)),
                          np.tile([0.0, 0.0, -1.0], (n, 1))], 1)
        dist = np.stack([d_side, d_top, d_bot], 1)
        ok = dist <= dist.min(axis=1, keepdims=True) + tol
        if near is not None:
            score = np.einsum("nkj,nj->nk", cands, unit(np.asarray(near, float)))
        else:
            score = np.array([1.0, 0.0, 0.0])[None, :].repeat(n, 0)
        score = np.where(ok, score, -np.inf)
        pick = np.argmax(score, axis=1)
        out = cands[np.arange(n), pick]
        defined &= np.linalg.norm(out, axis=1) > 0
        return out, defined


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

from vislight.core.geometry import PART_BOTTOM, PART_SURFACE, PART_TOP, TriMesh, bounds
from vislight.core.transforms import unit

#: rows handled at once by the chunked loops (2-3x faster than whole 5M-row arrays)
CHUNK = 1 << 18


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
    n = np.empty((len(faces), 3))
    for i in range(0, len(faces), CHUNK):  # in chunks: the gathers stay in cache
        f = faces[i:i + CHUNK]
        p0 = points[f[:, 0]]
        n[i:i + CHUNK] = cross(points[f[:, 1]] - p0, points[f[:, 2]] - p0)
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


def weld(points: np.ndarray, tolerance: float | None = None,
         ordered: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Merge vertices closer than ``tolerance`` (default 1e-9 of the bounding box diagonal).

    ``ordered``: the welded vertices in lexicographic order of position (as
    ``np.unique(axis=0)``); without it, in the order of their first vertex (one sort of a
    hash of the position, faster; the groups and each group's first vertex are the same).
    That order keeps the file's locality: faces that were near in memory stay near, so
    the gathers of :func:`compute_normals` stay in cache.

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
    low, high = bounds(points)
    if tolerance is None:
        diag = float(np.linalg.norm(high - low))
        tolerance = max(diag, 1e-300) * 1e-9
    key = np.round((points - low) / tolerance).astype(np.int64)
    if not ordered:
        found = _weld_by_hash(key)
        if found is not None:
            return found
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


def _weld_by_hash(key: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """Groups of equal rows of ``key`` by one stable sort of a hash; None on a collision."""
    with np.errstate(over="ignore"):
        h = (key[:, 0] * np.int64(-7046029254386353131)) ^ (key[:, 1] * np.int64(
            0x9E3779B97F4A7C15 - 2**64)) ^ (key[:, 2] * np.int64(0x632BE59BD9B4E019))
    order = np.argsort(h, kind="stable")  # stable: each group's first is its lowest index
    hs = h[order]
    start = np.ones(len(order), bool)
    start[1:] = hs[1:] != hs[:-1]
    # within a run of equal hashes every key must be equal too: compare each vertex after a
    # run's first with the one before it (only those rows are gathered: few, usually)
    dup = np.flatnonzero(~start[1:]) + 1
    if np.any(key[order[dup]] != key[order[dup - 1]]):
        return None  # two positions share a hash: the ordered path decides
    group = np.empty(len(order), np.int64)  # each vertex's group, numbered in hash order
    group[order] = np.cumsum(start) - 1
    first = order[start]  # each group's lowest vertex (the sort is stable)
    # renumber the groups by their first vertex: no second sort, a running count will do
    is_first = np.zeros(len(order), bool)
    is_first[first] = True
    rank = np.cumsum(is_first) - 1
    return np.flatnonzero(is_first), rank[first[group]]


def _components(n: int, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Connected components of ``n`` nodes joined by edges ``a[i] - b[i]``: a label per node.

    Hooking and pointer jumping: each round, the root of every edge's larger label hooks to
    its smaller one, then pointers jump until each node holds its root. Edges whose ends
    already share a root are dropped (they stay settled), and the jumps only visit the
    nodes that still move, so a pole's long fan does not cost passes over the whole mesh.
    """
    lab = np.arange(n, dtype=np.int32 if n < 2**31 else np.int64)
    if len(a):  # the first round: every label is its node, every edge open
        np.minimum.at(lab, np.maximum(a, b), np.minimum(a, b))
        moving = np.flatnonzero(lab != lab[lab])
        while len(moving):
            lab[moving] = lab[lab[moving]]
            moving = moving[lab[moving] != lab[lab[moving]]]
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
    faces = np.ascontiguousarray(faces)
    i0, i1, same = _edge_corners(faces)
    f = np.stack([i0 // 3, i1 // 3], 1)
    k = np.stack([i0 % 3, i1 % 3], 1)
    return f, k, same


def _edge_corners(faces: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`edge_pairs` as corners: ``i0, i1`` (``3 * face + k``) start each shared edge.

    One sort of the edges as int64 keys ``lo * n + hi``, written a column at a time; groups
    of exactly two found from the group starts alone (no counting). Indices come back as
    32-bit integers where they fit.
    """
    a = faces.ravel()  # corner i = 3 * face + k starts the edge k -> k + 1 (a view)
    m = len(faces)
    n = int(faces.max()) + 1 if faces.size else 1
    key = np.empty(a.size, np.int64)  # edge k of every face in block k: contiguous writes
    for j in range(3):  # one column at a time: no (3M,) temporaries of both ends
        lo, hi = faces[:, j], faces[:, (j + 1) % 3]
        np.multiply(np.minimum(lo, hi), n, out=key[j * m:(j + 1) * m], dtype=np.int64)
        key[j * m:(j + 1) * m] += np.maximum(lo, hi)
    # stable: a merge sort that runs along the stretches already in order (a file's faces
    # mostly come in order: each block is nearly sorted), 4-10x faster than the default
    # here, and no slower on shuffled faces; ties (the two faces of an edge) in face order
    order = np.argsort(key, kind="stable")
    key = key[order]
    start = np.ones(len(order) + 2, bool)  # start[i]: sorted edge i opens a group
    start[1:len(order)] = key[1:] != key[:-1]
    del key
    # groups of exactly two: a start, a non-start, then a start (or the end)
    first = np.flatnonzero(start[:-2] & ~start[1:-1] & start[2:])
    del start
    index = np.int32 if a.size < 2**31 else np.int64
    p0 = order[first].astype(index)
    p1 = order[first + 1].astype(index)
    del order, first
    # block position p = k * m + face back to the corner 3 * face + k
    i0 = (p0 % m) * 3 + p0 // m
    i1 = (p1 % m) * 3 + p1 // m
    return i0, i1, a[i0] == a[i1]


#: corner 3f + k -> the next corner of the same face, 3f + (k + 1) % 3, by k
_NEXT_STEP = np.array([1, 1, -2], np.int8)


def _next_corner(c: np.ndarray) -> np.ndarray:
    """The next corner of the same face: ``3f + k`` -> ``3f + (k + 1) % 3``."""
    return c + _NEXT_STEP[c % 3].astype(c.dtype)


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
    # 32-bit indices where they fit: half the memory traffic of the gathers below
    small = len(points) < 2**31 and 3 * len(mesh.faces) < 2**31
    index = np.int32 if small else np.int64
    faces = np.asarray(mesh.faces).astype(index, copy=False)
    if weld_vertices:
        first, inverse = weld(points, ordered=False)
        src = first
        faces_w = inverse.astype(index, copy=False)[faces]
    else:
        src = np.arange(len(points))
        faces_w = faces
    pts_w = points[src]
    # area weighting: each corner adds its face's un-normalised normal; no (M, 3, 3) array
    fn_raw = face_normals(pts_w, faces_w, normalize=False)
    w = corner_weights(pts_w, faces_w, weighting) if weighting != "area" else None
    info = {**{k: v for k, v in mesh.info.items() if k not in ("part", "uv", "point_data")},
            "normals": "computed", "weighting": weighting, "feature_angle": feature_angle}
    if feature_angle is None or feature_angle >= 180.0:
        feature_angle = 180.0
    corners = len(faces_w) * 3
    i0, i1, same = _edge_corners(np.ascontiguousarray(faces_w))
    if feature_angle >= 180.0:
        smooth = ~same
    else:
        # the angle test in float32 (half the memory traffic of the gathers); edges within
        # 1e-5 of the threshold are decided again in float64
        fn = unit(fn_raw).astype(np.float32)
        cosang = np.empty(len(i0), np.float32)
        for i in range(0, len(i0), CHUNK):
            cosang[i:i + CHUNK] = np.einsum("ij,ij->i", fn[i0[i:i + CHUNK] // 3],
                                            fn[i1[i:i + CHUNK] // 3])
        del fn
        threshold = np.cos(np.radians(feature_angle)) - 1e-12
        near = np.flatnonzero(np.abs(cosang - threshold) < 1e-5)
        smooth = cosang >= threshold
        if len(near):
            n0, n1 = unit(fn_raw[i0[near] // 3]), unit(fn_raw[i1[near] // 3])
            smooth[near] = np.einsum("ij,ij->i", n0, n1) >= threshold
        smooth &= ~same
        del cosang
    i0, i1 = i0[smooth], i1[smooth]
    del smooth, same
    # the edge runs k -> k+1 in face 0 and k' -> k'+1 in face 1, opposite ways: corner k of
    # face 0 is the vertex at corner k'+1 of face 1, and the other way round
    ca = np.concatenate([i0, _next_corner(i0)])
    cb = np.concatenate([_next_corner(i1), i1])
    del i0, i1
    lab = _components(corners, ca, cb)
    del ca, cb
    # each label is the smallest corner of its component, which holds it itself: the roots,
    # ascending, are np.unique(lab) and its first occurrences; no sort needed
    rep = np.flatnonzero(lab == np.arange(corners, dtype=lab.dtype))
    relabel = np.empty(corners, index)
    relabel[rep] = np.arange(len(rep), dtype=index)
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
    new_faces = inv.reshape(-1, 3).astype(np.int64)
    if mesh.info.get("point_data"):
        new_pts, new_faces, normals = _follow_point_data(mesh, faces, new_pts, new_faces,
                                                         normals, info)
    return TriMesh(new_pts, new_faces, normals, info)


def _follow_point_data(mesh: TriMesh, faces, new_pts, new_faces, normals, info: dict):
    """Carry a mesh file's point arrays (``info["point_data"]``) to the new vertices.

    Welding merged coincident vertices whose data may differ (a seam of the data): each new
    vertex is split again by the original vertices of its corners, every copy with the
    same normal (the shading is unchanged) and its own vertex's data. Without point data
    (or with nothing welded) the mesh is as it was.
    """
    data = mesh.info["point_data"]
    n = len(mesh.points)
    pair = new_faces * n + np.asarray(faces, np.int64)  # (new vertex, original vertex)
    keys, inverse = np.unique(pair.ravel(), return_inverse=True)
    vertex, original = keys // n, keys % n
    if len(keys) != len(new_pts):
        new_pts, normals = new_pts[vertex], normals[vertex]
        new_faces = inverse.reshape(-1, 3).astype(np.int64)
    else:  # one original vertex per new vertex: only the order of np.unique differs
        original = np.empty(len(new_pts), np.int64)
        original[vertex] = keys % n
    info["source"] = original
    info["point_data"] = {name: np.asarray(values)[original] for name, values in data.items()}
    return new_pts, new_faces, normals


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


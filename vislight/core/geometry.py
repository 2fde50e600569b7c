"""Triangle meshes of the scene's shapes, with analytic normals (numpy only).

Each builder returns a :class:`TriMesh` in object space. Normals come "by symmetry", as
the lecture derives them: the sphere's normal is its normalised position, the cylinder's
is radial on the side and axial on the caps (rim vertices are duplicated so each keeps its
own normal), the cone's follows the slope, with a choice at the apex.

Axes: the cylinder, cone and torus have their axis along +z, centred on the origin
(``z`` from ``-height/2`` to ``+height/2``; the cone's apex at ``+height/2``); the sphere's
poles are on the z axis; the plane lies in z = 0 facing +z.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from vislight.core.transforms import unit

#: codes of ``TriMesh.info["part"]``: which piece of the analytic surface a vertex is on
PART_SURFACE, PART_TOP, PART_BOTTOM, PART_APEX = 0, 1, 2, 3


@dataclass
class TriMesh:
    """A triangle mesh: ``points (N, 3)``, ``faces (M, 3)`` and ``normals (N, 3)``."""

    points: np.ndarray
    faces: np.ndarray
    normals: np.ndarray | None = None
    #: what the mesh is; for analytic shapes also per-vertex ``"part"`` (a ``PART_*`` code)
    #: and ``"uv"`` (the surface parameters of that part, see :mod:`vislight.normals.computed`)
    info: dict = field(default_factory=dict)

    @property
    def n_points(self) -> int:
        """Number of vertices."""
        return int(self.points.shape[0])

    @property
    def n_faces(self) -> int:
        """Number of triangles."""
        return int(self.faces.shape[0])

    def face_normals(self) -> np.ndarray:
        """Unit face normals by the cross product of two edges (zero for degenerate faces)."""
        p = self.points[self.faces]
        return unit(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]))


def _grid_faces(rows: int, cols: int, offset: int = 0) -> np.ndarray:
    """Two triangles per cell of a (rows+1) x (cols+1) vertex grid, counter-clockwise."""
    r, c = np.meshgrid(np.arange(rows), np.arange(cols), indexing="ij")
    a = (r * (cols + 1) + c).ravel() + offset
    b = a + 1
    d = a + cols + 1
    e = d + 1
    return np.concatenate([np.stack([a, b, e], 1), np.stack([a, e, d], 1)])


def along_segments(resolution: int, length: float, circumference: float) -> int:
    """Segments along an axis so that cells are about square (at least 1)."""
    if circumference <= 0:
        return 1
    return max(1, int(round(resolution * length / circumference)))


def sphere(radius: float = 0.5, resolution: int = 64) -> TriMesh:
    """A UV sphere: ``resolution`` segments around, ``resolution // 2`` from pole to pole.

    The normal at every vertex is the normalised position (exact).
    """
    n_around = max(3, int(resolution))
    n_along = max(2, n_around // 2)
    theta = np.linspace(0.0, 2 * np.pi, n_around + 1)
    phi = np.linspace(0.0, np.pi, n_along + 1)
    ph, th = np.meshgrid(phi, theta, indexing="ij")
    normals = np.stack([np.sin(ph) * np.cos(th), np.sin(ph) * np.sin(th), np.cos(ph)], -1)
    normals = normals.reshape(-1, 3)
    # exact poles (sin(pi) is not exactly 0)
    normals[: n_around + 1] = (0.0, 0.0, 1.0)
    normals[-(n_around + 1) :] = (0.0, 0.0, -1.0)
    faces = _grid_faces(n_along, n_around)
    # drop the degenerate half of each pole cell
    p0 = faces // (n_around + 1)
    keep = ~(np.all(p0 == 0, axis=1) | np.all(p0 == n_along, axis=1))
    faces = faces[keep]
    p = faces // (n_around + 1)
    degenerate = ((p == 0).sum(1) >= 2) | ((p == n_along).sum(1) >= 2)
    faces = faces[~degenerate]
    # outward winding: the grid goes +theta then +phi (down from +z), which is clockwise
    # seen from outside; flip.
    faces = faces[:, [0, 2, 1]]
    uv = np.stack([th.ravel(), ph.ravel()], -1)
    info = {"shape": "sphere", "part": np.zeros(len(uv), np.int8), "uv": uv}
    return TriMesh(radius * normals, faces.astype(np.int64), normals.copy(), info)


def _disk(radius: float, z: float, n: int, up: bool, offset: int) -> tuple:
    theta = np.linspace(0.0, 2 * np.pi, n + 1)[:-1]
    rim = np.stack([radius * np.cos(theta), radius * np.sin(theta), np.full(n, z)], -1)
    pts = np.vstack([[0.0, 0.0, z], rim])
    nz = 1.0 if up else -1.0
    normals = np.tile([0.0, 0.0, nz], (n + 1, 1))
    i = np.arange(n)
    tri = np.stack([np.zeros(n, int), 1 + i, 1 + (i + 1) % n], 1)
    if not up:
        tri = tri[:, [0, 2, 1]]
    uv = np.vstack([[0.0, 0.0], np.stack([np.full(n, radius), theta], -1)])  # (rho, theta)
    return pts, tri + offset, normals, uv


def cylinder(radius: float = 0.5, height: float = 1.0, resolution: int = 64,
             caps: bool = True) -> TriMesh:
    """A cylinder along z with radial side normals and axial cap normals.

    The rim vertices are duplicated: the side copy carries the radial normal, the cap copy
    the axial one, so the edge stays sharp.
    """
    n = max(3, int(resolution))
    rows = along_segments(n, height, 2 * np.pi * radius)
    theta = np.linspace(0.0, 2 * np.pi, n + 1)
    z = np.linspace(-height / 2, height / 2, rows + 1)
    zz, th = np.meshgrid(z, theta, indexing="ij")
    side_n = np.stack([np.cos(th), np.sin(th), np.zeros_like(th)], -1).reshape(-1, 3)
    side_p = np.stack([radius * np.cos(th), radius * np.sin(th), zz], -1).reshape(-1, 3)
    faces = [_grid_faces(rows, n)]
    pts, nrm = [side_p], [side_n]
    uvs = [np.stack([th.ravel(), zz.ravel()], -1)]
    parts = [np.full(len(side_p), PART_SURFACE, np.int8)]
    if caps:
        off = len(side_p)
        for z0, up in ((height / 2, True), (-height / 2, False)):
            p, f, nn, uv = _disk(radius, z0, n, up, off)
            pts.append(p)
            faces.append(f)
            nrm.append(nn)
            uvs.append(uv)
            parts.append(np.full(len(p), PART_TOP if up else PART_BOTTOM, np.int8))
            off += len(p)
    info = {"shape": "cylinder", "part": np.concatenate(parts), "uv": np.vstack(uvs)}
    return TriMesh(np.vstack(pts), np.vstack(faces).astype(np.int64), np.vstack(nrm), info)


def cone(radius: float = 0.5, height: float = 1.0, resolution: int = 64,
         apex: str = "split", base: bool = True) -> TriMesh:
    """A cone along z, apex at ``+height/2``, with the slope normal on its side.

    Parameters
    ----------
    apex : {"split", "shared", "zero"}
        The normal at the apex, where the surface has none (the lecture's example of a
        normal that is not unique): ``"split"`` gives each segment its own apex vertex with
        that segment's normal (at the segment's middle angle); ``"shared"`` one apex vertex
        with the average of the side normals (the axis); ``"zero"`` one apex vertex with a
        zero normal (what a naive average of opposite normals gives).
    """
    n = max(3, int(resolution))
    slant = float(np.hypot(radius, height))
    rows = along_segments(n, slant, 2 * np.pi * radius)
    theta = np.linspace(0.0, 2 * np.pi, n + 1)
    # side normal from the slope: (h cos t, h sin t, r) / slant
    nr, nz = (height / slant, radius / slant) if slant > 0 else (1.0, 0.0)
    t = np.linspace(0.0, 1.0, rows + 1)[:-1]  # rings from the base up, apex excluded
    tt, th = np.meshgrid(t, theta, indexing="ij")
    r = radius * (1.0 - tt)
    side_p = np.stack([r * np.cos(th), r * np.sin(th), -height / 2 + height * tt], -1)
    side_p = side_p.reshape(-1, 3)
    side_n = np.stack([nr * np.cos(th), nr * np.sin(th), np.full_like(th, nz)], -1)
    side_n = side_n.reshape(-1, 3)
    faces = [_grid_faces(rows - 1, n)] if rows > 1 else []
    top = (rows - 1) * (n + 1)  # first vertex of the last ring
    off = len(side_p)
    i = np.arange(n)
    if apex == "split":
        mid = theta[:-1] + np.pi / n
        ap_p = np.tile([0.0, 0.0, height / 2], (n, 1))
        ap_n = np.stack([nr * np.cos(mid), nr * np.sin(mid), np.full(n, nz)], -1)
        tri = np.stack([top + i, top + i + 1, off + i], 1)
    elif apex in ("shared", "zero"):
        ap_p = np.array([[0.0, 0.0, height / 2]])
        ap_n = np.array([[0.0, 0.0, 1.0 if apex == "shared" else 0.0]])
        tri = np.stack([top + i, top + i + 1, np.full(n, off)], 1)
    else:
        raise ValueError(f"unknown apex mode {apex!r}; expected split, shared or zero")
    faces.append(tri)
    pts, nrm = [side_p, ap_p], [side_n, ap_n]
    ap_uv = np.stack([mid, np.ones(n)], -1) if apex == "split" else np.array([[0.0, 1.0]])
    uvs = [np.stack([th.ravel(), tt.ravel()], -1), ap_uv]
    parts = [np.full(len(side_p), PART_SURFACE, np.int8), np.full(len(ap_p), PART_APEX, np.int8)]
    if base:
        p, f, nn, uv = _disk(radius, -height / 2, n, False, off + len(ap_p))
        pts.append(p)
        faces.append(f)
        nrm.append(nn)
        uvs.append(uv)
        parts.append(np.full(len(p), PART_BOTTOM, np.int8))
    info = {"shape": "cone", "apex": apex, "apex_index": off, "apex_count": len(ap_p),
            "part": np.concatenate(parts), "uv": np.vstack(uvs)}
    return TriMesh(np.vstack(pts), np.vstack(faces).astype(np.int64), np.vstack(nrm), info)


def torus(radius: float = 0.5, tube_radius: float = 0.15, resolution: int = 64) -> TriMesh:
    """A torus around z: ``resolution`` segments around the axis, about square cells."""
    n = max(3, int(resolution))
    m = max(3, along_segments(n, 2 * np.pi * tube_radius, 2 * np.pi * radius))
    u = np.linspace(0.0, 2 * np.pi, n + 1)
    v = np.linspace(0.0, 2 * np.pi, m + 1)
    vv, uu = np.meshgrid(v, u, indexing="ij")
    normals = np.stack([np.cos(vv) * np.cos(uu), np.cos(vv) * np.sin(uu), np.sin(vv)], -1)
    ring = np.stack([np.cos(uu), np.sin(uu), np.zeros_like(uu)], -1)
    pts = radius * ring + tube_radius * normals
    faces = _grid_faces(m, n)
    uv = np.stack([uu.ravel(), vv.ravel()], -1)
    info = {"shape": "torus", "part": np.zeros(len(uv), np.int8), "uv": uv}
    return TriMesh(pts.reshape(-1, 3), faces.astype(np.int64), normals.reshape(-1, 3), info)


def plane(size=(1.0, 1.0), resolution: int = 16) -> TriMesh:
    """A rectangle in z = 0 facing +z, ``resolution`` cells along its longer side."""
    sx, sy = float(size[0]), float(size[1])
    n = max(1, int(resolution))
    nx = n if sx >= sy else max(1, int(round(n * sx / max(sy, 1e-300))))
    ny = n if sy >= sx else max(1, int(round(n * sy / max(sx, 1e-300))))
    x = np.linspace(-sx / 2, sx / 2, nx + 1)
    y = np.linspace(-sy / 2, sy / 2, ny + 1)
    yy, xx = np.meshgrid(y, x, indexing="ij")
    pts = np.stack([xx, yy, np.zeros_like(xx)], -1).reshape(-1, 3)
    normals = np.tile([0.0, 0.0, 1.0], (len(pts), 1))
    info = {"shape": "plane", "part": np.zeros(len(pts), np.int8), "uv": pts[:, :2].copy()}
    return TriMesh(pts, _grid_faces(ny, nx).astype(np.int64), normals, info)


def bounds(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The smallest and largest coordinate of ``(N, 3)`` points: ``points.min(0), .max(0)``.

    Column by column: the same values, 10x faster than numpy's reduction over the long axis
    of a ``(N, 3)`` array (it matters for 5M-triangle meshes).
    """
    points = np.asarray(points)
    cols = range(points.shape[1])
    return (np.array([points[:, j].min() for j in cols]),
            np.array([points[:, j].max() for j in cols]))


def bounding_radius(obj) -> float:
    """Radius of a sphere about the object-space origin that holds the whole shape."""
    if obj.shape == "sphere":
        return float(obj.radius)
    if obj.shape in ("cylinder", "cone"):
        return float(np.hypot(obj.radius, obj.height / 2.0))
    if obj.shape == "torus":
        return float(obj.radius + obj.tube_radius)
    if obj.shape == "plane":
        return float(np.hypot(obj.size[0], obj.size[1]) / 2.0)
    raise ValueError(f"shape {obj.shape!r} has no analytic extent")


def build(obj, resolution: int | None = None) -> TriMesh:
    """Tessellate a scene object's analytic shape (not ``mesh``) in object space."""
    res = int(resolution if resolution is not None else obj.resolution)
    if obj.shape == "sphere":
        return sphere(obj.radius, res)
    if obj.shape == "cylinder":
        return cylinder(obj.radius, obj.height, res)
    if obj.shape == "cone":
        return cone(obj.radius, obj.height, res, apex=obj.apex)
    if obj.shape == "torus":
        return torus(obj.radius, obj.tube_radius, res)
    if obj.shape == "plane":
        return plane(obj.size, res)
    raise ValueError(f"shape {obj.shape!r} has no analytic tessellation")


#: the resolutions ``resolution = "auto"`` chooses from (segments around), 3 to 512; the
#: triangle budget counts an auto object at the last (:mod:`vislight.rendering.preflight`)
RESOLUTION_LADDER = (3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256, 384, 512)


def estimate_triangles(obj, resolution: int) -> int:
    """How many triangles :func:`build` makes for an analytic shape, without building it.

    Exact for the tessellations above (up to a few triangles at the poles), so a scene's
    triangle budget can be checked before any array is allocated.
    """
    n = max(3, int(resolution))
    r, h = float(obj.radius), float(obj.height)
    if obj.shape == "sphere":
        return 2 * n * max(2, n // 2) - 2 * n
    if obj.shape == "cylinder":
        return 2 * n * along_segments(n, h, 2 * np.pi * r) + 2 * n
    if obj.shape == "cone":
        rows = along_segments(n, float(np.hypot(r, h)), 2 * np.pi * r)
        return 2 * n * max(0, rows - 1) + 2 * n
    if obj.shape == "torus":
        m = max(3, along_segments(n, 2 * np.pi * obj.tube_radius, 2 * np.pi * r))
        return 2 * n * m
    if obj.shape == "plane":
        sx, sy = float(obj.size[0]), float(obj.size[1])
        n = max(1, int(resolution))
        nx = n if sx >= sy else max(1, int(round(n * sx / max(sy, 1e-300))))
        ny = n if sy >= sx else max(1, int(round(n * sy / max(sx, 1e-300))))
        return 2 * nx * ny
    raise ValueError(f"shape {obj.shape!r} has no analytic tessellation")

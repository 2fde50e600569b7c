"""The exact reference: the scene's lighting on the analytic surfaces, ray-cast in float64.

No tessellation and no rasterisation: every pixel centre of the scene's camera
(:class:`~vislight.core.camera.PinholeCamera`, the same pinhole model as VTK's) casts a ray,
the ray is taken into each object's space by the inverse of its full model matrix
(:func:`~vislight.core.transforms.object_matrix`) and intersected with the exact shape there:

- sphere ``|p| = radius``;
- cylinder along z (side and both caps), ``|z| <= height/2``;
- cone along z with its apex at ``+height/2`` and its base disk at ``-height/2``;
- torus around z (a quartic, solved by the eigenvalues of its companion matrix on the rays
  that enter the bounding sphere, then polished by Newton steps);
- plane ``z = 0``, ``|x| <= size[0]/2``, ``|y| <= size[1]/2``, facing +z.

The ray parameter is the world distance along the unit ray (an affine map keeps it), so
the nearest hit over all objects wins. The object-space unit normal goes to world space by
the scene's normal matrix (:func:`~vislight.core.transforms.normal_matrix`, the inverse
transpose or the naive ``mat3(M)``), exactly as the shader does it: the lecture model sees
that vector unnormalised, the corrected models normalise it. Where the surface faces away
from the eye (judged by the true, inverse-transpose normal, as ``gl_FrontFacing`` judges
the triangle) a two-sided surface (:func:`vislight.core.lighting.two_sided`: open ones
by default) negates the normal; a one-sided one keeps it, as OpenGL does. The equations
are :func:`vislight.core.lighting.shade`, the numpy twin of the GLSL, with every light
of the scene (each light's share is kept too).

Triangle meshes (``shape = "mesh"``) have no analytic surface: they raise
:class:`~vislight.core.errors.VislightError`.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from vislight.core.camera import PinholeCamera
from vislight.core.errors import VislightError
from vislight.core.geometry import bounding_radius
from vislight.core.lighting import LightingParams, shade
from vislight.core.shading_point import lit_two_sided, shader_normals
from vislight.core.transforms import analyze, object_matrix, unit

#: rays start this far (world units) in front of the eye; hits closer are ignored
T_MIN = 1e-9

_INF = np.inf


@dataclass
class ReferenceImage:
    """The exact render of a scene, with each lighting term and the coverage.

    All images are ``(height, width, 3)`` float64 with row 0 at the top; uncovered pixels
    hold the window's background colour in ``image``/``unclamped`` and 0 in the terms.
    """

    unclamped: np.ndarray
    """The sum of the terms before clamping (background where nothing is hit)."""
    image: np.ndarray
    """``unclamped`` clamped to [0, 1]: what the framebuffer would hold."""
    ambient: np.ndarray
    """Emission, global ambient and every light's ambient term (what ``terms`` calls ambient)."""
    diffuse: np.ndarray
    specular: np.ndarray
    mask: np.ndarray
    """``(height, width)`` bool: a surface is hit at the pixel centre."""
    object_id: np.ndarray
    """``(height, width)`` int: the index of the object hit, -1 for background."""
    depth: np.ndarray
    """``(height, width)``: distance from the eye along the ray (inf for background)."""
    normals: np.ndarray
    """``(height, width, 3)``: the world normal the lighting used (after the two-sided flip)."""
    ms: float
    """Wall time of the ray cast and shading, in milliseconds."""
    lights: list[np.ndarray] | None = None
    """Each light of the scene alone (``(height, width, 3)``, unclamped, 0 off the
    surface), in the scene's order; a disabled light's image is 0."""

    def term(self, name: str) -> np.ndarray:
        """Return the image of one term (``ambient``, ``diffuse`` or ``specular``)."""
        if name not in ("ambient", "diffuse", "specular"):
            raise ValueError(f"unknown term {name!r}")
        return getattr(self, name)

    def as_uint8(self) -> np.ndarray:
        """The clamped image quantised to 8 bits, as a framebuffer would store it."""
        return np.round(np.clip(self.image, 0.0, 1.0) * 255.0).astype(np.uint8)


# -- ray / shape intersection in object space ------------------------------------------------
# Every function takes ray origins ``o`` and directions ``d`` (N, 3) in object space, with
# ``d`` the image of a world-space unit vector (not unit here), and returns ``t`` (N,) the
# nearest parameter > T_MIN (inf where missed) and the unit object-space normal (N, 3).


def _quadratic_roots(a, bh, c):
    """Both roots of ``a t^2 + 2 bh t + c = 0`` (inf where none), numerically stable.

    Where ``a`` is 0 the single root of the linear equation is returned twice.
    """
    disc = bh * bh - a * c
    real = disc >= 0.0
    sq = np.sqrt(np.where(real, disc, 0.0))
    q = -(bh + np.where(bh >= 0.0, sq, -sq))  # never cancels
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = np.where(a != 0.0, q / np.where(a != 0.0, a, 1.0), _INF)
        t2 = np.where(q != 0.0, c / np.where(q != 0.0, q, 1.0), _INF)
        lin = a == 0.0
        t_lin = np.where(bh != 0.0, -c / (2.0 * np.where(bh != 0.0, bh, 1.0)), _INF)
    t1 = np.where(lin, t_lin, t1)
    t2 = np.where(lin, t_lin, t2)
    t1 = np.where(real, t1, _INF)
    t2 = np.where(real, t2, _INF)
    return np.minimum(t1, t2), np.maximum(t1, t2)


def _pick(candidates):
    """The nearest valid candidate: ``candidates`` is a list of ``(t, valid, normal)``."""
    n = candidates[0][0].shape[0]
    best = np.full(n, _INF)
    normal = np.zeros((n, 3))
    for t, valid, nrm in candidates:
        ok = valid & np.isfinite(t) & (t > T_MIN) & (t < best)
        best = np.where(ok, t, best)
        normal = np.where(ok[:, None], nrm, normal)
    return best, normal


def _at(o, d, t):
    tt = np.where(np.isfinite(t), t, 0.0)
    return o + tt[:, None] * d


def _disk(o, d, z0, radius, up):
    """A disk at ``z = z0`` of ``radius``, facing +z (``up``) or -z."""
    dz = d[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(dz != 0.0, (z0 - o[:, 2]) / np.where(dz != 0.0, dz, 1.0), _INF)
    p = _at(o, d, t)
    valid = p[:, 0] ** 2 + p[:, 1] ** 2 <= radius * radius
    nrm = np.broadcast_to([0.0, 0.0, 1.0 if up else -1.0], o.shape)
    return t, valid, nrm


def hit_sphere(o, d, radius):
    """Ray against the sphere ``|p| = radius``."""
    if radius <= 0.0:
        return np.full(len(o), _INF), np.zeros_like(o)
    a = np.einsum("ij,ij->i", d, d)
    bh = np.einsum("ij,ij->i", o, d)
    c = np.einsum("ij,ij->i", o, o) - radius * radius
    t1, t2 = _quadratic_roots(a, bh, c)
    cands = []
    for t in (t1, t2):
        cands.append((t, np.ones(len(o), bool), unit(_at(o, d, t))))
    return _pick(cands)


def hit_cylinder(o, d, radius, height):
    """Ray against the capped cylinder along z, ``|z| <= height/2``."""
    n = len(o)
    if radius <= 0.0:
        return np.full(n, _INF), np.zeros_like(o)
    h2 = height / 2.0
    cands = []
    if height > 0.0:
        a = d[:, 0] ** 2 + d[:, 1] ** 2
        bh = o[:, 0] * d[:, 0] + o[:, 1] * d[:, 1]
        c = o[:, 0] ** 2 + o[:, 1] ** 2 - radius * radius
        a_safe = np.where(a > 1e-300, a, 0.0)  # parallel to the axis: no side hit
        t1, t2 = _quadratic_roots(a_safe, bh, c)
        for t in (t1, t2):
            t = np.where(a > 1e-300, t, _INF)
            p = _at(o, d, t)
            side_n = unit(np.stack([p[:, 0], p[:, 1], np.zeros(n)], 1))
            cands.append((t, np.abs(p[:, 2]) <= h2, side_n))
    cands.append(_disk(o, d, h2, radius, True))
    cands.append(_disk(o, d, -h2, radius, False))
    return _pick(cands)


def hit_cone(o, d, radius, height):
    """Ray against the cone along z: apex at ``+height/2``, base disk at ``-height/2``."""
    n = len(o)
    if radius <= 0.0:
        return np.full(n, _INF), np.zeros_like(o)
    h2 = height / 2.0
    cands = []
    if height > 0.0:
        k2 = (radius / height) ** 2
        w = h2 - o[:, 2]
        a = d[:, 0] ** 2 + d[:, 1] ** 2 - k2 * d[:, 2] ** 2
        bh = o[:, 0] * d[:, 0] + o[:, 1] * d[:, 1] + k2 * w * d[:, 2]
        c = o[:, 0] ** 2 + o[:, 1] ** 2 - k2 * w * w
        t1, t2 = _quadratic_roots(a, bh, c)
        slant = float(np.hypot(radius, height))
        for t in (t1, t2):
            p = _at(o, d, t)
            ang = np.arctan2(p[:, 1], p[:, 0])  # defined at the apex too (atan2(0, 0) = 0)
            side_n = np.stack([height * np.cos(ang), height * np.sin(ang),
                               np.full(n, radius)], 1) / slant
            cands.append((t, (p[:, 2] >= -h2) & (p[:, 2] <= h2), side_n))
    cands.append(_disk(o, d, -h2, radius, False))
    return _pick(cands)


def _torus_sdf(p, big, small):
    """Exact distance from points to the torus surface (negative inside the tube)."""
    return np.hypot(np.hypot(p[:, 0], p[:, 1]) - big, p[:, 2]) - small


def _quartic_roots(coef):
    """The four complex roots of monic quartics ``u^4 + c3 u^3 + c2 u^2 + c1 u + c0``.

    ``coef`` is ``(N, 4)`` holding ``c3, c2, c1, c0``; the roots are the eigenvalues of
    the companion matrices (vectorised; the robust way numpy's ``roots`` uses too).
    """
    comp = np.zeros((len(coef), 4, 4))
    comp[:, 0, :] = -coef
    comp[:, 1, 0] = comp[:, 2, 1] = comp[:, 3, 2] = 1.0
    return np.linalg.eigvals(comp)


def hit_torus(o, d, radius, tube_radius, march_steps: int = 48, newton_steps: int = 3):
    """Ray against the torus around z (ring ``radius``, tube ``tube_radius``).

    Rays that enter the bounding sphere are sphere-traced on the exact distance function
    (which approaches the nearest intersection from the eye side, so it cannot skip it);
    the hit is polished by Newton steps on the quartic. Rays the march leaves unresolved
    (near-tangent ones) get all four roots of the quartic (companion-matrix eigenvalues),
    of which the nearest real root on the surface wins.
    """
    n = len(o)
    t_out = np.full(n, _INF)
    n_out = np.zeros_like(o)
    big, small = float(radius), float(tube_radius)
    if small <= 0.0 or big <= 0.0:
        return t_out, n_out
    scale = np.linalg.norm(d, axis=1)
    dn = d / scale[:, None]
    rb = big + small
    bh = np.einsum("ij,ij->i", o, dn)
    c = np.einsum("ij,ij->i", o, o) - rb * rb
    u_in, u_far = _quadratic_roots(np.ones(n), bh, c)
    idx = np.nonzero(np.isfinite(u_in) & (u_far > T_MIN))[0]
    if idx.size == 0:
        return t_out, n_out
    # march in a frame centred on the bounding-sphere entry: small, well-scaled numbers
    u0 = np.maximum(u_in[idx], T_MIN * scale[idx])
    oo = o[idx] + u0[:, None] * dn[idx]
    dd = dn[idx]
    u_end = u_far[idx] - u0
    eps = 1e-7 * rb
    u = np.zeros(len(idx))
    state = np.zeros(len(idx), np.int8)  # 0 marching, 1 hit, 2 missed
    inside = _torus_sdf(oo, big, small) < 0.0  # eye inside the tube: use the quartic
    state[inside] = 3
    act = np.nonzero(state == 0)[0]
    for _ in range(march_steps):
        if act.size == 0:
            break
        dist = _torus_sdf(oo[act] + u[act, None] * dd[act], big, small)
        done = dist < eps
        state[act[done]] = 1
        u[act] += np.where(done, 0.0, dist)
        gone = ~done & (u[act] > u_end[act])
        state[act[gone]] = 2
        act = act[~done & ~gone]
    state[act] = 3  # unresolved: all roots
    e = np.einsum("ij,ij->i", oo, oo) + big * big - small * small
    f = np.einsum("ij,ij->i", oo, dd)
    r2 = 4.0 * big * big
    coef = np.stack([
        4.0 * f,
        4.0 * f * f + 2.0 * e - r2 * (dd[:, 0] ** 2 + dd[:, 1] ** 2),
        4.0 * e * f - 2.0 * r2 * (oo[:, 0] * dd[:, 0] + oo[:, 1] * dd[:, 1]),
        e * e - r2 * (oo[:, 0] ** 2 + oo[:, 1] ** 2),
    ], 1)

    def polish(uu, cc):
        for _ in range(newton_steps):
            val = (((uu + cc[:, 0]) * uu + cc[:, 1]) * uu + cc[:, 2]) * uu + cc[:, 3]
            der = ((4.0 * uu + 3.0 * cc[:, 0]) * uu + 2.0 * cc[:, 1]) * uu + cc[:, 2]
            ok = np.abs(der) > 1e-300
            step = np.where(ok, val / np.where(ok, der, 1.0), 0.0)
            uu = uu - np.clip(step, -eps * 10, eps * 10)
        return uu

    hit_u = np.full(len(idx), _INF)
    h1 = np.nonzero(state == 1)[0]
    hit_u[h1] = polish(u[h1], coef[h1])
    h3 = np.nonzero(state == 3)[0]
    if h3.size:
        roots = _quartic_roots(coef[h3])
        real = np.abs(roots.imag) <= 1e-4 * rb
        cand = roots.real
        best = np.full(h3.size, _INF)
        for j in range(4):
            uj = polish(cand[:, j], coef[h3])
            p = oo[h3] + uj[:, None] * dd[h3]
            on = np.abs(_torus_sdf(p, big, small)) <= 1e-6 * rb
            ok = real[:, j] & on & (uj + u0[h3] > T_MIN * scale[idx[h3]]) & (uj >= -u0[h3])
            best = np.where(ok & (uj < best), uj, best)
        hit_u[h3] = best
    hit = np.isfinite(hit_u)
    p = oo + np.where(hit, hit_u, 0.0)[:, None] * dd
    ring = unit(np.stack([p[:, 0], p[:, 1], np.zeros(len(idx))], 1)) * big
    t_out[idx] = np.where(hit, (hit_u + u0) / scale[idx], _INF)
    n_out[idx] = np.where(hit[:, None], unit(p - ring), 0.0)
    return t_out, n_out


def hit_plane(o, d, size):
    """Ray against the rectangle ``z = 0``, ``|x| <= size[0]/2``, ``|y| <= size[1]/2``."""
    sx, sy = float(size[0]) / 2.0, float(size[1]) / 2.0
    dz = d[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(dz != 0.0, -o[:, 2] / np.where(dz != 0.0, dz, 1.0), _INF)
    p = _at(o, d, t)
    valid = (np.abs(p[:, 0]) <= sx) & (np.abs(p[:, 1]) <= sy) & (sx > 0) & (sy > 0)
    return _pick([(t, valid, np.broadcast_to([0.0, 0.0, 1.0], o.shape))])


def hit_object(obj, o, d):
    """Intersect object-space rays with one scene object's exact shape."""
    if obj.shape == "sphere":
        return hit_sphere(o, d, obj.radius)
    if obj.shape == "cylinder":
        return hit_cylinder(o, d, obj.radius, obj.height)
    if obj.shape == "cone":
        return hit_cone(o, d, obj.radius, obj.height)
    if obj.shape == "torus":
        return hit_torus(o, d, obj.radius, obj.tube_radius)
    if obj.shape == "plane":
        return hit_plane(o, d, obj.size)
    raise VislightError(f"no analytic reference for shape {obj.shape!r}")


def _bounding_candidates(obj, m, eye, rays) -> np.ndarray:
    """Indices of the rays that meet the object's world bounding sphere (a cheap cull)."""
    a = m[:3, :3]
    radius = 1.0001 * bounding_radius(obj) * float(np.linalg.norm(a, 2)) + 1e-12
    oc = eye - m[:3, 3]
    c = float(oc @ oc) - radius * radius
    if c <= 0.0:  # the eye is inside the bounding sphere
        return np.arange(len(rays))
    b = rays @ oc
    return np.nonzero((b < 0.0) & (b * b >= c))[0]


def hit_flattened(obj, m, eye, rays):
    """World rays against an object flattened by a rank-2 matrix (it lies in a plane).

    The ray meets the plane the matrix maps onto at ``w``; the points of the object that
    land on ``w`` form a line in object space (``w``'s least-norm pre-image plus the null
    direction). The object covers ``w`` when the shape meets that line; its normal is the
    one at the first meeting along the null direction (the normal matrix of a rank-2 matrix
    maps every normal onto the plane's normal, up to sign and length).
    """
    a = m[:3, :3]
    u, _sv, vt = np.linalg.svd(a)
    plane_n, null = u[:, 2], vt[2]
    c = m[:3, 3]
    denom = rays @ plane_n
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(np.abs(denom) > 1e-15, ((c - eye) @ plane_n) / denom, _INF)
    t = np.where(t > T_MIN, t, _INF)
    w = eye + np.where(np.isfinite(t), t, 0.0)[:, None] * rays
    p0 = (w - c) @ np.linalg.pinv(a).T
    reach = bounding_radius(obj) + 1.0
    start = p0 - (np.linalg.norm(p0, axis=1) + reach)[:, None] * null
    s, n_obj = hit_object(obj, start, np.broadcast_to(null, start.shape).copy())
    hit = np.isfinite(t) & np.isfinite(s)
    return np.where(hit, t, _INF), np.where(hit[:, None], n_obj, 0.0)


def check_reference_object(obj, index: int, file: str | None = None) -> None:
    """Raise a one-line error when an object has no exact reference (a triangle mesh)."""
    if obj.shape == "mesh":
        raise VislightError(
            "no analytic reference for meshes (shape = \"mesh\"): the exact renderer needs "
            "an analytic surface; compare a sphere, cylinder, cone, torus or plane",
            file, f"[[objects]][{index}].shape",
        )


def render_reference(scene, size: tuple[int, int] | None = None,
                     file: str | None = None) -> ReferenceImage:
    """Ray-cast and shade a scene exactly.

    Parameters
    ----------
    scene : Scene
        The scene; every visible object must be an analytic shape.
    size : (width, height), optional
        Render at this size instead of the window's (same camera and view angle).
    file : str, optional
        Named in errors (the scene file).

    Returns
    -------
    ReferenceImage

    Raises
    ------
    VislightError
        For a triangle mesh, or a model matrix of rank < 2 (a line or a point). A rank-2
        matrix (a flattened object) is drawn as the flat shape it becomes.

    Examples
    --------
    >>> from vislight.scene import Scene
    >>> ref = render_reference(Scene(), size=(80, 60))
    >>> bool(ref.mask[30, 40]), bool(ref.mask[0, 0])
    (True, False)
    """
    t0 = time.perf_counter()
    cam = PinholeCamera.from_scene(scene, size)
    w, h = cam.width, cam.height
    rays = cam.rays().reshape(-1, 3)
    npx = rays.shape[0]
    best = np.full(npx, _INF)
    oid = np.full(npx, -1, dtype=np.int64)
    obj_normal = np.zeros((npx, 3))
    for i, obj in enumerate(scene.objects):
        check_reference_object(obj, i, file)
        if not obj.visible:
            continue
        m = object_matrix(obj)
        rank = analyze(m).rank
        if rank < 2:
            raise VislightError(
                f"the model matrix has rank {rank}: the object is a line or a point, with no "
                "normal to light", file, f"[[objects]][{i}].transform",
            )
        cand = _bounding_candidates(obj, m, cam.position, rays)
        if cand.size == 0:
            continue
        if rank == 2:
            t, n_obj = hit_flattened(obj, m, cam.position, rays[cand])
        else:
            a_inv = np.linalg.inv(m[:3, :3])
            o = np.broadcast_to((cam.position - m[:3, 3]) @ a_inv.T, (cand.size, 3))
            d = rays[cand] @ a_inv.T
            t, n_obj = hit_object(obj, np.ascontiguousarray(o), d)
        nearer = t < best[cand]
        sel = cand[nearer]
        best[sel] = t[nearer]
        oid[sel] = i
        obj_normal[sel] = n_obj[nearer]

    unclamped = np.zeros((npx, 3))
    terms = {k: np.zeros((npx, 3)) for k in ("ambient", "diffuse", "specular")}
    used_normals = np.zeros((npx, 3))
    per_light = [np.zeros((npx, 3)) for _ in scene.lights]
    enabled = [j for j, li in enumerate(scene.lights) if li.enabled]
    for i in np.unique(oid[oid >= 0]):
        sel = np.nonzero(oid == i)[0]
        obj = scene.objects[i]
        m = object_matrix(obj)
        sh = scene.shading_for(int(i))
        # the normal the shader lights with (matrix, length, side): shading_point decides
        n_w = shader_normals(obj_normal[sel], m, sh.normal_matrix, sh.model, -rays[sel],
                             lit_two_sided(scene.lighting.two_sided, obj.shape, m))
        points = cam.position + best[sel, None] * rays[sel]
        lit = shade(n_w, points, LightingParams.from_scene(scene, int(i)))
        for k in terms:
            terms[k][sel] = getattr(lit, k)
        terms["ambient"][sel] += lit.emission
        for j, lt in zip(enabled, lit.lights):
            per_light[j][sel] = lt.unclamped
        unclamped[sel] = lit.unclamped
        used_normals[sel] = n_w
    mask = oid >= 0
    unclamped[~mask] = np.asarray(scene.window.background, float)
    depth = np.where(mask, best, _INF)

    def img(a):
        return a.reshape(h, w, -1)

    out = ReferenceImage(
        unclamped=img(unclamped),
        image=np.clip(img(unclamped), 0.0, 1.0),
        ambient=img(terms["ambient"]),
        diffuse=img(terms["diffuse"]),
        specular=img(terms["specular"]),
        mask=mask.reshape(h, w),
        object_id=oid.reshape(h, w),
        depth=depth.reshape(h, w),
        normals=img(used_normals),
        ms=0.0,
        lights=[img(a) for a in per_light],
    )
    out.ms = (time.perf_counter() - t0) * 1e3
    return out

"""The measured quantities a lesson's task may check (numpy only, from the scene alone).

Each quantity is a function ``f(scene, index) -> float | ndarray | None`` of the scene
document and one object; ``None`` means "not defined here" (a ``"auto"`` resolution, a
mesh file, an object the camera's ray misses), and a check on it is not met. Per-channel
quantities return an RGB array; the check picks a channel (``r``, ``g``, ``b``, ``max``,
``min``, ``sum``).

"The point" of an object is where the camera's ray towards the object's centre meets its
exact (analytic) surface, the middle of the object as the camera sees it: the lighting
there is the lecture's formula evaluated with the exact normal, as the probe evaluates it
at a clicked point.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from vislight.core.geometry import build
from vislight.core.lighting import LECTURE_SHININESS, LightingParams, light_vectors, reflect, shade
from vislight.core.reference import hit_object
from vislight.core.shading_point import shade_point
from vislight.core.transforms import normal_matrix, object_matrix, transform_points, unit
from vislight.normals.computed import Surface, compute_normals
from vislight.normals.diagnostics import diagnose
from vislight.normals.matrix_error import normal_error

CHANNELS = ("r", "g", "b", "max", "min", "sum")


@dataclass(frozen=True)
class PointLight:
    """The lighting of one object at one point (world space), term by term."""

    index: int
    point: np.ndarray
    normal: np.ndarray
    """The normal the shader uses: through the scene's normal matrix, re-normalised
    except for the lecture model."""
    l: np.ndarray  # noqa: E741 - the lecture's names
    r: np.ndarray
    v: np.ndarray
    ambient: np.ndarray
    diffuse: np.ndarray
    specular: np.ndarray

    @property
    def n_dot_l(self) -> float:
        """``n . l`` with the unit normal (the cosine of Lambert's law)."""
        return float(np.dot(unit(self.normal), self.l))

    @property
    def r_dot_v(self) -> float:
        """``r . v``: the cosine of the angle between the reflected ray and the camera."""
        return float(np.dot(self.r, self.v))

    @property
    def color(self) -> np.ndarray:
        """The sum of the terms before the framebuffer clamps it."""
        return self.ambient + self.diffuse + self.specular


def view_point(scene, index: int) -> tuple[np.ndarray, np.ndarray] | None:
    """Where the camera's ray to the centre of object ``index`` meets it.

    Returns
    -------
    (point, object_normal) or None
        The world point and the exact unit object-space normal there; None when the ray
        misses the object or the object has no analytic surface.
    """
    obj = scene.objects[index]
    if obj.shape == "mesh":
        return None
    m = object_matrix(obj)
    eye = np.asarray(scene.camera.position, float)
    d = m[:3, 3] - eye
    if np.linalg.norm(d) < 1e-12:
        return None
    d = d / np.linalg.norm(d)
    inv = np.linalg.inv(m)
    o_obj = transform_points(inv, eye[None])
    d_obj = (inv[:3, :3] @ d)[None]
    t, n_obj = hit_object(obj, o_obj, d_obj)
    if not np.isfinite(t[0]):
        return None
    return eye + t[0] * d, n_obj[0]


def light_at(scene, index: int, point: np.ndarray, object_normal: np.ndarray) -> PointLight:
    """Evaluate the scene's lighting of object ``index`` at a point with its normal.

    As the shader lights it (:func:`vislight.core.shading_point.shade_point`): the
    object-space normal through the scene's normal matrix, re-normalised by the corrected
    models (as given by the lecture's), and negated on a back face only where the surface
    is lit two-sided: a one-sided surface seen from behind keeps its front normal, so a
    light on the camera's side does not light it, as on screen.
    """
    n, t = shade_point(scene, index, point, object_normal)
    params = LightingParams.from_scene(scene, index)
    l_vec, v = light_vectors(np.asarray(point, float)[None], params)
    r = reflect(-l_vec, unit(n[None]))
    return PointLight(index, np.asarray(point, float), n, l_vec[0], r[0], v[0],
                      t.ambient[0], t.diffuse[0], t.specular[0])


def light_at_view_point(scene, index: int) -> PointLight | None:
    """:func:`light_at` at the object's :func:`view_point` (None where there is none)."""
    hit = view_point(scene, index)
    return None if hit is None else light_at(scene, index, *hit)


# -- the quantities ------------------------------------------------------------------------


def shininess_of(scene, index: int) -> float:
    """The exponent the shader uses: the material's, or the lecture's fixed 8."""
    if scene.shading_for(index).model == "lecture":
        return LECTURE_SHININESS
    return float(scene.objects[index].material.shininess)


def highlight_half_width_deg(scene, index: int) -> float:
    """Half-width of the specular lobe: the angle ``a`` where ``cos(a)^n = 1/2``.

    For Phong ``a`` is the angle between the reflected ray and the camera direction; for
    Blinn-Phong, between the normal and the half vector. ``a = acos(2^(-1/n))``: 60 deg
    for ``n = 1``, about 10 deg for ``n = 45``.
    """
    n = shininess_of(scene, index)
    return math.degrees(math.acos(0.5 ** (1.0 / n)))


def _resolution(scene, index: int) -> int | None:
    obj = scene.objects[index]
    if obj.shape == "mesh" or obj.resolution == "auto":
        return None
    return int(obj.resolution)


def segment_angle_deg(scene, index: int) -> float | None:
    """The angle between neighbouring vertices around the shape: 360 / resolution."""
    res = _resolution(scene, index)
    return None if res is None else 360.0 / max(3, res)


def chord_error_pct(scene, index: int) -> float | None:
    """How far the mesh falls inside a round shape, in % of its radius.

    A chord of ``360 / resolution`` degrees leaves the circle by ``1 - cos(180 / res)``
    at its middle (the sagitta).
    """
    res = _resolution(scene, index)
    return None if res is None else 100.0 * (1.0 - math.cos(math.pi / max(3, res)))


_AT_VIEW_DOCS = {
    "n_dot_l": "n . l at the object's middle: the cosine of Lambert's law (negative: unlit).",
    "r_dot_v": "r . v at the object's middle: the reflected ray against the camera direction.",
    "brightness": "The lecture's v_svjetlina at the object's middle: dot(l, n), n as the "
                  "normal matrix leaves it (not re-normalised).",
    "ambient": "The ambient term Ia ka at the object's middle, per channel.",
    "diffuse": "The diffuse term Id kd max(n . l, 0) at the object's middle, per channel.",
    "specular": "The specular term Is ks (r . v)^n at the object's middle, per channel.",
    "color": "The sum of the three terms at the object's middle, before the clamp, per channel.",
}


def _at_view(term: str) -> Callable:
    def q(scene, index: int):
        pl = light_at_view_point(scene, index)
        if pl is None:
            return None
        if term == "n_dot_l":
            return pl.n_dot_l
        if term == "r_dot_v":
            return pl.r_dot_v
        if term == "brightness":  # the lecture's v_svjetlina: dot(l, normal), as it is
            return float(np.dot(pl.l, pl.normal))
        return getattr(pl, term)

    q.__doc__ = _AT_VIEW_DOCS[term]
    return q


def ambient_ratio(scene, index: int) -> np.ndarray | None:
    """The ambient light as a fraction of the source: ``Ia / Id`` per channel."""
    ia = np.asarray(scene.light.ambient, float)
    idf = np.asarray(scene.light.diffuse, float)
    if np.any(idf <= 0):
        return None
    return ia / idf


def _mesh(obj):
    mesh = build(obj)
    if obj.normals == "computed":
        mesh = compute_normals(mesh, "angle", obj.feature_angle)
    return mesh


def gouraud_highlight_ratio(scene, index: int) -> float | None:
    """How much of the highlight Gouraud shading keeps on this mesh (1 = all of it).

    Gouraud lights the vertices and interpolates the colours, so no pixel is brighter
    than the brightest vertex: the ratio is the largest specular term over the mesh's
    vertices that face the camera, over the exact peak (the specular term at the point of
    the exact surface where ``r = v``, found for a sphere by iterating ``n = (l + v)/|l + v|``;
    for other shapes the largest over a 512-segment mesh).
    """
    obj = scene.objects[index]
    if _resolution(scene, index) is None or obj.shape == "mesh":
        return None
    sh = scene.shading_for(index)
    params = LightingParams.from_scene(scene, index)
    m = object_matrix(obj)
    eye = np.asarray(scene.camera.position, float)

    def vertex_specular(mesh) -> float:
        pts = transform_points(m, mesh.points)
        nrm = np.asarray(mesh.normals, float) @ normal_matrix(m, sh.normal_matrix).T
        facing = np.sum(unit(nrm) * (eye - pts), axis=1) > 0
        if not facing.any():
            return 0.0
        spec = shade(nrm[facing], pts[facing], params).specular
        return float(spec.sum(axis=1).max())

    got = vertex_specular(_mesh(obj))
    if obj.shape == "sphere" and sh.normal_matrix == "inverse-transpose":
        peak = _sphere_peak(scene, index, params, m)
    else:
        peak = vertex_specular(build(obj, 512))
    if peak <= 1e-12:
        return None
    return min(got / peak, 1.0)


def _sphere_peak(scene, index: int, params: LightingParams, m: np.ndarray) -> float:
    """The specular peak of a (transformed) sphere: at the point whose normal bisects l, v."""
    obj = scene.objects[index]
    inv_t = normal_matrix(m, "inverse-transpose")
    n_obj = unit(np.linalg.inv(inv_t) @ unit(np.asarray(scene.camera.position, float) - m[:3, 3]))
    for _ in range(60):
        p = transform_points(m, (obj.radius * n_obj)[None])
        l_vec, v = light_vectors(p, params)
        h = unit(l_vec[0] + v[0])
        if np.linalg.norm(h) == 0:
            return 0.0
        # the object normal whose world normal is h
        n_obj = unit(np.linalg.solve(inv_t, h))
    p = transform_points(m, (obj.radius * n_obj)[None])
    n_w = unit(inv_t @ n_obj)
    return float(shade(n_w[None], p, params).specular.sum())


def _matrix_error(mode: str) -> Callable:
    def q(scene, index: int):
        obj = scene.objects[index]
        if _resolution(scene, index) is None:
            return None
        return normal_error(obj, _mesh(obj), mode).max

    q.__doc__ = f"The largest angle (deg) between the {mode!r} normal matrix's normals and the exact ones."
    return q


def normal_error_deg(scene, index: int) -> float | None:
    """The largest angle (deg) between the mesh's normals and the exact surface's.

    Analytic normals (by symmetry) are exact; normals computed from the faces (cross
    products) are not. Vertices where the surface has no normal (a cone's apex) are left
    out.
    """
    obj = scene.objects[index]
    if _resolution(scene, index) is None:
        return None
    err = diagnose(_mesh(obj), Surface.of(obj)).error_deg
    err = err[np.isfinite(err)] if err is not None else np.zeros(0)
    return float(err.max()) if err.size else None


def apex_normal_length(scene, index: int) -> float | None:
    """The shortest normal at a cone's apex (0 when the apex gets a zero normal)."""
    obj = scene.objects[index]
    if obj.shape != "cone" or _resolution(scene, index) is None:
        return None
    mesh = build(obj)
    i0, count = mesh.info["apex_index"], mesh.info["apex_count"]
    return float(np.linalg.norm(mesh.normals[i0:i0 + count], axis=1).min())


def apex_normals(scene, index: int) -> float | None:
    """How many normals the cone's apex carries (one per segment when split)."""
    obj = scene.objects[index]
    if obj.shape != "cone" or _resolution(scene, index) is None:
        return None
    return float(build(obj).info["apex_count"])


@dataclass(frozen=True)
class Quantity:
    """One measurable quantity: its function, unit and whether it is per channel."""

    name: str
    func: Callable
    unit: str = ""
    rgb: bool = False

    def __call__(self, scene, index: int):
        """Evaluate on object ``index`` of ``scene``."""
        return self.func(scene, index)

    @property
    def doc(self) -> str:
        """The first line of the function's docstring."""
        return (self.func.__doc__ or "").strip().splitlines()[0]


QUANTITIES: dict[str, Quantity] = {q.name: q for q in (
    Quantity("shininess", shininess_of),
    Quantity("highlight_half_width_deg", highlight_half_width_deg, "deg"),
    Quantity("segment_angle_deg", segment_angle_deg, "deg"),
    Quantity("chord_error_pct", chord_error_pct, "%"),
    Quantity("n_dot_l", _at_view("n_dot_l")),
    Quantity("r_dot_v", _at_view("r_dot_v")),
    Quantity("brightness", _at_view("brightness")),
    Quantity("ambient_term", _at_view("ambient"), rgb=True),
    Quantity("diffuse_term", _at_view("diffuse"), rgb=True),
    Quantity("specular_term", _at_view("specular"), rgb=True),
    Quantity("color", _at_view("color"), rgb=True),
    Quantity("ambient_ratio", ambient_ratio, rgb=True),
    Quantity("gouraud_highlight_ratio", gouraud_highlight_ratio),
    Quantity("naive_normal_error_deg", _matrix_error("model"), "deg"),
    Quantity("inverse_transpose_error_deg", _matrix_error("inverse-transpose"), "deg"),
    Quantity("normal_error_deg", normal_error_deg, "deg"),
    Quantity("apex_normal_length", apex_normal_length),
    Quantity("apex_normals", apex_normals),
)}


def pick_channel(value, channel: str | None):
    """Reduce an RGB value to one number by ``channel`` (``max`` when not given)."""
    if value is None:
        return None
    a = np.asarray(value, float)
    if a.ndim == 0:
        return float(a)
    ch = channel or "max"
    if ch in ("r", "g", "b"):
        return float(a["rgb".index(ch)])
    return float({"max": a.max, "min": a.min, "sum": a.sum}[ch]())

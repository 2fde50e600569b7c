"""The lighting equations, in numpy: the same formulas as the GLSL in ``shaders/``.

OpenGL's fixed-function lighting (OpenGL 2.1, section 2.14.1), per RGB channel, in world
space, for the corrected models::

    I = clamp(e + Ga*ka + sum_i f_i * (Ia_i*ka + Id_i*kd*max(n.l_i, 0) + Is_i*ks*S_i), 0, 1)
    f_i = att_i * spot_i
    att_i = 1 / (kc + kl*d + kq*d^2)       (d: distance to light i; 1 for directional)
    spot_i = max(-l_i . s_i, 0)^exponent   inside the cone (-l_i . s_i >= cos(cutoff)),
             0 outside it, 1 with cutoff 180 (and for point and directional lights)
    S = max(r.v, 0)^shininess * [n.l > 0],  r = reflect(-l, n)        (phong)
    S = max(n.h, 0)^shininess * [n.l > 0],  h = normalize(l + v)      (blinn-phong: GL's)
    S = 0                                                             (lambert)

``e`` is the material's emission, ``Ga`` the global ambient light, ``l_i`` points to light
``i``, ``s_i`` is a spot light's unit axis. ``v`` points to the camera, or is the unit view
direction (towards the viewer) everywhere when ``local_viewer`` is false (GL's infinite
viewer, ``(0, 0, 1)`` in eye space). Disabled lights are left out.

The ``lecture`` model is the lecture's vertex shader, flaws included, summed over the
lights (with their ``f_i``; it ignores the light colours, emission and ambient):
``b = dot(normalize(light - p), n)`` with ``n`` neither re-normalised nor clamped,
``I = sum_i f_i * (0.5*b + 0.5*max(dot(reflect(-l, n), c), 0)^8) * kd``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from vislight.core.transforms import unit

MODEL_CODES = {"lambert": 0, "phong": 1, "blinn-phong": 2, "lecture": 3}
INTERPOLATION_CODES = {"flat": 0, "vertex": 1, "fragment": 2}
LECTURE_SHININESS = 8.0


NO_CONE = 180.0


@dataclass(frozen=True)
class LightParams:
    """One enabled light, as plain numbers (world space)."""

    type: str
    position: np.ndarray
    direction: np.ndarray
    """Unit: the way a directional light travels, or a spot light's axis."""
    ambient: np.ndarray
    diffuse: np.ndarray
    specular: np.ndarray
    attenuation: np.ndarray = field(default_factory=lambda: np.array([1.0, 0.0, 0.0]))
    spot_cutoff: float = NO_CONE
    spot_exponent: float = 0.0

    @classmethod
    def from_light(cls, li) -> LightParams:
        """From a scene's :class:`~vislight.scene.schema.Light`."""
        arr = np.asarray
        d = arr(li.direction, float)
        n = np.linalg.norm(d)
        return cls(
            type=li.type,
            position=arr(li.position, float),
            direction=d / n if n > 0 else d,
            ambient=arr(li.ambient, float),
            diffuse=arr(li.diffuse, float),
            specular=arr(li.specular, float),
            attenuation=arr(li.attenuation, float),
            spot_cutoff=float(li.spot_cutoff),
            spot_exponent=float(li.spot_exponent),
        )

    @property
    def positional(self) -> bool:
        """A point or spot light (at a position), not a directional one."""
        return self.type != "directional"


@dataclass(frozen=True)
class LightingParams:
    """Everything the equations need besides the geometry (plain numbers)."""

    model: str
    terms: tuple[str, ...]
    lights: tuple[LightParams, ...]
    """The enabled lights, in the scene's order."""
    ka: np.ndarray
    kd: np.ndarray
    ks: np.ndarray
    shininess: float
    camera_position: np.ndarray
    emission: np.ndarray = field(default_factory=lambda: np.zeros(3))
    global_ambient: np.ndarray = field(default_factory=lambda: np.zeros(3))
    local_viewer: bool = True
    view_direction: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 1.0]))
    """Unit, from the focal point towards the camera: ``v`` for an infinite viewer."""

    @classmethod
    def from_scene(cls, scene, index: int) -> LightingParams:
        """Collect the parameters of object ``index`` of a scene."""
        obj = scene.objects[index]
        sh = scene.shading_for(index)
        m = obj.material
        arr = np.asarray
        cam = scene.camera
        return cls(
            model=sh.model,
            terms=tuple(sh.terms),
            lights=tuple(LightParams.from_light(li) for li in scene.lights if li.enabled),
            ka=arr(m.ka, float),
            kd=arr(m.kd, float),
            ks=arr(m.ks, float),
            shininess=float(m.shininess),
            camera_position=arr(cam.position, float),
            emission=arr(m.emission, float),
            global_ambient=arr(scene.lighting.global_ambient, float),
            local_viewer=bool(scene.lighting.local_viewer),
            view_direction=unit(arr(cam.position, float) - arr(cam.focal_point, float)),
        )


@dataclass
class LightTerms:
    """One light's share (``(..., 3)``), its attenuation and spot factor included."""

    ambient: np.ndarray
    diffuse: np.ndarray
    specular: np.ndarray
    attenuation: np.ndarray
    """``(..., 1)``: ``1 / (kc + kl d + kq d^2)`` (1 for a directional light)."""
    spot: np.ndarray
    """``(..., 1)``: the spot factor (1 outside spot lights)."""

    @property
    def unclamped(self) -> np.ndarray:
        """The sum of the light's terms."""
        return self.ambient + self.diffuse + self.specular


@dataclass
class LitTerms:
    """Each term per channel (``(..., 3)``), before clamping; ``total`` is clamped.

    ``ambient`` is the global ambient light's plus every light's; ``emission`` the
    material's own light; ``lights`` each enabled light's share.
    """

    ambient: np.ndarray
    diffuse: np.ndarray
    specular: np.ndarray
    emission: np.ndarray | float = 0.0
    lights: tuple[LightTerms, ...] = ()

    @property
    def unclamped(self) -> np.ndarray:
        """The sum of the terms, as the shader computes it before the framebuffer clamps."""
        return self.emission + self.ambient + self.diffuse + self.specular

    @property
    def total(self) -> np.ndarray:
        """The colour written to the image: the sum clamped to [0, 1]."""
        return np.clip(self.unclamped, 0.0, 1.0)


def reflect(i: np.ndarray, n: np.ndarray) -> np.ndarray:
    """GLSL's ``reflect(I, N) = I - 2 dot(N, I) N`` (``N`` used as given)."""
    return i - 2.0 * np.sum(n * i, axis=-1, keepdims=True) * n


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.sum(a * b, axis=-1, keepdims=True)


def view_vectors(points: np.ndarray, p: LightingParams) -> np.ndarray:
    """Unit ``v`` at points: towards the camera, or the view direction (infinite viewer)."""
    if p.local_viewer:
        return unit(p.camera_position - points)
    return np.broadcast_to(p.view_direction, points.shape)


def to_light(points: np.ndarray, light: LightParams) -> tuple[np.ndarray, np.ndarray]:
    """Unit ``l`` (towards the light) and the distance to it (``(..., 1)``; 0: directional)."""
    if not light.positional:
        return np.broadcast_to(-light.direction, points.shape), np.zeros(points.shape[:-1] + (1,))
    d = light.position - points
    dist = np.linalg.norm(d, axis=-1, keepdims=True)
    return unit(d), dist


def attenuation(dist: np.ndarray, light: LightParams) -> np.ndarray:
    """``1 / (kc + kl d + kq d^2)``, and 1 for a directional light."""
    if not light.positional:
        return np.ones_like(dist)
    kc, kl, kq = light.attenuation
    return 1.0 / (kc + kl * dist + kq * dist * dist)


def spot_factor(l_vec: np.ndarray, light: LightParams) -> np.ndarray:
    """GL's spotlight effect: ``max(-l.s, 0)^exponent`` inside the cone, 0 outside.

    1 for point and directional lights and for a cutoff of 180 degrees.
    """
    shape = l_vec.shape[:-1] + (1,)
    if light.type != "spot" or light.spot_cutoff == NO_CONE:
        return np.ones(shape)
    c = _dot(-l_vec, light.direction)
    inside = c >= np.cos(np.radians(light.spot_cutoff))
    return np.where(inside, np.maximum(c, 0.0) ** light.spot_exponent, 0.0)


def light_vectors(points: np.ndarray, p: LightingParams, index: int = 0
                  ) -> tuple[np.ndarray, np.ndarray]:
    """Return unit ``l`` (towards light ``index``) and ``v`` at points."""
    points = np.asarray(points, float)
    if not p.lights:
        return np.zeros_like(points), view_vectors(points, p)
    return to_light(points, p.lights[index])[0], view_vectors(points, p)


def shade(normals: np.ndarray, points: np.ndarray, p: LightingParams) -> LitTerms:
    """Evaluate the lighting model at points with the given world-space normals.

    Parameters
    ----------
    normals : ndarray, shape (..., 3)
        Surface normals. Corrected models re-normalise them; ``lecture`` uses them as given.
    points : ndarray, shape (..., 3)
        Surface points in world space.
    p : LightingParams
        Model, terms, lights, material and camera.

    Returns
    -------
    LitTerms
        The emission, ambient, diffuse and specular terms per channel, and each light's.

    Examples
    --------
    A light straight above a horizontal surface gives the full diffuse term:

    >>> import numpy as np
    >>> from vislight.scene import Scene
    >>> s = Scene.model_validate({"light": {"position": [0, 0, 10]},
    ...                           "camera": {"position": [0, 0, 5]}})
    >>> t = shade(np.array([[0.0, 0, 1]]), np.zeros((1, 3)), LightingParams.from_scene(s, 0))
    >>> np.allclose(t.diffuse, s.objects[0].material.kd)
    True
    """
    normals = np.asarray(normals, dtype=float)
    points = np.asarray(points, dtype=float)
    v = view_vectors(points, p)
    zero = np.zeros(np.broadcast_shapes(normals.shape, points.shape))
    on = {t: (t in p.terms) for t in ("ambient", "diffuse", "specular")}
    lecture = p.model == "lecture"
    n = normals if lecture else unit(normals)
    per_light = []
    for li in p.lights:
        l_vec, dist = to_light(points, li)
        att = attenuation(dist, li)
        spot = spot_factor(l_vec, li)
        f = att * spot
        ndl = _dot(n, l_vec)
        if lecture:
            refl = np.maximum(_dot(reflect(-l_vec, n), v), 0.0) ** LECTURE_SHININESS
            amb = zero
            dif = zero + f * 0.5 * ndl * p.kd if on["diffuse"] else zero
            spe = zero + f * 0.5 * refl * p.kd if on["specular"] else zero
        else:
            amb = zero + f * li.ambient * p.ka if on["ambient"] else zero
            dif = zero + f * li.diffuse * p.kd * np.maximum(ndl, 0.0) if on["diffuse"] else zero
            if p.model == "lambert" or not on["specular"]:
                spe = zero
            else:
                if p.model == "blinn-phong":
                    cos = _dot(n, unit(l_vec + v))
                else:
                    cos = _dot(reflect(-l_vec, n), v)
                s = np.where(ndl > 0.0, np.maximum(cos, 0.0) ** p.shininess, 0.0)
                spe = zero + f * li.specular * p.ks * s
        per_light.append(LightTerms(amb, dif, spe, zero[..., :1] + att, zero[..., :1] + spot))
    if lecture or not on["ambient"]:
        emission, ambient = zero, zero + 0.0
    else:
        emission, ambient = zero + p.emission, zero + p.global_ambient * p.ka
    diffuse, specular = zero + 0.0, zero + 0.0
    for t in per_light:
        ambient = ambient + t.ambient
        diffuse = diffuse + t.diffuse
        specular = specular + t.specular
    return LitTerms(ambient, diffuse, specular, emission, tuple(per_light))


#: the analytic shapes that enclose a volume (their back faces are never seen)
CLOSED_SHAPES = ("sphere", "cylinder", "cone", "torus")


def two_sided(setting: bool | str, closed: bool) -> bool:
    """Whether a surface is lit two-sided (GL_LIGHT_MODEL_TWO_SIDE).

    Parameters
    ----------
    setting : bool or "auto"
        ``[lighting] two_sided``; ``"auto"`` lights open surfaces two-sided.
    closed : bool
        The surface encloses a volume (an analytic closed shape not flattened by its
        transform, or a mesh whose every edge has two faces).

    Two-sided: a back face is lit with the negated normal (its own side). One-sided: with
    the front normal, as OpenGL does without GL_LIGHT_MODEL_TWO_SIDE.

    >>> two_sided("auto", closed=True), two_sided("auto", closed=False), two_sided(True, True)
    (False, True, True)
    """
    return (not closed) if setting == "auto" else bool(setting)

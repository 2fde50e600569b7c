"""The lighting equations, in numpy: the same formulas as the GLSL in ``shaders/``.

Corrected models, per RGB channel, in world space::

    I = clamp(Ia*ka + Id*kd*max(n.l, 0) + Is*ks*S, 0, 1)
    S = max(r.v, 0)^shininess * [n.l > 0],  r = reflect(-l, n)        (phong)
    S = max(n.h, 0)^shininess * [n.l > 0],  h = normalize(l + v)      (blinn-phong)
    S = 0                                                             (lambert)

``l`` points to the light, ``v`` to the camera. The ``lecture`` model is the lecture's
vertex shader, flaws included: ``b = dot(normalize(light - p), n)`` with ``n`` neither
re-normalised nor clamped, ``I = (0.5*b + 0.5*max(dot(reflect(-l, n), c), 0)^8) * kd``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vislight.core.transforms import unit

MODEL_CODES = {"lambert": 0, "phong": 1, "blinn-phong": 2, "lecture": 3}
INTERPOLATION_CODES = {"flat": 0, "vertex": 1, "fragment": 2}
LECTURE_SHININESS = 8.0


@dataclass(frozen=True)
class LightingParams:
    """Everything the equations need besides the geometry (plain numbers)."""

    model: str
    terms: tuple[str, ...]
    light_type: str
    light_position: np.ndarray
    light_direction: np.ndarray
    ia: np.ndarray
    id: np.ndarray
    is_: np.ndarray
    ka: np.ndarray
    kd: np.ndarray
    ks: np.ndarray
    shininess: float
    camera_position: np.ndarray

    @classmethod
    def from_scene(cls, scene, index: int) -> LightingParams:
        """Collect the parameters of object ``index`` of a scene."""
        obj = scene.objects[index]
        sh = scene.shading_for(index)
        m, li = obj.material, scene.light
        arr = np.asarray
        return cls(
            model=sh.model,
            terms=tuple(sh.terms),
            light_type=li.type,
            light_position=arr(li.position, float),
            light_direction=unit(arr(li.direction, float)),
            ia=arr(li.ambient, float),
            id=arr(li.diffuse, float),
            is_=arr(li.specular, float),
            ka=arr(m.ka, float),
            kd=arr(m.kd, float),
            ks=arr(m.ks, float),
            shininess=float(m.shininess),
            camera_position=arr(scene.camera.position, float),
        )


@dataclass
class LitTerms:
    """Each term per channel (``(..., 3)``), before clamping; ``total`` is clamped."""

    ambient: np.ndarray
    diffuse: np.ndarray
    specular: np.ndarray

    @property
    def unclamped(self) -> np.ndarray:
        """The sum of the terms, as the shader computes it before the framebuffer clamps."""
        return self.ambient + self.diffuse + self.specular

    @property
    def total(self) -> np.ndarray:
        """The colour written to the image: the sum clamped to [0, 1]."""
        return np.clip(self.unclamped, 0.0, 1.0)


def reflect(i: np.ndarray, n: np.ndarray) -> np.ndarray:
    """GLSL's ``reflect(I, N) = I - 2 dot(N, I) N`` (``N`` used as given)."""
    return i - 2.0 * np.sum(n * i, axis=-1, keepdims=True) * n


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.sum(a * b, axis=-1, keepdims=True)


def light_vectors(points: np.ndarray, p: LightingParams) -> tuple[np.ndarray, np.ndarray]:
    """Return unit ``l`` (towards the light) and ``v`` (towards the camera) at points."""
    if p.light_type == "directional":
        l_vec = np.broadcast_to(-p.light_direction, points.shape)
    else:
        l_vec = unit(p.light_position - points)
    v = unit(p.camera_position - points)
    return l_vec, v


def shade(normals: np.ndarray, points: np.ndarray, p: LightingParams) -> LitTerms:
    """Evaluate the lighting model at points with the given world-space normals.

    Parameters
    ----------
    normals : ndarray, shape (..., 3)
        Surface normals. Corrected models re-normalise them; ``lecture`` uses them as given.
    points : ndarray, shape (..., 3)
        Surface points in world space.
    p : LightingParams
        Model, terms, light, material and camera.

    Returns
    -------
    LitTerms
        The ambient, diffuse and specular terms per channel.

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
    l_vec, v = light_vectors(points, p)
    zero = np.zeros(np.broadcast_shapes(normals.shape, points.shape))
    on = {t: (t in p.terms) for t in ("ambient", "diffuse", "specular")}

    if p.model == "lecture":
        n = normals
        b = _dot(l_vec, n)
        r = reflect(-l_vec, n)
        refl = np.maximum(_dot(r, v), 0.0) ** LECTURE_SHININESS
        diffuse = 0.5 * b * p.kd if on["diffuse"] else zero
        specular = 0.5 * refl * p.kd if on["specular"] else zero
        return LitTerms(zero + 0.0, zero + diffuse, zero + specular)

    n = unit(normals)
    ndl = _dot(n, l_vec)
    lit = ndl > 0.0
    ambient = zero + p.ia * p.ka if on["ambient"] else zero
    diffuse = zero + p.id * p.kd * np.maximum(ndl, 0.0) if on["diffuse"] else zero
    if p.model == "lambert" or not on["specular"]:
        specular = zero
    else:
        if p.model == "blinn-phong":
            cos = _dot(n, unit(l_vec + v))
        else:
            cos = _dot(reflect(-l_vec, n), v)
        specular = zero + p.is_ * p.ks * np.where(lit, np.maximum(cos, 0.0) ** p.shininess, 0.0)
    return LitTerms(ambient, diffuse, specular)

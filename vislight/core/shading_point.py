"""Shade a point as the shader does: one place for the normal our GLSL lights with.

The probe, the lessons and the reference turn an object-space normal into a lit colour
here.

The steps, each decided here once:

1. the normal matrix the scene's ``normal_matrix`` names (:func:`normal_matrix`);
2. its length: re-normalised by the corrected models, left as the matrix leaves it by the
   lecture's (its shader does not normalise);
3. the side: on a surface lit two-sided (:func:`lit_two_sided`), a point whose true
   (inverse-transpose) normal faces away from the eye is lit with the negated normal; a
   one-sided surface is lit with the front normal, as OpenGL does without
   GL_LIGHT_MODEL_TWO_SIDE, and so a back face there sees no light from the front;
4. the equations (:func:`vislight.core.lighting.shade`).

Gouraud (``interpolation = "vertex"``) lights the triangle's three vertices this way and
interpolates the colours (:func:`shade_triangle`); flat and per-fragment light one normal.
The uniforms the shader reads are made from the same decisions
(:func:`vislight.scene.uniforms.uniforms_for` calls :func:`lit_two_sided`).
"""

from __future__ import annotations

import numpy as np

from vislight.core.lighting import CLOSED_SHAPES, LightingParams, LitTerms, shade, two_sided
from vislight.core.transforms import analyze, normal_matrix, object_matrix, unit


def surface_closed(shape: str, flattens: bool, closed: bool | None = None) -> bool:
    """Whether a drawn surface encloses a volume (``two_sided = "auto"`` lights it one-sided).

    An analytic shape is closed when it is one of
    :data:`~vislight.core.lighting.CLOSED_SHAPES`, a mesh when the caller measured it so
    (``closed``: every edge has two faces; default open); a model matrix that flattens the
    object (rank 2) opens it.
    """
    is_closed = bool(closed) if shape == "mesh" else shape in CLOSED_SHAPES
    return is_closed and not flattens


def lit_two_sided(setting: bool | str, shape: str, world: np.ndarray,
                  closed: bool | None = None) -> bool:
    """Whether an object is lit two-sided (its back faces with the negated normal).

    Parameters
    ----------
    setting : bool or "auto"
        ``[lighting] two_sided``.
    shape : str
        The object's shape: an analytic one is closed when it is one of
        :data:`~vislight.core.lighting.CLOSED_SHAPES`.
    world : ndarray (4, 4)
        The model matrix: one that flattens the object (rank 2) makes an open, flat surface
        whose two sides can both face the eye.
    closed : bool, optional
        For a mesh: whether every edge has two faces (default: open).

    >>> import numpy as np
    >>> lit_two_sided("auto", "sphere", np.eye(4)), lit_two_sided("auto", "plane", np.eye(4))
    (False, True)
    >>> lit_two_sided("auto", "sphere", np.diag([1.0, 1.0, 0.0, 1.0]))
    True
    """
    return two_sided(setting, surface_closed(shape, analyze(world).flattens, closed))


def shader_normals(object_normals: np.ndarray, world: np.ndarray, mode: str, model: str,
                   towards_eye: np.ndarray, both_sides: bool) -> np.ndarray:
    """The world normals the shader lights with, for object-space normals at points.

    Parameters
    ----------
    object_normals : ndarray (N, 3)
        Object-space normals (unit or not, as the mesh has them).
    world : ndarray (4, 4)
        The model matrix.
    mode : str
        The normal matrix (``"inverse-transpose"``, ``"model"``, or the transform lab's
        ``"inverse-transpose-unnormalized"``).
    model : str
        The lighting model: ``"lecture"`` keeps the length the matrix gives.
    towards_eye : ndarray (N, 3) or (3,)
        From each point towards the eye (any length): which side of the surface is seen.
    both_sides : bool
        :func:`lit_two_sided`: a point seen from behind gets the negated normal.

    Returns
    -------
    ndarray (N, 3)
    """
    n_obj = np.atleast_2d(np.asarray(object_normals, float))
    n = n_obj @ normal_matrix(world, mode).T
    if model != "lecture" and mode != "inverse-transpose-unnormalized":
        n = unit(n)
    if both_sides:
        true_n = n_obj @ normal_matrix(world, "inverse-transpose").T
        back = np.einsum("ij,ij->i", true_n,
                         np.broadcast_to(np.asarray(towards_eye, float), true_n.shape)) < 0.0
        n = np.where(back[:, None], -n, n)
    return n


def shade_point(scene, index: int, point, object_normal, *, eye=None, towards_viewer=None,
                world: np.ndarray | None = None,
                closed: bool | None = None) -> tuple[np.ndarray, LitTerms]:
    """Light object ``index`` of ``scene`` at one world point with its object-space normal.

    Parameters
    ----------
    scene : Scene
        The scene (its shading for the object, the material, the lights, ``[lighting]``).
    index : int
        The object.
    point : sequence of 3 float
        The world point.
    object_normal : sequence of 3 float
        The object-space normal there (the exact one, or a mesh's interpolated one).
    eye : sequence of 3 float, optional
        The camera position (default: the scene camera's).
    towards_viewer : sequence of 3 float, optional
        The infinite viewer's direction (default: the scene camera's).
    world : ndarray (4, 4), optional
        The model matrix (default: the object's).
    closed : bool, optional
        For a mesh: whether it is closed (:func:`lit_two_sided`).

    Returns
    -------
    normal : ndarray (3,)
        The world normal lit with (its length is the lecture's where that model is used).
    terms : LitTerms
        The terms at the point (arrays of one row).

    Examples
    --------
    A plane seen from behind, a light on its front side. One-sided (OpenGL without
    GL_LIGHT_MODEL_TWO_SIDE): the back is lit with the front normal, so it shows the light
    the front gets; two-sided: with the negated normal, which faces away from the light.

    >>> from vislight.scene import parse_scene
    >>> s = parse_scene({"objects": [{"shape": "plane"}], "lighting": {"two_sided": False},
    ...                  "camera": {"position": [0, 0, -3]},
    ...                  "lights": [{"type": "point", "position": [0, 0, 3]}]})
    >>> n, t = shade_point(s, 0, [0, 0, 0], [0, 0, 1])
    >>> n.tolist(), float(t.diffuse[0].max())
    ([0.0, 0.0, 1.0], 0.8)
    >>> s2 = s.model_copy(update={"lighting": s.lighting.model_copy(update={"two_sided": True})})
    >>> n, t = shade_point(s2, 0, [0, 0, 0], [0, 0, 1])
    >>> n.tolist(), float(t.diffuse[0].max())
    ([-0.0, -0.0, -1.0], 0.0)
    """
    sh, world, eye, params, both = _setting(scene, index, eye, towards_viewer, world, closed)
    point = np.asarray(point, float)
    n = shader_normals(np.asarray(object_normal, float)[None], world, sh.normal_matrix,
                       sh.model, eye - point, both)[0]
    return n, shade(n[None], point[None], params)


def shade_triangle(scene, index: int, points, object_normals, weights, *, eye=None,
                   towards_viewer=None, world: np.ndarray | None = None,
                   closed: bool | None = None) -> tuple[LitTerms, np.ndarray]:
    """Gouraud: light a triangle's three vertices, then interpolate to a point.

    ``points`` (3, 3) are the vertices in world space, ``object_normals`` (3, 3) their
    object-space normals, ``weights`` (3,) the point's barycentric weights.

    As the shader does: the side is the triangle's (the fragment's, judged at the point by
    the true normal there), not each vertex's; each vertex colour is clamped to [0, 1]
    before it is interpolated, as fixed-function OpenGL clamps vertex colours (the lecture's
    shader interpolates the raw brightness and the framebuffer clamps it).

    Returns
    -------
    terms : LitTerms
        Each term at the point (arrays of one row): the weighted sum of the vertices'
        unclamped terms (what each term brings).
    colour : ndarray (3,)
        The colour drawn there: the weighted sum of the clamped vertex colours, clamped.
    """
    sh, world, eye, params, both = _setting(scene, index, eye, towards_viewer, world, closed)
    pts = np.asarray(points, float)
    w = np.asarray(weights, float)
    n_obj = np.asarray(object_normals, float)
    n = shader_normals(n_obj, world, sh.normal_matrix, sh.model, eye - pts, both_sides=False)
    if both:
        true_n = normal_matrix(world, "inverse-transpose") @ (w @ n_obj)
        if np.dot(true_n, eye - w @ pts) < 0.0:  # the fragment is a back face
            n = -n
    lit = shade(n, pts, params)
    vertex_colours = lit.unclamped if sh.model == "lecture" else lit.total
    return _interpolate(lit, w), np.clip(w @ vertex_colours, 0.0, 1.0)


def _setting(scene, index: int, eye, towards_viewer, world, closed):
    """What both shading functions start from: shading, matrix, eye, parameters, two-sided."""
    from dataclasses import replace

    obj = scene.objects[index]
    world = object_matrix(obj) if world is None else np.asarray(world, float)
    eye = np.asarray(scene.camera.position if eye is None else eye, float)
    params = replace(LightingParams.from_scene(scene, index), camera_position=eye)
    if towards_viewer is not None:
        params = replace(params, view_direction=unit(np.asarray(towards_viewer, float)))
    both = lit_two_sided(scene.lighting.two_sided, obj.shape, world, closed)
    return scene.shading_for(index), world, eye, params, both


def _interpolate(t: LitTerms, w: np.ndarray) -> LitTerms:
    """The terms of three vertices, weighted into one point (arrays of one row)."""
    from dataclasses import fields, is_dataclass, replace

    def mix(value):
        if isinstance(value, np.ndarray) and value.ndim >= 2 and value.shape[0] == 3:
            return (w @ value.reshape(3, -1)).reshape((1, *value.shape[1:]))
        if is_dataclass(value):
            return replace(value, **{f.name: mix(getattr(value, f.name)) for f in fields(value)})
        if isinstance(value, (list, tuple)):
            return type(value)(mix(v) for v in value)
        return value

    return mix(t)

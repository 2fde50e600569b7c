"""The uniforms an object is drawn with: one pure function of the scene (numpy only).

:func:`uniforms_for` is the one place that turns a scene object into the values our GLSL
reads (``vislight/shaders/*.glsl``). The VTK views upload its dict through a diffing
uploader (:class:`vislight.rendering.shader.UniformUploader`: only the entries that changed go
to VTK); the ParaView export bakes the same dict into constants
(:mod:`vislight.rendering.paraview_shaders`); the probe and the tests read it. Nothing else
keeps a copy of the model, the material or the lights for the shader.

Each value is ``(setter, args)``: the ``vtkUniforms.SetUniform<setter>(name, *args)`` call
that sets it, with plain Python numbers in tuples (so two dicts compare exactly, and a diff
is a dict comparison). Matrices are column-major, as GLSL stores them.

>>> from vislight.scene.schema import Scene
>>> u = uniforms_for(Scene(), 0, eye=(0.0, 0.0, 5.0))
>>> u["vlModel"], u["vlLightCount"], u["vlShininess"]
(('i', (1,)), ('i', (1,)), ('f', (20.0,)))
>>> program_name(Scene(), 0), sorted(PER_EYE)
('phong', ['vlLightGeom', 'vlViewToRel', 'vlViewer'])
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from vislight.core.lighting import (
    INTERPOLATION_CODES,
    LECTURE_SHININESS,
    MODEL_CODES,
    NO_CONE,
    two_sided,
)
from vislight.core.shading_point import surface_closed
from vislight.core.transforms import (
    NORMAL_MATRIX_MODES,
    analyze,
    normal_matrix,
    object_matrix,
    orientation,
)
from vislight.scene.schema import MAX_LIGHTS

#: ``(setter, args)``: how one uniform is set (``SetUniform<setter>(name, *args)``)
Uniform = tuple[str, tuple]
#: a directional light, and an infinite viewer, are a point this far along their direction
#: (camera-relative): ``FAR * d - p`` rounds to ``FAR * d`` in float32 for ``|p| < 3e7``,
#: so the shader's ``normalize(xyz - p)`` is the exact direction without reading a w flag,
#: and ``|FAR * d|^2 = 1e30`` is still a float32
FAR = 1e15
#: the lecture's exponent (its shader's ``pow(..., 8.0)``), defined once in the equations
LECTURE_EXPONENT = LECTURE_SHININESS
#: the uniforms that depend on the camera (its position, and for ``vlViewToRel`` its
#: orientation): set again when it moves
PER_EYE = frozenset({"vlViewToRel", "vlLightGeom", "vlViewer"})


def enabled_lights(lights) -> list:
    """The lights the shader's arrays hold: the enabled ones, at most :data:`MAX_LIGHTS`."""
    return [li for li in lights if li.enabled][:MAX_LIGHTS]


def has_spots(lights) -> bool:
    """Whether any of the (enabled) ``lights`` has a cone: the ``*_spot`` programs draw them."""
    return any(li.enabled and li.type == "spot" and li.spot_cutoff != NO_CONE for li in lights)


#: :func:`light_plan`'s letter for each kind of light (a spot without a cone lights as a point)
PLAN_LETTERS = {"directional": "d", "point": "p", "spot": "s"}


def light_plan(lights) -> str:
    """What each enabled light is, a letter each: ``"d"`` directional, ``"p"`` point, ``"s"`` spot.

    A program written for a plan lights each light with the code its kind needs, with no
    loop (``VL_LIGHT_PLAN`` in ``lighting.glsl``); a spot without a cone is a ``"p"``.

    >>> from vislight.scene.schema import Light
    >>> spot = Light(type="spot", direction=[0, 0, -1], spot_cutoff=30)
    >>> light_plan([Light(type="directional"), Light(enabled=False), spot])
    'ds'
    """
    return "".join(
        PLAN_LETTERS["point" if li.type == "spot" and li.spot_cutoff == NO_CONE else li.type]
        for li in enabled_lights(lights))


def program_for(interpolation: str, spots: bool = False, plan: str | None = None) -> str:
    """The program that draws an interpolation mode.

    Without ``plan``, one of the four for any lights and model (``spots``: some light has
    a cone, the ``*_spot`` programs); with it, the one written for a model and its lights
    (``"MODEL:LIGHTS"``, :func:`plan_of`): ``"phong:blinn-phong:ddd"``,
    ``"gouraud_flat:lecture:ps"``, ``"phong:phong:"`` (no light on).
    """
    base = "phong" if interpolation == "fragment" else "gouraud_flat"
    if plan is not None:
        return f"{base}:{plan}"
    return f"{base}_spot" if spots else base


def plan_of(scene, index: int) -> str:
    """``"MODEL:LIGHTS"``: object ``index``'s model and :func:`light_plan` of the lights.

    >>> from vislight.scene.schema import Scene
    >>> plan_of(Scene(), 0)
    'phong:p'
    """
    return f"{scene.shading_for(index).model}:{light_plan(scene.lights)}"


def program_name(scene, index: int, planned: bool = False) -> str:
    """The program that draws object ``index`` of ``scene`` (see :func:`program_for`).

    ``planned``: the one written for its model and the scene's lights (:func:`plan_of`),
    else the one for any.
    """
    interpolation = scene.shading_for(index).interpolation
    if planned:
        return program_for(interpolation, plan=plan_of(scene, index))
    return program_for(interpolation, has_spots(scene.lights))


def light_products(model: str, terms, material, lights, global_ambient) -> tuple:
    """The colours the shader sums: the material times the lights, per term.

    ``I = E + sum_i f_i (A_i + D_i dn_i + S_i S'_i)`` (``vislight/shaders/lighting.glsl``),
    where only ``f_i`` (spot and attenuation), ``dn_i`` (n.l) and ``S'_i`` (the highlight)
    vary over the surface.

    Parameters
    ----------
    model : str
        The lighting model (``"lambert"``, ``"phong"``, ``"blinn-phong"``, ``"lecture"``).
    terms : collection of str
        The terms drawn, of ``"ambient"``, ``"diffuse"``, ``"specular"``.
    material : Material
        ``emission``, ``ka``, ``kd``, ``ks``.
    lights : list of Light
        The enabled lights, as the shader's arrays hold them (``ambient``, ``diffuse``,
        ``specular``).
    global_ambient : sequence of float
        ``[lighting] global_ambient``, ``Ga``.

    Returns
    -------
    base : ndarray, shape (3,)
        ``E = e + Ga*ka + sum A_i`` over the directional lights (0 with the ambient term
        off, and for the lecture model): a directional light's ``f_i`` is 1, so its ambient
        is a constant, added here once rather than per fragment (measured: 11% of a
        frame with pyvista's five-light kit).
    ambient : ndarray, shape (3,)
        The part of ``base`` a data colour multiplies: ``Ga*ka + sum A_i`` (``base``
        without the emission).
    colors : ndarray, shape (MAX_LIGHTS, 4, 4)
        ``vlLightColor``: columns ``A_i = Ia_i*ka`` (0 for a directional light: it is in
        ``base``), ``D_i = Id_i*kd``, ``S_i = Is_i*ks`` (each 0 with its term off; lambert
        has no specular). The lecture model ignores the lights' colours: ``A_i = 0``,
        ``D_i = S_i = 0.5*kd``.

    Examples
    --------
    >>> from vislight.scene.schema import Light, Material
    >>> m = Material(ka=[0.1, 0.1, 0.1], kd=[0.8, 0.4, 0.2], ks=[1, 1, 1])
    >>> base, ambient, colors = light_products("phong", ["diffuse"], m, [Light()], [0.2] * 3)
    >>> base.tolist(), colors[0, 1, :3].tolist(), colors[0, 2, :3].tolist()
    ([0.0, 0.0, 0.0], [0.8, 0.4, 0.2], [0.0, 0.0, 0.0])
    >>> sun = Light(type="directional", ambient=[0.5, 0.5, 0.5])
    >>> base, ambient, colors = light_products("phong", ["ambient"], m, [sun], [0.2] * 3)
    >>> base.round(3).tolist(), colors[0, 0, :3].tolist()
    ([0.07, 0.07, 0.07], [0.0, 0.0, 0.0])
    """
    on = {t: float(t in terms) for t in ("ambient", "diffuse", "specular")}
    ka, kd, ks = (np.asarray(x, float) for x in (material.ka, material.kd, material.ks))
    colors = np.zeros((MAX_LIGHTS, 4, 4))
    if model == "lecture":
        for i in range(len(lights)):
            colors[i, 1, :3] = on["diffuse"] * 0.5 * kd
            colors[i, 2, :3] = on["specular"] * 0.5 * kd
        return np.zeros(3), np.zeros(3), colors
    spec = on["specular"] * (model != "lambert")
    ambient = on["ambient"] * np.asarray(global_ambient, float) * ka
    for i, li in enumerate(lights):
        a = on["ambient"] * np.asarray(li.ambient, float) * ka
        if li.type == "directional":
            ambient = ambient + a
        else:
            colors[i, 0, :3] = a
        colors[i, 1, :3] = on["diffuse"] * np.asarray(li.diffuse, float) * kd
        colors[i, 2, :3] = spec * np.asarray(li.specular, float) * ks
    base = on["ambient"] * np.asarray(material.emission, float) + ambient
    return base, ambient, colors


def light_geometry(lights, eye: np.ndarray) -> np.ndarray:
    """``vlLightGeom``: per light, its columns for an eye position (camera-relative).

    Column 0: the position relative to the eye (w = 1), or ``FAR`` times the direction the
    light comes from (w = 0); column 1: the spot axis and the cosine of the cut-off (-2: no
    cone); column 2: the attenuation ``kc, kl, kq`` and the spot exponent; column 3: a
    directional light's unit vector towards it (0 for the others).
    """
    geom = np.zeros((MAX_LIGHTS, 4, 4))
    geom[:, 1, 3] = -2.0  # no cone
    geom[:, 2, 0] = 1.0  # kc = 1: an unused slot is harmless
    for i, li in enumerate(lights):
        d = np.asarray(li.direction, float)
        d = d / np.linalg.norm(d)
        if li.type == "directional":
            geom[i, 0] = [*(-d * FAR), 0.0]
            geom[i, 3, :3] = -d
            continue
        geom[i, 0] = [*(np.asarray(li.position, float) - eye), 1.0]
        geom[i, 2, :3] = li.attenuation
        if li.type == "spot" and li.spot_cutoff != NO_CONE:
            geom[i, 1] = [*d, np.cos(np.radians(li.spot_cutoff))]
            geom[i, 2, 3] = li.spot_exponent
    return geom


def look_at(eye: Sequence[float], focal_point: Sequence[float],
            view_up: Sequence[float]) -> np.ndarray:
    """The world-to-view matrix of a camera at ``eye`` looking at ``focal_point`` (VTK's).

    Rows: right, up and backwards (view space looks down -z), then ``-R @ eye``.
    """
    eye = np.asarray(eye, float)
    back = eye - np.asarray(focal_point, float)
    if not np.linalg.norm(back) > 0.0:  # the eye on the focal point: looking down -z
        back = np.array([0.0, 0.0, 1.0])
    back = back / np.linalg.norm(back)
    right = np.cross(np.asarray(view_up, float), back)
    if not np.linalg.norm(right) > 1e-12:  # looking along the view up: any right will do
        right = np.cross([1.0, 0.0, 0.0] if abs(back[0]) < 0.9 else [0.0, 1.0, 0.0], back)
    right = right / np.linalg.norm(right)
    up = np.cross(back, right)
    view = np.eye(4)
    view[:3, :3] = [right, up, back]
    view[:3, 3] = -view[:3, :3] @ eye
    return view


def view_to_relative(view: np.ndarray, eye: Sequence[float]) -> np.ndarray:
    """``vlViewToRel``: view space to camera-relative world space, ``T(-eye) @ inverse(view)``.

    The shader takes VTK's view-space position (``MCVCMatrix * vertexMC``, which includes
    any shift and scale VTK stored the points with) there; the translation is small
    (computed in float64), so float32 stays precise for objects far from the origin.
    """
    rel = np.linalg.inv(np.asarray(view, float))
    rel[:3, 3] -= np.asarray(eye, float)
    return rel


def _flat(values) -> tuple:
    return tuple(float(x) for x in np.ravel(values))


def _mat(m: np.ndarray) -> tuple:
    # GLSL is column-major: the transpose of the row-major numpy matrix, flattened
    return (_flat(np.asarray(m, float).T),)


def _mat_array(columns: np.ndarray) -> tuple:
    # (count, 4 columns, 4): each matrix given column by column, as GLSL stores it
    return (len(columns), _flat(columns))


def uniforms_for(scene, index: int, eye: Sequence[float], *, world: np.ndarray | None = None,
                 closed: bool | None = None, towards_viewer: Sequence[float] | None = None,
                 normal_mode: str | None = None, view: np.ndarray | None = None
                 ) -> dict[str, Uniform]:
    """Every uniform our GLSL reads for object ``index`` of ``scene``, seen from ``eye``.

    The union of :func:`surface_uniforms` (what the scene says about the object) and
    :func:`eye_uniforms` (what moves with the camera, :data:`PER_EYE`).

    Parameters
    ----------
    scene : Scene
        The scene (its shading for the object, the object's material, the lights,
        ``[lighting]`` and, for the infinite viewer, ``[camera]``).
    index : int
        The object.
    eye : sequence of 3 float
        The camera position the frame is drawn from (positions are sent relative to it).
    world : ndarray (4, 4), optional
        The model matrix drawn (default: the object's, :func:`object_matrix`).
    closed : bool, optional
        For a mesh: whether it is closed (see
        :func:`~vislight.core.shading_point.lit_two_sided`).
    towards_viewer : sequence of 3 float, optional
        The unit vector from the focal point to the eye: the infinite viewer's ``v``
        (``local_viewer = false``; default: the scene camera's).
    normal_mode : str, optional
        One of :data:`~vislight.core.transforms.NORMAL_MATRIX_MODES` in place of the
        shading's ``normal_matrix`` (the transform lab draws the third).
    view : ndarray (4, 4), optional
        The camera's world-to-view matrix VTK draws with (``GetModelViewTransformMatrix``):
        the shader takes VTK's view-space position back to camera-relative world space
        (default: :func:`look_at` from ``eye`` to the scene camera's focal point).

    Returns
    -------
    dict
        Uniform name -> ``(setter, args)``; the names of :data:`PER_EYE` change with ``eye``.
    """
    world = object_matrix(scene.objects[index]) if world is None else world
    return {**surface_uniforms(scene, index, world=world, closed=closed,
                               normal_mode=normal_mode),
            **eye_uniforms(scene, eye, towards_viewer=towards_viewer, view=view)}


def surface_uniforms(scene, index: int, *, world: np.ndarray | None = None,
                     closed: bool | None = None,
                     normal_mode: str | None = None) -> dict[str, Uniform]:
    """The uniforms that do not move with the camera: model, material, light colours, matrices.

    A view computes them once per edit and keeps them while the camera moves
    (parameters as :func:`uniforms_for`'s).
    """
    obj = scene.objects[index]
    sh = scene.shading_for(index)
    world = object_matrix(obj) if world is None else np.asarray(world, float)
    mode = normal_mode or sh.normal_matrix
    lights = enabled_lights(scene.lights)
    lighting = scene.lighting
    base, base_ambient, colors = light_products(sh.model, sh.terms, obj.material, lights,
                                                lighting.global_ambient)
    if mode not in NORMAL_MATRIX_MODES:
        raise ValueError(f"unknown normal matrix mode {mode!r}; expected {NORMAL_MATRIX_MODES}")
    nm = normal_matrix(world, mode)
    # flat shading starts from the true face normal f of the transformed face: M^T f is the
    # object-space face normal, and the scene's normal matrix takes it back, as it does the
    # vertex normals (so the lecture model sees the same normal length). A flattened M has
    # M^T f = 0: there f itself is the answer.
    flattens = analyze(world).flattens
    # vlNormalMode: 1 re-normalise; 0 n as the matrix leaves it; -1 the lecture's
    normal_code = (-1.0 if sh.model == "lecture"
                   else 0.0 if mode == "inverse-transpose-unnormalized" else 1.0)
    # a flattened object (rank 2: scale 0 on an axis) is an open, flat surface: both of its
    # sides can face the eye (the decision is shading_point's, shared with the reference)
    both_sides = two_sided(lighting.two_sided, surface_closed(obj.shape, flattens, closed))
    return {
        "vlModel": ("i", (MODEL_CODES[sh.model],)),
        "vlInterp": ("i", (INTERPOLATION_CODES[sh.interpolation],)),
        "vlNormalMode": ("f", (normal_code,)),
        "vlShininess": ("f", (LECTURE_EXPONENT if sh.model == "lecture"
                              else float(obj.material.shininess),)),
        "vlBaseColor": ("3f", (_flat(base),)),
        "vlBaseAmbient": ("3f", (_flat(base_ambient),)),
        "vlLightColor": ("Matrix4x4v", _mat_array(colors)),
        "vlLightCount": ("i", (len(lights),)),
        "vlNormalMatrix": ("Matrix3x3", _mat(nm)),
        "vlFaceToObject": ("Matrix3x3", _mat(np.eye(3) if flattens else world[:3, :3].T)),
        "vlFaceNormalMatrix": ("Matrix3x3", _mat(np.eye(3) if flattens else nm)),
        "vlFrontSign": ("f", (orientation(world),)),
        "vlTwoSided": ("f", (1.0 if both_sides else 0.0,)),
    }


def eye_uniforms(scene, eye: Sequence[float], *,
                 towards_viewer: Sequence[float] | None = None,
                 view: np.ndarray | None = None) -> dict[str, Uniform]:
    """The uniforms that move with the camera (:data:`PER_EYE`): the same for every object.

    Parameters as :func:`uniforms_for`'s.
    """
    eye = np.asarray(eye, float)
    lighting = scene.lighting
    if towards_viewer is None:
        d = np.asarray(scene.camera.position, float) - np.asarray(scene.camera.focal_point, float)
        towards_viewer = d / np.linalg.norm(d)
    if view is None:
        view = look_at(eye, scene.camera.focal_point, scene.camera.view_up)
    viewer = ([0.0, 0.0, 0.0, 1.0] if lighting.local_viewer
              else [*(np.asarray(towards_viewer, float) * FAR), 0.0])
    return {
        "vlViewToRel": ("Matrix4x4", _mat(view_to_relative(view, eye))),
        "vlLightGeom": ("Matrix4x4v", _mat_array(light_geometry(enabled_lights(scene.lights),
                                                                eye))),
        "vlViewer": ("4f", (_flat(viewer),)),
    }


def value(uniforms: dict[str, Uniform], name: str) -> Any:
    """One uniform as a number or a numpy array (matrices row-major, as numpy writes them).

    >>> from vislight.scene.schema import Scene
    >>> u = uniforms_for(Scene(), 0, eye=(0.0, 0.0, 5.0))
    >>> value(u, "vlTwoSided"), value(u, "vlNormalMatrix").shape
    (0.0, (3, 3))
    """
    setter, args = uniforms[name]
    if setter in ("i", "f"):
        return args[0]
    if setter == "Matrix3x3":
        return np.asarray(args[0]).reshape(3, 3).T
    if setter == "Matrix4x4":
        return np.asarray(args[0]).reshape(4, 4).T
    if setter == "Matrix4x4v":
        return np.asarray(args[1]).reshape(args[0], 4, 4)
    return np.asarray(args[0])

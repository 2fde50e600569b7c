"""Our lighting on a pyvista user's own actor: :func:`apply_lighting` and :func:`add_lit_mesh`.

The handle, :class:`LitActor`, keeps everything it needs (the lighting as a one-object
:class:`~vislight.scene.Scene`, the uniforms, the observer that follows the camera) and
writes no attribute onto VTK objects. Changing one of its attributes sets uniforms only;
VTK compiles each of our programs (per-fragment; per-vertex and flat; each with and without
spot lights) once, the first time it draws with it.
"""

from __future__ import annotations

import warnings
import weakref
from typing import Any

import numpy as np

from vislight import _vtk as vtk
from vislight.core.errors import VislightError
from vislight.render.shader import LightingUniforms, install_replacements, remove_replacements
from vislight.scene import Light, Material, Scene, apply_override, parse_scene

#: actor -> a weak reference to its handle: one lighting per actor (a second apply_lighting
#: replaces the first). The renderer's observer owns the handle, and the handle its actor.
_HANDLES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()

#: what the errors of this module name as their source
_WHERE = "apply_lighting"


def _matrix(m: vtk.vtkMatrix4x4) -> np.ndarray:
    return np.array([[m.GetElement(i, j) for j in range(4)] for i in range(4)], float)


def _renderer_of(actor, plotter):
    """The renderer of ``plotter`` that holds ``actor`` (the active one if none does)."""
    for renderer in getattr(plotter, "renderers", []):
        if renderer.HasViewProp(actor):
            return renderer
    return plotter.renderer


def _camera_light(camera) -> dict:
    """A directional light over the camera's right shoulder, as a scene's ``[light]``."""
    pos = np.asarray(camera.GetPosition(), float)
    forward = np.asarray(camera.GetFocalPoint(), float) - pos
    forward /= np.linalg.norm(forward) or 1.0
    up = np.asarray(camera.GetViewUp(), float)
    right = np.cross(forward, up)
    right /= np.linalg.norm(right) or 1.0
    up = np.cross(right, forward)
    return {"type": "directional", "direction": list(forward - 0.5 * right - 0.5 * up)}


class LitActor:
    """The handle :func:`apply_lighting` returns: our lighting on one actor.

    Setting an attribute changes uniforms only (no shader is compiled for it); call
    ``plotter.render()`` (or ``show``) to see the change. Values are checked like the keys
    of a scene file; a bad one raises ``ValueError`` and changes nothing.

    Attributes
    ----------
    model : {"lambert", "phong", "blinn-phong", "lecture"}
    interpolation : {"flat", "vertex", "fragment"}
    normal_matrix : {"inverse-transpose", "model"}
    terms : list of str
        Some of ``"ambient"``, ``"diffuse"``, ``"specular"``.
    ka, kd, ks : list of float
        Ambient, diffuse and specular reflectance per RGB channel.
    shininess : float
    material : vislight.scene.Material
        All four coefficients; set it to a ``Material``, a dict or a preset name.
    light : vislight.scene.Light or None
        The light; ``None`` is the camera light (over the camera's right shoulder,
        following the camera).
    lights : list of vislight.scene.Light or None
        All the lights (up to 8); ``None`` is the camera light.
    actor : pyvista.Actor or vtk.vtkActor
        The actor lit.
    renderer : pyvista.Renderer
        The renderer that draws it.

    Examples
    --------
    >>> import pyvista as pv
    >>> import vislight as vl
    >>> pl = pv.Plotter(off_screen=True)
    >>> lit = vl.apply_lighting(pl.add_mesh(pv.Sphere()), pl, model="blinn-phong")
    >>> lit.shininess = 80
    >>> lit.interpolation = "vertex"
    >>> lit.model, lit.shininess
    ('blinn-phong', 80.0)
    >>> lit.remove()
    >>> pl.close()
    """

    def __init__(self, actor, renderer, scene: Scene, follow_camera: bool, closed: bool):
        # The renderer's observer owns the handle (the lighting follows the camera even if
        # the handle is dropped); the handle holds the renderer weakly, so no cycle keeps
        # VTK objects alive.
        self.actor = actor
        self._renderer = weakref.ref(renderer)
        self._scene = scene
        self._follow_camera = follow_camera
        self._closed = closed  # no open edges: two-sided "auto" lights the front only
        self._removed = False
        self._key: bytes | None = None  # the camera and model matrix the uniforms were set for
        prop = actor.GetProperty()
        self._saved_prop = (prop.GetInterpolation(), prop.GetLighting())
        self._saved_input = self._ensure_normals()
        install_replacements(actor, program="phong")
        self._uniforms = LightingUniforms(actor)
        self._observer = renderer.AddObserver(vtk.vtkCommand.StartEvent, self._on_render)
        self._push()

    @property
    def renderer(self):
        """The renderer that draws the actor."""
        return self._renderer()

    # -- the lighting, as attributes -------------------------------------------------------
    def _get_shading(self, name: str):
        return getattr(self._scene.shading, name)

    def _set(self, key: str, value: Any) -> None:
        if self._removed:
            raise RuntimeError("this lighting was removed; call vl.apply_lighting again")
        try:
            self._scene = apply_override(self._scene, key, value, file=_WHERE)
        except VislightError as exc:
            raise ValueError(exc.one_line()) from None
        self._push()

    model = property(lambda self: self._get_shading("model"),
                     lambda self, v: self._set("shading.model", v), doc="The lighting model.")
    interpolation = property(lambda self: self._get_shading("interpolation"),
                             lambda self, v: self._set("shading.interpolation", v),
                             doc="Where the lighting is computed: per face, vertex or fragment.")
    normal_matrix = property(lambda self: self._get_shading("normal_matrix"),
                             lambda self, v: self._set("shading.normal_matrix", v),
                             doc="How normals are transformed: the inverse transpose or M itself.")
    terms = property(lambda self: list(self._get_shading("terms")),
                     lambda self, v: self._set("shading.terms", list(v)),
                     doc="The terms drawn (ambient, diffuse, specular).")
    ka = property(lambda self: list(self._scene.objects[0].material.ka),
                  lambda self, v: self._set("objects.0.material.ka", list(v)),
                  doc="Ambient reflectance, RGB.")
    kd = property(lambda self: list(self._scene.objects[0].material.kd),
                  lambda self, v: self._set("objects.0.material.kd", list(v)),
                  doc="Diffuse reflectance, RGB.")
    ks = property(lambda self: list(self._scene.objects[0].material.ks),
                  lambda self, v: self._set("objects.0.material.ks", list(v)),
                  doc="Specular reflectance, RGB.")
    shininess = property(lambda self: self._scene.objects[0].material.shininess,
                         lambda self, v: self._set("objects.0.material.shininess", v),
                         doc="The specular exponent.")

    @property
    def material(self) -> Material:
        """The material (a copy: set the attribute to change it)."""
        return self._scene.objects[0].material.model_copy(deep=True)

    @material.setter
    def material(self, value) -> None:
        self._set("objects.0.material", _material_dict(value))

    @property
    def light(self) -> Light | None:
        """The (first) light, or None for the camera light."""
        return None if self._follow_camera else self._scene.light.model_copy(deep=True)

    @light.setter
    def light(self, value) -> None:
        self.lights = None if value is None else [value]

    @property
    def lights(self) -> list[Light] | None:
        """All the lights (up to 8, as a scene's ``[[lights]]``), or None for the camera light."""
        if self._follow_camera:
            return None
        return [li.model_copy(deep=True) for li in self._scene.lights]

    @lights.setter
    def lights(self, value) -> None:
        if value is None:
            self._follow_camera = True
            self._key = None
            self._push()
            return
        self._set("lights", _light_dicts(value))
        self._follow_camera = False
        self._push()

    # -- keeping VTK in step ---------------------------------------------------------------
    def _ensure_normals(self):
        """Give the mapper point normals (computed, on a copy) if its mesh has none.

        Returns what to restore on :meth:`remove` (None when the mesh was left alone).
        """
        mapper = self.actor.GetMapper()
        if mapper is None:
            raise ValueError(f"{_WHERE}: the actor has no mapper (no mesh to light)")
        mapper.Update()
        data = mapper.GetInput()
        if data is None or data.GetPointData().GetNormals() is not None:
            return None
        import pyvista as pv

        surface = pv.wrap(data)
        if not isinstance(surface, pv.PolyData):
            surface = surface.extract_surface()
        with_normals = surface.compute_normals(cell_normals=False, split_vertices=True,
                                               feature_angle=30.0)
        connection = mapper.GetInputConnection(0, 0) if mapper.GetNumberOfInputConnections(0) else None
        saved = ("connection", connection) if connection is not None else ("data", data)
        mapper.SetInputData(with_normals)
        return saved

    def _world(self) -> np.ndarray:
        return _matrix(self.actor.GetMatrix())

    def _push(self) -> None:
        """Set every uniform from the handle's scene (uniforms only)."""
        scene = self._scene
        if self.renderer is None:  # the plotter is gone
            return
        camera = self.renderer.GetActiveCamera()
        if self._follow_camera:
            scene = apply_override(scene, "lights", [_camera_light(camera)], file=_WHERE)
        eye = np.asarray(camera.GetPosition(), float)
        self._uniforms.set_all(scene, 0, eye, self._world(), closed=self._closed)

    def _on_render(self, *_args) -> None:
        camera = self.renderer.GetActiveCamera()
        world = self._world()
        key = np.concatenate([camera.GetPosition(), camera.GetFocalPoint(), camera.GetViewUp(),
                              world.ravel()]).tobytes()
        if key == self._key:
            return
        self._key = key
        self._push()  # the eye, the model matrix and (camera light) the light moved

    def remove(self) -> None:
        """Give the actor back to VTK's own lighting, as it was before.

        Examples
        --------
        >>> import pyvista as pv
        >>> import vislight as vl
        >>> pl = pv.Plotter(off_screen=True)
        >>> actor = pl.add_mesh(pv.Sphere())
        >>> vl.apply_lighting(actor, pl).remove()
        >>> pl.close()
        """
        if self._removed:
            return
        self._removed = True
        if self.renderer is not None:
            self.renderer.RemoveObserver(self._observer)
        remove_replacements(self.actor)
        sp = self.actor.GetShaderProperty()
        for uniforms in (sp.GetVertexCustomUniforms(), sp.GetFragmentCustomUniforms()):
            names = [uniforms.GetNthUniformName(i) for i in range(uniforms.GetNumberOfUniforms())]
            for name in names:
                if name.startswith("vl"):
                    uniforms.RemoveUniform(name)
        prop = self.actor.GetProperty()
        prop.SetInterpolation(self._saved_prop[0])
        prop.SetLighting(self._saved_prop[1])
        if self._saved_input is not None:
            kind, what = self._saved_input
            mapper = self.actor.GetMapper()
            if kind == "connection":
                mapper.SetInputConnection(what)
            else:
                mapper.SetInputData(what)
        if lighting_of(self.actor) is self:
            del _HANDLES[self.actor]

    def __repr__(self) -> str:
        state = "removed" if self._removed else f"{self.model}, {self.interpolation}"
        return f"<LitActor {state}, shininess {self.shininess:g}>"


def _light_dicts(value) -> list[dict]:
    """A light (Light or dict) or a list of them, as a scene's ``lights`` list."""
    if isinstance(value, (Light, dict)):
        value = [value]
    return [li.model_dump() if isinstance(li, Light) else dict(li) for li in value]


def _material_dict(value) -> dict:
    if isinstance(value, str):
        return {"preset": value}
    if isinstance(value, Material):
        return value.model_dump(exclude_none=True)
    return dict(value)


def _is_closed(actor) -> bool:
    """Whether the actor's surface has no open edges (Gouraud then lights the front only)."""
    data = actor.GetMapper().GetInput()
    if not isinstance(data, vtk.vtkPolyData) or data.GetNumberOfCells() == 0:
        return False
    import pyvista as pv

    return pv.wrap(data).n_open_edges == 0


def _lighting_scene(*, model="phong", interpolation="fragment", normal_matrix="inverse-transpose",
                   terms=None, ka=None, kd=None, ks=None, shininess=None, preset=None,
                   light=None) -> Scene:
    """The one-object scene that holds an actor's lighting (validated like a scene file)."""
    material: dict[str, Any] = {}
    if preset is not None:
        material["preset"] = preset
    for name, value in (("ka", ka), ("kd", kd), ("ks", ks), ("shininess", shininess)):
        if value is not None:
            material[name] = list(value) if name != "shininess" else value
    shading: dict[str, Any] = {"model": model, "interpolation": interpolation,
                               "normal_matrix": normal_matrix}
    if terms is not None:
        shading["terms"] = list(terms)
    obj = {"shape": "mesh", "path": "<your mesh>", "material": material}
    data: dict[str, Any] = {"shading": shading, "objects": [obj]}
    if light is not None:
        data["lights"] = _light_dicts(light)
    try:
        return parse_scene(data, _WHERE)
    except VislightError as exc:
        raise ValueError(exc.one_line()) from None


def apply_lighting(actor, plotter, *, model: str = "phong", interpolation: str = "fragment",
                   normal_matrix: str = "inverse-transpose", terms=None, ka=None, kd=None,
                   ks=None, shininess=None, preset: str | None = None, light=None) -> LitActor:
    """Light a pyvista (or plain VTK) actor with vislight's shaders.

    The actor keeps its mesh, its place in the plotter and pyvista's other shader features
    (its replacements go through pyvista's ``Actor.add_shader_replacement``, under the
    feature name ``"vislight"``); its colour comes from the material, not from
    ``add_mesh``'s ``color`` or scalars. A mesh without point normals is drawn with normals
    computed on a copy (sharp edges over 30 degrees kept). ``show_edges`` is drawn by VTK's
    own lighting, which ours replaces: the surface is lit, but its edges do not show (a
    warning says so); add them as a mesh of their own.

    Parameters
    ----------
    actor : pyvista.Actor or vtk.vtkActor
        What ``plotter.add_mesh`` returned, or a ``vtkActor`` added to ``plotter``.
    plotter : pyvista.Plotter
        The plotter that draws it (its renderer needs one VTK light switched on, as
        pyvista's default lighting has; our shader uses its own light).
    model : {"phong", "blinn-phong", "lambert", "lecture"}
        The lighting model.
    interpolation : {"fragment", "vertex", "flat"}
        Lit per fragment (Phong shading), per vertex (Gouraud) or per face.
    normal_matrix : {"inverse-transpose", "model"}
        Normals through the inverse transpose of the actor's matrix, or naively through
        the matrix itself.
    terms : list of str, optional
        The terms drawn; all three by default.
    ka, kd, ks : sequence of 3 floats, optional
        Reflectances per RGB channel; by default the preset's, else vislight's default
        material.
    shininess : float, optional
        The specular exponent.
    preset : str, optional
        A material of ``vl.examples.materials()`` (``"gold"``); explicit values win.
    light : vislight.scene.Light or dict, or a list of them, optional
        A light as a scene file's ``[light]`` table, in world coordinates
        (``{"type": "point", "position": [2, 2, 3]}``), or up to 8 (``[[lights]]``); by
        default a light over the camera's right shoulder that follows the camera.

    Returns
    -------
    LitActor
        The handle: change its attributes, or ``remove()`` it.

    Raises
    ------
    ValueError
        A value out of range (the message names the field), or a renderer without a light.

    Examples
    --------
    >>> import pyvista as pv
    >>> import vislight as vl
    >>> pl = pv.Plotter(off_screen=True, window_size=(200, 200))
    >>> actor = pl.add_mesh(pv.Sphere(theta_resolution=12, phi_resolution=12))
    >>> lit = vl.apply_lighting(actor, pl, model="blinn-phong", preset="gold")
    >>> lit.interpolation = "vertex"
    >>> pl.screenshot().shape
    (200, 200, 3)
    >>> pl.close()
    """
    renderer = _renderer_of(actor, plotter)
    lights = renderer.GetLights()
    if not any(lights.GetItemAsObject(i).GetSwitch() for i in range(lights.GetNumberOfItems())):
        raise ValueError(f"{_WHERE}: the plotter has no light switched on; vislight's shader needs "
                         "one VTK light (its values are not used): keep pyvista's default lighting "
                         "or add a pyvista.Light")
    scene = _lighting_scene(model=model, interpolation=interpolation, normal_matrix=normal_matrix,
                           terms=terms, ka=ka, kd=kd, ks=ks, shininess=shininess, preset=preset,
                           light=light)
    if actor.GetProperty().GetEdgeVisibility():
        warnings.warn("apply_lighting: VTK draws show_edges into its own lighting, which ours "
                      "replaces: the edges do not show; add them as a mesh of their own "
                      "(plotter.add_mesh(mesh.extract_all_edges(), color='black'))", stacklevel=2)
    old = lighting_of(actor)
    if old is not None:
        old.remove()
    handle = LitActor(actor, renderer, scene, follow_camera=light is None,
                      closed=_is_closed(actor) if actor.GetMapper() else False)
    _HANDLES[actor] = weakref.ref(handle)
    return handle


def lighting_of(actor) -> LitActor | None:
    """The handle of the lighting :func:`apply_lighting` put on ``actor`` (None if none).

    Examples
    --------
    >>> import pyvista as pv
    >>> import vislight as vl
    >>> pl = pv.Plotter(off_screen=True)
    >>> actor = pl.add_mesh(pv.Sphere())
    >>> vl.lighting_of(actor) is None
    True
    >>> lit = vl.apply_lighting(actor, pl)
    >>> vl.lighting_of(actor) is lit
    True
    >>> pl.close()
    """
    ref = _HANDLES.get(actor)
    return ref() if ref is not None else None


def add_lit_mesh(plotter, mesh, *, model: str = "phong", interpolation: str = "fragment",
                 normal_matrix: str = "inverse-transpose", terms=None, ka=None, kd=None, ks=None,
                 shininess=None, preset: str | None = None, light=None,
                 **add_mesh_kwargs) -> LitActor:
    """Add a mesh to a plotter, lit by vislight: ``plotter.add_mesh`` + :func:`apply_lighting`.

    Parameters
    ----------
    plotter : pyvista.Plotter
        Where to draw.
    mesh : pyvista.DataSet
        The mesh (point normals are computed when it has none).
    model, interpolation, normal_matrix, terms, ka, kd, ks, shininess, preset, light
        As for :func:`apply_lighting`.
    **add_mesh_kwargs
        Passed to ``plotter.add_mesh`` (``name``, ``opacity``, ``show_edges``...).

    Returns
    -------
    LitActor
        The handle; its ``actor`` is what ``add_mesh`` returned.

    Examples
    --------
    >>> import pyvista as pv
    >>> import vislight as vl
    >>> pl = pv.Plotter(off_screen=True, window_size=(200, 200))
    >>> lit = vl.add_lit_mesh(pl, pv.ParametricTorus(), model="blinn-phong", shininess=60)
    >>> lit.actor is pl.actors[next(iter(pl.actors))]
    True
    >>> pl.close()
    """
    actor = plotter.add_mesh(mesh, **add_mesh_kwargs)
    return apply_lighting(actor, plotter, model=model, interpolation=interpolation,
                          normal_matrix=normal_matrix, terms=terms, ka=ka, kd=kd, ks=ks,
                          shininess=shininess, preset=preset, light=light)

"""Our lighting on a pyvista user's own actor: :func:`apply_lighting` and :func:`add_lit_mesh`.

The handle, :class:`LitActor`, keeps everything it needs (the lighting as a one-object
:class:`~vislight.scene.Scene`, the uniforms, the observer that follows the camera) and
writes no attribute onto VTK objects. Changing one of its attributes sets uniforms; the
program is written for the interpolation, the model and the kinds of the lights on
(:func:`~vislight.scene.uniforms.program_name` ``planned``), and VTK compiles each once,
the first time it draws with it, as it does its own lighting.

Everything is checked before anything is drawn: a bad argument raises one ``TypeError`` or
``ValueError`` line that starts with the function's name and names the argument, and
:func:`add_lit_mesh` leaves nothing in the plotter when it raises. What each of pyvista's
``add_mesh`` keywords does here is the table of ``docs/python-api.md``.
"""

from __future__ import annotations

import difflib
import functools
import warnings
import weakref
from collections.abc import Iterable, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from vislight import _vtk as vtk
from vislight.core.errors import VislightError
from vislight.rendering.data_color import DATA_DEFINES as _DATA_DEFINES
from vislight.rendering.data_color import (  # noqa: F401 (DATA_KA, DATA_KD: re-exported)
    DATA_KA,
    DATA_KD,
    data_color_path,
)
from vislight.rendering.shader import (
    MAX_LIGHTS,
    LightingUniforms,
    install_replacements,
    remove_replacements,
    set_actor_defines,
)
from vislight.scene import Light, Material, Scene, apply_override, parse_scene
from vislight.scene.schema import InterpolationName, ModelName, NormalMatrixName

if TYPE_CHECKING:  # for type checkers only: pyvista is imported on first use
    import pyvista as pv

    #: what ``ka``, ``kd`` and ``ks`` take: numbers per RGB channel (numpy's too), or a
    #: colour as pyvista names one (``"red"``, ``"#ff0000"``, a ``pyvista.Color``)
    Coefficient = Sequence[float] | np.ndarray | str | pv.Color

#: actor -> a weak reference to its handle: one lighting per actor (a second apply_lighting
#: replaces the first). The renderer's observer owns the handle, and the handle its actor.
_HANDLES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()

#: what the errors of this module name as their source
_WHERE = "apply_lighting"

#: ``light="plotter"``: the plotter's own lights (pyvista's), read again every frame
PLOTTER_LIGHTS = "plotter"


def _matrix(m: vtk.vtkMatrix4x4) -> np.ndarray:
    return np.array([[m.GetElement(i, j) for j in range(4)] for i in range(4)], float)


def _kind(value) -> str:
    """A short name of a value's type for an error message (``pyvista.PolyData``)."""
    cls = type(value)
    module = cls.__module__.split(".")[0]
    return cls.__name__ if module in ("builtins", "vtkmodules") else f"{module}.{cls.__name__}"


def _plain(value):
    """Return numpy scalars and arrays (and tuples) as plain Python numbers and lists.

    That is what the schema reads; anything else is returned unchanged (the schema then
    names what it expected).
    """
    if isinstance(value, np.ndarray):
        return [_plain(v) for v in value.tolist()] if value.ndim else _plain(value.item())
    if isinstance(value, np.bool_):
        return bool(value)
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.floating):
        return float(value)
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    return value


def _coefficient(value, name: str, where: str):
    """Read ``ka``/``kd``/``ks``: numbers per RGB channel, or a colour.

    Numbers are taken as given (numpy too); a colour as pyvista names one (``"red"``,
    ``"#ff0000"``, ``pyvista.Color``).
    """
    if value is None:
        return None
    if isinstance(value, str) or type(value).__name__ == "Color":
        return _color(value, name, where)
    return _plain(value)


def _color(value, name: str, where: str) -> list[float]:
    """A colour as ``pyvista.Color`` reads it (names, hex, 0..1 floats, 0..255 ints, numpy)."""
    import pyvista as pv

    try:
        return list(pv.Color(_plain(value)).float_rgb)
    except (ValueError, TypeError):
        raise ValueError(f"{where}: {name}: expected a colour as pyvista takes it (a name, "
                         f"'#rrggbb', 3 floats in 0..1 or 3 ints in 0..255), got "
                         f"{_describe(value)}") from None


def _describe(value) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _number(value, name: str, where: str, low: float, high: float, low_open=False) -> float:
    v = _plain(value)
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not np.isfinite(v) \
            or not (low < v if low_open else low <= v) or v > high:
        span = f"{'>' if low_open else ''}{low:g}..{high:g}"
        raise ValueError(f"{where}: {name}: expected a number in {span}, got {_describe(value)}")
    return float(v)


def _renderer_of(actor, plotter):
    """The renderer of ``plotter`` that holds ``actor`` (None if none does)."""
    for renderer in getattr(plotter, "renderers", []):
        if renderer.HasViewProp(actor):
            return renderer
    return None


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


# -- pyvista's lights -----------------------------------------------------------------------------
def _vtk_light(light, camera) -> dict:
    """A ``pyvista.Light`` (or ``vtkLight``) as a scene's light, in world coordinates now.

    VTK's lighting, which this reproduces: the light's colour is its diffuse colour times
    its intensity, for the diffuse and the specular term; its ambient colour is not used
    (VTK's ambient term is the material's, once: see :func:`_light_source`). A camera light
    is placed by the camera (``GetCameraLightTransformMatrix``), a headlight sits at the
    camera; a positional light with a cone of 90 degrees or more is a point light.
    """
    pos = np.asarray(light.GetPosition(), float)
    focal = np.asarray(light.GetFocalPoint(), float)
    if light.LightTypeIsHeadlight():
        pos = np.asarray(camera.GetPosition(), float)
        focal = np.asarray(camera.GetFocalPoint(), float)
    else:
        m = (camera.GetCameraLightTransformMatrix() if light.LightTypeIsCameraLight()
             else light.GetTransformMatrix())
        if m is not None:
            m = _matrix(m)
            pos, focal = ((m @ [*p, 1.0])[:3] / (m @ [*p, 1.0])[3] for p in (pos, focal))
    color = [float(c) * light.GetIntensity() for c in light.GetDiffuseColor()]
    out: dict[str, Any] = {"ambient": [0.0, 0.0, 0.0], "diffuse": color, "specular": color,
                           "enabled": bool(light.GetSwitch())}
    direction = [float(x) for x in focal - pos]
    if not light.GetPositional():
        out.update(type="directional", direction=direction)
        return out
    out.update(position=[float(x) for x in pos],
               attenuation=[float(x) for x in light.GetAttenuationValues()])
    if light.GetConeAngle() >= 90.0:
        out["type"] = "point"
    else:
        out.update(type="spot", direction=direction, spot_cutoff=float(light.GetConeAngle()),
                   spot_exponent=float(light.GetExponent()))
    return out


def _lights_on(renderer) -> list:
    lights = renderer.GetLights()
    return [li for li in (lights.GetItemAsObject(i) for i in range(lights.GetNumberOfItems()))
            if li.GetSwitch()]


def _signature(light) -> np.ndarray:
    # a headlight's position is the camera's (VTK moves it every frame): not compared
    where = (0.0,) * 6 if light.LightTypeIsHeadlight() else (*light.GetPosition(),
                                                             *light.GetFocalPoint())
    return np.array([light.GetLightType(), light.GetPositional(), *where,
                     light.GetIntensity(), *light.GetDiffuseColor()])


@functools.cache
def _light_kit() -> tuple:
    """The signatures of pyvista's default lights (``lighting="light kit"``)."""
    from vtkmodules.vtkRenderingCore import vtkLightKit

    renderer = vtk.vtkRenderer()
    vtkLightKit().AddLightsToRenderer(renderer)
    return tuple(_signature(li) for li in _lights_on(renderer))


def _has_own_lights(renderer) -> bool:
    """Whether the renderer's lights are not pyvista's default light kit (the user's own)."""
    mine = [_signature(li) for li in _lights_on(renderer)]
    kit = _light_kit()
    # pyvista stores the kit's colours through 8-bit pyvista.Color: compare to 1/255
    return len(mine) != len(kit) or not all(np.allclose(a, b, atol=0.005)
                                            for a, b in zip(mine, kit))


def _light_items(value, where: str) -> list | str | None:
    """``light=``: None (the camera light), ``"plotter"``, or a list of dicts and vtkLights."""
    if value is None:
        return None
    if isinstance(value, str):
        if value != PLOTTER_LIGHTS:
            raise ValueError(f"{where}: light: expected a light, a list of lights or "
                             f"'{PLOTTER_LIGHTS}' (the plotter's own lights), got {value!r}")
        return PLOTTER_LIGHTS
    one = isinstance(value, (dict, Light, vtk.vtkLight))
    items = [value] if one else value
    if not isinstance(items, (list, tuple)):
        raise TypeError(f"{where}: light: expected a dict, a vislight.scene.Light, a "
                        f"pyvista.Light, a list of them or '{PLOTTER_LIGHTS}', got a "
                        f"{_kind(value)}")
    out: list = []
    for i, li in enumerate(items):
        if isinstance(li, vtk.vtkLight):
            out.append(li)
        elif isinstance(li, Light):
            out.append(li.model_dump())
        elif isinstance(li, dict):
            out.append(_plain(li))
        else:
            raise TypeError(f"{where}: light[{i}]: expected a dict, a vislight.scene.Light or a "
                            f"pyvista.Light, got a {_kind(li)}")
    return out


def _light_source(items, renderer, where: str) -> tuple[list[dict] | None, bool]:
    """Return the lights ``items`` give now, and whether any is pyvista's.

    The lights are the scene's list (None: the camera light). With a pyvista light the
    ambient term is VTK's: the material's ka, once.
    """
    if items is None:
        return None, False
    camera = renderer.GetActiveCamera()
    if items == PLOTTER_LIGHTS:
        on = _lights_on(renderer)
        if len(on) > MAX_LIGHTS:
            raise ValueError(f"{where}: light: the plotter has {len(on)} lights on; vislight "
                             f"draws up to {MAX_LIGHTS}")
        return [_vtk_light(li, camera) for li in on], True
    pyvista = any(isinstance(li, vtk.vtkLight) for li in items)
    return [_vtk_light(li, camera) if isinstance(li, vtk.vtkLight) else li for li in items], pyvista


def _global_ambient(pyvista_lights: bool) -> list[float]:
    # VTK adds the material's ambient colour once, whatever the lights; a pyvista light
    # brings no ambient of its own (see _vtk_light), so the scene's global ambient carries it
    return [1.0, 1.0, 1.0] if pyvista_lights else [0.0, 0.0, 0.0]


# -- read-only copies -----------------------------------------------------------------------------
@functools.cache
def _frozen_class(cls):
    from pydantic import ConfigDict

    def model_dump(self, **kwargs):
        kwargs.setdefault("warnings", False)  # its vectors are tuples, the schema's lists
        return cls.model_dump(self, **kwargs)

    frozen = type(cls.__name__, (cls,), {
        "model_config": ConfigDict(**{**cls.model_config, "frozen": True}),
        "__module__": cls.__module__, "__doc__": cls.__doc__, "model_dump": model_dump})
    frozen.__qualname__ = cls.__qualname__
    return frozen


def _frozen(model):
    """A read-only copy of a scene model: assigning raises, its vectors are tuples."""
    data = {k: tuple(v) if isinstance(v, list) else v for k, v in model.__dict__.items()}
    return _frozen_class(type(model)).model_construct(_fields_set=set(model.model_fields_set),
                                                      **data)


def _model_dict(model) -> dict:
    return {k: list(v) if isinstance(v, tuple) else v for k, v in model.model_dump().items()}


# -- colour by data -------------------------------------------------------------------------------
# shared with the scene view (a mesh file's array): vislight.rendering.data_color
def _vtk_material(actor, data: bool) -> dict:
    """ka, kd, ks and shininess as VTK lights the actor's property.

    ``ka = Ambient * AmbientColor``, ``kd = Diffuse * DiffuseColor``, ``ks = Specular *
    SpecularColor``; coloured by data (``data``), the data colour stands in for the ambient
    and the diffuse colour, so ka and kd are grey there.
    """
    prop = actor.GetProperty()
    white = np.ones(3)
    ambient = white if data else np.asarray(prop.GetAmbientColor(), float)
    diffuse = white if data else np.asarray(prop.GetDiffuseColor(), float)
    return {"ka": (prop.GetAmbient() * ambient).tolist(),
            "kd": (prop.GetDiffuse() * diffuse).tolist(),
            "ks": (prop.GetSpecular() * np.asarray(prop.GetSpecularColor(), float)).tolist(),
            "shininess": float(prop.GetSpecularPower())}


def _with_material(scene: Scene, values: dict, where: str) -> Scene:
    for name, value in values.items():
        try:
            scene = apply_override(scene, f"objects.0.material.{name}", _plain(value), file=where)
        except VislightError as exc:
            raise ValueError(exc.one_line()) from None
    return scene


class LitActor:
    """The handle :func:`apply_lighting` returns: our lighting on one actor.

    Setting an attribute changes uniforms; the first frame with a new interpolation, model
    or kind of light compiles the program written for it (once: VTK keeps it); call
    ``plotter.render()`` (or ``show``) to see the change. Values are checked like the keys
    of a scene file; a bad one raises ``ValueError`` and changes nothing. An attribute not
    listed here raises ``AttributeError`` (``lit.shinyness = 5`` is a typo, not a new
    attribute). What the getters return is read-only: tuples and frozen copies; set the
    attribute again to change it (``lit.kd = (1, 0, 0)``, not ``lit.kd[0] = 1``).

    Attributes
    ----------
    model : {"lambert", "phong", "blinn-phong", "lecture"}
    interpolation : {"flat", "vertex", "fragment"}
    normal_matrix : {"inverse-transpose", "model"}
    terms : tuple of str
        Some of ``"ambient"``, ``"diffuse"``, ``"specular"``.
    ka, kd, ks : tuple of float
        Ambient, diffuse and specular reflectance per RGB channel (set 3 numbers, numpy
        too, or a colour: ``"red"``, ``"#ff8000"``, ``pyvista.Color``).
    shininess : float
    material : vislight.scene.Material
        All four coefficients (a frozen copy); set it to a ``Material``, a dict or a preset
        name.
    light : vislight.scene.Light or None
        The (first) light, a frozen copy in world coordinates; ``None`` is the camera light
        (over the camera's right shoulder, following the camera). Set a dict, a ``Light``,
        a ``pyvista.Light``, ``"plotter"`` or ``None``.
    lights : tuple of vislight.scene.Light or None
        All the lights (up to 8); ``None`` is the camera light. Set as ``light``, or a list.
    actor : pyvista.Actor or vtk.vtkActor
        The actor lit (read-only).
    renderer : pyvista.Renderer
        The renderer that draws it (read-only).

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

    #: the attributes a user may set (the others are read-only or internal)
    SETTABLE = ("model", "interpolation", "normal_matrix", "terms", "ka", "kd", "ks",
                "shininess", "material", "light", "lights")

    def __init__(self, actor, renderer, scene: Scene, source, closed: bool):
        # The renderer's observer owns the handle (the lighting follows the camera even if
        # the handle is dropped); the handle holds the renderer weakly, so no cycle keeps
        # VTK objects alive.
        self._actor = actor
        self._renderer = weakref.ref(renderer)
        self._scene = scene
        # the lights: None, the camera light; "plotter", the renderer's; else a list of
        # scene light dicts and pyvista/VTK lights (these converted again every frame)
        self._source = source
        self._closed = closed  # no open edges: two-sided "auto" lights the front only
        self._removed = False
        self._key: bytes | None = None  # the camera and model matrix the uniforms were set for
        self._stamp: tuple | None = None  # VTK's modified times of what the key is made of
        prop = actor.GetProperty()
        self._saved_prop = (prop.GetInterpolation(), prop.GetLighting())
        self._saved_input = self._ensure_normals()
        self._data = data_color_path(actor)  # how VTK colours it by data (None: it does not)
        set_actor_defines(actor, _DATA_DEFINES[self._data])
        install_replacements(actor, program="phong")
        self._uniforms = LightingUniforms(actor)
        self._observer: int | None = None
        self._follow(True)
        # the renderer's props: when the actor leaves (remove_actor, clear, a name= re-add)
        # the renderer lets go of the handle (see _follow); the watcher holds it weakly
        props = renderer.GetViewProps()
        self._props = weakref.ref(props)
        self._watch = _watch_membership(props, weakref.ref(self))
        self._push()

    def __setattr__(self, name: str, value) -> None:
        if name.startswith("_") or name in self.SETTABLE:
            object.__setattr__(self, name, value)
            return
        if name in ("actor", "renderer"):
            raise AttributeError(f"LitActor.{name} is read-only")
        near = difflib.get_close_matches(name, self.SETTABLE, n=1)
        hint = f"did you mean {near[0]!r}? " if near else ""
        raise AttributeError(f"LitActor has no attribute {name!r}; {hint}the attributes are "
                             f"{', '.join(self.SETTABLE)}")

    @property
    def actor(self):
        """The actor lit."""
        return self._actor

    @property
    def renderer(self):
        """The renderer that draws the actor."""
        return self._renderer()

    # -- the lighting, as attributes -------------------------------------------------------
    def _get_shading(self, name: str):
        return getattr(self._scene.shading, name)

    def _check_live(self) -> None:
        if self._removed:
            raise RuntimeError("this lighting was removed; call vl.apply_lighting again")

    def _set(self, key: str, value: Any) -> None:
        self._check_live()
        try:
            self._scene = apply_override(self._scene, key, _plain(value), file=_WHERE)
        except VislightError as exc:
            raise ValueError(exc.one_line()) from None
        self._push()

    def _set_coefficient(self, name: str, value) -> None:
        self._set(f"objects.0.material.{name}", _coefficient(value, name, _WHERE))

    @property
    def model(self) -> ModelName:
        """The lighting model."""
        return self._get_shading("model")

    # the setters take any str (pyvista's idiom: ``for m in ["phong", ...]: lit.model = m``
    # type-checks); a wrong one is the schema's one-line ValueError, with a suggestion
    @model.setter
    def model(self, value: ModelName | str) -> None:
        self._set("shading.model", value)

    @property
    def interpolation(self) -> InterpolationName:
        """Where the lighting is computed: per face, vertex or fragment."""
        return self._get_shading("interpolation")

    @interpolation.setter
    def interpolation(self, value: InterpolationName | str) -> None:
        self._set("shading.interpolation", value)

    @property
    def normal_matrix(self) -> NormalMatrixName:
        """How normals are transformed: the inverse transpose or M itself."""
        return self._get_shading("normal_matrix")

    @normal_matrix.setter
    def normal_matrix(self, value: NormalMatrixName | str) -> None:
        self._set("shading.normal_matrix", value)

    @property
    def terms(self) -> tuple[str, ...]:
        """The terms drawn (ambient, diffuse, specular)."""
        return tuple(self._get_shading("terms"))

    @terms.setter
    def terms(self, value: Iterable[str]) -> None:
        # a list of terms (numpy's too); anything else goes to the schema, which names it
        # in one line (``lit.terms = 5`` was a raw TypeError)
        self._set("shading.terms", list(_plain(value))
                  if not isinstance(value, str) and hasattr(value, "__iter__") else value)

    @property
    def ka(self) -> tuple[float, float, float]:
        """Ambient reflectance, RGB."""
        return tuple(self._scene.objects[0].material.ka)

    @ka.setter
    def ka(self, value: Coefficient) -> None:
        self._set_coefficient("ka", value)

    @property
    def kd(self) -> tuple[float, float, float]:
        """Diffuse reflectance, RGB."""
        return tuple(self._scene.objects[0].material.kd)

    @kd.setter
    def kd(self, value: Coefficient) -> None:
        self._set_coefficient("kd", value)

    @property
    def ks(self) -> tuple[float, float, float]:
        """Specular reflectance, RGB."""
        return tuple(self._scene.objects[0].material.ks)

    @ks.setter
    def ks(self, value: Coefficient) -> None:
        self._set_coefficient("ks", value)

    @property
    def shininess(self) -> float:
        """The specular exponent."""
        return self._scene.objects[0].material.shininess

    @shininess.setter
    def shininess(self, value: float) -> None:
        self._set("objects.0.material.shininess", value)

    @property
    def material(self) -> Material:
        """The material (a frozen copy: set the attribute to change it)."""
        return _frozen(self._scene.objects[0].material)

    @material.setter
    def material(self, value) -> None:
        self._set("objects.0.material", _material_dict(value, _WHERE))

    @property
    def light(self) -> Light | None:
        """The (first) light, or None for the camera light."""
        lights = self.lights
        return None if lights is None else (lights[0] if lights else None)

    @light.setter
    def light(self, value) -> None:
        self.lights = value if value is None or isinstance(value, str) else [value]

    @property
    def lights(self) -> tuple[Light, ...] | None:
        """All the lights (up to 8, as a scene's ``[[lights]]``), or None for the camera light."""
        if self._source is None:
            return None
        lights = self._scene.lights
        live = self._live_lights(self.renderer.GetActiveCamera()) if self.renderer else None
        if live is not None:
            lights = apply_override(self._scene, "lights", live, file=_WHERE).lights
        return tuple(_frozen(li) for li in lights)

    @lights.setter
    def lights(self, value) -> None:
        self._check_live()
        source = _light_items(value, _WHERE)
        lights, pyvista = _light_source(source, self.renderer, _WHERE)
        scene = self._scene
        try:
            if lights is not None:
                scene = apply_override(scene, "lights", lights, file=_WHERE)
            scene = apply_override(scene, "lighting.global_ambient", _global_ambient(pyvista),
                                   file=_WHERE)
        except VislightError as exc:
            raise ValueError(exc.one_line()) from None
        self._scene, self._source, self._key, self._stamp = scene, source, None, None
        self._push()

    # -- keeping VTK in step ---------------------------------------------------------------
    def _ensure_normals(self):
        """Give the mapper point normals (computed) if its mesh has none.

        The normals are a VTK filter on the user's mesh, not a copy: VTK runs it again when
        the mesh changes (``mesh.points[:] = ...`` marks it modified), so an edit in place
        shows, lit with its new normals, as plain pyvista shows it. Sharp edges over 30
        degrees are kept (the points there split); a mesh that is not PolyData goes through
        its surface first. Returns what to restore on :meth:`remove` (None when the mesh
        was left alone).
        """
        mapper = self.actor.GetMapper()
        mapper.Update()
        data = mapper.GetInput()
        if data is None or data.GetPointData().GetNormals() is not None:
            return None
        if mapper.GetNumberOfInputConnections(0):
            saved, source = ("connection", mapper.GetInputConnection(0, 0)), None
        else:  # a mapper given its data directly
            saved, source = ("data", data), data
        port = saved[1] if source is None else None
        if not data.IsA("vtkPolyData"):
            surface = vtk.vtkDataSetSurfaceFilter()
            surface.SetInputConnection(port) if port is not None else surface.SetInputData(source)
            port, source = surface.GetOutputPort(), None
        # pyvista's compute_normals(cell_normals=False, split_vertices=True)
        normals = vtk.vtkPolyDataNormals()
        normals.SetComputeCellNormals(False)
        normals.SetComputePointNormals(True)
        normals.SetSplitting(True)
        normals.SetFeatureAngle(30.0)
        normals.SetConsistency(True)
        normals.SetAutoOrientNormals(False)
        normals.SetNonManifoldTraversal(True)
        normals.SetInputConnection(port) if port is not None else normals.SetInputData(source)
        mapper.SetInputConnection(normals.GetOutputPort())
        mapper.Update()
        return saved

    def _follow(self, on: bool) -> None:
        """Observe the renderer's frames (``on``), or stop: the observer owns the handle."""
        renderer = self.renderer
        if renderer is None or on == (self._observer is not None):
            return
        if on:
            self._observer = renderer.AddObserver(vtk.vtkCommand.StartEvent, self._on_render)
            self._key = self._stamp = None
        else:
            renderer.RemoveObserver(self._observer)
            self._observer = None

    def _membership_changed(self) -> None:
        """The renderer's props changed: follow its frames while it draws the actor."""
        renderer = self.renderer
        if renderer is None or self._removed:
            return
        self._follow(bool(renderer.HasViewProp(self.actor)))

    def _world(self) -> np.ndarray:
        return _matrix(self.actor.GetMatrix())

    def _live_lights(self, camera) -> list[dict] | None:
        """Return the lights that follow the camera or pyvista's lights, as they are now.

        None: the scene's own lights, which stay put.
        """
        if self._source is None:
            return [_camera_light(camera)]
        if self._source != PLOTTER_LIGHTS and not any(isinstance(li, vtk.vtkLight)
                                                      for li in self._source):
            return None
        if self._source == PLOTTER_LIGHTS:
            return [_vtk_light(li, camera) for li in _lights_on(self.renderer)[:MAX_LIGHTS]]
        return [_vtk_light(li, camera) if isinstance(li, vtk.vtkLight) else li
                for li in self._source]

    def _push(self, lights: list[dict] | None = None) -> None:
        """Set every uniform from the handle's scene (uniforms only)."""
        scene = self._scene
        if self.renderer is None:  # the plotter is gone
            return
        camera = self.renderer.GetActiveCamera()
        lights = self._live_lights(camera) if lights is None else lights
        if lights is not None:
            scene = apply_override(scene, "lights", lights, file=_WHERE)
        eye = np.asarray(camera.GetPosition(), float)
        self._uniforms.set_all(scene, 0, eye, self._world(), closed=self._lit_as_closed(),
                               view=_matrix(camera.GetModelViewTransformMatrix()))

    def _lit_as_closed(self) -> bool:
        # a translucent closed surface shows its inside: both sides are lit, as VTK does
        return self._closed and self.actor.GetProperty().GetOpacity() >= 1.0

    def _stamp_now(self, camera) -> tuple:
        """VTK's modified times of the camera, the actor and the lights read every frame.

        Unchanged, nothing the uniforms are made of has changed: a frame costs 10 us here
        rather than the 250 us of reading five lights into dicts (measured with pyvista's
        light kit).
        """
        if self._source == PLOTTER_LIGHTS:
            collection = self.renderer.GetLights()
            lights = [collection.GetItemAsObject(i) for i in range(collection.GetNumberOfItems())]
            stamp = [collection.GetMTime(), *(li.GetMTime() for li in lights)]
        elif self._source is None:
            stamp = []
        else:
            stamp = [li.GetMTime() for li in self._source if isinstance(li, vtk.vtkLight)]
        return (camera.GetMTime(), self.actor.GetMTime(), self._lit_as_closed(), *stamp)

    def _on_render(self, *_args) -> None:
        data = data_color_path(self.actor)
        if data != self._data:  # scalars shown or hidden (VTK rebuilds its program too)
            self._data = data
            set_actor_defines(self.actor, _DATA_DEFINES[data])
        camera = self.renderer.GetActiveCamera()
        stamp = self._stamp_now(camera)
        if stamp == self._stamp:
            return
        self._stamp = stamp
        world = self._world()
        lights = self._live_lights(camera)
        key = np.concatenate([camera.GetPosition(), camera.GetFocalPoint(), camera.GetViewUp(),
                              world.ravel()]).tobytes() + repr((lights, self._lit_as_closed())).encode()
        if key == self._key:
            return
        self._key = key
        self._push(lights)  # the eye, the model matrix or the (camera, pyvista) lights moved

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
        self._follow(False)
        props = self._props()
        if props is not None:
            props.RemoveObserver(self._watch)
        remove_replacements(self.actor)
        set_actor_defines(self.actor, "")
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


def _watch_membership(props, handle_ref) -> int:
    """Observe a renderer's props for one handle, held weakly; return the observer's tag.

    The observer removes itself once the handle is gone.
    """
    tag = [0]

    def on_modified(caller, _event):
        handle = handle_ref()
        if handle is None:
            caller.RemoveObserver(tag[0])
            return
        handle._membership_changed()

    tag[0] = props.AddObserver(vtk.vtkCommand.ModifiedEvent, on_modified)
    return tag[0]


def _material_dict(value, where: str) -> dict:
    if isinstance(value, str):
        return {"preset": value}
    if isinstance(value, Material):
        return _model_dict(value)
    if not isinstance(value, dict):
        raise TypeError(f"{where}: material: expected a vislight.scene.Material, a dict or a "
                        f"preset name, got a {_kind(value)}")
    out = _plain(value)
    for name in ("ka", "kd", "ks"):
        if name in value:
            out[name] = _coefficient(value[name], name, where)
    return out


def _is_closed(actor) -> bool:
    """Whether the actor's surface has no open edges (Gouraud then lights the front only)."""
    data = actor.GetMapper().GetInput()
    if not isinstance(data, vtk.vtkPolyData) or data.GetNumberOfCells() == 0:
        return False
    import pyvista as pv

    return pv.wrap(data).n_open_edges == 0


def _lighting_scene(where: str = _WHERE, *, model="phong", interpolation="fragment",
                    normal_matrix="inverse-transpose", terms=None, ka=None, kd=None, ks=None,
                    shininess=None, preset=None, lights=None, pyvista_lights=False) -> Scene:
    """The one-object scene that holds an actor's lighting (validated like a scene file)."""
    material: dict[str, Any] = {}
    if preset is not None:
        material["preset"] = preset
    for name, value in (("ka", ka), ("kd", kd), ("ks", ks)):
        if value is not None:
            material[name] = _coefficient(value, name, where)
    if shininess is not None:
        material["shininess"] = _plain(shininess)
    shading: dict[str, Any] = {"model": model, "interpolation": interpolation,
                               "normal_matrix": normal_matrix}
    if terms is not None:
        # a list of terms (numpy's too); anything else goes to the schema, which names it
        iterable = not isinstance(terms, str) and hasattr(terms, "__iter__")
        shading["terms"] = _plain(list(terms)) if iterable else terms
    obj = {"shape": "mesh", "path": "<your mesh>", "material": material}
    data: dict[str, Any] = {"shading": shading, "objects": [obj],
                            "lighting": {"global_ambient": _global_ambient(pyvista_lights)}}
    if lights is not None:
        data["lights"] = lights
    try:
        return parse_scene(data, where)
    except VislightError as exc:
        raise ValueError(exc.one_line()) from None


# -- what can be lit ------------------------------------------------------------------------------
def _is_plotter(value) -> bool:
    import pyvista as pv

    return isinstance(value, pv.BasePlotter)


def _check_plotter(plotter, where: str, call: str) -> None:
    if not _is_plotter(plotter):
        raise TypeError(f"{where}: plotter: expected a pyvista.Plotter, got a {_kind(plotter)}; "
                        f"the call is vl.{call}")


def _refuse_data(data, where: str, name: str) -> None:
    """Refuse, in one line, a mesh that our lighting cannot draw.

    That is composite data, and data with no faces (points and lines have no normal).
    """
    if data.IsA("vtkCompositeDataSet"):
        raise TypeError(f"{where}: {name}: a {_kind(data)} (several blocks) is not lit by "
                        "vislight; add each block (for block in mesh: vl.add_lit_mesh(plotter, "
                        "block)) or mesh.combine()")
    if data.IsA("vtkPolyData"):
        faces = data.GetNumberOfPolys() + data.GetNumberOfStrips()
    elif data.IsA("vtkDataSet"):
        faces = data.GetNumberOfCells() if data.GetMaxSpatialDimension() >= 2 else 0
    else:
        return
    if faces == 0:
        raise ValueError(f"{where}: {name}: the mesh has no faces (only points or lines), and "
                         "vislight lights surfaces (a point or a line has no normal): draw it "
                         "with plotter.add_mesh, or give it a surface (mesh.tube(), "
                         "mesh.glyph(geom=pv.Sphere()))")


def _check_actor(actor, plotter, where: str = _WHERE, name: str = "actor"):
    """The renderer of ``plotter`` that draws ``actor``, or one line saying what is wrong."""
    if _is_plotter(actor):
        raise TypeError(f"{where}: actor: expected what plotter.add_mesh returned, got a "
                        f"{_kind(actor)} (the arguments are swapped?); the call is "
                        f"vl.{where}(actor, plotter, ...)")
    _check_plotter(plotter, where, f"{where}(actor, plotter, ...)")
    if isinstance(actor, LitActor):
        raise TypeError(f"{where}: actor: got a LitActor (already lit); pass its .actor, or "
                        "change its attributes")
    if isinstance(actor, vtk.vtkDataSet) or hasattr(actor, "IsA") and actor.IsA("vtkDataObject"):
        raise TypeError(f"{where}: actor: expected what plotter.add_mesh returned, got a mesh "
                        f"({_kind(actor)}); for a mesh, use vl.add_lit_mesh(plotter, mesh)")
    if not isinstance(actor, vtk.vtkActor):
        what = ""
        if hasattr(actor, "IsA"):
            what = (" (text and 2D actors are not lit)" if actor.IsA("vtkActor2D") else
                    " (a volume is not a surface: vislight lights surfaces)"
                    if actor.IsA("vtkVolume") else
                    " (an image is not a surface: vislight lights surfaces)"
                    if actor.IsA("vtkImageSlice") else "")
        raise TypeError(f"{where}: actor: expected a surface actor (pyvista.Actor or "
                        f"vtk.vtkActor, what plotter.add_mesh returns), got a {_kind(actor)}{what}")
    renderer = _renderer_of(actor, plotter)
    if renderer is None:
        raise ValueError(f"{where}: actor: not in this plotter (it is in another one, or was "
                         "removed): pass the plotter that draws it, or plotter.add_actor(actor) "
                         "first")
    mapper = actor.GetMapper()
    if mapper is None:
        raise ValueError(f"{where}: actor: it has no mapper (no mesh to light)")
    if mapper.IsA("vtkPointGaussianMapper"):
        raise ValueError(f"{where}: actor: drawn with style='points_gaussian' (point sprites), "
                         "which vislight does not light; use style='points'")
    prop = actor.GetProperty()
    for flag, what in (("RenderPointsAsSpheres", "render_points_as_spheres"),
                       ("RenderLinesAsTubes", "render_lines_as_tubes")):
        if getattr(prop, f"Get{flag}")():
            raise ValueError(f"{where}: actor: drawn with {what}=True (VTK's impostor shaders), "
                             "which vislight does not light; switch it off")
    if mapper.IsA("vtkCompositePolyDataMapper"):
        raise TypeError(f"{where}: actor: it draws a MultiBlock (several blocks), which "
                        "vislight does not light; add each block with vl.add_lit_mesh")
    mapper.Update()
    data = mapper.GetInput()
    if data is not None:
        _refuse_data(data, where, name)
    return renderer


def _check_light_on(renderer, where: str) -> None:
    if not _lights_on(renderer):
        raise ValueError(f"{where}: the plotter has no light switched on; vislight's shader needs "
                         "one VTK light (its values are not used): keep pyvista's default lighting "
                         "or add a pyvista.Light")


def _prepare(where: str, renderer, *, model, interpolation, normal_matrix, terms, ka, kd, ks,
             shininess, preset, light, stacklevel: int):
    """Check every lighting argument (nothing is changed): the scene and the light source."""
    _check_light_on(renderer, where)
    source = _light_items(light, where)
    lights, pyvista = _light_source(source, renderer, where)
    scene = _lighting_scene(where, model=model, interpolation=interpolation,
                            normal_matrix=normal_matrix, terms=terms, ka=ka, kd=kd, ks=ks,
                            shininess=shininess, preset=preset, lights=lights,
                            pyvista_lights=pyvista)
    if source is None and _has_own_lights(renderer):
        warnings.warn(f"{where}: the plotter's own lights are not used (vislight lights with "
                      "its camera light); pass light='plotter' to light with them",
                      stacklevel=stacklevel + 1)
    return scene, source


def _attach(actor, renderer, scene, source, stacklevel: int, where: str = _WHERE) -> LitActor:
    if actor.GetProperty().GetEdgeVisibility():
        warnings.warn(f"{where}: VTK draws show_edges into its own lighting, which ours "
                      "replaces: the edges do not show; add them as a mesh of their own "
                      "(plotter.add_mesh(mesh.extract_all_edges(), color='black'))",
                      stacklevel=stacklevel + 1)
    old = lighting_of(actor)
    if old is not None:
        old.remove()
    handle = LitActor(actor, renderer, scene, source, closed=_is_closed(actor))
    _HANDLES[actor] = weakref.ref(handle)
    return handle


def apply_lighting(actor: vtk.vtkActor, plotter: pv.BasePlotter, *, model: ModelName = "phong",
                   interpolation: InterpolationName = "fragment",
                   normal_matrix: NormalMatrixName = "inverse-transpose", terms: Any = None,
                   ka: Any = None, kd: Any = None, ks: Any = None, shininess: Any = None,
                   preset: str | None = None, light: Any = None) -> LitActor:
    """Light a pyvista (or plain VTK) actor with vislight's shaders.

    The actor keeps its mesh, its place in the plotter and pyvista's other shader features
    (its replacements go through pyvista's ``Actor.add_shader_replacement``, under the
    feature name ``"vislight"``); its colour comes from the material, not from
    ``add_mesh``'s ``color`` (:func:`add_lit_mesh` maps pyvista's ``color``, ``ambient``,
    ``diffuse``, ``specular`` and ``specular_power`` to the material). An actor that shows
    scalars is coloured by its data: the colour VTK maps at each point or cell multiplies
    ``ka`` and ``kd`` (grey ``DATA_KA``, ``DATA_KD`` when neither nor a preset is given),
    as VTK's ColorMaterial makes it the ambient and the diffuse colour. A texture on the
    actor multiplies the lit colour, as VTK applies it. A mesh without point normals is
    drawn with normals computed by a VTK filter on it (sharp edges over 30 degrees kept),
    so an edit of the mesh in place shows. ``show_edges`` is drawn by VTK's own lighting,
    which ours replaces: the surface is lit, but its edges do not show (a warning says
    so); add them as a mesh of their own. The plotter keeps the handle while it draws the
    actor, and lets go when the actor is removed.

    Parameters
    ----------
    actor : pyvista.Actor or vtk.vtkActor
        What ``plotter.add_mesh`` returned, or a ``vtkActor`` added to ``plotter``: a
        surface (text, volumes, images, point clouds and lines are refused).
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
    ka, kd, ks : sequence of 3 floats or a colour, optional
        Reflectances per RGB channel (numpy arrays too, or a colour as pyvista names one:
        ``"red"``, ``"#ff8000"``, ``pyvista.Color``); by default the preset's, else
        vislight's default material.
    shininess : float, optional
        The specular exponent (any real number type, numpy's too).
    preset : str, optional
        A material of ``vl.examples.materials()`` (``"gold"``); explicit values win.
    light : dict, vislight.scene.Light, pyvista.Light, "plotter", or a list, optional
        A light as a scene file's ``[light]`` table, in world coordinates
        (``{"type": "point", "position": [2, 2, 3]}``), a ``pyvista.Light`` (converted as
        VTK lights it, followed when it changes), or up to 8 of these (``[[lights]]``);
        ``"plotter"``: the plotter's own lights (``pl.add_light``, pyvista's light kit),
        read again every frame. By default a light over the camera's right shoulder that
        follows the camera; the plotter's lights are not used then (a warning says so
        when the plotter has lights of its own, not pyvista's default light kit).

    Returns
    -------
    LitActor
        The handle: change its attributes, or ``remove()`` it.

    Raises
    ------
    TypeError
        ``actor`` or ``plotter`` is not what it should be (a mesh, a text or volume actor,
        swapped arguments): one line naming the argument.
    ValueError
        A value out of range (the message names the field), an actor of another plotter,
        a mesh with no faces, or a renderer without a light. Nothing is changed.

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
    renderer = _check_actor(actor, plotter)
    if preset is None and data_color_path(actor) is not None:  # coloured by data: grey
        ka = DATA_KA if ka is None else ka
        kd = DATA_KD if kd is None else kd
    scene, source = _prepare(_WHERE, renderer, model=model, interpolation=interpolation,
                             normal_matrix=normal_matrix, terms=terms, ka=ka, kd=kd, ks=ks,
                             shininess=shininess, preset=preset, light=light, stacklevel=2)
    handle = _attach(actor, renderer, scene, source, stacklevel=2)
    _watch_exports(plotter)
    return handle


def lighting_of(actor: Any) -> LitActor | None:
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
    try:
        ref = _HANDLES.get(actor)
    except TypeError:  # not weak-referenceable: not an actor we lit
        return None
    return ref() if ref is not None else None


# -- what a browser draws without our shaders -----------------------------------------------------
#: the plotter's methods that hand its scene to vtk.js, which lights it in the browser with
#: its own lighting (our GLSL is not part of the scene it is given)
VTKJS_METHODS = ("export_html", "export_vtksz")
#: the notebook backends that draw with vtk.js (``"static"``, and trame's server-side
#: rendering, ``"server"``, show pictures VTK rendered: our lighting)
VTKJS_BACKENDS = ("client", "html")

#: the plotters vislight lit an actor in: their vtk.js exports are watched (each once)
_WATCHED: weakref.WeakSet = weakref.WeakSet()
#: the plotters already warned about
_WARNED: weakref.WeakSet = weakref.WeakSet()


def lit_actor_count(plotter) -> int:
    """How many actors of ``plotter`` vislight lights now (handles not removed)."""
    count = 0
    for renderer in plotter.renderers:
        for actor in list(renderer.actors.values()):
            handle = lighting_of(actor)
            count += handle is not None and not handle._removed
    return count


def _warn_vtkjs(plotter, how: str) -> None:
    """Warn, once for ``plotter``, that ``how`` shows its lit actors without our lighting."""
    if plotter is None or plotter in _WARNED:
        return
    n = lit_actor_count(plotter)
    if not n:
        return
    _WARNED.add(plotter)
    warnings.warn(f"{how}: vtk.js draws this scene in the browser with its own lighting, so "
                  f"vislight's lighting of {n} actor(s) (its shaders: the model, interpolation, "
                  "material and lights) is lost there; for our lighting show a picture "
                  "(pl.show(jupyter_backend='static'), pl.screenshot) or use trame's "
                  "server-side rendering (jupyter_backend='server')", UserWarning, stacklevel=3)


class _TrameWatch:
    """``plotter.trame`` of a lit plotter: pyvista's trame component, warned about.

    The component (``trame-pyvista``'s) is looked up through pyvista, on first use; its
    vtk.js exports warn first. Kept in the plotter's own ``__dict__``, where pyvista keeps
    the component itself: no class is changed.
    """

    def __init__(self, plotter):
        self._plotter = weakref.ref(plotter)
        self._component = None

    def __getattr__(self, name: str):
        plotter = self._plotter()
        if self._component is None:
            own = plotter.__dict__
            own.pop("trame", None)
            try:
                self._component = plotter.trame  # pyvista's lookup (ImportError: no trame)
            finally:
                own["trame"] = self
        value = getattr(self._component, name)
        if name in VTKJS_METHODS and callable(value):
            @functools.wraps(value)
            def warned(*args, **kwargs):
                _warn_vtkjs(self._plotter(), f"plotter.trame.{name}")
                return value(*args, **kwargs)
            return warned
        return value


def _watch_exports(plotter) -> None:
    """Make ``plotter``'s vtk.js exports warn that our lighting does not go with them.

    Only this plotter is changed: its ``export_html``, ``export_vtksz``, ``show`` (with
    ``jupyter_backend="client"`` or ``"html"`` in a notebook) and ``trame`` are entries of
    its own ``__dict__`` that warn once, then call pyvista's. pyvista's classes and every
    other plotter are left as they are.
    """
    if plotter in _WATCHED:
        return
    _WATCHED.add(plotter)
    own = plotter.__dict__  # as pyvista's component registry writes it (the plotter is frozen)
    ref = weakref.ref(plotter)
    cls = type(plotter)
    for name in VTKJS_METHODS:
        method = getattr(cls, name, None)
        if method is None:
            continue

        def export(*args, _method=method, _name=name, **kwargs):
            _warn_vtkjs(ref(), f"plotter.{_name}")
            return _method(ref(), *args, **kwargs)

        own[name] = functools.wraps(method)(export)
    import pyvista as pv

    show = getattr(cls, "show", None) if isinstance(plotter, pv.Plotter) else None
    if show is not None:  # a notebook's plotter (not a Qt widget's show)
        def show_watched(*args, **kwargs):
            pl = ref()
            backend = kwargs.get("jupyter_backend") or pv.global_theme.jupyter_backend
            if getattr(pl, "notebook", False) and backend in VTKJS_BACKENDS:
                _warn_vtkjs(pl, f"plotter.show(jupyter_backend={backend!r})")
            return show(pl, *args, **kwargs)

        own["show"] = functools.wraps(show)(show_watched)
    if "trame" not in own and _has_trame_pyvista():  # else pl.trame stays pyvista's error
        own["trame"] = _TrameWatch(plotter)


@functools.cache
def _has_trame_pyvista() -> bool:
    """Whether trame-pyvista (which gives plotters ``.trame``) is installed."""
    from importlib.util import find_spec

    try:
        return find_spec("trame_pyvista") is not None
    except (ImportError, ValueError):
        return False


# -- add_mesh's keywords --------------------------------------------------------------------------
#: add_mesh keywords refused (when set to anything but None or False), and why: VTK draws
#: them with shaders or state that our lighting does not replace
REFUSED = {
    "render_points_as_spheres": "VTK draws points as spheres with impostor shaders that "
                                "vislight's lighting does not replace; use style='points', or "
                                "lit spheres: mesh.glyph(geom=pv.Sphere(radius=r), scale=False)",
    "render_lines_as_tubes": "VTK draws lines as tubes with impostor shaders that vislight's "
                             "lighting does not replace; use lit tubes: mesh.tube(radius=r)",
    "texture": "vislight's material has no texture (its colour is ka, kd, ks)",
    "pbr": "vislight's models are Phong's family, not physically based rendering",
    "metallic": "a PBR parameter; vislight's models are Phong's family",
    "roughness": "a PBR parameter; vislight's models are Phong's family",
    "emissive": "only for style='points_gaussian', which vislight does not light",
    "point_shape": "point sprites (style='points_gaussian') are not lit by vislight",
    "backface_params": "vislight lights both sides of a surface with one material",
}
#: pyvista's material keywords, mapped to ka, kd, ks, shininess
PYVISTA_MATERIAL = ("color", "ambient", "diffuse", "specular", "specular_power")
#: the keywords add_mesh takes through its **kwargs (pyvista 0.49)
ADD_MESH_EXTRA = ("rng", "colormap", "backface_culling", "rgba", "vertex_color", "vertex_style",
                  "vertex_opacity", "feature_angle")
#: our keywords that set what a pyvista material keyword sets
_SAME = {"ambient": "ka", "diffuse": "kd", "specular": "ks", "specular_power": "shininess"}


@functools.cache
def _add_mesh_keywords() -> frozenset:
    import inspect

    import pyvista as pv

    params = inspect.signature(pv.Plotter.add_mesh).parameters
    return frozenset(n for n, p in params.items() if n not in ("self", "mesh")
                     and p.kind is not p.VAR_KEYWORD) | frozenset(ADD_MESH_EXTRA)


_OURS = ("model", "interpolation", "normal_matrix", "terms", "ka", "kd", "ks", "shininess",
         "preset", "light")


def _check_keywords(kwargs: dict, where: str) -> None:
    """Refuse unknown keywords and what our lighting cannot draw, in one line each."""
    known = _add_mesh_keywords()
    for name, value in kwargs.items():
        if name not in known:
            near = difflib.get_close_matches(name, [*_OURS, *sorted(known)], n=1)
            hint = f"; did you mean {near[0]!r}?" if near else ""
            raise TypeError(f"{where}: unknown keyword {name!r} (neither vislight's nor "
                            f"pyvista add_mesh's){hint}")
        if name in REFUSED and value is not None and value is not False:
            raise ValueError(f"{where}: {name}={_describe(value)}: {REFUSED[name]}")
    style = kwargs.get("style")
    if isinstance(style, str) and style.lower() == "points_gaussian":
        raise ValueError(f"{where}: style='points_gaussian': point sprites are drawn by VTK's "
                         "own shaders, which vislight does not light; use style='points' "
                         "(or 'surface', 'wireframe')")
    if kwargs.get("lighting") is False:
        raise ValueError(f"{where}: lighting=False asks for no lighting at all, and "
                         "add_lit_mesh is vislight's lighting: use plotter.add_mesh(mesh, "
                         "lighting=False) for an unlit mesh")
    opacity = kwargs.get("opacity")
    if opacity is not None:
        if isinstance(opacity, str) or np.ndim(opacity) != 0:
            raise ValueError(f"{where}: opacity: expected one number in 0..1 (vislight draws "
                             "one opacity for the whole mesh, through VTK's), got "
                             f"{_describe(opacity)}")
        kwargs["opacity"] = _number(opacity, "opacity", where, 0.0, 1.0)


def _pyvista_material(plotter, kwargs: dict, ours: dict, where: str) -> dict:
    """Return ka, kd, ks and shininess from pyvista's material keywords.

    As VTK's lighting uses them: ``ka = ambient * color``, ``kd = diffuse * color``,
    ``ks = specular * color``, ``shininess = specular_power``; those not given are the
    plotter theme's (pyvista's defaults: 0, 1, 0 and 100), ``color`` the next colour
    ``add_mesh`` would take. Empty when none of them is given.
    """
    given = [n for n in PYVISTA_MATERIAL if kwargs.get(n) is not None]
    if not given:
        return {}
    if ours.get("preset") is not None:
        raise ValueError(f"{where}: preset= and pyvista's {'=, '.join(given)}= both give the "
                         "material; use one (ka, kd, ks, shininess override a preset)")
    for name in given:
        if name in _SAME and ours.get(_SAME[name]) is not None:
            raise ValueError(f"{where}: {_SAME[name]}= and {name}= both set the "
                             f"{'shininess' if name == 'specular_power' else name} "
                             "coefficient; give one")
    params = plotter.theme.lighting_params
    scalars = {}
    for name in ("ambient", "diffuse", "specular"):
        value = kwargs.get(name)
        scalars[name] = getattr(params, name) if value is None else \
            _number(value, name, where, 0.0, 1.0)
    power = kwargs.get("specular_power")
    power = params.specular_power if power is None else \
        _number(power, "specular_power", where, 0.0, 128.0, low_open=True)
    given = kwargs.get("color")
    # what add_mesh would take (not passed on: pyvista then shows the mesh's active
    # scalars, as plain add_mesh does; the values are read again from what it drew)
    color = np.array(_color(plotter.renderer.next_color if given is None or given is True
                            else given, "color", where))
    for name in ("ambient", "diffuse", "specular", "specular_power"):
        if kwargs.get(name) is not None:
            kwargs[name] = _plain(kwargs[name])
    return {"ka": (scalars["ambient"] * color).tolist(),
            "kd": (scalars["diffuse"] * color).tolist(),
            "ks": (scalars["specular"] * color).tolist(), "shininess": power}


def _check_mesh(mesh, where: str) -> None:
    if _is_plotter(mesh):
        raise TypeError(f"{where}: mesh: got a {_kind(mesh)} (the arguments are swapped?); the "
                        f"call is vl.{where}(plotter, mesh, ...)")
    if isinstance(mesh, LitActor) or isinstance(mesh, vtk.vtkObject) and mesh.IsA("vtkProp"):
        raise TypeError(f"{where}: mesh: got an actor ({_kind(mesh)}); to light an actor, use "
                        "vl.apply_lighting(actor, plotter)")
    if isinstance(mesh, vtk.vtkObject) and mesh.IsA("vtkDataObject"):
        _refuse_data(mesh, where, "mesh")


def _props(plotter) -> tuple[dict, set]:
    """What add_mesh may add: every renderer's actors, and the scalar bars."""
    actors = {id(r): dict(r.actors) for r in plotter.renderers}
    return actors, set(plotter.scalar_bars.keys()) if hasattr(plotter, "scalar_bars") else set()


def _undo(plotter, before) -> None:
    """Remove what was added since ``before`` (:func:`_props`): nothing is left behind."""
    actors, bars = before
    for r in plotter.renderers:
        old = actors.get(id(r), {})
        for name, actor in dict(r.actors).items():
            if name not in old or old[name] is not actor:
                r.remove_actor(actor, render=False)
    if hasattr(plotter, "scalar_bars"):
        for title in set(plotter.scalar_bars.keys()) - bars:
            plotter.remove_scalar_bar(title, render=False)


def add_lit_mesh(plotter: pv.BasePlotter, mesh: Any, *, model: ModelName = "phong",
                 interpolation: InterpolationName | None = None,
                 normal_matrix: NormalMatrixName = "inverse-transpose", terms: Any = None,
                 ka: Any = None, kd: Any = None, ks: Any = None, shininess: Any = None,
                 preset: str | None = None, light: Any = None,
                 **add_mesh_kwargs: Any) -> LitActor:
    """Add a mesh to a plotter, lit by vislight: ``plotter.add_mesh`` + :func:`apply_lighting`.

    Every argument is checked first: on any error nothing is added to the plotter.

    Parameters
    ----------
    plotter : pyvista.Plotter
        Where to draw.
    mesh : pyvista.DataSet
        The mesh, with faces (point normals are computed when it has none).
    model, normal_matrix, terms, ka, kd, ks, shininess, preset, light
        As for :func:`apply_lighting`.
    interpolation : {"fragment", "vertex", "flat"}, optional
        As for :func:`apply_lighting`; by default ``"flat"`` with ``smooth_shading=False``,
        else ``"fragment"``.
    **add_mesh_kwargs
        ``plotter.add_mesh``'s keywords (the table of ``docs/python-api.md``): pyvista's
        ``color``, ``ambient``, ``diffuse``, ``specular`` and ``specular_power`` give the
        material as in VTK (``kd = diffuse * color`` ...; explicit ``ka`` ... win), and are
        passed on too; ``opacity`` (one number) and ``smooth_shading`` are honoured;
        ``render_points_as_spheres``, ``render_lines_as_tubes``,
        ``style="points_gaussian"``, ``texture``, PBR and ``lighting=False`` are refused;
        the rest (``name``, ``pickable``, ``style``, ``show_edges`` ...) go to ``add_mesh``
        unchanged.

    Returns
    -------
    LitActor
        The handle; its ``actor`` is what ``add_mesh`` returned.

    Raises
    ------
    TypeError, ValueError
        One line, starting ``add_lit_mesh:``, naming the argument; the plotter is left as
        it was.

    Examples
    --------
    >>> import pyvista as pv
    >>> import vislight as vl
    >>> pl = pv.Plotter(off_screen=True, window_size=(200, 200))
    >>> lit = vl.add_lit_mesh(pl, pv.ParametricTorus(), model="blinn-phong", shininess=60)
    >>> lit.actor is pl.actors[next(iter(pl.actors))]
    True
    >>> lit = vl.add_lit_mesh(pl, pv.Sphere(), color="red", specular=0.5, smooth_shading=True)
    >>> lit.kd, lit.ks, lit.shininess
    ((1.0, 0.0, 0.0), (0.5, 0.0, 0.0), 100.0)
    >>> pl.close()
    """
    where = "add_lit_mesh"
    _check_plotter(plotter, where, f"{where}(plotter, mesh, ...)")
    _check_mesh(mesh, where)
    kwargs = dict(add_mesh_kwargs)
    _check_keywords(kwargs, where)
    ours = {"ka": ka, "kd": kd, "ks": ks, "shininess": shininess, "preset": preset}
    material = _pyvista_material(plotter, kwargs, ours, where)
    pyvista_material = bool(material)
    material.update({k: v for k, v in ours.items() if v is not None and k != "preset"})
    if interpolation is None:
        interpolation = "flat" if kwargs.get("smooth_shading") is False else "fragment"
    renderer = plotter.renderer  # where add_mesh adds
    scene, source = _prepare(where, renderer, model=model, interpolation=interpolation,
                             normal_matrix=normal_matrix, terms=terms, preset=preset,
                             light=light, stacklevel=2, **{k: material.get(k) for k in
                                                           ("ka", "kd", "ks", "shininess")})
    before = _props(plotter)
    try:
        actor = plotter.add_mesh(mesh, **kwargs)
    except (TypeError, ValueError, KeyError, NotImplementedError, OSError) as exc:
        # one line, as TypeError (a mesh pyvista cannot wrap), ValueError (a bad value, an
        # unknown scalars name: pyvista's KeyError) or the OSError of a mesh file not read
        _undo(plotter, before)
        text = str(exc.args[0]) if isinstance(exc, KeyError) and exc.args else str(exc)
        first = text.strip().splitlines()[0] if text.strip() else type(exc).__name__
        error: type[Exception] = (
            TypeError if isinstance(exc, (TypeError, NotImplementedError)) else
            type(exc) if isinstance(exc, OSError) else ValueError)
        raise error(f"{where}: plotter.add_mesh refused it: {first}") from None
    except BaseException:
        _undo(plotter, before)
        raise
    try:
        renderer = _check_actor(actor, plotter, where, "mesh")
        data = data_color_path(actor) is not None
        mine = {k for k, v in ours.items() if v is not None and k != "preset"}
        if pyvista_material:  # pyvista's keywords: the values VTK lights the actor with
            scene = _with_material(scene, {k: v for k, v in _vtk_material(actor, data).items()
                                           if k not in mine}, where)
        elif data and preset is None:  # coloured by data, no material colour given: grey
            scene = _with_material(scene, {k: v for k, v in (("ka", DATA_KA), ("kd", DATA_KD))
                                           if k not in mine}, where)
        handle = _attach(actor, renderer, scene, source, stacklevel=2, where=where)
        _watch_exports(plotter)
        return handle
    except BaseException:
        _undo(plotter, before)
        raise

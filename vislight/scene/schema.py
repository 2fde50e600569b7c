"""The scene model: every key a scene file may hold, with its type, range and default.

The models are plain pydantic models (validated once, on load or on an edit); the file
format is documented in ``docs/scene-format.md``. Field names are the TOML keys.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal, get_args

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, StrictBool, model_validator

from vislight.core.errors import show

#: the values of ``[shading]``'s keys as types (the Python API's parameters use them too)
ModelName = Literal["lambert", "phong", "blinn-phong", "lecture"]
InterpolationName = Literal["flat", "vertex", "fragment"]
NormalMatrixName = Literal["inverse-transpose", "model"]

SHAPES = ("sphere", "cylinder", "cone", "torus", "plane", "mesh")
MODELS: tuple[str, ...] = get_args(ModelName)
INTERPOLATIONS: tuple[str, ...] = get_args(InterpolationName)
TERMS = ("ambient", "diffuse", "specular")
NORMAL_MATRICES: tuple[str, ...] = get_args(NormalMatrixName)
NORMAL_SOURCES = ("analytic", "computed", "file")
APEX_MODES = ("shared", "split", "zero")


#: the largest coordinate (positions, translations, matrix entries) a scene may hold: the GPU
#: computes in float32, where a squared length of 1e40 overflows (max 3.4e38)
MAX_COORD = 1e12
#: the largest colour or coefficient (light and material RGB): products stay far from float32's max
MAX_COLOR = 1e6


def _number(value: object, limit: float | None = None) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"expected a number, got {_describe(value)}")
    try:
        v = float(value)
    except OverflowError:  # an integer of hundreds of digits
        raise ValueError(
            f"expected a finite number, got an integer of {len(str(abs(value))):,} digits"
        ) from None
    if not math.isfinite(v):
        raise ValueError(f"expected a finite number, got {value}")
    if limit is not None and abs(v) > limit:
        raise ValueError(f"expected a number in -{limit:g}..{limit:g} (float32 on the GPU), "
                         f"got {v:g}")
    return v


def _describe(value: object) -> str:
    if isinstance(value, str):
        return f'the string "{show(value, 60)}"'
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, dict):
        return "a table"
    if isinstance(value, list):
        return f"a list of {len(value)}"
    return show(repr(value), 60)


def _vector(n: int, limit: float | None = None):
    def check(value: object) -> list[float]:
        if not isinstance(value, (list, tuple)):
            raise ValueError(f"expected {n} numbers, got {_describe(value)}")
        if len(value) != n:
            raise ValueError(f"expected {n} numbers, got {len(value)}")
        out = []
        for i, x in enumerate(value):
            try:
                out.append(_number(x, limit))
            except ValueError as exc:
                raise ValueError(f"item {i}: {exc}") from None
        return out

    return check


def _finite(value: object) -> float:
    return _number(value)


#: a point or a vector: three numbers, each in -MAX_COORD..MAX_COORD
Vec3 = Annotated[list[float], BeforeValidator(_vector(3, MAX_COORD))]
Vec2 = Annotated[list[float], BeforeValidator(_vector(2, MAX_COORD))]
Finite = Annotated[float, BeforeValidator(_finite)]


def _color(value: object) -> list[float]:
    v = _vector(3)(value)
    for i, c in enumerate(v):
        if not 0 <= c <= MAX_COLOR:
            raise ValueError(f"item {i}: expected a value in 0..{MAX_COLOR:g}, got {c:g}")
    return v


Color = Annotated[list[float], BeforeValidator(_color)]


def _matrix4(value: object) -> list[list[float]]:
    if not isinstance(value, (list, tuple)) or len(value) != 4:
        n = len(value) if isinstance(value, (list, tuple)) else _describe(value)
        raise ValueError(f"expected 4 rows of 4 numbers, got {n} rows")
    rows = []
    for i, row in enumerate(value):
        try:
            rows.append(_vector(4, MAX_COORD)(row))
        except ValueError as exc:
            raise ValueError(f"row {i}: {exc}") from None
    return rows


Matrix4 = Annotated[list[list[float]], BeforeValidator(_matrix4)]


def _resolution(value: object) -> int | str:
    if value == "auto":
        return "auto"
    if (isinstance(value, bool) or not isinstance(value, (int, float))
            or (isinstance(value, float) and not math.isfinite(value)) or value != int(value)):
        raise ValueError(f'expected a whole number of segments or "auto", got {_describe(value)}')
    if not 3 <= value <= 2048:
        raise ValueError(f'expected 3..2048 segments or "auto", got {show(value, 40)}')
    return int(value)


def _density(value: object) -> float | str:
    if value == "all":
        return "all"
    v = _number(value)
    if v <= 0:
        raise ValueError(f'expected pixels between arrows (> 0) or "all", got {v:g}')
    return v


class _Model(BaseModel):
    """A validated, frozen part of a scene.

    An edit makes a new scene (``model_copy`` or :func:`vislight.scene.load.apply_override`);
    it never changes one that a view or the undo history may hold.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)


class Window(_Model):
    """The render window: size in pixels, background, multisampling."""

    size: Annotated[list[int], BeforeValidator(lambda v: _size(v))] = [800, 600]
    background: Color = [0.0, 0.0, 0.0]
    multisamples: int = Field(0, ge=0, le=16)


def _size(value: object) -> list[int]:
    v = _vector(2)(value)
    for i, x in enumerate(v):
        if x != int(x) or not (16 <= x <= 8192):
            raise ValueError(f"item {i}: expected a whole number of pixels in 16..8192, got {x:g}")
    return [int(x) for x in v]


class Camera(_Model):
    """A perspective pinhole camera, as VTK's (vertical view angle)."""

    position: Vec3 = [0.3, 0.4, 2.5]
    focal_point: Vec3 = [0.0, 0.0, 0.0]
    view_up: Vec3 = [0.0, 1.0, 0.0]
    view_angle: Finite = Field(30.0, ge=0.5, le=179.0)

    @model_validator(mode="after")
    def _check_frame(self) -> Camera:
        d = [f - p for f, p in zip(self.focal_point, self.position)]
        dn = math.sqrt(sum(x * x for x in d))
        if dn < 1e-9:
            raise ValueError("position: the camera sits on its focal point (no view direction)")
        u = self.view_up
        un = math.sqrt(sum(x * x for x in u))
        if un < 1e-12:
            raise ValueError("view_up: expected a non-zero vector")
        cross = [d[1] * u[2] - d[2] * u[1], d[2] * u[0] - d[0] * u[2], d[0] * u[1] - d[1] * u[0]]
        if math.sqrt(sum(x * x for x in cross)) < 1e-6 * dn * un:
            raise ValueError("view_up: parallel to the view direction; pick another up vector")
        return self


#: OpenGL's GL_MAX_LIGHTS: the most lights a scene may hold
MAX_LIGHTS = 8
LIGHT_TYPES = ("point", "directional", "spot")


def _attenuation(value: object) -> list[float]:
    v = _vector(3, MAX_COLOR)(value)
    for i, c in enumerate(v):
        if c < 0:
            raise ValueError(f"item {i}: expected a value >= 0, got {c:g}")
    if not any(v):
        raise ValueError("expected [kc, kl, kq] not all 0 (the light would be 1/0 bright)")
    return v


def _cutoff(value: object) -> float:
    v = _number(value)
    if v != 180.0 and not (0.0 <= v <= 90.0):
        raise ValueError(f"expected degrees in 0..90, or 180 for no cone, got {v:g}")
    return v


class Light(_Model):
    """One light of OpenGL's fixed-function model (GL_LIGHT0 .. GL_LIGHT7).

    ``type`` is ``"point"`` (``position``), ``"directional"`` (``direction``, the way the
    light travels) or ``"spot"`` (``position`` and ``direction``, the cone's axis, with
    ``spot_cutoff`` and ``spot_exponent``). ``attenuation`` ``[kc, kl, kq]`` divides a point
    or spot light by ``kc + kl d + kq d^2`` (directional lights are never attenuated).
    """

    type: Literal["point", "directional", "spot"] = "point"
    position: Vec3 = [1.5, 1.2, 2.0]
    direction: Vec3 = [-0.5, -0.4, -1.0]
    ambient: Color = [1.0, 1.0, 1.0]
    diffuse: Color = [1.0, 1.0, 1.0]
    specular: Color = [1.0, 1.0, 1.0]
    attenuation: Annotated[list[float], BeforeValidator(_attenuation)] = [1.0, 0.0, 0.0]
    spot_cutoff: Annotated[float, BeforeValidator(_cutoff)] = 180.0
    spot_exponent: Finite = Field(0.0, ge=0.0, le=128.0)
    enabled: StrictBool = True  # booleans are booleans: "off" or 1 is refused, as for two_sided

    @model_validator(mode="after")
    def _check_direction(self) -> Light:
        if self.type == "spot" and "direction" not in self.model_fields_set:
            raise ValueError("direction: a spot light needs a direction (the axis of its cone)")
        if self.type != "point" and sum(x * x for x in self.direction) < 1e-24:
            raise ValueError(f"direction: expected a non-zero vector for a {self.type} light")
        return self


#: the fields each type of light ignores: a point light shines every way (no direction, no
#: cone: in OpenGL a cut-off below 180 would make a positional light a spot), a directional
#: light is at infinity (no distance to attenuate by, no cone)
IGNORED_BY_TYPE: dict[str, tuple[str, ...]] = {
    "point": ("spot_cutoff", "spot_exponent", "direction"),
    "directional": ("attenuation", "spot_cutoff", "spot_exponent"),
    "spot": (),
}


def ignored_light_fields(light: Light) -> list[str]:
    """The fields of ``light`` that its type ignores and that differ from their defaults.

    A default value says nothing (a saved file holds it for every light); any other value
    there is something the user set that the picture does not show.
    """
    fields = Light.model_fields
    return [name for name in IGNORED_BY_TYPE[light.type]
            if getattr(light, name) != fields[name].get_default(call_default_factory=True)]


class Lighting(_Model):
    """What every light shares: OpenGL's light model (glLightModel).

    ``global_ambient`` is GL_LIGHT_MODEL_AMBIENT (OpenGL's default is 0.2; ours is 0, so
    that a scene's one light, whose ambient is 1 here, looks as it always did);
    ``local_viewer`` false puts the viewer at infinity (v is the view direction);
    ``two_sided`` is GL_LIGHT_MODEL_TWO_SIDE, ``"auto"`` for open surfaces only.
    """

    global_ambient: Color = [0.0, 0.0, 0.0]
    local_viewer: StrictBool = True
    two_sided: Annotated[bool | Literal["auto"], BeforeValidator(lambda v: _two_sided(v))] = "auto"


def _two_sided(value: object) -> bool | str:
    if value == "auto" or isinstance(value, bool):
        return value
    raise ValueError(f'expected true, false or "auto", got {_describe(value)}')


def _light_list(value: object) -> object:
    if isinstance(value, dict):
        raise ValueError("expected a list of lights, got one table: write [[lights]] for each "
                         "light, or one [light]")
    return value


def normalise_light_shorthand(data: object) -> tuple[object, bool]:
    """Turn ``[light]`` (one light, the old format) into ``lights = [that light]``.

    Returns the data (a copy where changed) and whether the shorthand was used; giving
    both ``[light]`` and ``[[lights]]`` is an error.
    """
    if not isinstance(data, dict) or "light" not in data:
        return data, False
    if "lights" in data:
        raise ValueError("light: give one [light] or a list of [[lights]], not both")
    data = dict(data)
    data["lights"] = [data.pop("light")]
    return data, True


Terms = Annotated[list[str], BeforeValidator(lambda v: _terms(v))]


def _terms(value: object) -> list[str]:
    if not isinstance(value, (list, tuple)):
        raise ValueError(f"expected a list of terms from {list(TERMS)}, got {_describe(value)}")
    out = []
    for t in value:
        if t not in TERMS:
            raise ValueError(f"unknown term {show(repr(t), 60)}; expected some of {list(TERMS)}")
        if t not in out:
            out.append(t)
    return [t for t in TERMS if t in out]


class Shading(_Model):
    """How objects are lit: model, interpolation, terms and normal matrix."""

    model: ModelName = "phong"
    interpolation: InterpolationName = "fragment"
    terms: Terms = list(TERMS)
    normal_matrix: NormalMatrixName = "inverse-transpose"


class ShadingOverride(_Model):
    """Per-object overrides of ``[shading]``; keys left out use the scene's."""

    model: ModelName | None = None
    interpolation: InterpolationName | None = None
    terms: Terms | None = None
    normal_matrix: NormalMatrixName | None = None


class Material(_Model):
    """Phong material coefficients per RGB channel, and the shininess exponent.

    ``preset`` names a row of ``data/materials.toml``; keys given explicitly override it.
    The loader resolves the preset, so a validated material always has all four values.
    """

    preset: str | None = None
    ka: Color = [0.2, 0.1, 0.1]
    kd: Color = [0.8, 0.3, 0.2]
    ks: Color = [0.6, 0.6, 0.6]
    shininess: Finite = Field(20.0, gt=0.0, le=10000.0)
    emission: Color = [0.0, 0.0, 0.0]


class Transform(_Model):
    """The object's model matrix ``M = T * R * H * S`` (or a full 4x4 ``matrix``)."""

    scale: Vec3 = [1.0, 1.0, 1.0]
    shear: Vec3 = [0.0, 0.0, 0.0]
    rotate: Vec3 = [0.0, 0.0, 0.0]
    translate: Vec3 = [0.0, 0.0, 0.0]
    matrix: Matrix4 | None = None

    @model_validator(mode="after")
    def _check_renderable(self) -> Transform:
        # rank 1 or 0 (a line or a point: no normal) or a projective row: say so at load
        from vislight.core.errors import VislightError
        from vislight.core.transforms import check_renderable, transform_matrix

        try:
            check_renderable(transform_matrix(self))
        except VislightError as exc:
            field = "matrix" if self.matrix is not None else "scale"
            raise ValueError(f"{field}: {exc.message}") from None
        return self


def _array_name(value: object) -> str:
    if not isinstance(value, str):
        raise ValueError(f"expected the name of a point or cell array of the mesh file (a "
                         f"string), got {_describe(value)}")
    if not value.strip():
        raise ValueError("expected the name of a point or cell array of the mesh file, got an "
                         "empty string")
    if len(value) > 200:
        raise ValueError(f"expected an array name of at most 200 characters, got {len(value)}")
    return value


#: the colormap of ``scalars`` when ``cmap`` is not given (pyvista's default too)
DEFAULT_CMAP = "viridis"


def colormap_names() -> list[str]:
    """The colormap names ``cmap`` takes: matplotlib's registry (as pyvista takes them)."""
    import matplotlib

    return sorted(matplotlib.colormaps)


def _cmap(value: object) -> str:
    if not isinstance(value, str):
        raise ValueError(f"expected a matplotlib colormap name (a string), got {_describe(value)}")
    names = colormap_names()
    if value in names:
        return value
    import difflib

    near = difflib.get_close_matches(value, names, n=1, cutoff=0.6)
    hint = f'; did you mean "{near[0]}"?' if near else ""
    raise ValueError(f'unknown colormap "{show(value, 60)}"{hint} (matplotlib\'s names: '
                     'viridis, plasma, inferno, magma, cividis, coolwarm, gray, turbo, ...; '
                     '"_r" reverses one)')


def _clim(value: object) -> list[float]:
    if not isinstance(value, (list, tuple)):
        raise ValueError(f"expected [lo, hi], two numbers, got {_describe(value)}")
    lo, hi = _vector(2)(value)
    if not lo < hi:
        raise ValueError(f"expected [lo, hi] with lo < hi, got [{lo:g}, {hi:g}]")
    if not math.isfinite(hi - lo):
        raise ValueError(f"expected [lo, hi] whose span hi - lo is finite, got [{lo:g}, {hi:g}]")
    return [lo, hi]


class SceneObject(_Model):
    """One object of the scene: a shape, its material, transform and shading.

    A mesh may be coloured by a data array of its file (``scalars``, through ``cmap`` over
    ``clim``): the mapped colour stands in for the colour of ``ka`` and ``kd``.
    """

    shape: Literal["sphere", "cylinder", "cone", "torus", "plane", "mesh"] = "sphere"
    label: str | None = Field(None, max_length=60)
    center: Vec3 = [0.0, 0.0, 0.0]
    radius: Finite = Field(0.5, ge=0.0, le=1e6)
    height: Finite = Field(1.0, ge=0.0, le=1e6)
    tube_radius: Finite = Field(0.15, ge=0.0, le=1e6)
    size: Vec2 = [1.0, 1.0]
    path: str | None = None
    resolution: Annotated[int | Literal["auto"], BeforeValidator(lambda v: _resolution(v))] = 64
    normals: Literal["analytic", "computed", "file"] = "analytic"
    apex: Literal["shared", "split", "zero"] = "split"
    feature_angle: Finite = Field(30.0, ge=0.0, le=180.0)
    visible: StrictBool = True
    scalars: Annotated[str | None,
                       BeforeValidator(lambda v: v if v is None else _array_name(v))] = None
    cmap: Annotated[str | None, BeforeValidator(lambda v: v if v is None else _cmap(v))] = None
    clim: Annotated[list[float] | None,
                    BeforeValidator(lambda v: v if v is None else _clim(v))] = None
    material: Material = Field(default_factory=Material)
    transform: Transform = Field(default_factory=Transform)
    shading: ShadingOverride = Field(default_factory=ShadingOverride)

    @model_validator(mode="before")
    @classmethod
    def _mesh_normals(cls, data: Any) -> Any:
        # a mesh has no analytic surface: its normals are the file's or computed, and
        # "analytic" (the default for the shapes) has always meant computed there; say so
        if (isinstance(data, dict) and data.get("shape") == "mesh"
                and data.get("normals", "analytic") == "analytic"):
            return {**data, "normals": "computed"}
        return data

    @model_validator(mode="after")
    def _check_shape(self) -> SceneObject:
        if self.shape == "mesh":
            if not self.path:
                raise ValueError('path: a shape = "mesh" object needs a path to a mesh file')
        elif self.normals == "file":
            raise ValueError(f'normals: "file" needs shape = "mesh", not "{self.shape}"')
        elif self.scalars is not None:
            raise ValueError(f'scalars: colouring by a data array needs shape = "mesh" (an '
                             f'array of its file), not "{self.shape}"')
        if self.scalars is None:
            for name in ("cmap", "clim"):
                if getattr(self, name) is not None:
                    raise ValueError(f"{name}: only used with scalars (the name of a point "
                                     "or cell array of the mesh file to colour by)")
        if self.shape == "torus" and self.tube_radius > self.radius > 0:
            raise ValueError(
                f"tube_radius: {self.tube_radius:g} is larger than radius {self.radius:g}; "
                "the torus would intersect itself"
            )
        return self


class Quality(_Model):
    """Accuracy asked for when ``resolution = "auto"``."""

    tolerance: Finite = Field(1.0, gt=0.0, le=255.0)
    metric: Literal["mean", "p99"] = "mean"
    #: ``counted``: a coarse mesh's faceted outline counts (pixels the exact surface covers
    #: and the render does not, and the reverse); ``banded``: the lighting alone, on the
    #: pixels both cover, a 2-pixel band along both outlines left out
    silhouettes: Literal["counted", "banded"] = "counted"


class Arrows(_Model):
    """How normals are drawn as arrows."""

    show: StrictBool = False
    which: Literal["model", "inverse-transpose", "both"] = "inverse-transpose"
    at: Literal["vertices", "faces"] = "vertices"
    density: Annotated[float | Literal["all"], BeforeValidator(lambda v: _density(v))] = 12.0
    length: Finite = Field(0.15, gt=0.0, le=10.0)
    color_by_error: StrictBool = True


class Scene(_Model):
    """A whole scene file."""

    window: Window = Field(default_factory=Window)
    camera: Camera = Field(default_factory=Camera)
    lights: Annotated[list[Light], BeforeValidator(_light_list)] = Field(
        default_factory=lambda: [Light()])
    lighting: Lighting = Field(default_factory=Lighting)
    shading: Shading = Field(default_factory=Shading)
    quality: Quality = Field(default_factory=Quality)
    arrows: Arrows = Field(default_factory=Arrows)
    objects: list[SceneObject] = Field(default_factory=lambda: [SceneObject()])

    @model_validator(mode="before")
    @classmethod
    def _light_shorthand(cls, data: object) -> object:
        return normalise_light_shorthand(data)[0]

    @model_validator(mode="after")
    def _check_lights(self) -> Scene:
        if len(self.lights) > MAX_LIGHTS:
            raise ValueError(f"lights: at most {MAX_LIGHTS} lights (OpenGL's GL_MAX_LIGHTS), "
                             f"got {len(self.lights)}")
        return self

    @property
    def light(self) -> Light:
        """The first light (what the one-light ``[light]`` shorthand sets); read only.

        A scene with no lights gives a disabled default light.
        """
        return self.lights[0] if self.lights else Light(enabled=False)

    def shading_for(self, index: int) -> Shading:
        """Return the effective shading of object ``index`` (scene defaults + overrides)."""
        base = self.shading.model_dump()
        over = self.objects[index].shading.model_dump(exclude_none=True)
        return Shading(**{**base, **over})

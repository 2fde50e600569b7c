"""Our GLSL lighting as VTK shader replacements, and the uniforms that drive it.

The GLSL lives in ``vislight/shaders/*.glsl``; this module only assembles it into VTK's
replacement tags and sets uniform values.

There are two programs, because a software rasteriser (llvmpipe) runs both sides of every
branch: folding Gouraud lighting (a vertex-stage job) into the per-fragment program made
every Phong-shaded frame pay for it (measured: 1.44x VTK's own Phong on 1M triangles,
against 1.13x without it). So:

* ``"phong"`` (interpolation = "fragment"): the normal interpolated and lit per fragment;
* ``"gouraud_flat"`` (interpolation = "vertex" or "flat"): lit per vertex, or per face;

and each again with the spot-light test compiled in (``"phong_spot"``,
``"gouraud_flat_spot"``), used while some enabled light has a cone: the same branch rule
made every light pay for a cone test otherwise (7% of a frame at 10k triangles).

Everything else (model, terms, normal matrix, material, the lights, flat vs vertex) is a
uniform; what does not vary over the surface is multiplied here, once, not per fragment
(:func:`light_products`: on llvmpipe each uniform a fragment reads costs more than the
arithmetic done with it, measured). The lights are uniform arrays of :data:`MAX_LIGHTS`
with a count, so adding, removing, enabling or editing a light never compiles a shader.
Going from one program to the other swaps the replacements; the scene view has VTK build
both in its first frame, and VTK's program cache (keyed by source) makes every swap free:
:class:`ShaderBuildCounter` counts the distinct programs used, four per snippet.
"""

from __future__ import annotations

import functools
import hashlib
import weakref

import numpy as np

from vislight import _vtk as vtk
from vislight.core.lighting import (
    CLOSED_SHAPES,
    INTERPOLATION_CODES,
    MODEL_CODES,
    NO_CONE,
    two_sided,
)
from vislight.core.resources import SHADER_DIR
from vislight.core.transforms import analyze, normal_matrix, orientation

LIGHT_IMPL = "//VTK::Light::Impl"
#: the lights' uniform arrays hold this many (OpenGL's GL_MAX_LIGHTS)
MAX_LIGHTS = 8
#: a directional light, and an infinite viewer, are a point this far along their direction
#: (camera-relative): ``FAR * d - p`` rounds to ``FAR * d`` in float32 for ``|p| < 3e7``,
#: so the shader's ``normalize(xyz - p)`` is the exact direction without reading a w flag,
#: and ``|FAR * d|^2 = 1e30`` is still a float32
FAR = 1e15
#: the lecture's exponent (its shader's ``pow(..., 8.0)``)
LECTURE_EXPONENT = 8.0


def _program(prefix: str) -> tuple:
    return (
        ("vertex", "//VTK::Normal::Dec", False,
         ("varyings.glsl", f"{prefix}_vs_dec.glsl", "lighting.glsl")),
        ("vertex", LIGHT_IMPL, False, (f"{prefix}_vs_impl.glsl",)),
        ("fragment", "//VTK::Normal::Dec", False,
         ("varyings.glsl", f"{prefix}_fs_dec.glsl", "lighting.glsl")),
        ("fragment", LIGHT_IMPL, True, (f"{prefix}_fs_impl.glsl",)),
        # only used when VTK draws with a geometry shader (edges, wide lines)
        ("geometry", "//VTK::Light::Dec", False, (f"{prefix}_gs_dec.glsl",)),
        ("geometry", LIGHT_IMPL, False, (f"{prefix}_gs_impl.glsl",)),
    )


#: program name -> (stage, VTK tag, replace_first, GLSL files) in the order they are applied;
#: each program also comes with spot lights (``*_spot``: the cone test compiled in)
PROGRAMS = {name: _program(base) for base in ("phong", "gouraud_flat")
            for name in (base, f"{base}_spot")}
#: what a program defines before ``lighting.glsl`` (at ``//VTK::Normal::Dec``)
DEFINES = {f"{base}_spot": "#define VL_SPOT_LIGHTS\n" for base in ("phong", "gouraud_flat")}
NORMAL_DEC = "//VTK::Normal::Dec"


def program_for(interpolation: str, spots: bool = False) -> str:
    """The program that draws an interpolation mode (``spots``: some light has a cone)."""
    base = "phong" if interpolation == "fragment" else "gouraud_flat"
    return f"{base}_spot" if spots else base


def has_spots(lights) -> bool:
    """Whether any of the (enabled) ``lights`` has a cone: the ``*_spot`` programs draw them."""
    return any(li.enabled and li.type == "spot" and li.spot_cutoff != NO_CONE for li in lights)


def stage_code(program: str, tag: str, files: tuple[str, ...]) -> str:
    """The GLSL of one replacement of ``program`` (its defines before the lighting)."""
    code = replacement_code(files)
    return DEFINES.get(program, "") + code if tag == NORMAL_DEC else code


@functools.cache
def glsl(name: str) -> str:
    """Return the text of one shipped GLSL file."""
    return (SHADER_DIR / name).read_text(encoding="utf-8")


def replacement_code(files: tuple[str, ...]) -> str:
    """Concatenate GLSL files into one replacement."""
    return "\n".join(glsl(f) for f in files)


#: pyvista's name for our replacements in its registry (``Actor.add_shader_replacement``)
FEATURE = "vislight"

#: actor -> (program, snippet) of the replacements we put on it: state kept here, not as
#: attributes on VTK objects (a pyvista ``Actor`` refuses new attributes)
_INSTALLED: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def installed(actor: vtk.vtkActor) -> tuple[str, str] | None:
    """The ``(program, snippet)`` our replacements on ``actor`` draw, or None without them."""
    return _INSTALLED.get(actor)


def snippet_of(actor: vtk.vtkActor) -> str:
    """The user snippet on ``actor``'s fragment shader (``""``: none)."""
    return (_INSTALLED.get(actor) or ("phong", ""))[1]


def remove_replacements(actor: vtk.vtkActor) -> None:
    """Take our replacements (only ours) off an actor's shader property."""
    if hasattr(actor, "clear_shader_replacements"):  # a pyvista Actor: its registry
        actor.clear_shader_replacements(_feature_name=FEATURE)
    else:
        sp = actor.GetShaderProperty()
        for stage, tag, first, _files in PROGRAMS["phong"]:  # every program uses these tags
            clear = {"vertex": sp.ClearVertexShaderReplacement,
                     "geometry": sp.ClearGeometryShaderReplacement}.get(
                         stage, sp.ClearFragmentShaderReplacement)
            clear(tag, first)
    _INSTALLED.pop(actor, None)


def install_replacements(
    actor: vtk.vtkActor, extra_fragment: str = "", program: str | None = None
) -> None:
    """Put our lighting into an actor's shader property.

    On a pyvista ``Actor`` the replacements go through pyvista's registry
    (``add_shader_replacement``, feature ``"vislight"``), so pyvista's own shader features
    on other tags stay; on a plain ``vtkActor`` only our tags are replaced.

    Parameters
    ----------
    actor : vtk.vtkActor
        An actor whose mapper is a ``vtkPolyDataMapper`` with point normals.
    extra_fragment : str
        GLSL appended after our fragment code (the GUI's snippet editor).
    program : str, optional
        Which of :data:`PROGRAMS`; by default the one the actor has (``"phong"`` at first).
    """
    program = program or (installed(actor) or ("phong", ""))[0]
    remove_replacements(actor)
    sp = actor.GetShaderProperty()
    for stage, tag, first, files in PROGRAMS[program]:
        code = stage_code(program, tag, files)
        if stage == "fragment" and tag == LIGHT_IMPL and extra_fragment:
            code += "\n  // user snippet\n" + extra_fragment + "\n"
        if hasattr(actor, "add_shader_replacement"):
            actor.add_shader_replacement(stage, tag, code, replace_first=first,
                                         _feature_name=FEATURE)
        else:
            add = {"vertex": sp.AddVertexShaderReplacement,
                   "geometry": sp.AddGeometryShaderReplacement}.get(
                       stage, sp.AddFragmentShaderReplacement)
            add(tag, first, code, False)
    _INSTALLED[actor] = (program, extra_fragment)
    # VTK keeps lighting (and so the normal attribute) only with a light on and
    # non-flat interpolation; we choose flat/vertex/fragment ourselves.
    actor.GetProperty().SetInterpolationToPhong()
    actor.GetProperty().LightingOn()


def use_program(actor: vtk.vtkActor, interpolation: str, spots: bool = False) -> bool:
    """Switch the actor to the program of ``interpolation`` (and spots), keeping its snippet.

    Returns True when the program changed.
    """
    program = program_for(interpolation, spots)
    now, snippet = installed(actor) or ("phong", "")
    if now == program:
        return False
    install_replacements(actor, snippet, program)
    return True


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
        ``E = e + Ga*ka`` (0 with the ambient term off, and for the lecture model).
    colors : ndarray, shape (MAX_LIGHTS, 4, 4)
        ``vlLightColor``: columns ``A_i = Ia_i*ka``, ``D_i = Id_i*kd``, ``S_i = Is_i*ks``
        (each 0 with its term off; lambert has no specular). The lecture model ignores
        the lights' colours: ``A_i = 0``, ``D_i = S_i = 0.5*kd``.

    Examples
    --------
    >>> from vislight.scene.schema import Light, Material
    >>> m = Material(ka=[0.1, 0.1, 0.1], kd=[0.8, 0.4, 0.2], ks=[1, 1, 1])
    >>> base, colors = light_products("phong", ["diffuse"], m, [Light()], [0.2, 0.2, 0.2])
    >>> base.tolist(), colors[0, 1, :3].tolist(), colors[0, 2, :3].tolist()
    ([0.0, 0.0, 0.0], [0.8, 0.4, 0.2], [0.0, 0.0, 0.0])
    """
    on = {t: float(t in terms) for t in ("ambient", "diffuse", "specular")}
    ka, kd, ks = (np.asarray(x, float) for x in (material.ka, material.kd, material.ks))
    colors = np.zeros((MAX_LIGHTS, 4, 4))
    if model == "lecture":
        for i in range(len(lights)):
            colors[i, 1, :3] = on["diffuse"] * 0.5 * kd
            colors[i, 2, :3] = on["specular"] * 0.5 * kd
        return np.zeros(3), colors
    spec = on["specular"] * (model != "lambert")
    for i, li in enumerate(lights):
        colors[i, 0, :3] = on["ambient"] * np.asarray(li.ambient, float) * ka
        colors[i, 1, :3] = on["diffuse"] * np.asarray(li.diffuse, float) * kd
        colors[i, 2, :3] = spec * np.asarray(li.specular, float) * ks
    base = on["ambient"] * (np.asarray(material.emission, float)
                            + np.asarray(global_ambient, float) * ka)
    return base, colors


class LightingUniforms:
    """Sets our uniforms on one actor from a scene object (vertex and fragment stage)."""

    def __init__(self, actor: vtk.vtkActor):
        self.actor = actor
        sp = actor.GetShaderProperty()
        self._stages = (sp.GetVertexCustomUniforms(), sp.GetFragmentCustomUniforms())
        self.world_matrix = np.eye(4)
        self.lights: list = []  # the enabled lights (schema Light), set by set_lights
        # what light_products multiplies: set by set_shading, set_material, set_lights
        self.model = "phong"
        self.terms: tuple = ("ambient", "diffuse", "specular")
        self.material = None
        self.global_ambient = (0.0, 0.0, 0.0)  # the schema's default
        self.renormalize = True  # set_transform: false for "inverse-transpose-unnormalized"
        self.interpolation = "fragment"  # set_shading
        self.spots = False  # set_lights: a light has a cone (the *_spot programs)
        self.local_viewer = True
        self.view_direction = np.array([0.0, 0.0, 1.0])
        self.two_sided_setting: bool | str = "auto"
        self.closed = True
        self.flattens = False  # the model matrix has rank 2 (set_transform)
        self._eye_key: bytes | None = None  # the eye set_eye last set for (None: stale)
        self._mat4v("vlLightGeom", np.zeros((MAX_LIGHTS, 4, 4)))
        self._mat4v("vlLightColor", np.zeros((MAX_LIGHTS, 4, 4)))
        self._vec3("vlBaseColor", np.zeros(3))
        self._int("vlLightCount", 0)

    def _vec3(self, name: str, v) -> None:
        v = [float(x) for x in v]
        for u in self._stages:
            u.SetUniform3f(name, v)

    def _int(self, name: str, v: int) -> None:
        for u in self._stages:
            u.SetUniformi(name, int(v))

    def _float(self, name: str, v: float) -> None:
        for u in self._stages:
            u.SetUniformf(name, float(v))

    def _mat3(self, name: str, m: np.ndarray) -> None:
        # GLSL is column-major: pass the transpose of the row-major numpy matrix
        flat = [float(x) for x in np.asarray(m, float).T.ravel()]
        for u in self._stages:
            u.SetUniformMatrix3x3(name, flat)

    def _mat4(self, name: str, m: np.ndarray) -> None:
        flat = [float(x) for x in np.asarray(m, float).T.ravel()]
        for u in self._stages:
            u.SetUniformMatrix4x4(name, flat)

    def _mat4v(self, name: str, columns: np.ndarray) -> None:
        # (count, 4 columns, 4): each matrix given column by column, as GLSL stores it
        flat = [float(x) for x in np.asarray(columns, float).ravel()]
        for u in self._stages:
            u.SetUniformMatrix4x4v(name, len(columns), flat)

    def set_shading(self, shading) -> None:
        """Model, interpolation and terms (and the program that draws the interpolation)."""
        self.interpolation = shading.interpolation
        use_program(self.actor, self.interpolation, self.spots)
        self.model, self.terms = shading.model, tuple(shading.terms)
        self._int("vlModel", MODEL_CODES[shading.model])
        self._update_normal_mode()
        self._int("vlInterp", INTERPOLATION_CODES[shading.interpolation])
        self._upload_colors()

    def set_material(self, material) -> None:
        """ka, kd, ks, shininess and emission."""
        self.material = material
        self._upload_colors()

    def set_lights(self, lights, lighting=None, camera=None) -> None:
        """The scene's lights (the enabled ones, packed), and ``[lighting]``.

        Parameters
        ----------
        lights : list of Light
            ``scene.lights``; disabled ones are left out. Only values change: the arrays
            always hold :data:`MAX_LIGHTS`, so no shader is compiled.
        lighting : Lighting, optional
            Global ambient, local or infinite viewer, two-sided.
        camera : Camera, optional
            For the infinite viewer's direction.
        """
        self.lights = [li for li in lights if li.enabled][:MAX_LIGHTS]
        if has_spots(self.lights) != self.spots:
            self.spots = not self.spots
            use_program(self.actor, self.interpolation, self.spots)
        self._int("vlLightCount", len(self.lights))
        if lighting is not None:
            self.global_ambient = tuple(lighting.global_ambient)
            self.local_viewer = bool(lighting.local_viewer)
            self.two_sided_setting = lighting.two_sided
            self._update_two_sided()
        self._upload_colors()
        if camera is not None:
            d = np.asarray(camera.position, float) - np.asarray(camera.focal_point, float)
            self.view_direction = d / np.linalg.norm(d)
        self._eye_key = None

    def _upload_colors(self) -> None:
        """Upload vlBaseColor and vlLightColor (:func:`light_products`) once a material is known."""
        if self.material is None:
            return
        self._float("vlShininess", LECTURE_EXPONENT if self.model == "lecture"
                    else self.material.shininess)
        base, colors = light_products(self.model, self.terms, self.material, self.lights,
                                      self.global_ambient)
        self._vec3("vlBaseColor", base)
        self._mat4v("vlLightColor", colors)

    def _light_geometry(self, eye: np.ndarray) -> np.ndarray:
        """The vlLightGeom columns for an eye position (camera-relative positions)."""
        geom = np.zeros((MAX_LIGHTS, 4, 4))
        geom[:, 1, 3] = -2.0  # no cone
        geom[:, 2, 0] = 1.0  # kc = 1: an unused slot is harmless
        for i, li in enumerate(self.lights):
            d = np.asarray(li.direction, float)
            d = d / np.linalg.norm(d)
            if li.type == "directional":
                geom[i, 0] = [*(-d * FAR), 0.0]
                continue
            geom[i, 0] = [*(np.asarray(li.position, float) - eye), 1.0]
            geom[i, 2, :3] = li.attenuation
            if li.type == "spot" and li.spot_cutoff != NO_CONE:
                geom[i, 1] = [*d, np.cos(np.radians(li.spot_cutoff))]
                geom[i, 2, 3] = li.spot_exponent
        return geom

    def set_transform(self, world: np.ndarray, mode: str) -> None:
        """The model matrix (kept for the per-frame camera-relative update) and normal matrix."""
        self.world_matrix = np.asarray(world, float)
        self._eye_key = None
        m3 = self.world_matrix[:3, :3]
        nm = normal_matrix(self.world_matrix, mode)
        self._mat3("vlNormalMatrix", nm)
        # flat shading starts from the true face normal f of the transformed face: M^T f is
        # the object-space face normal, and the scene's normal matrix takes it back, as it
        # does the vertex normals (so the lecture model sees the same normal length). A
        # flattened M has M^T f = 0: there f itself is the answer.
        self.flattens = flat_object = analyze(self.world_matrix).flattens
        self._mat3("vlFaceToObject", np.eye(3) if flat_object else m3.T)
        self._mat3("vlFaceNormalMatrix", np.eye(3) if flat_object else nm)
        self._float("vlFrontSign", orientation(self.world_matrix))
        # "inverse-transpose-unnormalized" (the transform lab's third mode) lights with n as
        # the matrix leaves it; the scene's modes re-normalise
        self.renormalize = mode != "inverse-transpose-unnormalized"
        self._update_normal_mode()
        self._update_two_sided()

    def set_eye(self, eye: np.ndarray, towards_viewer: np.ndarray | None = None) -> None:
        """Per frame: everything that is relative to the camera position (float64 here).

        ``towards_viewer`` (unit, from the focal point to the eye) is the infinite viewer's
        ``v`` (``local_viewer = false``). Does nothing when neither the eye nor the model
        matrix or lights changed since the last call (a still camera costs no update).
        """
        eye = np.asarray(eye, float)
        if towards_viewer is not None:
            self.view_direction = np.asarray(towards_viewer, float)
        key = eye.tobytes() + self.view_direction.tobytes()
        if key == self._eye_key:
            return
        self._eye_key = key
        rel = np.eye(4)
        rel[:3, 3] = -eye
        self._mat4("vlModelRel", rel @ self.world_matrix)
        self._mat4v("vlLightGeom", self._light_geometry(eye))
        viewer = ([0.0, 0.0, 0.0, 1.0] if self.local_viewer
                  else [*(self.view_direction * FAR), 0.0])
        for u in self._stages:
            u.SetUniform4f("vlViewer", [float(x) for x in viewer])

    def _update_normal_mode(self) -> None:
        """vlNormalMode: 1 re-normalise; 0 n as the matrix leaves it; -1 the lecture."""
        mode = -1.0 if self.model == "lecture" else (1.0 if self.renormalize else 0.0)
        self._float("vlNormalMode", mode)

    def set_two_sided(self, shape: str, closed: bool | None = None) -> None:
        """Tell the programs whether the surface is closed (for ``two_sided = "auto"``).

        Parameters
        ----------
        shape : str
            The object's shape; the analytic closed ones are :data:`CLOSED_SHAPES`.
        closed : bool, optional
            For a mesh: whether every edge has two faces (default: open).
        """
        self.closed = bool(closed) if shape == "mesh" else shape in CLOSED_SHAPES
        self._update_two_sided()

    def _update_two_sided(self) -> None:
        # a flattened object (rank 2: scale 0 on an axis) is an open, flat surface: both of
        # its sides can face the eye
        closed = self.closed and not self.flattens
        self._float("vlTwoSided", 1.0 if two_sided(self.two_sided_setting, closed) else 0.0)

    def set_all(self, scene, index: int, eye: np.ndarray, world: np.ndarray,
                closed: bool | None = None) -> None:
        """Set every uniform of object ``index`` (``closed``: see :meth:`set_two_sided`)."""
        self.set_two_sided(scene.objects[index].shape, closed)
        self.set_shading(scene.shading_for(index))
        self.set_material(scene.objects[index].material)
        self.set_lights(scene.lights, scene.lighting, scene.camera)
        self.set_transform(world, scene.shading_for(index).normal_matrix)
        self.set_eye(eye)


class ShaderBuildCounter:
    """Counts the distinct shader programs (by source) that mappers have rendered with.

    VTK calls ``UpdateShaderEvent`` before each draw with the program in use; a rebuild
    shows up as a program with new source. VTK's shader cache keeps a program object for
    every source it has built, so the source is read and hashed only the first time a
    program object is seen (not on every draw).
    """

    def __init__(self):
        self.sources: set[str] = set()
        self.program_ids: set[str] = set()
        self.last_vertex = ""
        self.last_fragment = ""
        self._source_of: dict[str, tuple[str, str]] = {}  # program address -> (vs, fs)

    @property
    def programs(self) -> int:
        """Distinct program objects seen (a recompile of a known source would add one)."""
        return len(self.program_ids)

    @property
    def builds(self) -> int:
        """Distinct programs seen."""
        return len(self.sources)

    def watch(self, mapper: vtk.vtkMapper) -> None:
        """Observe a mapper."""

        @vtk.calldata_type(vtk.VTK_OBJECT)
        def on_update(_caller, _event, program):
            if program is None:
                return
            pid = program.GetAddressAsString("vtkShaderProgram")
            known = self._source_of.get(pid)
            if known is None:  # a program object not seen before: read and hash it once
                vs = program.GetVertexShader().GetSource()
                fs = program.GetFragmentShader().GetSource()
                known = self._source_of[pid] = (vs, fs)
                self.program_ids.add(pid)
                self.sources.add(hashlib.sha1((vs + "\0" + fs).encode()).hexdigest())
            self.last_vertex, self.last_fragment = known

        mapper.AddObserver(vtk.vtkCommand.UpdateShaderEvent, on_update)

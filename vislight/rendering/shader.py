"""Our GLSL lighting as VTK shader replacements, and the uniforms that drive it.

The GLSL lives in ``vislight/shaders/*.glsl``; this module only assembles it into VTK's
replacement tags and uploads uniform values; what the values are is one pure function,
:func:`vislight.scene.uniforms.uniforms_for`.

There are two programs, because a software rasteriser (llvmpipe) runs both sides of every
branch: folding Gouraud lighting (a vertex-stage job) into the per-fragment program made
every Phong-shaded frame pay for it (measured: 1.44x VTK's own Phong on 1M triangles,
against 1.13x without it). So:

* ``"phong"`` (interpolation = "fragment"): the normal interpolated and lit per fragment;
* ``"gouraud_flat"`` (interpolation = "vertex" or "flat"): lit per vertex, or per face;

and each again with the spot-light test compiled in (``"phong_spot"``,
``"gouraud_flat_spot"``), used while some enabled light has a cone: the same branch rule
made every light pay for a cone test otherwise (7% of a frame at 10k triangles). These four
light any lights in a loop, with the model a uniform.

Beside them, the programs written for an object's model and the kinds of the scene's
lights (``"phong:blinn-phong:ddp"``: ``VL_MODEL`` and ``VL_LIGHT_PLAN``, see
:func:`program_defines`), as VTK writes its own lighting for the lights it has: no loop,
each light lit by the code its kind needs at a constant index (with pyvista's five-light
kit, 1.01-1.05x VTK's frame where the loop took 1.47x; docs/bench.md).

Everything else (terms, normal matrix, material, the lights' colours and places, flat vs
vertex) is a uniform; what does not vary over the surface is multiplied once, on the CPU,
not per fragment (:func:`~vislight.scene.uniforms.light_products`: on llvmpipe each uniform
a fragment reads costs more than the arithmetic done with it, measured). The lights are
uniform arrays of :data:`MAX_LIGHTS` with a count.
Going from one program to another swaps the replacements, and VTK's program cache (keyed by
source) makes a swap to a program built before free. The GUI's view has VTK build the four
loop programs in its first frame (beside the scene's written ones) and draws an edit that
needs a written program not built yet with one of them at once, so no click compiles; the
written program follows when the edits pause
(:class:`~vislight.rendering.scene_view.SceneView` ``interactive``). :class:`ShaderBuildCounter`
counts the distinct programs used.
"""

from __future__ import annotations

import functools
import hashlib
import weakref

import numpy as np

from vislight import _vtk as vtk
from vislight.core.lighting import MODEL_CODES
from vislight.core.resources import SHADER_DIR
from vislight.scene.uniforms import (  # noqa: F401 (the shader's names, re-exported)
    FAR,
    LECTURE_EXPONENT,
    MAX_LIGHTS,
    PLAN_LETTERS,
    Uniform,
    has_spots,
    light_plan,
    light_products,
    plan_of,
    program_for,
    program_name,
    uniforms_for,
)

LIGHT_IMPL = "//VTK::Light::Impl"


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


#: program name -> (stage, VTK tag, replace_first, GLSL files) in the order they are applied:
#: the four programs for any lights (the loop), each also with spot lights (``*_spot``: the
#: cone test compiled in); a program written for a plan of lights (``"phong:ddp"``,
#: :func:`~vislight.scene.uniforms.light_plan`) has its base's replacements
PROGRAMS = {name: _program(base) for base in ("phong", "gouraud_flat")
            for name in (base, f"{base}_spot")}
NORMAL_DEC = "//VTK::Normal::Dec"


def program_stages(program: str) -> tuple:
    """The replacements of a program: one of :data:`PROGRAMS`, or ``BASE:PLAN``."""
    base, planned, _plan = program.partition(":")
    if planned and base not in ("phong", "gouraud_flat"):
        raise KeyError(program)
    return PROGRAMS[base]


def program_defines(program: str) -> str:
    """What ``program`` defines before ``lighting.glsl`` (at ``//VTK::Normal::Dec``).

    >>> print(program_defines("phong_spot"), end="")
    #define VL_SPOT_LIGHTS
    >>> print(program_defines("gouraud_flat:blinn-phong:dps"), end="")
    #define VL_MODEL 2
    #define VL_LIGHT_PLAN VL_D(0) VL_P(1) VL_S(2)
    """
    base, planned, plan = program.partition(":")
    if planned:
        model, _, lights = plan.partition(":")
        if (model not in MODEL_CODES or len(lights) > MAX_LIGHTS
                or set(lights) - set(PLAN_LETTERS.values())):
            raise ValueError(f"program {program!r}: expected BASE:MODEL:LIGHTS, a model of "
                             f"{sorted(MODEL_CODES)} and up to {MAX_LIGHTS} of d, p, s")
        calls = " ".join(f"VL_{letter.upper()}({i})" for i, letter in enumerate(lights))
        # an empty plan (no light on) adds nothing
        return f"#define VL_MODEL {MODEL_CODES[model]}\n#define VL_LIGHT_PLAN {calls}\n"
    return "#define VL_SPOT_LIGHTS\n" if base.endswith("_spot") else ""


def stage_code(program: str, tag: str, files: tuple[str, ...], defines: str = "") -> str:
    """The GLSL of one replacement of ``program`` (its defines before the lighting).

    ``defines``: the actor's own (:func:`set_actor_defines`), put before each stage's
    declarations too (the geometry stage's first replacement is at ``Light::Dec``).
    """
    code = replacement_code(files)
    if tag == NORMAL_DEC:
        return program_defines(program) + defines + code
    if tag == "//VTK::Light::Dec" and defines:  # the geometry stage's declarations
        return defines + code
    return code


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


#: actor -> GLSL ``#define`` lines of its own (colouring by data: ``VL_DATA_COLOR`` ...),
#: chosen when the lighting is installed, kept when the program switches
_ACTOR_DEFINES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def actor_defines(actor: vtk.vtkActor) -> str:
    """The ``#define`` lines our replacements on ``actor`` have of their own (``""``: none)."""
    return _ACTOR_DEFINES.get(actor, "")


def set_actor_defines(actor: vtk.vtkActor, defines: str) -> bool:
    """Give ``actor``'s replacements these ``#define`` lines; return whether they changed.

    A change re-installs the replacements (VTK compiles the new source once, then caches
    it): for what changes how VTK itself draws the actor (scalars shown or not), when VTK
    rebuilds its program anyway.
    """
    if actor_defines(actor) == defines:
        return False
    if defines:
        _ACTOR_DEFINES[actor] = defines
    else:
        _ACTOR_DEFINES.pop(actor, None)
    now = installed(actor)
    if now is not None:
        install_replacements(actor, now[1], now[0])
    return True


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
    defines = actor_defines(actor)
    for stage, tag, first, files in program_stages(program):
        code = stage_code(program, tag, files, defines)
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


class UniformUploader:
    """Keeps one actor's uniforms equal to a :func:`~vislight.scene.uniforms.uniforms_for` dict.

    :meth:`upload` sends only the entries that differ from what it sent last (both stages
    get the same values), and switches the actor's program when the dict's program is
    another (the snippet stays). It holds no model, material or light of its own: what it
    remembers is what VTK was given (:attr:`sent`), so the probe and the tests can read the
    values the GPU has.

    Attributes
    ----------
    sent : dict
        Uniform name -> ``(setter, args)`` as last uploaded.
    """

    def __init__(self, actor: vtk.vtkActor):
        self.actor = actor
        sp = actor.GetShaderProperty()
        self._stages = (sp.GetVertexCustomUniforms(), sp.GetFragmentCustomUniforms())
        self.sent: dict[str, Uniform] = {}

    def upload(self, uniforms: dict[str, Uniform], program: str | None = None) -> int:
        """Send what changed of ``uniforms`` (and switch to ``program``); return how many."""
        if program is not None:
            now, snippet = installed(self.actor) or ("phong", "")
            if now != program:
                install_replacements(self.actor, snippet, program)
        sent = self.sent
        count = 0
        for name, (setter, args) in uniforms.items():
            if sent.get(name) == (setter, args):
                continue
            for u in self._stages:
                getattr(u, "SetUniform" + setter)(name, *args)
            sent[name] = (setter, args)
            count += 1
        return count


class LightingUniforms(UniformUploader):
    """An uploader with a one-call form: every uniform of a scene object (the Python API)."""

    def set_all(self, scene, index: int, eye: np.ndarray, world: np.ndarray,
                closed: bool | None = None, view: np.ndarray | None = None) -> int:
        """Upload :func:`~vislight.scene.uniforms.uniforms_for` object ``index`` (and its program).

        ``view``: the camera's world-to-view matrix VTK draws with.
        """
        return self.upload(uniforms_for(scene, index, eye, world=world, closed=closed,
                                        view=view), program_name(scene, index, planned=True))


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

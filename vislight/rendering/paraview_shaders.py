"""Our lighting as ParaView shader replacements: the same GLSL, with the uniforms baked in.

ParaView (5.11) takes shader replacements on a representation as JSON (its
``ShaderReplacements`` property, read only with ``UseShaderReplacements = 1``) but has no
way to set custom uniforms. So the replacements are assembled exactly as
:mod:`vislight.rendering.shader` assembles them for VTK (:data:`PROGRAMS`,
:func:`stage_code`: the same ``vislight/shaders/*.glsl`` files, no second copy of the
equations), with a generated prelude that turns each uniform into a constant:

* the values are the dict :func:`~vislight.scene.uniforms.uniforms_for` gives, the one
  the VTK views upload (so every uniform the GLSL reads is covered, whatever its name);
* of the uniforms it sets per frame, relative to the eye (:data:`PER_EYE`), the
  view-to-camera-relative matrix becomes the identity (the shader starts from VTK's
  view-space position, ``MCVCMatrix * vertexMC``: the eye at the origin, the same
  lighting as camera-relative world space up to a rotation); the normal
  matrices are composed with the world-to-view rotation (the normalised columns of
  ``MCVCMatrix``: ParaView's mapper may shift and scale coordinates per axis, so neither
  it nor VTK's ``normalMatrix`` is the bare rotation); the lights (and an infinite
  viewer's direction) are baked in the view space of the scene's camera, as the shader
  cannot learn the eye's world position: exact for the scene's camera, and a camera the
  user turns in ParaView carries the lights with it. With ``world_lights`` (what the
  export uses) their positions and directions come instead from VTK's own light uniforms
  every frame (:func:`world_light_code`): ParaView lights fixed in the world.

The fragment stage gets the rotation from the vertex stage (a ``flat`` varying), as
ParaView sets no uniform there either.
"""

from __future__ import annotations

import numpy as np

from vislight import _vtk as vtk
from vislight.rendering.shader import LIGHT_IMPL, PROGRAMS, has_spots, program_for, stage_code
from vislight.scene.uniforms import PER_EYE as EYE_RELATIVE
from vislight.scene.uniforms import (
    PLAN_LETTERS,
    light_plan,
    program_name,
    uniforms_for,
)

#: mat3 uniforms that take a vector into world space: composed with world -> view
TO_WORLD = ("vlNormalMatrix", "vlFaceNormalMatrix")
#: mat3 uniforms that take a world-space vector elsewhere: composed with view -> world
FROM_WORLD = ("vlFaceToObject",)
#: what the generated code calls the view rotation and the view-space light
VIEW_ROT = "vlPvViewRot"

_GLSL_TYPES = {"i": "int", "f": "float", "2f": "vec2", "3f": "vec3", "4f": "vec4",
               "Matrix3x3": "mat3", "Matrix4x4": "mat4"}
_ARRAY_TYPES = {"1iv": "int", "1fv": "float", "2fv": "vec2", "3fv": "vec3", "4fv": "vec4"}
_WIDTH = {"int": 1, "float": 1, "vec2": 2, "vec3": 3, "vec4": 4, "mat3": 9, "mat4": 16}


def _float(x: float) -> str:
    s = f"{float(x):.9g}"
    return s if any(c in s for c in ".en") else s + ".0"


def _literal(glsl_type: str, values) -> str:
    flat = [float(v) for v in np.ravel(values)]
    if glsl_type == "int":
        return str(int(flat[0]))
    if glsl_type == "float":
        return _float(flat[0])
    return f"{glsl_type}({', '.join(_float(v) for v in flat)})"


def _declaration(name: str, kind: str, args: tuple) -> tuple[str, str]:
    """``(glsl type, "const TYPE NAME = VALUE;")`` for one recorded uniform."""
    if kind in _GLSL_TYPES:
        t = _GLSL_TYPES[kind]
        return t, f"const {t} {name} = {_literal(t, args[0])};"
    if kind == "Matrix4x4v":  # SetUniformMatrix4x4v(name, count, column-major values)
        count, values = int(args[0]), np.ravel(args[1])
        items = ", ".join(_literal("mat4", values[k * 16:(k + 1) * 16]) for k in range(count))
        return f"mat4[{count}]", f"const mat4 {name}[{count}] = mat4[{count}]({items});"
    if kind in _ARRAY_TYPES:  # SetUniform3fv(name, count, values)
        t = _ARRAY_TYPES[kind]
        count, values = int(args[0]), np.ravel(args[1])
        w = _WIDTH[t]
        items = ", ".join(_literal(t, values[k * w:(k + 1) * w]) for k in range(count))
        return f"{t}[{count}]", f"const {t} {name}[{count}] = {t}[{count}]({items});"
    if kind == "Matrix4x4v":  # SetUniformMatrix4x4v(name, count, values): column by column
        count, values = int(args[0]), np.ravel(args[1])
        items = ", ".join(_literal("mat4", values[k * 16:(k + 1) * 16]) for k in range(count))
        return f"mat4[{count}]", f"const mat4 {name}[{count}] = mat4[{count}]({items});"
    raise ValueError(f"uniform {name}: SetUniform{kind} has no GLSL constant form here")


def record_uniforms(scene, index: int, world: np.ndarray):
    """What object ``index`` is drawn with (:func:`uniforms_for`), and which of it is per eye.

    Returns
    -------
    values : dict
        Uniform name -> (setter kind, args), with the eye at the world origin (so the
        eye-relative uniforms hold their world-space values).
    per_eye : set of str
        The uniforms that change with the camera (:data:`~vislight.scene.uniforms.PER_EYE`).
    program : str
        The program (``PROGRAMS`` key) that draws the object.
    """
    values = uniforms_for(scene, index, np.zeros(3), world=world)
    return values, set(EYE_RELATIVE), program_name(scene, index)


#: the per-frame matrix that takes VTK's view-space position to camera-relative world space:
#: ParaView's shader lights in view space, so it is the identity there
VIEW_TO_REL = "vlViewToRel"


def _check_view_to_rel(name: str, kind: str, args: tuple) -> None:
    if name != VIEW_TO_REL or kind != "Matrix4x4":
        raise ValueError(f"per-frame uniform {name} is not the view-to-camera-relative matrix: "
                         "the ParaView generator does not know how to replace it")


def _light_geometry_in_view(name: str, kind: str, args: tuple, view: np.ndarray) -> str:
    """``vlLightGeom[N]`` with its positions and directions in the camera's view space.

    Per light, the columns are: position (w = 1) or direction (w = 0); spot axis and cos
    cutoff; attenuation and spot exponent; a directional light's unit vector to it.
    """
    count, flat = int(args[0]), np.asarray(args[1], float).reshape(-1, 4, 4).copy()
    rot = view[:3, :3]
    for g in flat[:count]:
        g[0] = view @ g[0]  # a position (w = 1) moves and turns; a direction (w = 0) turns
        g[1, :3] = rot @ g[1, :3]
        g[3, :3] = rot @ g[3, :3]
    return _declaration(name, "Matrix4x4v", (count, flat.ravel()))[1]


def _viewer_in_view(name: str, kind: str, args: tuple, view: np.ndarray) -> str:
    """``vlViewer``: w = 1 is a flag (a local viewer, v from the eye), w = 0 a direction."""
    v = np.asarray(args[0], float).copy()
    if v[3] < 0.5:
        v[:3] = view[:3, :3] @ v[:3]
    return _declaration(name, "4f", (v,))[1]


def world_light_code(kinds):
    """GLSL that takes the lights' geometry from VTK's own light uniforms, every frame.

    VTK (``vtkOpenGLRenderer``) sets, for the renderer's ``I``-th light that is on,
    ``lightDirectionVCI`` (the way it shines, unit, view space) and, when some light is
    positional, ``lightPositionVCI`` (view space), declaring them in the fragment stage. A
    ParaView light with ``Coords = "Scene"`` stays where it is in the world as the camera
    turns, and VTK's uniforms follow the camera for it. So ``vlLightGeom`` becomes a global
    that this code fills from them: column 0 the position (w = 1), or a point ``FAR`` back
    along the direction (w = 0), and for a directional light column 3, the unit vector to
    it; for a spot, column 1's axis; the rest (cone, attenuation, exponent) as
    ``vlLightGeomBaked`` holds them.

    Self-contained (builtins only): the ParaView macro (:mod:`vislight.rendering.paraview_macro`)
    carries this function's source and runs it in ParaView's Python.

    Parameters
    ----------
    kinds : list of str
        Per light, in the renderer's order: ``"point"``, ``"spot"`` (a cone) or
        ``"directional"``.

    Returns
    -------
    declarations : str
        The vertex stage's declarations of VTK's uniforms (VTK declares them in the
        fragment stage only) and of the global ``vlLightGeom``.
    fill : str
        The statements that fill ``vlLightGeom`` (first in each stage's ``main``).
    """
    positional = any(k != "directional" for k in kinds)
    fill = ["vlLightGeom = vlLightGeomBaked;"]
    uniforms = []
    for i, kind in enumerate(kinds):
        uniforms.append(f"uniform vec3 lightDirectionVC{i};")
        if positional:  # VTK declares the positions only when some light is positional
            uniforms.append(f"uniform vec3 lightPositionVC{i};")
        if kind == "directional":
            fill.append(f"vlLightGeom[{i}][0] = vec4(lightDirectionVC{i} * -1e+15, 0.0);")
            fill.append(f"vlLightGeom[{i}][3] = vec4(-lightDirectionVC{i}, 0.0);")
        else:
            fill.append(f"vlLightGeom[{i}][0] = vec4(lightPositionVC{i}, 1.0);")
        if kind == "spot":
            fill.append(f"vlLightGeom[{i}][1].xyz = lightDirectionVC{i};")
    declarations = "\n".join(uniforms + ["mat4 vlLightGeom[8];"]) + "\n"
    return declarations, "  " + "\n  ".join(fill) + "\n"


def light_kinds(lights) -> list[str]:
    """Per enabled light, its kind for :func:`world_light_code`.

    The lights are :func:`~vislight.scene.uniforms.enabled_lights`'; a spot without a cone
    lights as a point.
    """
    kind = {letter: name for name, letter in PLAN_LETTERS.items()}
    return [kind[letter] for letter in light_plan(lights)]


#: the eye-relative uniforms, and how each goes into view space (the
#: view-to-camera-relative matrix becomes the identity, separately); a new one fails
#: loudly in the generator (and its test) until it is added here
PER_EYE = {"vlLightGeom": _light_geometry_in_view, "vlViewer": _viewer_in_view}


def view_matrix(camera) -> np.ndarray:
    """VTK's world-to-view matrix for the scene's ``[camera]`` (as ``set_camera`` sets it)."""
    cam = vtk.vtkCamera()
    cam.SetPosition(*camera.position)
    cam.SetFocalPoint(*camera.focal_point)
    cam.SetViewUp(*camera.view_up)
    cam.OrthogonalizeViewUp()
    m = cam.GetViewTransformMatrix()
    return np.array([[m.GetElement(i, j) for j in range(4)] for i in range(4)])


def preludes(scene, index: int, world: np.ndarray, world_lights: bool = False
             ) -> tuple[str, str, str, str, str]:
    """The generated GLSL of one object.

    With ``world_lights`` the lights' positions and directions come from VTK's light
    uniforms every frame (:func:`world_light_code`: ParaView lights, one per enabled light,
    in order), so they stay fixed in the world as the camera turns; without, they are baked
    in the view space of the scene's camera.

    Returns
    -------
    tuple of str
        (vertex decl, vertex impl, fragment decl, fragment impl, program).
    """
    values, per_eye, program = record_uniforms(scene, index, world)
    view = view_matrix(scene.camera)
    consts, vs_defs, fs_defs, vs_impl, fs_impl = [], [], [], [], []
    # the rotation of world into view space: the columns of VTK's MCVCMatrix normalised
    # (ParaView's mapper may shift and scale the coordinates per axis, which MCVCMatrix
    # undoes, so neither it nor normalMatrix is the bare rotation)
    vs_defs.append(f"#define {VIEW_ROT}_of(m) mat3(normalize(m[0].xyz), normalize(m[1].xyz), "
                   "normalize(m[2].xyz))")
    vs_defs.append(f"#define {VIEW_ROT}VS {VIEW_ROT}_of(MCVCMatrix)")
    vs_out, fs_in = [f"flat out mat3 {VIEW_ROT};"], [f"flat in mat3 {VIEW_ROT};"]
    vs_impl.append(f"{VIEW_ROT} = {VIEW_ROT}VS;")
    for name in sorted(values):
        kind, args = values[name]
        t, decl = _declaration(name, kind, args)
        if name in per_eye and t == "mat4":
            _check_view_to_rel(name, kind, args)
            vs_defs.append(f"#define {name} mat4(1.0)")
        elif name in per_eye and name in PER_EYE:
            consts.append(PER_EYE[name](name, kind, args, view))
        elif name in per_eye:
            raise ValueError(f"per-frame uniform {name} ({t}) has no ParaView form here")
        elif name in TO_WORLD:
            consts.append(decl.replace(f" {name}", f" {name}_w", 1))
            vs_defs.append(f"#define {name} ({VIEW_ROT}VS * {name}_w)")
            fs_defs.append(f"#define {name} ({VIEW_ROT} * {name}_w)")
        elif name in FROM_WORLD:
            consts.append(decl.replace(f" {name}", f" {name}_w", 1))
            vs_defs.append(f"#define {name} ({name}_w * transpose({VIEW_ROT}VS))")
            fs_defs.append(f"#define {name} ({name}_w * transpose({VIEW_ROT}))")
        elif t == "mat3" or t == "mat4":
            raise ValueError(f"uniform {name} ({t}): is it a world-space matrix? The ParaView "
                             "generator must be told (TO_WORLD / FROM_WORLD)")
        else:
            consts.append(decl)
    head = ("// generated by `vislight paraview`: the uniforms of vislight/shaders baked in "
            f"for object {index}")
    vs_lights = fs_lights = ""
    if world_lights:
        consts = [c.replace("const mat4 vlLightGeom[", "const mat4 vlLightGeomBaked[", 1)
                  for c in consts]
        vs_lights, fill = world_light_code(light_kinds(scene.lights))
        fs_lights = "mat4 vlLightGeom[8];\n"  # VTK declares its uniforms in this stage
        vs_impl.append(fill.strip())
        fs_impl.append(fill.strip())
    vs_dec = "\n".join([head, *consts, *vs_out, *vs_defs]) + "\n" + vs_lights
    fs_dec = "\n".join([head, *consts, *fs_in, *fs_defs]) + "\n" + fs_lights
    vs_set = "  " + "\n  ".join(vs_impl) + "\n"
    fs_set = "  " + "\n  ".join(fs_impl) + "\n" if fs_impl else ""
    return vs_dec, vs_set, fs_dec, fs_set, program


def paraview_replacements(scene, index: int, world: np.ndarray,
                          world_lights: bool = False) -> list[dict]:
    """ParaView's ``ShaderReplacements`` (as a list) that light object ``index`` our way.

    Each replacement keeps VTK's tag at its start where VTK must still put its own code
    there (ParaView applies a replacement before VTK's substitution of the tag), and
    leaves it out at the fragment stage's ``Light::Impl``, which ours replaces.
    ``world_lights``: see :func:`preludes`.
    """
    vs_dec, vs_set, fs_dec, fs_set, program = preludes(scene, index, world, world_lights)
    if program != program_for(scene.shading_for(index).interpolation, has_spots(scene.lights)):
        raise ValueError("program mismatch")  # pragma: no cover - a uniforms_for change
    out = []
    for stage, tag, _first, files in PROGRAMS[program]:
        if stage == "geometry":  # pass-throughs for a geometry shader; pvbatch draws none
            continue
        code = stage_code(program, tag, files)
        if tag == LIGHT_IMPL and stage == "fragment":
            text = fs_set + code
        elif tag == LIGHT_IMPL:
            text = f"{tag}\n{vs_set}{code}"
        else:
            text = f"{tag}\n{vs_dec if stage == 'vertex' else fs_dec}{code}"
        out.append({"type": stage, "original": tag, "replacement": text})
    return out

"""A ParaView macro that lights the user's own surfaces with vislight's lighting.

``vislight paraview SCENE --macro OUT.py`` writes it (:func:`macro_text`). In ParaView
(Macros > Import new macro..., then its button; or ``import`` it in pvpython) it gives the
active source's surface representation our shaders: the same GLSL files as
:mod:`vislight.rendering.paraview_shaders` assembles for the export (generated here with
markers, :func:`template_programs`), with the material and the model written in as
constants when it is applied. Its properties are ``apply()``'s arguments, and their
defaults the settings at the top of the file (the scene's first object's material and
shading, its ``[lighting]``).

The lights are the view's own ParaView lights: the shaders read their positions and
directions from VTK's light uniforms every frame (:func:`~vislight.rendering.paraview_shaders.
world_light_code`), so a light with ``Coords = "Scene"`` stays fixed in the world as the
camera turns (a ``"Camera"`` light or a headlight moves with it, as ParaView means it to).
Their colour (``DiffuseColor * Intensity``, for the diffuse and the specular term; a
ParaView light has no ambient colour) is read when the macro is applied. The light kit,
ParaView's default lighting, is turned off in that view: its lights follow the camera and
would come first in VTK's light list.

ParaView gives a shader no custom uniform, so the macro bakes what it reads: run it again
after changing the material, or the number, kind or colour of the lights.
:func:`glsl_constants` and :func:`~vislight.rendering.paraview_shaders.world_light_code`
are self-contained (builtins only): the macro carries their source and runs it in
ParaView's Python, which cannot import vislight (it would load a second VTK).
"""

from __future__ import annotations

import inspect
import json
import re

import numpy as np

from vislight.core.lighting import INTERPOLATION_CODES, LECTURE_SHININESS, MODEL_CODES
from vislight.rendering.paraview_shaders import paraview_replacements, world_light_code
from vislight.scene.schema import MAX_LIGHTS

#: the constants :func:`glsl_constants` writes when the macro is applied: the rest of the
#: prelude is the same for every surface (drawn without a transform of its own)
APPLIED = ("vlModel", "vlInterp", "vlNormalMode", "vlShininess", "vlBaseColor",
           "vlBaseAmbient", "vlLightColor", "vlLightCount", "vlTwoSided", "vlViewer",
           "vlLightGeomBaked")
#: the template scenes' light, one per program family (a spot needs the *_spot programs)
_TEMPLATE_LIGHTS = {"": {"type": "point"},
                    "_spot": {"type": "spot", "direction": [0.0, 0.0, -1.0],
                              "spot_cutoff": 30.0}}
_TEMPLATE_KINDS = {"": ["point"], "_spot": ["spot"]}


def glsl_constants(model, interpolation, ka, kd, ks, emission, shininess, global_ambient,
                   two_sided, local_viewer, lights):
    """The GLSL constants of a material, a model and the view's lights (name -> line).

    The products are :func:`~vislight.scene.uniforms.light_products`' for lights with no
    ambient colour and one colour for the diffuse and the specular term (a ParaView
    light's ``DiffuseColor * Intensity``), every term on: ``E = e + Ga*ka``, ``D_i =
    c_i*kd``, ``S_i = c_i*ks`` (0 for lambert); the lecture model ignores the lights'
    colours (``D_i = S_i = 0.5*kd``, ``E = 0``) and uses its exponent 8.

    Self-contained (builtins and the module's ``MODEL_CODES``, ``INTERPOLATION_CODES``,
    ``LECTURE_SHININESS``, ``MAX_LIGHTS``): the macro carries this source.

    Parameters
    ----------
    model, interpolation : str
        As a scene's ``[shading]`` names them.
    ka, kd, ks, emission, global_ambient : sequence of 3 float
        The material's colours and ``[lighting] global_ambient``.
    shininess : float
        The Phong exponent.
    two_sided, local_viewer : bool
        As ``[lighting]``'s.
    lights : list of (str, sequence of 3 float, float)
        Per light: its kind (``"point"``, ``"spot"`` or ``"directional"``), its colour and,
        for a spot, the cosine of its cut-off (ignored for the others).

    Returns
    -------
    dict
        Name -> ``"const TYPE NAME = VALUE;"``, for each of ``APPLIED``.
    """
    def num(x):
        s = f"{float(x):.9g}"
        return s if any(c in s for c in ".en") else s + ".0"

    def vec(values):
        return f"vec{len(values)}({', '.join(num(v) for v in values)})"

    def mat4_array(name, columns):  # per light, four columns of four
        items = ", ".join("mat4(" + ", ".join(num(v) for col in m for v in col) + ")"
                          for m in columns)
        return f"const mat4 {name}[{len(columns)}] = mat4[{len(columns)}]({items});"

    lecture = model == "lecture"
    ka, kd, ks = [float(v) for v in ka], [float(v) for v in kd], [float(v) for v in ks]
    ambient = [0.0] * 3 if lecture else [g * a for g, a in zip(global_ambient, ka)]
    base = [0.0] * 3 if lecture else [e + a for e, a in zip(emission, ambient)]
    light_colors, geometry = [], []
    for i in range(MAX_LIGHTS):
        on = i < len(lights)
        c = [float(v) for v in lights[i][1]] if on else [0.0] * 3
        if not on:
            d, s = [0.0] * 3, [0.0] * 3
        elif lecture:
            d = s = [0.5 * k for k in kd]
        else:
            d = [ci * k for ci, k in zip(c, kd)]
            s = [0.0] * 3 if model == "lambert" else [ci * k for ci, k in zip(c, ks)]
        light_colors.append([[0.0] * 4, d + [0.0], s + [0.0], [0.0] * 4])
        # column 0 comes from VTK every frame; a spot's cone is VTK's cut-off (cos written
        # here) and its exponent VTK's default, 1; attenuation 1, 0, 0 (VTK's default)
        spot = on and lights[i][0] == "spot"
        cone = float(lights[i][2]) if spot else -2.0
        geometry.append([[0.0] * 4, [0.0, 0.0, 0.0, cone], [1.0, 0.0, 0.0, 1.0 if spot else 0.0],
                         [0.0] * 4])
    viewer = [0.0, 0.0, 0.0, 1.0] if local_viewer else [0.0, 0.0, 1e15, 0.0]
    return {
        "vlModel": f"const int vlModel = {MODEL_CODES[model]};",
        "vlInterp": f"const int vlInterp = {INTERPOLATION_CODES[interpolation]};",
        "vlNormalMode": f"const float vlNormalMode = {num(-1.0 if lecture else 1.0)};",
        "vlShininess": "const float vlShininess = "
                       f"{num(LECTURE_SHININESS if lecture else shininess)};",
        "vlBaseColor": f"const vec3 vlBaseColor = {vec(base)};",
        "vlBaseAmbient": f"const vec3 vlBaseAmbient = {vec(ambient)};",
        "vlLightColor": mat4_array("vlLightColor", light_colors),
        "vlLightCount": f"const int vlLightCount = {len(lights)};",
        "vlTwoSided": f"const float vlTwoSided = {num(1.0 if two_sided else 0.0)};",
        "vlViewer": f"const vec4 vlViewer = {vec(viewer)};",
        "vlLightGeomBaked": mat4_array("vlLightGeomBaked", geometry),
    }


def template_programs() -> dict[str, list[dict]]:
    """Per program, the export's replacements for an untransformed surface, with markers.

    Each constant of :data:`APPLIED` is ``@NAME@``, the vertex stage's declarations of
    VTK's light uniforms ``@LIGHT_DECLARATIONS@`` and the code that fills the lights'
    geometry ``@LIGHT_FILL@``: what the macro writes when it is applied.
    """
    from vislight.scene.schema import Scene

    out = {}
    for base, interpolation in (("phong", "fragment"), ("gouraud_flat", "vertex")):
        for suffix, light in _TEMPLATE_LIGHTS.items():
            scene = Scene.model_validate({"objects": [{"shape": "sphere"}], "lights": [light],
                                          "shading": {"interpolation": interpolation}})
            reps = paraview_replacements(scene, 0, np.eye(4), world_lights=True)
            declarations, fill = world_light_code(_TEMPLATE_KINDS[suffix])
            marked = []
            for rep in reps:
                text = rep["replacement"]
                for name in APPLIED:
                    text = re.sub(rf"^const \w+ {name}(\[\d+\])? = .*;$", f"@{name}@", text,
                                  flags=re.M)
                text = text.replace(declarations, "@LIGHT_DECLARATIONS@\n")
                text = text.replace(fill.strip(), "@LIGHT_FILL@")
                marked.append({**rep, "replacement": text})
            joined = "\n".join(r["replacement"] for r in marked)
            for marker in [*APPLIED, "LIGHT_DECLARATIONS", "LIGHT_FILL"]:
                if f"@{marker}@" not in joined:  # pragma: no cover - a shader change
                    raise ValueError(f"the macro's template lost @{marker}@")
            if "vlLightGeom[0]" in joined.replace("@LIGHT_FILL@", ""):  # pragma: no cover
                raise ValueError("the macro's template kept the template light's code")
            out[base + suffix] = marked
    return out


#: the macro, filled in by :func:`macro_text` (``@NAME@``): numbers, our own names and text
MACRO = '''\
"""vislight's lighting for your own ParaView surfaces (written by `vislight paraview --macro`).

In the ParaView GUI: Macros > Import new macro... and pick this file; then select a source
in the Pipeline Browser and click the macro's button: its surface is lit our way, in the
active view. In pvpython / pvbatch: put this file's folder on sys.path, then

    import THIS as vislight_lighting
    vislight_lighting.apply(representation, view, model="blinn-phong", shininess=60)

Properties (apply()'s arguments; their defaults are the settings below, which you may
edit): model ("lambert", "phong", "blinn-phong", "lecture"), interpolation ("flat",
"vertex" = Gouraud, "fragment" = Phong shading), ka, kd, ks, emission (RGB, 0..1),
shininess, global_ambient (RGB), two_sided, local_viewer.

Lights: the view's own lights (View > Light Inspector). A light with Coords "Scene" stays
fixed in the world as you turn the camera; the shaders read its position and direction
from VTK every frame. Its colour (Diffuse Color times Intensity) lights the diffuse and
the specular term; a spot's cone is its Cone Angle (below 90), its exponent VTK's 1. With
no light of its own, the view gets one, a Scene light where the camera is now. The light
kit (ParaView's default lighting, which follows the camera) is turned off in that view.
ParaView gives shaders no custom uniforms: the material, and the number, kind and colour
of the lights, are written into the shaders when the macro runs; run it again after
changing them. The surface needs point normals (Filters > Generate Surface Normals) and
is drawn in the material's colour (colouring by an array is not carried).
"""

import json

MODEL = @MODEL@
INTERPOLATION = @INTERPOLATION@
KA = @KA@
KD = @KD@
KS = @KS@
EMISSION = @EMISSION@
SHININESS = @SHININESS@
GLOBAL_AMBIENT = @GLOBAL_AMBIENT@
TWO_SIDED = @TWO_SIDED@
LOCAL_VIEWER = @LOCAL_VIEWER@

MODEL_CODES = @MODEL_CODES@
INTERPOLATION_CODES = @INTERPOLATION_CODES@
LECTURE_SHININESS = @LECTURE_SHININESS@
MAX_LIGHTS = @MAX_LIGHTS@
#: vtkDataSetAttributes::NORMALS
NORMALS = 2
#: per program, the replacements with @NAME@ where apply() writes the constants
PROGRAMS = @PROGRAMS@


@WORLD_LIGHT_CODE@

@GLSL_CONSTANTS@

def view_lights(view, pvs):
    """The view's enabled lights as (kind, colour, cos cut-off); gives it one if it has none."""
    import math

    if view.UseLight:
        view.UseLight = 0  # the light kit's lights would come first in VTK's list
    lights = [li for li in view.AdditionalLights if li.Enable]
    if not lights:
        light = pvs.AddLight(view=view)
        light.Coords = "Scene"
        light.Type = "Positional"
        light.Position = list(view.CameraPosition)
        light.FocalPoint = list(view.CameraFocalPoint)
        light.ConeAngle = 90.0
        lights = [light]
    if len(lights) > MAX_LIGHTS:
        raise ValueError("the view has %d lights on: vislight lights with %d at most"
                         % (len(lights), MAX_LIGHTS))
    if len(lights) == 1 and lights[0].Coords == "Headlight" and lights[0].Intensity == 1.0:
        raise ValueError("a lone headlight gives the shaders no direction: make it a Scene "
                         "or Camera light (View > Light Inspector)")
    if any(li.Coords == "Ambient" for li in lights):
        raise ValueError("an Ambient light has no place in vislight's lighting: use "
                         "global_ambient, and turn the light off")
    out = []
    for li in lights:
        c = [float(v) * float(li.Intensity) for v in li.DiffuseColor]
        if li.Type == "Directional" or li.Coords == "Headlight":
            out.append(("directional", c, -2.0))
        elif float(li.ConeAngle) < 90.0:  # VTK: a cone below 90 degrees
            out.append(("spot", c, math.cos(math.radians(float(li.ConeAngle)))))
        else:
            out.append(("point", c, -2.0))
    return out


def replacements(lights, model=MODEL, interpolation=INTERPOLATION, ka=KA, kd=KD,
                 ks=KS, emission=EMISSION, shininess=SHININESS, global_ambient=GLOBAL_AMBIENT,
                 two_sided=TWO_SIDED, local_viewer=LOCAL_VIEWER):
    """The ShaderReplacements (JSON text) for these lights (view_lights()) and material."""
    if model not in MODEL_CODES:
        raise ValueError("model: expected one of %s, got %r" % (sorted(MODEL_CODES), model))
    if interpolation not in INTERPOLATION_CODES:
        raise ValueError("interpolation: expected one of %s, got %r"
                         % (sorted(INTERPOLATION_CODES), interpolation))
    for name, value in (("ka", ka), ("kd", kd), ("ks", ks), ("emission", emission),
                        ("global_ambient", global_ambient)):
        if len(value) != 3 or not all(0.0 <= float(v) <= 1.0 for v in value):
            raise ValueError("%s: expected 3 numbers from 0 to 1, got %r" % (name, value))
    if not float(shininess) > 0.0:
        raise ValueError("shininess: expected a number above 0, got %r" % (shininess,))
    base = "phong" if interpolation == "fragment" else "gouraud_flat"
    kinds = [light[0] for light in lights]
    program = base + ("_spot" if "spot" in kinds else "")
    values = glsl_constants(model, interpolation, ka, kd, ks, emission, shininess,
                            global_ambient, two_sided, local_viewer, lights)
    declarations, fill = world_light_code(kinds)
    out = []
    for rep in PROGRAMS[program]:
        text = rep["replacement"]
        for name, line in values.items():
            text = text.replace("@%s@" % name, line)
        text = text.replace("@LIGHT_DECLARATIONS@\\n", declarations)
        text = text.replace("@LIGHT_FILL@", fill.strip())
        out.append(dict(rep, replacement=text))
    return json.dumps(out)


def apply(representation=None, view=None, **properties):
    """Light ``representation`` (default: the active source's in ``view``, default the
    active view) our way; ``properties`` as replacements()' keywords. Returns it."""
    import paraview.simple as pvs

    view = view or pvs.GetActiveView()
    if view is None or not view.IsA("vtkSMRenderViewProxy"):
        raise ValueError("no render view is active")
    if representation is None:
        source = pvs.GetActiveSource()
        if source is None:
            raise ValueError("no source is selected: select one in the Pipeline Browser")
        representation = pvs.GetDisplayProperties(source, view)
    source = representation.Input
    info = source.GetDataInformation().DataInformation.GetPointDataInformation()
    if info.GetAttributeInformation(NORMALS) is None:
        names = [key[0] for key, proxy in pvs.GetSources().items() if proxy == source]
        raise ValueError("%s has no point normals: apply Filters > Generate Surface Normals "
                         "to it first" % (ascii(names[0]) if names else "the source"))
    replacements([], **properties)  # a bad property: one line, and nothing changed
    lights = view_lights(view, pvs)
    text = replacements(lights, **properties)
    representation.Interpolation = "Gouraud"  # VTK keeps the point normals (ours light)
    representation.ShaderReplacements = text
    representation.UseShaderReplacements = 1
    if hasattr(view, "UseFXAA"):
        view.UseFXAA = 0  # FXAA blurs what the shaders lit
    pvs.Render(view)
    return representation


# run as a script, or as a macro (ParaView 5.11's GUI runs a macro in its console's
# namespace, "__vtkconsole__"): the active source is lit; imported (import
# vislight_lighting), the module only defines apply()
if __name__ in ("__main__", "__vtkconsole__"):
    import sys

    try:
        apply()
    except ValueError as e:
        sys.stderr.write("vislight macro: %s\\n" % e)
'''


def macro_text(scene) -> str:
    """The macro, with ``scene``'s first object's material and shading as its defaults.

    Every value is a number, a list of numbers, a bool, one of our own names, or our GLSL
    (written by :func:`json.dumps`, a Python literal as well): no text of the user's.
    """
    obj = scene.objects[0] if scene.objects else None
    sh = scene.shading_for(0) if obj is not None else scene.shading
    from vislight.scene.schema import Material

    mat = obj.material if obj is not None else Material()

    def rgb(v):
        return [float(x) for x in v]

    values = {
        "MODEL": sh.model, "INTERPOLATION": sh.interpolation,
        "KA": rgb(mat.ka), "KD": rgb(mat.kd), "KS": rgb(mat.ks), "EMISSION": rgb(mat.emission),
        "SHININESS": float(mat.shininess),
        "GLOBAL_AMBIENT": rgb(scene.lighting.global_ambient),
        "TWO_SIDED": scene.lighting.two_sided is not False,
        "LOCAL_VIEWER": bool(scene.lighting.local_viewer),
        "MODEL_CODES": dict(MODEL_CODES), "INTERPOLATION_CODES": dict(INTERPOLATION_CODES),
        "LECTURE_SHININESS": float(LECTURE_SHININESS), "MAX_LIGHTS": int(MAX_LIGHTS),
    }
    text = MACRO
    for key, value in values.items():
        literal = json.dumps(value, allow_nan=False)
        if isinstance(value, bool):
            literal = str(value)  # True / False
        text = text.replace(f"@{key}@", literal)
    text = text.replace("@PROGRAMS@", json.dumps(template_programs(), indent=1))
    text = text.replace("@WORLD_LIGHT_CODE@", inspect.getsource(world_light_code))
    return text.replace("@GLSL_CONSTANTS@", inspect.getsource(glsl_constants))

"""A vislight scene as a POV-Ray 3.7 scene: an outside renderer, written by nobody here.

POV-Ray ray-traces the analytic shapes (no tessellation) and evaluates, per light
(``source/core/lighting/` in POV-Ray 3.7, and the finish reference in its docs):

* ambient: ``finish.ambient * global ambient_light * pigment``;
* diffuse: ``diffuse * (n.l)^brilliance * light * pigment`` (brilliance 1; no ``crand``;
  ``diffuse`` without ``albedo``);
* phong: ``phong * (r.v)^phong_size * light`` with ``r`` the mirrored eye ray (the
  highlight takes the light's colour, not the pigment's, unless ``metallic``);
* specular: ``specular * (n.h)^(1/roughness) * light`` with ``h`` the half vector;
* both highlights only where ``n.l > 0`` (a light behind the surface adds nothing), and
  the normal is turned to face the eye (two-sided).

So vislight's corrected models map term by term, for grey ``ks`` and a light whose diffuse
and specular colours are equal (POV-Ray has one colour per light): pigment = ``kd``,
``diffuse 1``, ``ambient ka/kd`` (POV-Ray multiplies ambient by the pigment) with
``ambient_light = Ia``; ``phong ks phong_size n`` (phong) or ``specular ks roughness 1/n``
(blinn-phong). Point lights have no ``fade_distance`` (no attenuation); objects are
``no_shadow`` (vislight casts no shadows; a torus would shadow itself in POV-Ray).

The camera: POV-Ray is left-handed by default, but with explicit ``direction``, ``up`` and
``right`` vectors it casts the ray ``direction + (x - 1/2) right + (1/2 - y) up`` for the
image position (x, y) in [0, 1] (x to the right, y down): giving it vislight's forward,
up and right (right = forward x up, right-handed) draws the image vislight draws, not its
mirror. ``|up| = 2 tan(view_angle / 2)`` is VTK's vertical view angle, ``|right| = |up|
* width / height``. Output is linear: ``assumed_gamma 1``, ``File_Gamma=1``,
``Display_Gamma=1``, no anti-aliasing, 16-bit PNG with alpha (0 where nothing is hit).
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import numpy as np

from vislight.core.camera import PinholeCamera
from vislight.core.transforms import object_matrix


def _v(x) -> str:
    return "<" + ", ".join(f"{float(c):.17g}" for c in x) + ">"


def _matrix(m: np.ndarray) -> str:
    """POV-Ray's ``matrix`` (row vectors, p' = p M) from a column-vector 4x4 ``m``."""
    vals = [m[r, c] for c in range(4) for r in range(3)]
    return "matrix <" + ", ".join(f"{float(x):.17g}" for x in vals) + ">"


def _shape(obj) -> str:
    h = obj.height / 2.0
    if obj.shape == "sphere":
        return f"sphere {{ <0, 0, 0>, {obj.radius:.17g} }}"
    if obj.shape == "cylinder":
        return f"cylinder {{ <0, 0, {-h:.17g}>, <0, 0, {h:.17g}>, {obj.radius:.17g} }}"
    if obj.shape == "cone":
        return f"cone {{ <0, 0, {-h:.17g}>, {obj.radius:.17g}, <0, 0, {h:.17g}>, 0 }}"
    if obj.shape == "torus":  # POV-Ray's torus lies in the xz plane, around y: turn y to z
        return (f"torus {{ {obj.radius:.17g}, {obj.tube_radius:.17g} "
                f"rotate <90, 0, 0> }}")
    raise ValueError(f"no POV-Ray shape for {obj.shape!r}")


def _finish(scene, i: int) -> str:
    sh = scene.shading_for(i)
    m = scene.objects[i].material
    kd, ka, ks = (np.asarray(x, float) for x in (m.kd, m.ka, m.ks))
    if np.ptp(ks) > 0:
        raise ValueError("POV-Ray's highlights are grey: use a grey ks")
    if np.any(kd <= 0):
        raise ValueError("POV-Ray multiplies ambient by the pigment: kd must be > 0")
    on = set(sh.terms)
    parts = ["brilliance 1", "crand 0", "metallic 0", "emission 0",
             f"diffuse {1.0 if 'diffuse' in on else 0.0}",
             f"ambient rgb {_v(ka / kd if 'ambient' in on else np.zeros(3))}"]
    if "specular" in on and sh.model == "phong":
        parts.append(f"phong {ks[0]:.17g} phong_size {m.shininess:.17g}")
    elif "specular" in on and sh.model == "blinn-phong":
        parts.append(f"specular {ks[0]:.17g} roughness {1.0 / m.shininess:.17g}")
    elif sh.model not in ("phong", "blinn-phong", "lambert"):
        raise ValueError(f"POV-Ray has no {sh.model!r} model")
    return "finish { " + " ".join(parts) + " }"


def scene_to_pov(scene) -> str:
    """Return the POV-Ray 3.7 source of a vislight scene (corrected models only)."""
    lights = getattr(scene, "lights", None)  # [[lights]] or the one [light]
    if lights is not None and len(lights) != 1:
        raise ValueError("the POV-Ray comparison takes one light")
    li = lights[0] if lights is not None else scene.light
    if li.diffuse != li.specular:
        raise ValueError("POV-Ray has one colour per light: light.diffuse must equal specular")
    cam = PinholeCamera.from_scene(scene)
    t = 2.0 * np.tan(np.radians(cam.view_angle) / 2.0)
    out = [
        "#version 3.7;",
        f"global_settings {{ assumed_gamma 1.0 ambient_light rgb {_v(li.ambient)} "
        "max_trace_level 1 }",
        f"background {{ rgbt {_v([*scene.window.background, 1.0])} }}",
        "camera { perspective",
        f"  location {_v(cam.position)}",
        f"  direction {_v(cam.forward)}",
        f"  up {_v(cam.up * t)}",
        f"  right {_v(cam.right * t * cam.width / cam.height)}",
        "}",
    ]
    if li.type == "point":
        out.append(f"light_source {{ {_v(li.position)} color rgb {_v(li.diffuse)} }}")
    else:
        d = np.asarray(li.direction, float) / np.linalg.norm(li.direction)
        out.append(f"light_source {{ {_v(-1e3 * d)} color rgb {_v(li.diffuse)} "
                   f"parallel point_at <0, 0, 0> }}")
    for i, obj in enumerate(scene.objects):
        if not obj.visible:
            continue
        out.append(
            f"object {{ {_shape(obj)} {_matrix(object_matrix(obj))}\n"
            f"  texture {{ pigment {{ rgb {_v(obj.material.kd)} }} {_finish(scene, i)} }}\n"
            "  no_shadow }"
        )
    return "\n".join(out) + "\n"


def povray() -> str | None:
    """The ``povray`` executable, or None."""
    return shutil.which("povray")


def render_pov(scene, workdir: Path) -> tuple[np.ndarray, np.ndarray]:
    """Render a scene with POV-Ray: ``(image float (H, W, 3) in [0, 1], covered (H, W))``."""
    w, h = scene.window.size
    pov = workdir / "scene.pov"
    png = workdir / "scene.png"
    pov.write_text(scene_to_pov(scene))
    cmd = [povray(), f"+I{pov}", f"+O{png}", f"+W{w}", f"+H{h}", "-A", "+UA", "+FN16",
           "-D", "-V", "-GA", "+WT1", "File_Gamma=1.0", "Display_Gamma=1.0"]
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=120, cwd=workdir)
    if res.returncode != 0 or not png.exists():
        raise RuntimeError(f"povray failed ({res.returncode}): {res.stderr[-2000:]}")
    arr = _read_png16(png)
    rgba = arr.astype(float) / 65535.0
    return rgba[..., :3], rgba[..., 3] > 0.5


def _read_png16(path: Path) -> np.ndarray:
    """A 16-bit RGBA PNG as uint16 ``(H, W, 4)``, row 0 at the top (VTK's PNG reader)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader

    r = vtkPNGReader()
    r.SetFileName(str(path))
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    arr = vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, -1)
    if arr.dtype != np.uint16 or arr.shape[2] != 4:
        raise RuntimeError(f"{path}: expected 16-bit RGBA, got {arr.dtype} x {arr.shape[2]}")
    return arr[::-1]

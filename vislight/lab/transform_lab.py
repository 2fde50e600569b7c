"""The transform lab: sweep anisotropy and shear, measure each normal matrix's damage.

Two sweeps over one object (the first of a base scene, by default the ellipsoid scene's
sphere): a scale of ``s`` on z (``s`` = 1..10, the anisotropy ratio) and a shear
``x += k z`` (``k`` = 0..3, anisotropy ``((k + sqrt(k^2 + 4)) / 2)^2`` up to 10.9). At
every step:

- the angle error of each normal matrix mode per vertex, against the exact normals of the
  transformed surface (:mod:`vislight.normals.matrix_error`), numpy only;
- optionally the image error: the VTK render with that normal matrix against the exact
  reference (:func:`vislight.core.reference.render_reference`, lit with the true normals), on
  the pixels both cover away from the silhouette (:func:`vislight.core.metrics.compare`).

Each step gets its own camera, fitted to the transformed object's bounding sphere from a
fixed direction (the object stays the same size on screen), with the light fixed relative
to the camera, so the sweep changes the matrix and nothing else.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from vislight.core.errors import VislightError
from vislight.core.geometry import bounding_radius, build
from vislight.core.transforms import NORMAL_MATRIX_MODES, analyze, object_matrix
from vislight.normals.matrix_error import naive_error_bound_deg, normal_error
from vislight.scene import Scene, parse_scene

#: what each sweep varies: name -> (axis label, values, values with --quick)
SWEEPS = {
    "anisotropy": ("anisotropy ratio s (scale 1, 1, s)",
                   np.round(np.arange(1.0, 10.01, 0.5), 3), np.array([1.0, 2.0, 4.0, 7.0, 10.0])),
    "shear": ("shear k (x += k z)",
              np.round(np.arange(0.0, 3.001, 0.25), 3), np.array([0.0, 0.5, 1.0, 2.0, 3.0])),
}

#: camera direction (from the object) and light direction (relative to the camera frame)
VIEW_DIR = np.array([0.35, -1.0, 0.3])
LIGHT_DIR = np.array([0.9, -0.9, 1.1])


def sweep_transform(sweep: str, value: float) -> dict:
    """The ``[objects.transform]`` table of one step of a sweep."""
    if sweep == "anisotropy":
        return {"scale": [1.0, 1.0, float(value)]}
    if sweep == "shear":
        return {"shear": [0.0, float(value), 0.0]}
    raise ValueError(f"unknown sweep {sweep!r}; expected {tuple(SWEEPS)}")


def lab_scene(base: Scene, transform: dict, size: tuple[int, int] = (320, 320)) -> Scene:
    """One object of ``base`` with ``transform``, framed by a fitted camera and light."""
    data = base.model_dump()
    obj = data["objects"][0]
    obj["transform"] = transform
    obj["center"] = [0.0, 0.0, 0.0]
    obj["visible"] = True
    data["objects"] = [obj]
    data["window"]["size"] = list(size)
    probe = parse_scene(data, "<transform lab>")
    m = object_matrix(probe.objects[0])
    s_max = float(np.linalg.svd(m[:3, :3], compute_uv=False)[0])
    extent = bounding_radius(probe.objects[0]) * s_max
    view_angle = 30.0
    dist = 1.15 * extent / np.sin(np.radians(view_angle / 2.0))
    eye = dist * VIEW_DIR / np.linalg.norm(VIEW_DIR)
    light = dist * LIGHT_DIR / np.linalg.norm(LIGHT_DIR)
    data["camera"] = {"position": eye.tolist(), "focal_point": [0.0, 0.0, 0.0],
                      "view_up": [0.0, 0.0, 1.0], "view_angle": view_angle}
    data["lights"] = [{**data["lights"][0], "type": "point", "position": light.tolist()}]
    return parse_scene(data, "<transform lab>")


@dataclass
class Step:
    """One step of a sweep: the matrix report and each mode's errors."""

    value: float
    det: float
    condition: float
    bound_deg: float
    """``arctan((c - 1/c) / 2)``: the naive matrix's worst case for condition number c."""
    angle_mean: dict[str, float] = field(default_factory=dict)
    angle_max: dict[str, float] = field(default_factory=dict)
    intensity_max: dict[str, float] = field(default_factory=dict)
    image: dict[str, dict] = field(default_factory=dict)
    """mode -> {"mean", "p99", "max", "pixels"} in 1/255 (when images were measured)."""
    renders: dict[str, np.ndarray] = field(default_factory=dict, repr=False)
    """"reference" and each mode -> the uint8 image (only when asked to keep them)."""

    def to_dict(self) -> dict:
        """Plain numbers, for JSON."""
        return {"value": self.value, "det": self.det, "condition": self.condition,
                "bound_deg": self.bound_deg, "angle_mean": self.angle_mean,
                "angle_max": self.angle_max, "intensity_max": self.intensity_max,
                "image": self.image}


def angle_step(base: Scene, sweep: str, value: float, resolution: int | None = None) -> Step:
    """Angle errors of every mode at one step (numpy only)."""
    scene = lab_scene(base, sweep_transform(sweep, value), (16, 16))
    obj = scene.objects[0]
    res = int(resolution or (obj.resolution if obj.resolution != "auto" else 64))
    mesh = build(obj, res)
    if obj.normals == "computed":
        from vislight.normals.computed import vertex_normals

        mesh.normals = vertex_normals(mesh.points, mesh.faces)
    m = object_matrix(obj)
    rep = analyze(m)
    step = Step(float(value), rep.det, rep.condition, naive_error_bound_deg(m))
    for mode in NORMAL_MATRIX_MODES:
        e = normal_error(obj, mesh, mode, resolution=res)
        step.angle_mean[mode] = e.mean
        step.angle_max[mode] = e.max
        step.intensity_max[mode] = e.max_intensity
    return step


def image_step(step: Step, base: Scene, sweep: str, size: tuple[int, int], view=None,
               band: int = 2, keep: bool = False):
    """Add the image error of every mode to ``step``; returns the (reused) view.

    Renders through VTK, so it needs an OpenGL context.
    """
    from vislight.core.metrics import compare
    from vislight.core.reference import render_reference
    from vislight.rendering.readback import read_frame
    from vislight.rendering.scene_view import SceneView

    scene = lab_scene(base, sweep_transform(sweep, step.value), size)
    exact = scene if scene.shading.normal_matrix == "inverse-transpose" else parse_scene(
        {**scene.model_dump(), "shading": {**scene.shading.model_dump(),
                                           "normal_matrix": "inverse-transpose"}})
    reference = render_reference(exact)
    if view is None:
        view = SceneView(scene)
    else:
        view.set_scene(scene, "")
    for mode in NORMAL_MATRIX_MODES:
        for oa in view.objects:
            view.set_normal_mode(oa.index, mode)
        view.render()
        img, mask = read_frame(view.plotter.ren_win)
        c = compare(img, mask, reference, band).error
        if c.pixels == 0:
            raise VislightError(
                f"{sweep} = {step.value:g}, {mode}: the render and the reference share no "
                "pixels to compare (did the shader compile?)")
        step.image[mode] = {"mean": c.mean, "p99": c.p99, "max": c.max, "pixels": c.pixels}
        if keep:
            step.renders[mode] = img
    if keep:
        step.renders["reference"] = reference.as_uint8()
    return view


def run_sweep(base: Scene, sweep: str, quick: bool = False, images: bool = True,
              size: tuple[int, int] = (320, 320), keep_last: bool = False) -> list[Step]:
    """Every step of one sweep (angle errors, and image errors when ``images``).

    ``keep_last`` keeps the images of the last step (for a gallery).
    """
    values = SWEEPS[sweep][2] if quick else SWEEPS[sweep][1]
    steps = [angle_step(base, sweep, float(v)) for v in values]
    if images:
        view = None
        try:
            for k, st in enumerate(steps):
                keep = keep_last and k == len(steps) - 1
                view = image_step(st, base, sweep, size, view, keep=keep)
        finally:
            if view is not None:
                view.close()
    return steps

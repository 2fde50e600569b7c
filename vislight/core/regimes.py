"""Warnings for scenes that sit in a known failure regime of a shading method.

The checks are numpy-only estimates from the scene's parameters; see docs/bench.md on speed
against accuracy for the measured regimes behind them.
"""

from __future__ import annotations

import math

import numpy as np

from vislight.core.errors import VislightError
from vislight.core.geometry import bounding_radius
from vislight.core.transforms import analyze, object_matrix


def highlight_width_deg(shininess: float, model: str = "phong", level: float = 0.5) -> float:
    """Angular width (full, in degrees of normal rotation) where the highlight exceeds ``level``.

    For Phong, ``cos(a)^n >= level`` for the reflected-ray angle ``a``; rotating the normal
    by ``t`` rotates ``r`` by ``2t``, so the width in normal angle is half the lobe width.
    Blinn-Phong's half vector turns by ``t`` for a normal turn ``t``.
    """
    a = math.degrees(math.acos(level ** (1.0 / max(shininess, 1e-9))))
    return 2.0 * a / (2.0 if model == "phong" else 1.0)


def segment_angle_deg(resolution: int) -> float:
    """Angle between neighbouring vertex normals around a shape of ``resolution`` segments."""
    return 360.0 / max(3, int(resolution))


#: a spot light's cone narrower than this many triangles draws badly under Gouraud shading
SPOT_TRIANGLES = 4.0


def spot_width_deg(cutoff: float, exponent: float, level: float = 0.5) -> float:
    """Full angular width (degrees) of a spot light's lit cone.

    The cone is cut off at ``cutoff``; inside it the spot factor ``cos(a)^exponent`` falls
    below ``level`` at ``a = acos(level^(1/exponent))``, so the narrower of the two wins.

    >>> spot_width_deg(30.0, 0.0), round(spot_width_deg(90.0, 1.0), 6)
    (60.0, 120.0)
    """
    a = float(cutoff)
    if exponent > 0:
        a = min(a, math.degrees(math.acos(level ** (1.0 / exponent))))
    return 2.0 * a


def triangle_size(obj) -> float | None:
    """The object-space edge length of one of its triangles (None for meshes and "auto")."""
    if obj.shape == "mesh" or obj.resolution == "auto":
        return None
    res = max(3, int(obj.resolution))
    if obj.shape == "plane":
        return max(obj.size) / res
    if obj.shape == "torus":
        return 2.0 * math.pi * (obj.radius + obj.tube_radius) / res
    return 2.0 * math.pi * obj.radius / res


def _spot_warnings(scene, i: int, obj, sh) -> list[str]:
    """Vertex interpolation of a spot light whose cone spans few triangles.

    Gouraud shading lights the vertices only: a cone less than :data:`SPOT_TRIANGLES`
    triangles across is drawn as the blocky shape of the few vertices it catches, and one
    narrower than a triangle can fall between the vertices and vanish.
    """
    out: list[str] = []
    if sh.interpolation != "vertex" or sh.model == "lecture":
        return out
    edge = triangle_size(obj)
    if edge is None:
        return out
    try:
        m = object_matrix(obj)
    except VislightError:
        return out
    scale = float(np.linalg.svd(m[:3, :3], compute_uv=False)[0])
    centre = m[:3, 3]
    for j, li in enumerate(scene.lights):
        if not li.enabled or li.type != "spot" or li.spot_cutoff == 180.0:
            continue
        to_obj = centre - np.asarray(li.position, float)
        dist = float(np.linalg.norm(to_obj))
        width = spot_width_deg(li.spot_cutoff, li.spot_exponent)
        if width >= 180.0 or dist <= 0.0:
            continue
        axis = np.asarray(li.direction, float) / np.linalg.norm(li.direction)
        off_axis = math.degrees(math.acos(max(-1.0, min(1.0, float(to_obj @ axis) / dist))))
        reach = math.degrees(math.atan2(bounding_radius(obj) * scale, dist))
        if off_axis > width / 2.0 + reach:
            continue  # the cone misses the object
        footprint = 2.0 * dist * math.tan(math.radians(width / 2.0))
        across = footprint / (edge * scale)
        if across < SPOT_TRIANGLES:
            what = ("narrower than a triangle: it can fall between the vertices and vanish"
                    if across < 1.0 else "expect a blocky spot, the shape of the vertices it "
                    "catches")
            out.append(
                f"object {i} ({obj.shape}): vertex interpolation of spot light {j}: its cone "
                f"({width:.1f} deg, {footprint:.3g} wide at the object) spans {across:.1f} "
                f"triangles ({edge * scale:.3g} each); {what}"
            )
    return out


def regime_warnings(scene) -> list[str]:
    """Return human-readable warnings for each object in a known failure regime."""
    out: list[str] = []
    for i, obj in enumerate(scene.objects):
        sh = scene.shading_for(i)
        out.extend(_model_warnings(i, obj, sh))
        out.extend(_spot_warnings(scene, i, obj, sh))
        if obj.shape in ("mesh", "plane") or obj.resolution == "auto":
            continue
        res = int(obj.resolution)
        specular = "specular" in sh.terms and sh.model in ("phong", "blinn-phong")
        seg = segment_angle_deg(res)
        width = highlight_width_deg(obj.material.shininess, sh.model)
        name = f"object {i} ({obj.shape})"
        if specular and sh.interpolation == "vertex" and width < seg:
            out.append(
                f"{name}: vertex interpolation at {res} segments with shininess "
                f"{obj.material.shininess:g}: the highlight ({width:.1f} deg) is narrower than a "
                f"triangle ({seg:.1f} deg); expect it missed or smeared"
            )
        if specular and sh.interpolation == "flat":
            out.append(
                f"{name}: flat shading never converges for a specular highlight; "
                "each face shows one normal"
            )
    return out


def _model_warnings(i: int, obj, sh) -> list[str]:
    """Warnings that do not depend on the tessellation: normal matrix and lecture model."""
    out = []
    name = f"object {i} ({obj.shape})"
    try:
        m = object_matrix(obj)
        rep = analyze(m)
    except VislightError:  # a bad matrix is reported by the renderer with its field
        return out
    a = m[:3, :3]
    sv = [float(x) for x in np.linalg.svd(a, compute_uv=False)]
    if sh.normal_matrix == "model" and not rep.orthogonal:
        out.append(
            f"{name}: normal_matrix = \"model\" with a non-uniform scale or shear "
            f"(singular values {sv[0]:.3g} .. {sv[-1]:.3g}): the normals lean; "
            "the inverse transpose is needed"
        )
    if sh.model == "lecture":
        if "diffuse" in sh.terms:
            where = (" and Gouraud interpolates the negative brightness into the lit side"
                     if sh.interpolation == "vertex" else "")
            out.append(
                f"{name}: the lecture model does not clamp its diffuse term: it goes "
                f"negative on the dark side{where}"
            )
        if rep.rank == 3 and abs(sv[0] - 1.0) > 1e-6 and rep.orthogonal:
            out.append(
                f"{name}: the lecture model does not re-normalise the normal: a uniform "
                f"scale of {sv[0]:.3g} scales its brightness by "
                f"{sv[0] if sh.normal_matrix == 'model' else 1.0 / sv[0]:.3g}"
            )
    return out

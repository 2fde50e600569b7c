"""Warnings for scenes that sit in a known failure regime of a shading method.

The checks are numpy-only estimates from the scene's parameters; see docs/bench.md on speed
against accuracy for the measured regimes behind them.
"""

from __future__ import annotations

import math

import numpy as np

from vislight.core.errors import VislightError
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


def regime_warnings(scene) -> list[str]:
    """Return human-readable warnings for each object in a known failure regime."""
    out: list[str] = []
    for i, obj in enumerate(scene.objects):
        sh = scene.shading_for(i)
        out.extend(_model_warnings(i, obj, sh))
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

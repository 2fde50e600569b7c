"""A lesson's live formula: the lecture's equation with the numbers of one point.

:func:`formula_values` turns the lighting at a point (a
:class:`~vislight.lessons.quantities.PointLight`, or anything with the same fields, like
the GUI probe's result) into formatted numbers; :func:`fill` puts them into the lesson's
``live`` template, where ``{name}`` stands for a value. Nothing is evaluated: a name is
looked up in the table or left as it is.
"""

from __future__ import annotations

import math
import re

import numpy as np

from vislight.core.transforms import unit
from vislight.lessons.quantities import chord_error_pct, highlight_half_width_deg, shininess_of

#: every name a live template may use
VALUE_NAMES = (
    "n", "l", "r", "v", "p", "n_dot_l", "brightness", "r_dot_v", "theta", "n_len", "shininess", "half_width",
    "cos_n", "Ia", "Id", "Is", "ka", "kd", "ks", "ambient", "diffuse", "specular", "color",
    "shown", "normal_matrix", "model", "interpolation", "resolution", "chord",
)
_PLACEHOLDER = re.compile(r"\{([A-Za-z_]+)\}")


def _vec(a) -> str:
    return "(" + ", ".join(f"{x:.3f}" for x in np.asarray(a, float)) + ")"


def formula_values(scene, point_light) -> dict[str, str]:
    """The numbers of a point, formatted for the live formula.

    Parameters
    ----------
    scene : Scene
        The scene (material, light, shading of the object).
    point_light : PointLight or ProbeResult
        ``index``, ``point``, ``normal``, ``l``, ``r``, ``v``, ``ambient``, ``diffuse``,
        ``specular`` of one point.
    """
    pl = point_light
    i = pl.index
    obj, li, sh = scene.objects[i], scene.light, scene.shading_for(i)
    n = np.asarray(pl.normal, float)
    ndl = float(np.dot(unit(n), pl.l))
    rdv = float(np.dot(pl.r, pl.v))
    shin = shininess_of(scene, i)
    color = np.asarray(pl.ambient) + np.asarray(pl.diffuse) + np.asarray(pl.specular)
    chord = chord_error_pct(scene, i) if obj.shape != "mesh" else None
    return {
        "n": _vec(n), "l": _vec(pl.l), "r": _vec(pl.r), "v": _vec(pl.v), "p": _vec(pl.point),
        "n_dot_l": f"{ndl:.3f}", "brightness": f"{float(np.dot(pl.l, n)):.3f}", "r_dot_v": f"{rdv:.3f}",
        "theta": f"{math.degrees(math.acos(max(-1.0, min(1.0, ndl)))):.1f}°",
        "n_len": f"{float(np.linalg.norm(n)):.3f}",
        "shininess": f"{shin:g}",
        "half_width": f"{highlight_half_width_deg(scene, i):.1f}°",
        "cos_n": f"{max(rdv, 0.0) ** shin:.3f}",
        "Ia": _vec(li.ambient), "Id": _vec(li.diffuse), "Is": _vec(li.specular),
        "ka": _vec(obj.material.ka), "kd": _vec(obj.material.kd), "ks": _vec(obj.material.ks),
        "ambient": _vec(pl.ambient), "diffuse": _vec(pl.diffuse), "specular": _vec(pl.specular),
        "color": _vec(color), "shown": _vec(np.clip(color, 0.0, 1.0)),
        "normal_matrix": sh.normal_matrix, "model": sh.model, "interpolation": sh.interpolation,
        # the mesh drawn: segments around, and how far its chords fall inside the shape
        "resolution": str(getattr(obj, "resolution", "?")),
        "chord": f"{chord:.2f}%" if chord is not None else "?",
    }


def fill(template: str, values: dict[str, str] | None) -> str:
    """Put the values into a template; without values every ``{name}`` becomes ``?``."""
    def one(match: re.Match) -> str:
        name = match.group(1)
        if values is None:
            return "?"
        return values.get(name, match.group(0))

    return _PLACEHOLDER.sub(one, template)

"""The scene format's words as the GUI shows them: each value in the GUI's language.

A combo box of scene-file values (:class:`~vislight_ui.widgets.QtValueCombo`) holds the
value itself as its item's data and shows its name from :data:`VALUE_NAMES` through
``tr()``. English shows the file's own word; Croatian shows a Croatian name with the file's
word after it, ``po vrhovima (vertex)``, so the lessons' "interpolation = vertex" and a
scene file read beside the window still match what the combo shows.
"""

from __future__ import annotations

from PySide6.QtCore import QT_TR_NOOP
from vislight_ui.translation import tr

#: every value a combo box of the panels offers, marked for lupdate
VALUE_NAMES = {v: v for v in (
    # [shading] model, interpolation, normal_matrix
    QT_TR_NOOP("lambert"), QT_TR_NOOP("phong"), QT_TR_NOOP("blinn-phong"), QT_TR_NOOP("lecture"),
    QT_TR_NOOP("flat"), QT_TR_NOOP("vertex"), QT_TR_NOOP("fragment"),
    QT_TR_NOOP("inverse-transpose"),
    # terms
    QT_TR_NOOP("ambient"), QT_TR_NOOP("diffuse"), QT_TR_NOOP("specular"),
    # [[objects]] shape, normals, apex
    QT_TR_NOOP("sphere"), QT_TR_NOOP("cylinder"), QT_TR_NOOP("cone"), QT_TR_NOOP("torus"),
    QT_TR_NOOP("plane"), QT_TR_NOOP("mesh"),
    QT_TR_NOOP("analytic"), QT_TR_NOOP("computed"), QT_TR_NOOP("file"),
    QT_TR_NOOP("shared"), QT_TR_NOOP("split"), QT_TR_NOOP("zero"),
    # [arrows] which, at
    QT_TR_NOOP("both"), QT_TR_NOOP("vertices"), QT_TR_NOOP("faces"),
    # materials.toml's presets
    QT_TR_NOOP("brass"), QT_TR_NOOP("bronze"), QT_TR_NOOP("chrome"), QT_TR_NOOP("copper"),
    QT_TR_NOOP("gold"), QT_TR_NOOP("silver"), QT_TR_NOOP("pewter"), QT_TR_NOOP("emerald"),
    QT_TR_NOOP("jade"), QT_TR_NOOP("obsidian"), QT_TR_NOOP("pearl"), QT_TR_NOOP("ruby"),
    QT_TR_NOOP("turquoise"), QT_TR_NOOP("black_plastic"), QT_TR_NOOP("cyan_plastic"),
    QT_TR_NOOP("green_plastic"), QT_TR_NOOP("red_plastic"), QT_TR_NOOP("white_plastic"),
    QT_TR_NOOP("yellow_plastic"), QT_TR_NOOP("black_rubber"), QT_TR_NOOP("cyan_rubber"),
    QT_TR_NOOP("green_rubber"), QT_TR_NOOP("red_rubber"), QT_TR_NOOP("white_rubber"),
    QT_TR_NOOP("yellow_rubber"),
)}


# "model" is also the Shading panel's label for the illumination model: the value (the
# model matrix M, for normals) is translated from a source text of its own
VALUE_NAMES["model"] = QT_TR_NOOP("model (the model matrix M)")
# the light types too: the light list's own words ("directional from ...") are not these
VALUE_NAMES.update(point=QT_TR_NOOP("point (light type)"),
                   directional=QT_TR_NOOP("directional (light type)"),
                   spot=QT_TR_NOOP("spot (light type)"))


def value_name(value: str) -> str:
    """How the GUI names a scene-file value: the file's word in English, a translation else.

    A value without a name (a preset added to materials.toml) is shown as it is.
    """
    from vislight_ui.translation import language

    if language() == "en" or value not in VALUE_NAMES:
        return value
    return tr(VALUE_NAMES[value])

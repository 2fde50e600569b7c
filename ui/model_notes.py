"""What each control sets in the lecture's equation, and which controls a model ignores.

The lecture writes the Phong model as ``I = Ia ka + Id kd (n.l) + Is ks (r.v)^n``. Every
control's tooltip names the symbol it sets (:data:`TOOLTIPS`); a control the current
lighting model does not use is disabled with the reason as its tooltip (:func:`ignored`).
All user-visible strings are here, in one place, for translation.
"""

from __future__ import annotations

from PySide6.QtCore import QT_TR_NOOP
from vislight_ui.translation import tr

EQUATION = "I = Ia ka + Id kd (n.l) + Is ks (r.v)^n"

class _Translated(dict):
    """A table whose texts come out translated (``tr``)."""

    def __getitem__(self, key):
        return tr(super().__getitem__(key))


#: control -> tooltip naming its symbol in the lecture's equation
TOOLTIPS = _Translated({
    "ka": QT_TR_NOOP("ka: the material's ambient coefficient (per RGB channel), in Ia ka"),
    "kd": QT_TR_NOOP("kd: the material's diffuse coefficient (per RGB channel), in Id kd (n.l)"),
    "ks": QT_TR_NOOP("ks: the material's specular coefficient (per RGB channel), in Is ks (r.v)^n"),
    "shininess": QT_TR_NOOP("n: the shininess exponent in (r.v)^n (Blinn-Phong: (n.h)^n); "
                 "larger n, a smaller, sharper highlight"),
    "preset": QT_TR_NOOP("a named material (ka, kd, ks and n together) from data/materials.toml"),
    "light.type": QT_TR_NOOP("point: l points from the surface to the light's position; "
                  "directional: l is the same everywhere"),
    "light.position": QT_TR_NOOP("the point light's position (l = unit(light - p))"),
    "light.direction": QT_TR_NOOP("the way the directional light travels, or a spot's axis "
                       "(need not be unit length); l = -direction points towards the light"),
    "light.ambient": QT_TR_NOOP("Ia: the ambient light intensity (per RGB channel), in Ia ka"),
    "light.diffuse": QT_TR_NOOP("Id: the light's diffuse intensity, in Id kd (n.l)"),
    "light.specular": QT_TR_NOOP("Is: the light's specular intensity, in Is ks (r.v)^n"),
    "light.attenuation": QT_TR_NOOP("kc, kl, kq: Id and Is are divided by kc + kl d + kq d^2 "
                         "(d: the distance to the light)"),
    "light.cutoff": QT_TR_NOOP("a spot light lights only within this angle of its direction"),
    "light.exponent": QT_TR_NOOP("a spot light's fall-off towards its cutoff: (spot direction . -l)^e"),
    "light.global_ambient": QT_TR_NOOP("an ambient intensity added for every object (times ka)"),
    "light.local_viewer": QT_TR_NOOP("on: v points to the camera from each point; off: v is the same "
                          "everywhere (the viewer at infinity)"),
    "light.two_sided": QT_TR_NOOP("light the back faces too, with the normal flipped"),
    "model": QT_TR_NOOP("phong: (r.v)^n; blinn-phong: (n.h)^n; lambert: no specular term; "
             "lecture: the lecture's formula as written (n = 8, no ambient term)"),
    "interpolation": QT_TR_NOOP("flat: one normal per face; vertex: lit at the vertices (Gouraud), "
                     "colours interpolated; fragment: normals interpolated, lit per pixel "
                     "(Phong shading)"),
    "terms": QT_TR_NOOP("which terms of I = Ia ka + Id kd (n.l) + Is ks (r.v)^n are added"),
    "term.ambient": QT_TR_NOOP("the ambient term Ia ka"),
    "term.diffuse": QT_TR_NOOP("the diffuse term Id kd (n.l)"),
    "term.specular": QT_TR_NOOP("the specular term Is ks (r.v)^n"),
    "normal_matrix": QT_TR_NOOP("how normals n are transformed: the inverse transpose of M (correct), "
                     "or M itself (the naive choice, wrong under non-uniform scale and shear)"),
    "scope": QT_TR_NOOP("all objects: the scene's [shading]; this object: the selected object's "
             "override (objects that override a field keep their own value)"),
    "scale": QT_TR_NOOP("the scale part of the model matrix M"),
    "shear": QT_TR_NOOP("the shear part of the model matrix M (xy, xz, yz)"),
    "rotate": QT_TR_NOOP("rotation about this axis, in degrees (part of M)"),
    "translate": QT_TR_NOOP("translation (part of M; does not change normals)"),
    "center": QT_TR_NOOP("where the transformed object is placed"),
    "radius": QT_TR_NOOP("the shape's radius"),
    "resolution": QT_TR_NOOP("segments around the shape: fewer, a coarser mesh (Gouraud and flat show it)"),
    "auto": QT_TR_NOOP("choose the fewest segments that keep the shading error under the tolerance"),
    "normals": QT_TR_NOOP("analytic: exact normals of the shape; computed: averaged from the faces; "
               "file: the mesh file's own"),
    "label": QT_TR_NOOP("a name for the object, shown in the list and in the view"),
})

#: model -> control -> why the model ignores it
IGNORED = {
    "lecture": {
        "ka": QT_TR_NOOP("the lecture model has no ambient term"),
        "ks": QT_TR_NOOP("the lecture model uses kd for the highlight, not ks"),
        "shininess": QT_TR_NOOP("the lecture model fixes the exponent at n = 8"),
        "light.ambient": QT_TR_NOOP("the lecture model has no ambient term"),
        "light.diffuse": QT_TR_NOOP("the lecture model uses 0.5 kd, not the light's colour"),
        "light.specular": QT_TR_NOOP("the lecture model uses 0.5 kd, not the light's colour"),
        "term.ambient": QT_TR_NOOP("the lecture model has no ambient term"),
    },
    "lambert": {
        "ks": QT_TR_NOOP("the Lambert model has no specular term"),
        "shininess": QT_TR_NOOP("the Lambert model has no specular term"),
        "light.specular": QT_TR_NOOP("the Lambert model has no specular term"),
        "term.specular": QT_TR_NOOP("the Lambert model has no specular term"),
    },
}

#: what the view says when nothing can be lit
ALL_TERMS_OFF = QT_TR_NOOP("All terms are off: I = 0 everywhere (turn a term on in Shading)")


def ignored(model: str, control: str) -> str | None:
    """Why ``model`` ignores ``control``, or None when it uses it."""
    why = IGNORED.get(model, {}).get(control)
    return tr(why) if why else None


def object_name(scene, i: int) -> str:
    """``"1: Gouraud"`` (its label) or ``"1: sphere"`` (its shape)."""
    o = scene.objects[i]
    from vislight_ui.value_names import value_name

    return f"{i}: {o.label}" if o.label else f"{i}: {value_name(o.shape)}"

"""What each control sets in the lecture's equation, and which controls a model ignores.

The lecture writes the Phong model as ``I = Ia ka + Id kd (n.l) + Is ks (r.v)^n``. Every
control's tooltip names the symbol it sets (:data:`TOOLTIPS`); a control the current
lighting model does not use is disabled with the reason as its tooltip (:func:`ignored`).
All user-visible strings are here, in one place, for translation.
"""

from __future__ import annotations

EQUATION = "I = Ia ka + Id kd (n.l) + Is ks (r.v)^n"

#: control -> tooltip naming its symbol in the lecture's equation
TOOLTIPS = {
    "ka": "ka: the material's ambient coefficient (per RGB channel), in Ia ka",
    "kd": "kd: the material's diffuse coefficient (per RGB channel), in Id kd (n.l)",
    "ks": "ks: the material's specular coefficient (per RGB channel), in Is ks (r.v)^n",
    "shininess": "n: the shininess exponent in (r.v)^n (Blinn-Phong: (n.h)^n); "
                 "larger n, a smaller, sharper highlight",
    "preset": "a named material (ka, kd, ks and n together) from data/materials.toml",
    "light.type": "point: l points from the surface to the light's position; "
                  "directional: l is the same everywhere",
    "light.position": "the point light's position (l = unit(light - p))",
    "light.direction": "the direction the directional light shines from (l)",
    "light.ambient": "Ia: the ambient light intensity (per RGB channel), in Ia ka",
    "light.diffuse": "Id: the light's diffuse intensity, in Id kd (n.l)",
    "light.specular": "Is: the light's specular intensity, in Is ks (r.v)^n",
    "light.attenuation": "kc, kl, kq: Id and Is are divided by kc + kl d + kq d^2 "
                         "(d: the distance to the light)",
    "light.cutoff": "a spot light lights only within this angle of its direction",
    "light.exponent": "a spot light's fall-off towards its cutoff: (spot direction . -l)^e",
    "light.global_ambient": "an ambient intensity added for every object (times ka)",
    "light.local_viewer": "on: v points to the camera from each point; off: v is the same "
                          "everywhere (the viewer at infinity)",
    "light.two_sided": "light the back faces too, with the normal flipped",
    "model": "phong: (r.v)^n; blinn-phong: (n.h)^n; lambert: no specular term; "
             "lecture: the lecture's formula as written (n = 8, no ambient term)",
    "interpolation": "flat: one normal per face; vertex: lit at the vertices (Gouraud), "
                     "colours interpolated; fragment: normals interpolated, lit per pixel "
                     "(Phong shading)",
    "terms": "which terms of I = Ia ka + Id kd (n.l) + Is ks (r.v)^n are added",
    "term.ambient": "the ambient term Ia ka",
    "term.diffuse": "the diffuse term Id kd (n.l)",
    "term.specular": "the specular term Is ks (r.v)^n",
    "normal_matrix": "how normals n are transformed: the inverse transpose of M (correct), "
                     "or M itself (the naive choice, wrong under non-uniform scale and shear)",
    "scope": "all objects: the scene's [shading]; this object: the selected object's "
             "override (objects that override a field keep their own value)",
    "scale": "the scale part of the model matrix M",
    "shear": "the shear part of the model matrix M (xy, xz, yz)",
    "rotate": "rotation about this axis, in degrees (part of M)",
    "translate": "translation (part of M; does not change normals)",
    "center": "where the transformed object is placed",
    "radius": "the shape's radius",
    "resolution": "segments around the shape: fewer, a coarser mesh (Gouraud and flat show it)",
    "auto": "choose the fewest segments that keep the shading error under the tolerance",
    "normals": "analytic: exact normals of the shape; computed: averaged from the faces; "
               "file: the mesh file's own",
    "label": "a name for the object, shown in the list and in the view",
}

#: model -> control -> why the model ignores it
IGNORED = {
    "lecture": {
        "ka": "the lecture model has no ambient term",
        "ks": "the lecture model uses kd for the highlight, not ks",
        "shininess": "the lecture model fixes the exponent at n = 8",
        "light.ambient": "the lecture model has no ambient term",
        "light.diffuse": "the lecture model uses 0.5 kd, not the light's colour",
        "light.specular": "the lecture model uses 0.5 kd, not the light's colour",
        "term.ambient": "the lecture model has no ambient term",
    },
    "lambert": {
        "ks": "the Lambert model has no specular term",
        "shininess": "the Lambert model has no specular term",
        "light.specular": "the Lambert model has no specular term",
        "term.specular": "the Lambert model has no specular term",
    },
}

#: what the view says when nothing can be lit
ALL_TERMS_OFF = "All terms are off: I = 0 everywhere (turn a term on in Shading)"


def ignored(model: str, control: str) -> str | None:
    """Why ``model`` ignores ``control``, or None when it uses it."""
    return IGNORED.get(model, {}).get(control)


def object_name(scene, i: int) -> str:
    """``"1: Gouraud"`` (its label) or ``"1: sphere"`` (its shape)."""
    o = scene.objects[i]
    return f"{i}: {o.label}" if o.label else f"{i}: {o.shape}"

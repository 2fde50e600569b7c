"""The change-kind table tells each listener the truth: an edit drawn incrementally is the
picture of the new scene drawn from scratch.

``vislight.scene.changes`` classifies every key once; ``SceneView.apply`` then does only what
the kind needs (new triangles for geometry, a new matrix for a transform, uniforms for the
rest). A field filed under the wrong kind (``feature_angle`` as a material, ``center`` as a
label) would leave the view showing the old scene. So each field of a scene is edited on a
live view and the frame compared with a fresh view of the edited scene: they must be equal
pixel for pixel. The table must also know every field the schema has (no ``OTHER``).
"""

from __future__ import annotations

import numpy as np
import pytest

from vislight.scene import parse_scene
from vislight.scene.changes import OBJECT_FIELDS, SECTIONS, Change, Kind
from vislight.scene.load import apply_override
from vislight.scene.schema import Scene, SceneObject

BASE = {
    "window": {"size": [120, 90]},
    "camera": {"position": [1.2, 0.9, 2.6]},
    "objects": [{"shape": "cone", "resolution": 12, "normals": "computed",
                 "feature_angle": 30.0, "transform": {"scale": [1.0, 1.0, 1.8]}},
                {"shape": "torus", "center": [0.9, 0.0, -0.5], "radius": 0.35,
                 "tube_radius": 0.15, "resolution": 10, "transform": {"rotate": [60.0, 0, 0]}},
                {"shape": "cone", "center": [-0.9, 0.3, -0.5], "radius": 0.35, "height": 0.7,
                 "resolution": 8, "transform": {"rotate": [-60.0, 0.0, 0.0]}}],
    "lights": [{"type": "point", "position": [2.0, 2.0, 3.0]}],
}

#: one edit per field (of an object where it is an object's), each visible in the picture
EDITS = [
    ("objects.0.shape", "cylinder"),
    ("objects.0.radius", 0.7),
    ("objects.0.height", 1.4),
    ("objects.0.resolution", 7),
    ("objects.0.normals", "analytic"),
    ("objects.2.apex", "zero"),
    ("objects.0.feature_angle", 10.0),
    ("objects.0.center", [0.2, -0.1, 0.0]),
    ("objects.0.transform.scale", [1.0, 1.6, 1.0]),
    ("objects.0.transform.shear", [0.3, 0.0, 0.0]),
    ("objects.0.transform.rotate", [20.0, 0.0, 0.0]),
    ("objects.0.visible", False),
    ("objects.0.material.kd", [0.2, 0.7, 0.3]),
    ("objects.0.material.shininess", 90.0),
    ("objects.0.shading.interpolation", "flat"),
    ("objects.0.shading.model", "lecture"),
    ("objects.1.shape", "sphere"),
    ("objects.1.tube_radius", 0.05),
    ("shading.model", "lambert"),
    ("shading.interpolation", "vertex"),
    ("shading.normal_matrix", "model"),
    ("shading.terms", ["ambient", "diffuse"]),
    ("lights.0.position", [-2.0, 1.0, 2.0]),
    ("lights.0.diffuse", [0.3, 0.3, 1.0]),
    ("lighting.global_ambient", [0.3, 0.0, 0.0]),
    ("lighting.local_viewer", False),
    ("lighting.two_sided", True),
    ("window.background", [0.2, 0.2, 0.3]),
    ("camera.position", [0.0, 1.5, 2.8]),
]


def test_every_field_of_the_schema_has_a_kind():
    objects = {f for f in SceneObject.model_fields}
    assert objects <= set(OBJECT_FIELDS), sorted(objects - set(OBJECT_FIELDS))
    sections = {f for f in Scene.model_fields if f != "objects"}
    assert sections <= set(SECTIONS), sorted(sections - set(SECTIONS))
    for key, _ in EDITS:
        assert Change(key).kind is not Kind.OTHER, key


@pytest.mark.render
def test_an_edit_drawn_on_a_live_view_is_the_edited_scene_drawn_afresh():
    from vislight.rendering.scene_view import SceneView

    base = parse_scene(BASE)
    live = SceneView(base)
    try:
        live.image()
        kinds = set()
        for key, value in EDITS:
            edited = apply_override(base, key, value, file="edit")
            live.set_scene(edited, key)  # the GUI's path: the kind decides the work
            got = live.image()
            fresh = SceneView(edited)
            try:
                want = fresh.image()
            finally:
                fresh.close()
            assert not np.array_equal(want, _image_of(base)), f"{key}: not visible"
            assert np.array_equal(got, want), f"{key} ({Change(key).kind}): the live view differs"
            kinds.add(Change(key).kind)
            live.set_scene(base, key)  # and back: the same path again
            assert np.array_equal(live.image(), _image_of(base)), f"{key}: not undone"
        assert {Kind.GEOMETRY, Kind.TRANSFORM, Kind.MATERIAL, Kind.OBJECT_SHADING,
                Kind.VISIBILITY, Kind.SHADING, Kind.LIGHTS, Kind.LIGHTING, Kind.WINDOW,
                Kind.CAMERA} <= kinds
    finally:
        live.close()


_BASE_IMAGE: dict = {}


def _image_of(scene) -> np.ndarray:
    from vislight.rendering.scene_view import SceneView

    if "img" not in _BASE_IMAGE:
        view = SceneView(scene)
        try:
            _BASE_IMAGE["img"] = view.image()
        finally:
            view.close()
    return _BASE_IMAGE["img"]

"""Where the GUI puts a new light and a new object (``vislight_ui.placement``; numpy only).

The frame test is checked against the pinhole camera's own projection of points sampled
on the object's bounding sphere (``vislight.core.camera``), not against the formula used.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from vislight.core.camera import PinholeCamera
from vislight.core.resources import SCENES_DIR
from vislight.scene import parse_scene
from vislight.scene.load import load_scene


def _on_screen(scene, centre, radius) -> bool:
    """Every sampled point of the sphere projects inside the scene's window, in front."""
    cam = PinholeCamera.from_scene(scene)
    k = np.arange(400) + 0.5
    z = 1.0 - 2.0 * k / 400
    phi = k * math.pi * (3.0 - math.sqrt(5.0))
    s = np.sqrt(1.0 - z * z)
    pts = np.asarray(centre) + radius * np.stack([s * np.cos(phi), s * np.sin(phi), z], 1)
    if np.any((pts - cam.position) @ cam.forward <= 0):
        return False
    col, row = cam.project(pts).T
    return bool(np.all((col > 0) & (col < cam.width) & (row > 0) & (row < cam.height)))


def test_fit_distance_against_hand_derived_values():
    from vislight_ui.placement import fit_distance

    cam = parse_scene({"camera": {"position": [0, 0, 4], "focal_point": [0, 0, 0],
                                  "view_angle": 60.0}}).camera
    # vertical half-angle 30 degrees: a unit sphere at the focal point needs z >= 1/sin 30 = 2
    assert fit_distance(cam, 1.0, [0, 0, 0], 1.0) == 0.0
    # 3 up: z >= 1/sin30 + 3/tan30 = 2 + 5.196 = 7.196, the eye is 4 away: 3.196 back
    assert fit_distance(cam, 1.0, [0, 3, 0], 1.0) == pytest.approx(2 + 3 * math.sqrt(3) - 4)
    # 3 right in a view twice as wide: tan(h) = 2 tan30 = 1.1547, sin(h) = 0.7559
    h = math.atan(2 * math.tan(math.radians(30)))
    assert fit_distance(cam, 2.0, [3, 0, 0], 1.0) == pytest.approx(
        max(0.0, 1 / math.sin(h) + 3 / math.tan(h) - 4))


@pytest.mark.parametrize("name, index", [("three_spheres.toml", 0), ("three_spheres.toml", 1),
                                         ("three_spheres.toml", 2), ("default.toml", 0),
                                         ("three_lights.toml", 1)])
def test_a_copy_is_placed_beside_the_object_and_on_screen(name, index):
    from vislight_ui.placement import MARGIN, bounding_sphere, place_in_view

    scene = load_scene(SCENES_DIR / name)
    centre, camera = place_in_view(scene, index)
    if camera is not None:
        data = scene.model_dump()
        data["camera"] |= camera
        moved = type(scene).model_validate(data)
        # the camera only stepped back: focal point, up and direction kept
        assert moved.camera.focal_point == scene.camera.focal_point
        way = np.subtract(moved.camera.focal_point, moved.camera.position)
        old = np.subtract(scene.camera.focal_point, scene.camera.position)
        assert np.cross(way, old) == pytest.approx(np.zeros(3), abs=1e-9)
        assert np.linalg.norm(way) > np.linalg.norm(old)
        scene = moved
    c0, r = bounding_sphere(scene.objects[index])
    assert _on_screen(scene, centre, r)
    for o in scene.objects:  # clear of every object
        c, ro = bounding_sphere(o)
        assert np.linalg.norm(np.subtract(centre, c)) >= r + ro
    assert np.linalg.norm(np.subtract(centre, c0)) <= 3 * (2 + 2 * MARGIN) * r + 1e-6


def test_the_camera_stays_when_there_is_room_and_the_old_place_was_off_screen():
    from vislight_ui.placement import place_in_view

    # a small sphere in a wide view: room beside it, nothing to move
    scene = parse_scene({"window": {"size": [800, 400]},
                         "camera": {"position": [0, 0, 6], "focal_point": [0, 0, 0]},
                         "objects": [{"radius": 0.3}]})
    centre, camera = place_in_view(scene, 0)
    assert camera is None and _on_screen(scene, centre, 0.3)
    assert centre[0] > 0.3 and abs(centre[1]) < 1e-9  # to its right, first
    # three_spheres: x = 2.93, where the Add button put it before, is off screen
    three = load_scene(SCENES_DIR / "three_spheres.toml")
    assert not _on_screen(three, [2.93, 0.0, 0.0], 0.5)


def test_the_kit_places_a_fill_then_a_rim_then_the_rest_apart():
    from vislight_ui.placement import (
        EXTRA_FACTOR,
        FILL_FACTOR,
        RIM_FACTOR,
        camera_frame,
        kit_light,
    )

    scene = load_scene(SCENES_DIR / "default.toml")
    _eye, forward, right, _up = camera_frame(scene.camera)
    data = scene.model_dump()
    factors = []
    for _ in range(7):
        new = kit_light(type(scene).model_validate(data))
        data["lights"].append(new)
        factors.append(new["diffuse"][0] / data["lights"][0]["diffuse"][0])
    assert factors == pytest.approx([FILL_FACTOR, RIM_FACTOR] + [EXTRA_FACTOR] * 5)
    assert [FILL_FACTOR, RIM_FACTOR, EXTRA_FACTOR] == [0.4, 0.5, 0.25]
    lights = type(scene).model_validate(data).lights
    assert all(li.ambient == [0.0, 0.0, 0.0] for li in lights[1:])  # only the key's Ia
    pos = np.array([li.position for li in lights])
    assert pos[0] @ right > 0 > pos[1] @ right  # the fill on the key's other side
    assert pos[1] @ -forward > 0  # ... in front of the sphere
    assert pos[2] @ -forward < 0  # the rim behind it
    unit = pos / np.linalg.norm(pos, axis=1)[:, None]
    cos = unit @ unit.T
    np.fill_diagonal(cos, -1.0)
    assert np.degrees(np.arccos(cos.max())) > 30  # every pair well apart
    # every one as far from the sphere as the key is
    assert np.linalg.norm(pos, axis=1) == pytest.approx(np.linalg.norm(pos[0]), rel=1e-3)


def test_the_kit_follows_a_directional_key_and_an_empty_scene():
    from vislight_ui.placement import kit_light

    from vislight.scene.schema import Light

    lone = parse_scene({"lights": [{"type": "directional", "direction": [1.0, 0.0, -1.0],
                                    "diffuse": [0.5, 1.0, 0.5]}]})
    fill = kit_light(lone)
    # the key comes from -x (it travels along +x): the fill is on the +x side
    assert fill["position"][0] > 0 and fill["diffuse"] == pytest.approx([0.2, 0.4, 0.2])
    empty = parse_scene({"lights": []})
    assert kit_light(empty) == Light().model_dump()

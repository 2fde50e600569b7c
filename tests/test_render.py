"""Our GLSL lighting rendered offscreen through VTK (EGL): baselines and behaviour."""

from __future__ import annotations

import numpy as np
import pytest

from vislight.core.camera import PinholeCamera
from vislight.core.geometry import sphere
from vislight.core.lighting import LightingParams, shade
from vislight.core.resources import SCENES_DIR
from vislight.core.transforms import normal_matrix, object_matrix, transform_points
from vislight.rendering.readback import read_coverage
from vislight.scene import apply_override, load_scene, parse_scene

pytestmark = pytest.mark.render

SMALL = {"window": {"size": [240, 180]}}


def small(scene, w=240, h=180):
    return apply_override(scene, "window.size", [w, h])


@pytest.mark.parametrize("name", sorted(p.stem for p in SCENES_DIR.glob("*.toml")))
def test_shipped_scene_baselines(name, render, image_baseline):
    scene = load_scene(SCENES_DIR / f"{name}.toml")
    w, h = scene.window.size
    k = 300 / max(w, h)
    img, view = render(small(scene, int(w * k), int(h * k)), base_dir=SCENES_DIR)
    assert img.max() > 60, "the scene rendered black"
    image_baseline(f"scene_{name}", img, read_coverage(view.plotter.ren_win))


def test_switching_lighting_choices_never_rebuilds_the_shader(render):
    scene = parse_scene({**SMALL, "objects": [{"resolution": 24}]})
    img0, view = render(scene, interactive=True)  # as the GUI draws
    # built in the first frame: the program written for the scene's model and light, and
    # all four for any lights (Phong shading; Gouraud and flat; each also with spot lights)
    assert view.builds.builds == 5 and view.builds.programs == 5
    edits = [
        ("shading.model", "blinn-phong"), ("shading.model", "lambert"), ("shading.model", "phong"),
        ("shading.interpolation", "vertex"), ("shading.interpolation", "flat"),
        ("shading.interpolation", "fragment"), ("shading.terms", ["diffuse", "specular"]),
        ("objects.0.material.kd", [0.1, 0.9, 0.1]), ("objects.0.material.shininess", 80.0),
        ("light.position", [-2.0, 1.0, 1.0]), ("light.type", "directional"),
        ("light.diffuse", [0.5, 0.5, 1.0]), ("objects.0.transform.scale", [1.0, 2.0, 1.0]),
        ("shading.normal_matrix", "model"), ("shading.model", "lecture"),
    ]
    images = [img0]
    for key, value in edits:
        scene = apply_override(scene, key, value)
        view.set_scene(scene, key)
        images.append(view.image())
    assert view.builds.builds == 5 and view.builds.programs == 5, "a switch built a program"
    for key, value in edits:  # a second round: every program is in VTK's cache now
        scene = apply_override(scene, key, "phong" if value == "lecture" else value)
        view.set_scene(scene, key)
        view.image()
    assert view.builds.builds == 5 and view.builds.programs == 5, "a switch rebuilt a program"
    # and each edit changed the picture
    for (key, _), a, b in zip(edits, images, images[1:]):
        assert np.abs(a.astype(int) - b.astype(int)).max() > 3, key


def test_vertex_interpolation_is_true_gouraud(render):
    """A coarse sphere with a sharp highlight: Gouraud (lit at vertices) loses the peak."""
    # camera on +x, light at 30 deg azimuth and elevation: the mirror point is at about
    # (15, 15) deg, the middle of a 30-degree cell of a 12-segment sphere, far from vertices
    base = {**SMALL, "light": {"position": [2.25, 1.3, 1.5]},
            "camera": {"position": [2.5, 0, 0], "view_up": [0, 0, 1]},
            "objects": [{"resolution": 12, "material": {"shininess": 200.0, "ks": [1, 1, 1]}}]}
    frag, _ = render(parse_scene({**base, "shading": {"interpolation": "fragment"}}))
    vert, _ = render(parse_scene({**base, "shading": {"interpolation": "vertex"}}))
    # the green channel: the material's red saturates from the diffuse term alone
    assert int(frag[..., 1].max()) >= 250  # the highlight is there per fragment
    # ... and interpolated from the vertices it is smeared away
    assert int(vert[..., 1].max()) < int(frag[..., 1].max()) - 60


def test_flat_interpolation_gives_one_colour_per_face(render):
    base = {**SMALL, "light": {"type": "directional", "direction": [0, 0, -1]},
            "camera": {"position": [0, 0, 2.5]},
            "shading": {"interpolation": "flat", "terms": ["diffuse"]},
            "objects": [{"resolution": 8}]}
    img, _ = render(parse_scene(base))
    colours = {tuple(c) for c in img.reshape(-1, 3) if c.any()}
    assert len(colours) < 60  # a smooth render of the same sphere has thousands
    smooth, _ = render(parse_scene({**base, "shading": {"interpolation": "fragment",
                                                       "terms": ["diffuse"]}}))
    assert len({tuple(c) for c in smooth.reshape(-1, 3) if c.any()}) > 5 * len(colours)


def test_lecture_model_matches_numpy_at_the_vertices(render):
    """The lecture shader (per vertex) against the lecture's formulas evaluated in numpy.

    At the pixel nearest each visible vertex the interpolated colour is within a pixel's
    gradient of the vertex colour.
    """
    data = {"window": {"size": [400, 400]}, "camera": {"position": [0.0, 0.0, 2.2]},
            "light": {"position": [1.0, 1.5, 2.0]},
            "shading": {"model": "lecture", "interpolation": "vertex", "normal_matrix": "model"},
            "objects": [{"resolution": 48, "material": {"kd": [0.9, 0.7, 0.5]},
                         "transform": {"scale": [1.2, 0.9, 1.0]}}]}
    scene = parse_scene(data)
    img, view = render(scene)
    obj = scene.objects[0]
    mesh = sphere(obj.radius, 48)
    m = object_matrix(obj)
    pts = transform_points(m, mesh.points)
    nrm = mesh.normals @ normal_matrix(m, "model").T  # the lecture: mat3(M) * n, not normalised
    expected = np.clip(shade(nrm, pts, LightingParams.from_scene(scene, 0)).unclamped, 0, 1) * 255
    cam = PinholeCamera.from_scene(scene)
    px = cam.project(pts)
    true_n = mesh.normals @ normal_matrix(m).T
    facing = np.sum(true_n * (cam.position - pts), 1) / np.linalg.norm(cam.position - pts, axis=1)
    visible = facing / np.linalg.norm(true_n, axis=1) > 0.5  # well inside the silhouette
    col, row = np.floor(px[visible]).astype(int).T
    got = img[row, col].astype(float)
    err = np.abs(got - expected[visible])
    assert visible.sum() > 200
    assert np.median(err) <= 1.5 and np.percentile(err, 95) <= 4.0, (np.median(err), err.max())


def test_auto_resolution_is_marked_stale_and_rechosen(render):
    """An edit that changes what "auto" needs (another highlight) re-chooses on refresh."""
    data = {**SMALL, "shading": {"interpolation": "vertex"},
            "objects": [{"resolution": "auto", "material": {"shininess": 5.0}}]}
    scene = parse_scene(data)
    _, view = render(scene)
    before = view.objects[0].resolution
    scene = apply_override(scene, "objects.0.material.shininess", 300.0)
    view.set_scene(scene, "objects.0.material.shininess")
    assert view.auto_stale == {0} and view.objects[0].resolution == before  # not yet
    from vislight.lab.autores import auto_resolutions

    chosen = auto_resolutions(scene, sorted(view.auto_stale))
    assert view.set_resolution(0, chosen[0])
    assert view.objects[0].resolution == chosen[0] != before
    assert not view.auto_stale


def test_computed_normals_have_no_seam(render):
    """Computed normals (welded, angle-weighted) light a sphere like its analytic normals:
    the tessellation's seam (theta = 0 = 2 pi) and poles must not show."""
    base = {**SMALL, "camera": {"position": [2.5, 0.0, 0.3], "view_up": [0, 0, 1]},
            "light": {"position": [2.0, 0.5, 1.0]}, "objects": [{"resolution": 48}]}
    analytic, _ = render(parse_scene(base))
    data = {**base, "objects": [{"resolution": 48, "normals": "computed"}]}
    computed, _ = render(parse_scene(data))
    diff = np.abs(analytic.astype(int) - computed.astype(int))
    assert diff.mean() < 0.5 and np.percentile(diff, 99.9) < 12, (diff.mean(), diff.max())

"""The exact reference renderer: shapes, normals, terms, edge cases, and agreement with VTK."""

from __future__ import annotations

import numpy as np
import pytest

from vislight.core import metrics
from vislight.core.errors import VislightError
from vislight.core.reference import hit_torus, render_reference
from vislight.scene import apply_override, parse_scene

SPHERE = {
    "window": {"size": [300, 225]},
    "objects": [{"shape": "sphere", "radius": 0.5, "resolution": 300}],
}


def scene_of(obj: dict, size=(200, 150), **top) -> object:
    return parse_scene({"window": {"size": list(size)}, "objects": [obj], **top})


# -- geometry of the hits ------------------------------------------------------------------


def test_sphere_depth_at_the_centre_pixel_is_distance_minus_radius():
    s = scene_of({"shape": "sphere", "radius": 0.5}, size=(201, 151),
                 camera={"position": [0.0, 0.0, 3.0]})
    ref = render_reference(s)
    assert ref.depth[75, 100] == pytest.approx(2.5, abs=1e-12)
    assert np.allclose(ref.normals[75, 100], [0, 0, 1], atol=1e-12)


@pytest.mark.parametrize("shape", ["sphere", "cylinder", "cone", "torus", "plane"])
def test_hit_points_lie_on_the_exact_surface(shape):
    obj = {"shape": shape, "radius": 0.5, "height": 0.8, "tube_radius": 0.2,
           "size": [1.2, 0.9], "transform": {"rotate": [20.0, 35.0, 10.0]}}
    s = scene_of(obj, camera={"position": [0.6, 1.5, 2.0]})
    ref = render_reference(s)
    assert ref.mask.sum() > 1000
    from vislight.core.camera import PinholeCamera
    from vislight.core.transforms import object_matrix

    cam = PinholeCamera.from_scene(s)
    rays = cam.rays()[ref.mask]
    p = cam.position + ref.depth[ref.mask][:, None] * rays
    m = object_matrix(s.objects[0])
    q = (p - m[:3, 3]) @ np.linalg.inv(m[:3, :3]).T
    x, y, z = q.T
    rho = np.hypot(x, y)
    if shape == "sphere":
        res = np.abs(np.linalg.norm(q, axis=1) - 0.5)
    elif shape == "cylinder":
        res = np.minimum(np.abs(rho - 0.5), np.abs(np.abs(z) - 0.4))
        assert np.all(np.abs(z) <= 0.4 + 1e-9) and np.all(rho <= 0.5 + 1e-9)
    elif shape == "cone":
        res = np.minimum(np.abs(rho - 0.5 * (0.4 - z) / 0.8), np.abs(z + 0.4))
    elif shape == "torus":
        res = np.abs(np.hypot(rho - 0.5, z) - 0.2)
    else:
        res = np.abs(z)
        assert np.all(np.abs(x) <= 0.6 + 1e-9) and np.all(np.abs(y) <= 0.45 + 1e-9)
    assert res.max() < 1e-9


def test_torus_march_agrees_with_the_quartic_roots_everywhere():
    from vislight.core.camera import PinholeCamera

    s = scene_of({"shape": "torus", "radius": 0.5, "tube_radius": 0.2},
                 camera={"position": [0.3, 1.5, 2.0]})
    cam = PinholeCamera.from_scene(s)
    d = cam.rays().reshape(-1, 3)
    o = np.broadcast_to(cam.position, d.shape).copy()
    t_march, n_march = hit_torus(o, d, 0.5, 0.2)
    t_roots, n_roots = hit_torus(o, d, 0.5, 0.2, march_steps=0)  # all by eigenvalues
    assert np.array_equal(np.isfinite(t_march), np.isfinite(t_roots))
    hit = np.isfinite(t_march)
    assert hit.sum() > 5000
    assert np.abs(t_march[hit] - t_roots[hit]).max() < 1e-9
    assert np.abs(n_march - n_roots).max() < 1e-7


def test_nearest_object_wins():
    s = parse_scene({
        "window": {"size": [201, 151]},
        "camera": {"position": [0.0, 0.0, 3.0]},
        "objects": [{"shape": "sphere", "center": [0, 0, -1.0], "radius": 0.6},
                    {"shape": "sphere", "center": [0, 0, 0.5], "radius": 0.2}],
    })
    ref = render_reference(s)
    assert ref.object_id[75, 100] == 1
    assert ref.depth[75, 100] == pytest.approx(2.3, abs=1e-12)
    assert ref.object_id[75, 20] == -1 and ref.object_id[75, 60] == 0


# -- normals by the inverse transpose: the exact ellipsoid -----------------------------------


def test_scaled_sphere_normals_are_the_exact_ellipsoid_gradient():
    s = scene_of({"shape": "sphere", "radius": 0.4, "transform": {"scale": [1.0, 1.0, 3.0]}},
                 camera={"position": [3.4, 1.6, 1.2], "view_up": [0, 0, 1], "view_angle": 40.0})
    ref = render_reference(s)
    from vislight.core.camera import PinholeCamera

    cam = PinholeCamera.from_scene(s)
    p = cam.position + ref.depth[ref.mask][:, None] * cam.rays()[ref.mask]
    grad = p / np.array([0.4, 0.4, 1.2]) ** 2  # gradient of x^2/a^2 + y^2/b^2 + z^2/c^2
    n = ref.normals[ref.mask]
    cosang = np.sum(grad * n, 1) / np.linalg.norm(grad, axis=1) / np.linalg.norm(n, axis=1)
    assert cosang.min() > 1 - 1e-12


# -- terms ------------------------------------------------------------------------------------


@pytest.mark.parametrize("model", ["phong", "blinn-phong", "lambert", "lecture"])
def test_terms_and_total_at_the_centre_pixel_are_the_hand_values(model):
    """Camera and light on +z, the centre pixel of an odd window hits the sphere at
    (0, 0, 0.5) with n = l = v = z: every cosine is 1, so by hand
    ambient = Ia ka, diffuse = Id kd, specular = Is ks (phong, blinn-phong; 0 for lambert);
    the lecture: no ambient, diffuse = 0.5 kd, specular = 0.5 kd. ks = 2 pushes the sum
    over 1: the image holds min(1, sum) there."""
    ka, kd, ks = np.array([0.2, 0.1, 0.3]), np.array([0.5, 0.4, 0.3]), np.array([2.0, 2.0, 2.0])
    s = scene_of({"shape": "sphere", "radius": 0.5,
                  "material": {"shininess": 5.0, "ka": ka.tolist(), "kd": kd.tolist(),
                               "ks": ks.tolist()}},
                 size=(51, 41), shading={"model": model},
                 camera={"position": [0.0, 0.0, 3.0]}, light={"position": [0.0, 0.0, 2.0]})
    ref = render_reference(s)
    px = (20, 25)
    want = {"phong": (ka, kd, ks), "blinn-phong": (ka, kd, ks), "lambert": (ka, kd, 0 * ks),
            "lecture": (0 * ka, 0.5 * kd, 0.5 * kd)}[model]
    for got, w in zip((ref.ambient[px], ref.diffuse[px], ref.specular[px]), want):
        assert np.allclose(got, w, atol=1e-12), (model, got, w)
    total = sum(want)
    assert np.allclose(ref.unclamped[px], total, atol=1e-12)
    assert np.allclose(ref.image[px], np.minimum(total, 1.0), atol=1e-12)


def test_switching_terms_off_zeroes_them():
    s = scene_of({"shape": "sphere"}, shading={"terms": ["diffuse"]})
    ref = render_reference(s)
    assert np.all(ref.ambient == 0) and np.all(ref.specular == 0)
    assert ref.diffuse.max() > 0.5


def test_lecture_uses_the_unnormalised_normal_like_the_shader():
    # the naive normal matrix of a uniform scale 2 doubles |n|: the lecture's brightness
    # doubles with it (not re-normalised), the corrected model does not change
    base = {"objects": [{"shape": "sphere", "radius": 0.25,
                         "transform": {"scale": [2.0, 2.0, 2.0]}}],
            "window": {"size": [160, 120]}}
    one = {"objects": [{"shape": "sphere", "radius": 0.5}], "window": {"size": [160, 120]}}
    for model, factor in (("lecture", 2.0), ("phong", 1.0)):
        sh = {"model": model, "normal_matrix": "model"}
        a = render_reference(parse_scene({**base, "shading": sh}))
        b = render_reference(parse_scene({**one, "shading": sh}))
        assert np.array_equal(a.mask, b.mask)
        m = a.mask
        assert np.allclose(a.diffuse[m], factor * b.diffuse[m], atol=1e-9)


# -- never NaN ----------------------------------------------------------------------------


def _finite(ref):
    for a in (ref.unclamped, ref.image, ref.ambient, ref.diffuse, ref.specular, ref.normals):
        assert np.all(np.isfinite(a))


@pytest.mark.parametrize("case", [
    {"objects": [{"shape": "sphere", "radius": 0.0}]},
    {"objects": [{"shape": "cylinder", "height": 0.0}]},
    {"objects": [{"shape": "cone", "height": 0.0}]},
    {"objects": [{"shape": "cone", "radius": 0.0}]},
    {"objects": [{"shape": "torus", "tube_radius": 0.0}]},
    {"objects": [{"shape": "plane", "size": [0.0, 1.0]}]},
    # the camera inside a sphere, inside a torus's tube, in the plane of a plane
    {"objects": [{"shape": "sphere", "radius": 5.0}]},
    {"camera": {"position": [0.5, 0.0, 0.0], "focal_point": [0.5, 1.0, 0.0],
                "view_up": [0, 0, 1]},
     "objects": [{"shape": "torus", "radius": 0.5, "tube_radius": 0.2}]},
    {"camera": {"position": [0.0, -3.0, 0.0], "view_up": [0, 0, 1]},
     "objects": [{"shape": "plane"}]},
    # the light on the surface, at the apex of a cone, a directional light
    {"light": {"position": [0.0, 0.0, 0.5]}, "camera": {"position": [0.0, 0.0, 2.5]},
     "objects": [{"shape": "sphere"}]},
    {"light": {"position": [0.0, 0.0, 0.5]}, "camera": {"position": [0.0, 0.3, 2.5]},
     "objects": [{"shape": "cone"}]},
    {"light": {"type": "directional"}, "objects": [{"shape": "cylinder"}],
     "shading": {"model": "lecture"}},
    # the camera looking straight down the cylinder's axis and at the cone's apex
    {"camera": {"position": [0.0, 0.0, 3.0], "view_up": [0, 1, 0]},
     "objects": [{"shape": "cylinder"}, {"shape": "cone", "center": [0, 0, 1.0]}]},
])
def test_edge_cases_are_finite(case):
    s = parse_scene({"window": {"size": [120, 90]}, **case})
    ref = render_reference(s)
    _finite(ref)


def test_zero_size_shapes_cover_nothing_and_camera_inside_sees_the_inside():
    assert not render_reference(scene_of({"shape": "sphere", "radius": 0.0})).mask.any()
    big = {"shape": "sphere", "radius": 5.0}
    inside = render_reference(scene_of(big, lighting={"two_sided": True}))
    assert inside.mask.all()
    # two-sided: the inner face is lit with the flipped normal, pointing at the eye
    from vislight.core.camera import PinholeCamera

    rays = PinholeCamera.from_scene(scene_of(big)).rays()
    assert np.all(np.sum(inside.normals * rays, -1) < 0)
    # one-sided ("auto" for a closed sphere, as OpenGL without GL_LIGHT_MODEL_TWO_SIDE):
    # the inner face keeps the outward normal, pointing away from the eye
    one = render_reference(scene_of(big))
    assert one.mask.all() and np.all(np.sum(one.normals * rays, -1) > 0)


def test_grazing_silhouette_pixels_are_finite_and_defined():
    # camera exactly tangent: rows through the sphere's top edge
    s = scene_of({"shape": "sphere", "radius": 0.5}, size=(400, 300),
                 camera={"position": [0.0, 0.0, 2.5]})
    ref = render_reference(s)
    _finite(ref)
    assert ref.mask.any()


def test_mesh_has_no_reference():
    s = parse_scene({"objects": [{"shape": "mesh", "path": "bunny.ply"}]})
    with pytest.raises(VislightError, match="no analytic reference for meshes") as e:
        render_reference(s, file="x.toml")
    assert e.value.one_line().startswith("x.toml: [[objects]][0].shape:")


@pytest.mark.render
@pytest.mark.parametrize("scale", [[1.0, 1.0, 0.0], [1.0, 0.0, 1.0]])
@pytest.mark.parametrize("shape", ["sphere", "torus", "cylinder"])
def test_flattened_objects_are_the_flat_shape_they_become(render, shape, scale):
    """A rank-2 matrix flattens the shape into a plane: the reference draws that flat
    shape (lit with the plane's normal), and agrees with the flattened mesh's render."""
    from vislight.rendering.measure import read_coverage

    s = parse_scene({"window": {"size": [200, 150]}, "camera": {"position": [0.8, 0.6, 2.0]},
                     "objects": [{"shape": shape, "resolution": 64,
                                  "transform": {"scale": scale}}]})
    ref = render_reference(s)
    _finite(ref)
    img, view = render(s)
    mask = read_coverage(view.plotter.ren_win)
    assert abs(int(mask.sum()) - int(ref.mask.sum())) <= 0.01 * ref.mask.sum() + 10
    st = metrics.error_stats(img, ref.image, _interior(mask, ref.mask))
    assert st.pixels > 500 and st.max <= 1.0


def test_invisible_objects_are_not_drawn():
    s = scene_of({"shape": "sphere", "visible": False})
    assert not render_reference(s).mask.any()


# -- against VTK -----------------------------------------------------------------------------


def _interior(mask_a, mask_b):
    return metrics.compared_pixels(mask_a, mask_b, 2)


@pytest.mark.render
def test_reference_agrees_with_vtk_builtin_phong_on_a_fine_sphere():
    """Two independent implementations: within 1/255 on interior pixels."""
    from vislight.rendering.builtin import BuiltinView
    from vislight.rendering.measure import read_coverage

    s = parse_scene(SPHERE)
    view = BuiltinView(s)
    try:
        img = view.image()
        mask = read_coverage(view.plotter.ren_win)
    finally:
        view.close()
    ref = render_reference(s)
    st = metrics.error_stats(img, ref.image, _interior(mask, ref.mask))
    assert st.pixels > 15000
    assert st.max <= 1.0
    assert st.mean < 0.5


@pytest.mark.parametrize("extra", [
    {},
    {"objects": [{"shape": "sphere", "resolution": 48, "transform": {"scale": [1.3, 0.8, 0.8]},
                  "material": {"shininess": 60.0}}]},
    {"objects": [{"shape": "cylinder", "radius": 0.4, "resolution": 48,
                  "transform": {"rotate": [60.0, 0.0, 20.0]}}]},
])
@pytest.mark.render
def test_our_phong_shader_matches_vtk_builtin(render, extra):
    """External check: 2/255 max, 0.5/255 mean on interior pixels."""
    from vislight.rendering.builtin import BuiltinView
    from vislight.rendering.measure import read_coverage

    s = parse_scene({"window": {"size": [240, 180]},
                     "objects": [{"shape": "sphere", "resolution": 48}], **extra})
    ours, oview = render(s)
    ours_mask = read_coverage(oview.plotter.ren_win)
    bview = BuiltinView(s)
    try:
        theirs = bview.image()
        theirs_mask = read_coverage(bview.plotter.ren_win)
    finally:
        bview.close()
    st = metrics.error_stats(ours, theirs, _interior(ours_mask, theirs_mask))
    assert st.pixels > 5000
    assert st.max <= 2.0
    assert st.mean <= 0.5


@pytest.mark.render
def test_fragment_error_converges_with_resolution():
    from vislight.rendering.measure import measure
    from vislight.rendering.scene_view import SceneView

    s = parse_scene({"window": {"size": [200, 150]},
                     "objects": [{"shape": "sphere", "resolution": 8,
                                  "material": {"shininess": 60.0}}]})
    view = SceneView(s)
    try:
        errs = []
        for res in (8, 16, 32, 64, 256):
            m = measure(apply_override(s, "objects.0.resolution", res), view=view, terms=False)
            errs.append(m.comparison.error.mean)
    finally:
        view.close()
    assert all(b < a for a, b in zip(errs, errs[1:])), errs
    assert errs[-1] < 1.0
    assert errs[0] > 5 * errs[-1]


@pytest.mark.render
def test_fragment_beats_vertex_beats_flat_on_a_specular_scene():
    from vislight.rendering.measure import measure
    from vislight.rendering.scene_view import SceneView

    s = parse_scene({"window": {"size": [200, 150]},
                     "objects": [{"shape": "sphere", "resolution": 24,
                                  "material": {"shininess": 40.0}}]})
    view = SceneView(s)
    try:
        e = {}
        for interp in ("fragment", "vertex", "flat"):
            m = measure(apply_override(s, "shading.interpolation", interp), view=view,
                        terms=False)
            e[interp] = m.comparison.error.mean
    finally:
        view.close()
    assert e["fragment"] < e["vertex"] < e["flat"], e


@pytest.mark.render
@pytest.mark.parametrize("shape", ["cylinder", "cone", "torus", "plane"])
def test_fine_tessellations_converge_to_each_exact_shape(render, shape):
    """The mesh builders and the ray-caster are independent: a fine fragment-shaded mesh
    must match the exact shape within 1/255 mean (away from silhouettes)."""
    from vislight.rendering.measure import read_coverage

    s = parse_scene({
        "window": {"size": [200, 150]},
        "camera": {"position": [1.6, 1.1, 1.7], "view_up": [0, 0, 1]},
        "light": {"position": [2.0, 0.5, 3.0]},
        "objects": [{"shape": shape, "radius": 0.45, "height": 0.8, "tube_radius": 0.15,
                     "size": [1.0, 0.8], "resolution": 256,
                     "transform": {"rotate": [10.0, -15.0, 20.0]}}],
    })
    img, view = render(s)
    ref = render_reference(s)
    where = _interior(read_coverage(view.plotter.ren_win), ref.mask)
    st = metrics.error_stats(img, ref.image, where)
    assert st.pixels > 2000
    assert st.mean < 1.0, st


@pytest.mark.render
def test_mirrored_objects_keep_outward_normals(render):
    from vislight.rendering.measure import read_coverage

    def scene(sx):
        return parse_scene({"window": {"size": [200, 150]},
                            "objects": [{"shape": "cone", "resolution": 128,
                                         "transform": {"scale": [sx, 1.0, 1.0],
                                                       "rotate": [-60.0, 0.0, 0.0]}}]})

    plain, mirrored = render_reference(scene(1.0)), render_reference(scene(-1.0))
    # a cone is symmetric under x -> -x: the mirror changes nothing, normals stay outward
    assert np.array_equal(plain.mask, mirrored.mask)
    assert np.allclose(plain.image, mirrored.image, atol=1e-12)
    img, view = render(scene(-1.0))
    where = _interior(read_coverage(view.plotter.ren_win), mirrored.mask)
    assert metrics.error_stats(img, mirrored.image, where).mean < 1.0

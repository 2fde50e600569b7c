"""Model matrices and normal matrices: properties, degenerate input, and what renders show."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from vislight.core.errors import SceneError, VislightError
from vislight.core.geometry import build, sphere
from vislight.core.resources import SCENES_DIR
from vislight.core.transforms import (
    analyze,
    check_renderable,
    compose,
    normal_matrix,
    object_matrix,
    rotation_xyz,
    unit,
)
from vislight.normals.matrix_error import (
    angle_errors,
    exact_world_normals,
    naive_error_bound_deg,
    normal_error,
    tangents,
)
from vislight.scene import apply_override, load_scene, parse_scene

PROPS = settings(max_examples=150, deadline=None)
finite = st.floats(-3.0, 3.0, allow_nan=False, allow_infinity=False)
matrices3 = arrays(np.float64, (3, 3), elements=finite)
angles = st.tuples(*[st.floats(-180.0, 180.0)] * 3)
unit_vectors = arrays(np.float64, (3,), elements=st.floats(-1.0, 1.0)).filter(
    lambda v: np.linalg.norm(v) > 0.1).map(lambda v: v / np.linalg.norm(v))


def as4(a):
    m = np.eye(4)
    m[:3, :3] = a
    return m


def random_orthogonal(rng):
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    return q * np.sign(np.diag(r))


# -- properties over random matrices ------------------------------------------------------------


@PROPS
@given(matrices3, unit_vectors)
def test_inverse_transpose_normals_stay_perpendicular_to_transformed_tangents(a, n):
    assume(abs(np.linalg.det(a)) > 1e-3 and np.linalg.cond(a) < 1e4)
    t1, t2 = tangents(n[None])
    nm = unit(n[None] @ normal_matrix(as4(a)).T)
    for t in (t1, t2):
        mt = unit(t @ a.T)
        assert abs(float(np.sum(nm * mt))) < 1e-9
    # and it points to the outside the mirror or not: n . t_out keeps its sign
    out = n[None] @ np.eye(3)  # a direction leaving the surface in object space
    assert float(np.sum(nm * unit(out @ a.T))) > 0


@PROPS
@given(angles, st.floats(0.01, 100.0))
def test_rotations_transform_normals_as_themselves(deg, k):
    r = rotation_xyz(list(deg))
    assert np.allclose(normal_matrix(as4(r)), r, atol=1e-12)
    # a uniform scale changes only the length: the renormalised normals are R n
    n = unit(np.random.default_rng(0).normal(size=(20, 3)))
    got = unit(n @ normal_matrix(as4(k * r)).T)
    assert np.allclose(got, n @ r.T, atol=1e-12)
    assert analyze(as4(k * r)).orthogonal


@PROPS
@given(st.integers(0, 2**32 - 1), st.floats(0.05, 20.0), st.booleans())
def test_naive_error_is_zero_for_scaled_orthogonal_matrices(seed, k, mirror):
    q = random_orthogonal(np.random.default_rng(seed))
    if mirror:
        q = q @ np.diag([1.0, 1.0, -1.0])
    m = as4(k * q)
    obj = parse_scene({"objects": [{"shape": "sphere", "transform": {"matrix": m.tolist()}}]}
                      ).objects[0]
    mesh = sphere(obj.radius, 12)
    assert naive_error_bound_deg(m) < 1e-6
    assert angle_errors(obj, mesh, "model").max() < 1e-6
    assert analyze(m).orthogonal and analyze(m).mirrors == (np.linalg.det(q) < 0)


@PROPS
@given(st.integers(0, 2**32 - 1), st.floats(1.02, 10.0))
def test_naive_error_is_nonzero_for_every_other_matrix(seed, ratio):
    rng = np.random.default_rng(seed)
    s = np.sort(rng.uniform(0.2, 3.0, 3))
    s[2] = s[0] * ratio  # condition number = ratio (s[1] in between or above)
    a = random_orthogonal(rng) @ np.diag(s) @ random_orthogonal(rng)
    m = as4(a)
    obj = parse_scene({"objects": [{"shape": "sphere", "transform": {"matrix": m.tolist()}}]}
                      ).objects[0]
    err = angle_errors(obj, sphere(obj.radius, 24), "model")
    bound = naive_error_bound_deg(m)
    assert bound > 0.5
    # a 24-segment sphere comes within 15 degrees of the worst normal direction
    assert bound * 0.5 < err.max() <= bound + 1e-9
    assert not analyze(m).orthogonal


# -- the matrix report and degenerate matrices -------------------------------------------------


def test_analyze_reports_det_condition_and_kind():
    rep = analyze(compose(scale=(1, 1, 3)))
    assert rep.det == pytest.approx(3.0) and rep.condition == pytest.approx(3.0)
    assert (rep.rank, rep.orthogonal, rep.mirrors, rep.flattens) == (3, False, False, False)
    rep = analyze(compose(scale=(-2, 2, 2), rotate=(10, 20, 30)))
    assert rep.orthogonal and rep.mirrors and rep.det == pytest.approx(-8.0)
    rep = analyze(compose(scale=(1, 1, 0)))
    assert rep.flattens and rep.rank == 2 and rep.condition == float("inf")
    assert "flattens (rank 2)" in rep.summary()
    rep = analyze(compose(shear=(0, 1, 0)))
    assert rep.det == pytest.approx(1.0) and rep.condition == pytest.approx(2.618, abs=1e-3)


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_near_singular_normal_matrix_is_continuous_and_keeps_outward(sign):
    """As z is squashed towards 0 the normals converge to the flat shape's normal, outward.

    Below |det| = 1e-12 the cofactor branch takes over (no division by det) and keeps the
    sign of det, so a mirrored, nearly flat object keeps outward normals. At det = 0
    exactly there is no outside (both sides are the surface): the normal is +-z and
    two-sided lighting picks the side facing the eye (the renders below check it).
    """
    n = unit(np.array([[0.3, 0.2, 0.9], [0.6, -0.1, 0.2], [-0.2, 0.5, -0.7]]))
    directions = []
    for eps in (1e-2, 1e-6, 1e-11, 1e-13, 1e-300):
        nm = normal_matrix(compose(scale=(sign, 1.0, eps)))
        assert np.all(np.isfinite(nm))
        d = unit(n @ nm.T)
        directions.append(d)
        # outward: z keeps the sign of the object normal's z (x is mirrored by sign)
        assert np.all(np.sign(d[:, 2]) == np.sign(n[:, 2]))
    assert np.allclose(directions[-1], [[0, 0, 1], [0, 0, 1], [0, 0, -1]], atol=1e-9)
    assert np.allclose(directions[-2], directions[-1], atol=1e-9)
    flat = unit(n @ normal_matrix(compose(scale=(sign, 1.0, 0.0))).T)
    assert np.allclose(np.abs(flat), [[0, 0, 1]] * 3, atol=1e-12)
    # the same holds through the tangent construction
    exact = exact_world_normals(compose(scale=(sign, 1.0, 1e-14)), n)
    assert np.allclose(exact, directions[-2], atol=1e-6)


@pytest.mark.parametrize("scale, rank", [((1, 0, 0), 1), ((0, 0, 0), 0), ((0, 5, 0), 1)])
def test_rank_one_or_zero_is_a_clear_error(scale, rank):
    with pytest.raises(VislightError, match=f"rank {rank}"):
        check_renderable(compose(scale=scale))
    with pytest.raises(VislightError, match="rank < 2"):
        normal_matrix(compose(scale=scale))
    with pytest.raises(SceneError, match=rf"transform\.scale: the matrix has rank {rank}"):
        parse_scene({"objects": [{"transform": {"scale": list(scale)}}]}, "s.toml")


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_nan_and_inf_matrices_are_a_clear_error(bad):
    m = np.eye(4)
    m[1, 2] = bad
    for f in (check_renderable, normal_matrix, analyze):
        with pytest.raises(VislightError, match="NaN or Inf"):
            f(m)


def test_projective_matrix_is_an_error():
    m = np.eye(4)
    m[3, 2] = 1.0
    with pytest.raises(VislightError, match="last row"):
        check_renderable(m)


def _cli(argv, capsys):
    from vislight.cli import main

    code = main(argv)
    return code, capsys.readouterr()


@pytest.mark.parametrize("text", [
    "objects.0.transform.scale=[1,0,0]",
    "objects.0.transform.matrix=[[0,0,0,0],[0,0,0,0],[0,0,0,0],[0,0,0,1]]",
    "objects.0.transform.matrix=[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,1,1]]",
])
def test_cli_rejects_degenerate_matrices_in_one_line(text, capsys, tmp_path):
    code, out = _cli(["render", str(SCENES_DIR / "ellipsoid.toml"), "--set", text,
                      "-o", str(tmp_path / "x.png")], capsys)
    assert code == 2 and not (tmp_path / "x.png").exists()
    lines = out.err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and "transform" in lines[0]


def test_cli_rejects_nan_in_a_scene_file(capsys, tmp_path):
    src = (SCENES_DIR / "ellipsoid.toml").read_text()
    bad = tmp_path / "nan.toml"
    bad.write_text(src.replace("transform = { scale = [1.0, 1.0, 3.0] }",
                               "transform = { scale = [1.0, nan, 3.0] }"))
    code, out = _cli(["render", str(bad), "-o", str(tmp_path / "x.png")], capsys)
    lines = out.err.strip().splitlines()
    assert code == 2 and len(lines) == 1
    assert str(bad) in lines[0] and "scale" in lines[0] and "finite" in lines[0]


# -- angle errors per vertex -------------------------------------------------------------------


def test_angle_errors_on_the_ellipsoid():
    scene = load_scene(SCENES_DIR / "ellipsoid.toml")
    obj = scene.objects[0]
    mesh = build(obj, 64)
    naive = normal_error(obj, mesh, "model")
    assert naive.angle.shape == (mesh.n_points,) and naive.valid.all()
    # scale (1, 1, 3): the worst normal is off by arctan(4/3) = 53.13 degrees
    assert naive.max == pytest.approx(53.13, abs=0.05)
    assert 30.0 < naive.mean < 45.0
    assert normal_error(obj, mesh, "inverse-transpose").max < 1e-9
    un = normal_error(obj, mesh, "inverse-transpose-unnormalized")
    assert un.max < 1e-9  # same direction...
    assert un.max_intensity == pytest.approx(2.0 / 3.0, abs=1e-9)  # ...but length 1/3 at poles


@pytest.mark.parametrize("shape", ["sphere", "cylinder", "cone", "torus", "plane"])
def test_inverse_transpose_is_exact_on_every_shape_even_mirrored(shape):
    t = {"scale": [-1.0, 2.0, 0.5], "shear": [0.3, -0.4, 0.7], "rotate": [10, 20, 30]}
    obj = parse_scene({"objects": [{"shape": shape, "apex": "zero", "transform": t}]}).objects[0]
    mesh = build(obj, 24)
    e = normal_error(obj, mesh, "inverse-transpose")
    assert e.max < 1e-9 and np.all(np.isfinite(e.angle))
    assert angle_errors(obj, mesh, "model").max() > 5.0 or shape == "plane"
    if shape == "cone":  # the zero apex normal has no direction: left out, not NaN
        assert (~e.valid).sum() == 1


def test_angle_errors_agree_with_the_normals_diagnostics():
    """Two independent routes to the exact normal (transformed tangents here, the analytic
    surface through inv(M)^T in vislight.normals.diagnostics) give the same errors."""
    from vislight.normals.computed import Surface
    from vislight.normals.diagnostics import normal_matrix_errors

    t = {"scale": [-1.0, 2.0, 0.5], "shear": [0.3, -0.4, 0.7], "rotate": [10, 20, 30]}
    for shape in ("sphere", "torus", "cylinder"):
        obj = parse_scene({"objects": [{"shape": shape, "transform": t}]}).objects[0]
        mesh = build(obj, 24)
        theirs = normal_matrix_errors(mesh, Surface.of(obj), object_matrix(obj))
        for mode in ("model", "inverse-transpose"):
            ours = normal_error(obj, mesh, mode)
            both = ours.valid & np.isfinite(theirs[mode])
            assert both.mean() > 0.95
            assert np.allclose(ours.angle[both], theirs[mode][both], atol=1e-6), (shape, mode)


def test_computed_normals_include_their_own_error():
    obj = parse_scene({"objects": [{"shape": "cylinder", "normals": "computed",
                                    "transform": {"scale": [1, 1, 2]}}]}).objects[0]
    from vislight.normals.computed import vertex_normals

    mesh = build(obj, 16)
    mesh.normals = vertex_normals(mesh.points, mesh.faces)
    e = normal_error(obj, mesh, "inverse-transpose", resolution=16)
    assert e.max > 1.0  # the rim normals are averaged, the exact ones are not


# -- renders (EGL) -------------------------------------------------------------------------------


def _view(scene):
    from vislight.rendering.scene_view import SceneView

    return SceneView(scene)


def _frame(view, scene, key=""):
    view.set_scene(scene, key)
    return view.image()


@pytest.fixture
def vtk_messages():
    """Collects everything VTK prints (warnings, errors) during the test."""
    import vtk

    old = vtk.vtkOutputWindow.GetInstance()
    out = vtk.vtkStringOutputWindow()
    vtk.vtkOutputWindow.SetInstance(out)
    yield out
    vtk.vtkOutputWindow.SetInstance(old)


def _interior(mask, band=2):
    from vislight.core.metrics import erode

    return erode(mask, band)


SYMMETRIC = {  # camera and light in the plane x = 0: mirroring the object in x mirrors the image
    "window": {"size": [200, 150]},
    "camera": {"position": [0.0, 0.7, 2.6], "focal_point": [0.0, 0.0, 0.0],
               "view_up": [0.0, 1.0, 0.0], "view_angle": 35.0},
    "light": {"position": [0.0, 1.6, 2.0]},
}


@pytest.mark.render
@pytest.mark.parametrize("interp", ["flat", "vertex", "fragment"])
def test_mirrored_object_renders_as_the_mirror_image(interp):
    """M' = diag(-1, 1, 1) M flips the winding; normals must stay outward: the render of the
    mirrored cone is the left-right flip of the plain one (both normal matrices)."""
    m = compose(scale=(1.0, 1.0, 1.4), rotate=(35.0, 0.0, 25.0))
    mirrored = np.diag([-1.0, 1.0, 1.0, 1.0]) @ m
    view = None
    try:
        for mode in ("inverse-transpose", "model"):
            shading = {"interpolation": interp, "normal_matrix": mode}
            objs = [{"shape": "cone", "resolution": 32, "transform": {"matrix": mm.tolist()}}
                    for mm in (m, mirrored)]
            a_scene = parse_scene({**SYMMETRIC, "shading": shading, "objects": objs[:1]})
            b_scene = parse_scene({**SYMMETRIC, "shading": shading, "objects": objs[1:]})
            view = view or _view(a_scene)
            a = _frame(view, a_scene)
            b = _frame(view, b_scene, "objects.0.transform")
            assert analyze(object_matrix(b_scene.objects[0])).mirrors
            diff = np.abs(a[:, ::-1].astype(int) - b.astype(int)).max(axis=2)
            lit = a.max(axis=2) > 0
            assert lit.sum() > 3000
            # a few rasterisation ties on the silhouette may fall the other way
            assert diff.mean() < 0.05 and np.mean(diff > 2) < 0.002, (mode, diff.mean())
    finally:
        if view is not None:
            view.close()


@pytest.mark.render
def test_mirrored_sphere_renders_like_the_plain_one():
    """A sphere mirrored through x (or through the origin) is the same sphere: flat and
    fragment shading are unchanged to 1/255. Gouraud interpolates across the other quad
    diagonal of the mirrored tessellation, so it may differ a little inside cells."""
    base = apply_override(load_scene(SCENES_DIR / "default.toml"), "window.size", [240, 180])
    view = _view(base)
    try:
        for interp in ("flat", "vertex", "fragment"):
            s = apply_override(base, "shading.interpolation", interp)
            plain = _frame(view, s)
            for scale in ([-1, 1, 1], [-1, -1, -1]):
                m = _frame(view, apply_override(s, "objects.0.transform.scale", scale),
                           "objects.0.transform")
                d = np.abs(plain.astype(int) - m.astype(int))
                if interp == "vertex":
                    assert d.mean() < 0.1 and d.max() <= 16, (scale, d.mean(), d.max())
                else:
                    assert d.max() <= 1, (interp, scale, d.max())
    finally:
        view.close()


def _flat_disk_expected(scene, m):
    """The exact flattened sphere: a disk (radius r in the plane M makes), lit with its
    plane normal facing the eye."""
    from vislight.core.camera import PinholeCamera
    from vislight.core.lighting import LightingParams, shade

    cam = PinholeCamera.from_scene(scene)
    rays = cam.rays()
    a = m[:3, :3]
    # plane through the centre spanned by the two non-zero columns
    cols = [a[:, i] for i in range(3) if np.linalg.norm(a[:, i]) > 0]
    nrm = unit(np.cross(cols[0], cols[1])[None])[0]
    if np.dot(nrm, cam.position - m[:3, 3]) < 0:
        nrm = -nrm
    t = np.dot(m[:3, 3] - cam.position, nrm) / (rays @ nrm)
    p = cam.position + t[..., None] * rays
    # inside the image of the disk: solve p - c = a q for the in-plane q, |q| < r
    q, *_ = np.linalg.lstsq(a, (p - m[:3, 3]).reshape(-1, 3).T, rcond=None)
    inside = (np.linalg.norm(q, axis=0) < scene.objects[0].radius).reshape(p.shape[:2])
    lit = shade(np.broadcast_to(nrm, p.shape), p, LightingParams.from_scene(scene, 0))
    return np.clip(lit.unclamped, 0, 1) * 255, inside


@pytest.mark.render
@pytest.mark.parametrize("transform", [
    {"scale": [1, 1, 0]},
    {"scale": [-1, 1, 0]},
    {"scale": [1, 0, 1], "rotate": [0, 0, 30]},
    {"scale": [0, 1.2, 0.8], "rotate": [20, 40, 0], "shear": [0.3, 0, 0]},
])
def test_flattened_object_is_a_lit_flat_shape(transform, vtk_messages):
    """Scale 0 on an axis: VTK gets a singular UserMatrix. Every mode of shading draws the
    disk with the plane's normal, no NaN, and VTK prints nothing."""
    base = {"window": {"size": [200, 150]},
            "camera": {"position": [0.3, 1.5, 2.0]},
            "light": {"position": [1.5, 1.2, 2.0]},
            "objects": [{"shape": "sphere", "resolution": 48, "transform": transform}]}
    view = None
    try:
        for interp in ("flat", "vertex", "fragment"):
            scene = parse_scene({**base, "shading": {"interpolation": interp}})
            assert analyze(object_matrix(scene.objects[0])).flattens
            view = view or _view(scene)
            img = _frame(view, scene)
            exp, inside = _flat_disk_expected(scene, object_matrix(scene.objects[0]))
            core = _interior(inside, 2)
            assert core.sum() > 800
            d = np.abs(img.astype(float) - exp)[core]
            assert d.mean() < 0.6 and d.max() <= 2.0, (interp, d.mean(), d.max())
    finally:
        if view is not None:
            view.close()
    assert vtk_messages.GetOutput() == ""


@pytest.mark.render
def test_far_translation_of_the_whole_scene_keeps_the_image(render):
    """Camera, light and object 1e6 from the origin (through transform.translate): the
    lighting runs camera-relative, so float32 loses nothing. Measured: identical images."""
    base = apply_override(load_scene(SCENES_DIR / "default.toml"), "window.size", [200, 150])
    t = 1e6
    view = _view(base)
    try:
        for interp in ("flat", "vertex", "fragment"):
            near = apply_override(base, "shading.interpolation", interp)
            far = apply_override(near, "camera.position", [p + t for p in near.camera.position])
            far = apply_override(far, "camera.focal_point",
                                 [p + t for p in near.camera.focal_point])
            far = apply_override(far, "light.position", [p + t for p in near.light.position])
            far = apply_override(far, "objects.0.transform.translate", [t, t, t])
            a = _frame(view, near)
            b = _frame(view, far)
            d = np.abs(a.astype(int) - b.astype(int))
            assert (a.max(axis=2) > 0).sum() > 5000
            assert d.max() <= 1 and d.mean() < 0.01, (interp, d.max(), d.mean())
    finally:
        view.close()


def _against_reference(view, scene, mode):
    from vislight.core.metrics import compare
    from vislight.core.reference import render_reference
    from vislight.rendering.measure import read_coverage
    from vislight.rendering.scene_view import read_pixels

    exact = apply_override(scene, "shading.normal_matrix", "inverse-transpose")
    ref = render_reference(exact)
    view.set_scene(scene, "")
    for oa in view.objects:
        view.set_normal_mode(oa.index, mode)
    view.render()
    img = read_pixels(view.plotter.ren_win)
    return compare(img, read_coverage(view.plotter.ren_win), ref, band=2).error, img


@pytest.mark.render
def test_ellipsoid_inverse_transpose_matches_the_exact_ellipsoid_and_naive_does_not():
    """The tolerance: mean <= 1/255 on the interior pixels (measured 0.26/255,
    p99 0.58). The naive mat3(M) is far off: measured 25.8/255 mean, p99 116; the test asks
    for >= 10/255, a margin of 10x over the tolerance and 2.5x under the measurement."""
    scene = apply_override(load_scene(SCENES_DIR / "ellipsoid.toml"), "window.size", [240, 240])
    view = _view(scene)
    try:
        good, img_good = _against_reference(view, scene, "inverse-transpose")
        naive, _ = _against_reference(view, scene, "model")
        unnorm, img_un = _against_reference(view, scene, "inverse-transpose-unnormalized")
        builds = view.builds.builds
    finally:
        view.close()
    assert good.pixels > 5000
    assert good.mean <= 1.0 and good.p99 <= 4.0, good
    assert naive.mean >= 10.0 and naive.mean > 10 * good.mean, naive
    # not re-normalising shortens the normals of the stretched ellipsoid (|inv(M)^T n| <= 1):
    # darker and wrong, though the directions are right
    assert unnorm.mean > 3.0
    assert img_un.astype(float).mean() < img_good.astype(float).mean()
    assert builds == 1  # one program for all three modes: the normal matrix is a uniform


@pytest.mark.render
def test_transforms_command_writes_charts_and_numbers(tmp_path, capsys):
    code, out = _cli(["transforms", "--quick", "--no-images", "-o", str(tmp_path)], capsys)
    assert code == 0, out.err
    for name in ("angle_error_anisotropy", "angle_error_shear"):
        assert (tmp_path / f"{name}.png").stat().st_size > 10_000
    data = json.loads((tmp_path / "transforms.json").read_text())
    aniso = data["sweeps"]["anisotropy"]
    last = aniso[-1]
    assert last["value"] == 10.0 and last["condition"] == pytest.approx(10.0)
    assert last["angle_max"]["model"] == pytest.approx(last["bound_deg"], abs=0.5)
    assert last["angle_max"]["inverse-transpose"] < 1e-9
    means = [s["angle_mean"]["model"] for s in aniso]
    assert means == sorted(means) and means[0] < 1e-9  # grows with the anisotropy
    obj = data["objects"][0]
    assert obj["det"] == pytest.approx(3.0) and not obj["orthogonal"]
    assert "object 0 (sphere): det 3" in out.out


@pytest.mark.render
def test_image_error_step_of_the_sweep(tmp_path):
    """One step of the image sweep (what image_error.png plots): shear k = 2."""
    from vislight.lab.transform_charts import image_chart
    from vislight.lab.transform_lab import angle_step, image_step

    base = load_scene(SCENES_DIR / "ellipsoid.toml")
    step = angle_step(base, "shear", 2.0)
    view = image_step(step, base, "shear", (160, 160), keep=True)
    view.close()
    img = step.image
    assert img["inverse-transpose"]["pixels"] > 1000
    assert img["inverse-transpose"]["mean"] <= 1.0
    assert img["model"]["mean"] > 10.0 and img["inverse-transpose-unnormalized"]["mean"] > 10.0
    assert set(step.renders) == {"reference", *img}
    image_chart({"shear": [step]}, {"shear": "k"}, "t", tmp_path / "i.png")
    assert (tmp_path / "i.png").stat().st_size > 10_000


def test_transforms_json_prints_only_the_json_object(tmp_path, capsys):
    code, out = _cli(["transforms", "--quick", "--no-images", "--json", "-o", str(tmp_path)],
                     capsys)
    assert code == 0, out.err
    data = json.loads(out.out)  # the whole of stdout: no report lines around it
    assert data["objects"][0]["det"] == pytest.approx(3.0)
    assert set(data["sweeps"]) == {"anisotropy", "shear"}


@pytest.mark.parametrize("shape", [(3,), (7, 3), (4, 5, 3), (0, 3), (2,), (6, 4)])
@pytest.mark.parametrize("dtype", [np.float64, np.float32, np.int64])
def test_unit_is_the_norm_formula_bit_for_bit(shape, dtype):
    """unit()'s fast path for 3-vectors (big meshes) gives exactly what np.linalg.norm
    gives, for one vector (a scalar norm), stacks, float32, integers and zero vectors."""
    from vislight.core.transforms import unit

    rng = np.random.default_rng(len(shape))
    v = (rng.normal(size=shape) * 10).astype(dtype)
    if v.size:
        v.reshape(-1, shape[-1])[0] = 0  # a zero vector stays zero
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    want = np.divide(v, n, out=np.zeros_like(v, dtype=float), where=n > 0)
    got = unit(v)
    assert got.dtype == want.dtype and got.shape == want.shape
    assert np.array_equal(got, want)


def test_bounds_are_min_and_max_per_column():
    from vislight.core.geometry import bounds

    p = np.random.default_rng(0).normal(size=(1000, 3))
    low, high = bounds(p)
    assert np.array_equal(low, p.min(0)) and np.array_equal(high, p.max(0))

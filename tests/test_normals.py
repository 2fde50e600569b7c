"""Normals: analytic, computed (ours and VTK's), and their diagnostics; the normals command."""

from __future__ import annotations

import json

import numpy as np
import pytest

from vislight.core import geometry as g
from vislight.core.transforms import angle_between_deg, compose
from vislight.normals.computed import Surface, compute_normals, vertex_normals
from vislight.normals.diagnostics import (
    diagnose,
    normal_matrix_errors,
    surface_world_normals,
)

SHAPES = [
    (lambda r: g.sphere(0.5, r), Surface("sphere")),
    (lambda r: g.cylinder(0.5, 1.0, r), Surface("cylinder")),
    (lambda r: g.cone(0.5, 1.0, r, apex="split"), Surface("cone")),
    (lambda r: g.torus(0.5, 0.15, r), Surface("torus")),
    (lambda r: g.plane((1.0, 1.0), r), Surface("plane")),
]
IDS = ["sphere", "cylinder", "cone", "torus", "plane"]


@pytest.mark.parametrize(("make", "surf"), SHAPES, ids=IDS)
def test_analytic_normals_are_unit_and_match_finite_differences(make, surf):
    mesh = make(24)
    part, uv = mesh.info["part"], mesh.info["uv"]
    length = np.linalg.norm(mesh.normals, axis=1)
    assert np.allclose(length, 1.0, atol=1e-12)
    checked = 0
    for code in np.unique(part):
        sel = part == code
        # the parametrisation reproduces the vertices, so uv really belongs to them
        assert np.allclose(surf.point(code, uv[sel, 0], uv[sel, 1]), mesh.points[sel], atol=1e-12)
        if code == g.PART_APEX:  # "split": the limit of the side normal along the segment
            fd = surf.finite_difference_normals(g.PART_SURFACE, uv[sel, 0], uv[sel, 1] - 1e-4)
        else:
            fd = surf.finite_difference_normals(code, uv[sel, 0], uv[sel, 1])
        ok = np.linalg.norm(fd, axis=1) > 0
        # only poles, the apex and cap centres (all on the axis) are singular
        assert np.all(np.hypot(*mesh.points[sel][~ok][:, :2].T) < 1e-9)
        err = angle_between_deg(fd[ok], mesh.normals[sel][ok])
        assert err.max() < 1e-4
        checked += int(ok.sum())
    assert checked > 0.8 * mesh.n_points


@pytest.mark.parametrize("apex", ["shared", "split", "zero"])
def test_every_apex_strategy_is_free_of_nan_and_zero_where_drawn(apex):
    mesh = g.cone(0.5, 1.0, 16, apex=apex)
    n = mesh.normals
    assert np.all(np.isfinite(n))
    start, count = mesh.info["apex_index"], mesh.info["apex_count"]
    apex_rows = np.zeros(mesh.n_points, bool)
    apex_rows[start:start + count] = True
    length = np.linalg.norm(n, axis=1)
    assert np.all(length[~apex_rows] > 0.999)
    if apex == "zero":
        assert np.all(length[apex_rows] == 0.0)
    else:
        assert np.allclose(length[apex_rows], 1.0)
    # what the rasteriser interpolates inside the apex triangles: finite, never zero
    fan = mesh.faces[np.any(apex_rows[mesh.faces], axis=1)]
    assert len(fan) == 16
    for bary in ([1 / 3, 1 / 3, 1 / 3], [0.05, 0.05, 0.9], [0.001, 0.001, 0.998]):
        interp = np.einsum("k,fkj->fj", np.asarray(bary), n[fan])
        assert np.all(np.isfinite(interp)) and np.all(np.linalg.norm(interp, axis=1) > 1e-4)
    rep = diagnose(mesh, Surface("cone"))
    assert rep.nan == 0
    assert rep.zero_length == (1 if apex == "zero" else 0)
    assert rep.undefined == count  # the surface has no normal at the apex
    assert np.nanmax(rep.error_deg) < 1e-9


@pytest.mark.parametrize(("make", "surf"), SHAPES[:4], ids=IDS[:4])
def test_computed_normal_error_falls_with_resolution(make, surf):
    means = {"area": [], "angle": [], "vtk": []}
    from vislight.rendering.vtk_normals import vtk_normals

    for res in (16, 32, 64, 128):
        mesh = make(res)
        for w in ("area", "angle"):
            means[w].append(np.nanmean(diagnose(compute_normals(mesh, w, 30.0), surf).error_deg))
        means["vtk"].append(np.nanmean(diagnose(vtk_normals(mesh, 30.0), surf).error_deg))
    for w, m in means.items():
        m = np.asarray(m)
        if m.max() < 1e-9:  # exact at every resolution (angle weighting on a cylinder)
            continue
        assert np.all(np.diff(m) < 0), (w, m)
        assert m[-1] < 0.1, (w, m)
    # the third opinion agrees with ours to within a small factor at fine resolution
    assert means["vtk"][-1] < 3 * means["area"][-1] + 1e-6


def test_feature_angle_splits_sharp_edges_and_welds_seams():
    c = g.cylinder(0.5, 1.0, 8)
    smooth = compute_normals(c, "angle", feature_angle=None)
    sharp = compute_normals(c, "angle", feature_angle=60.0)
    assert (c.n_points, sharp.n_points, smooth.n_points) == (54, 50, 34)
    top = sharp.points[:, 2] > 0.499
    cap = top & (np.abs(sharp.normals[:, 2]) > 0.99)
    side = top & (np.abs(sharp.normals[:, 2]) < 1e-9)
    assert cap.sum() == 9 and side.sum() == 8  # rim split: a cap copy and a side copy
    assert diagnose(sharp, Surface("cylinder")).error_deg.max() < 1e-9
    # the sphere's theta seam is welded: no seam in the result, one without welding
    s = g.sphere(0.5, 16)
    welded = compute_normals(s, "area", 30.0)
    assert diagnose(welded).seam_positions == 0
    raw = g.TriMesh(s.points, s.faces, vertex_normals(s.points, s.faces))
    assert diagnose(raw).seam_positions >= 7  # the seam column, one-sided averages


def _octahedron() -> g.TriMesh:
    pts = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float)
    faces = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4],
                      [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
    return g.TriMesh(pts, faces, pts.copy(), {"shape": "mesh"})


def test_crafted_mesh_seam_and_inward_normal_are_reported():
    clean = diagnose(_octahedron(), Surface("sphere", radius=1.0))
    assert clean.problems() == [] and clean.closed and clean.signed_volume > 0
    m = _octahedron()
    m.normals[2] *= -1  # one normal flipped inward
    # a seam: vertex 4 duplicated with a different normal, used by one face
    m.points = np.vstack([m.points, m.points[4]])
    m.normals = np.vstack([m.normals, [[1.0, 0.0, 0.0]]])
    m.faces[0] = [0, 2, 6]
    # a degenerate face and a NaN normal on an extra vertex
    m.points = np.vstack([m.points, [[2.0, 2.0, 2.0]]])
    m.normals = np.vstack([m.normals, [[np.nan, 0.0, 0.0]]])
    m.faces = np.vstack([m.faces, [[7, 7, 0]]])
    rep = diagnose(m, Surface("sphere", radius=1.0))
    assert rep.inward == 1 and rep.inward_index.tolist() == [2]
    assert rep.seam_positions == 1 and sorted(rep.seam_index.tolist()) == [4, 6]
    assert rep.max_seam_angle_deg == pytest.approx(90.0)
    assert rep.degenerate_faces == 1 and rep.nan == 1
    text = " ".join(rep.problems())
    assert "inward" in text and "seams" in text and "degenerate" in text and "NaN" in text
    assert rep.error_deg[2] == pytest.approx(180.0)
    d = rep.to_dict()
    assert d["first"]["inward"] == [2] and json.dumps(d, allow_nan=False)


def test_inside_out_winding_is_told_apart_from_inward_normals():
    m = _octahedron()
    m.faces = m.faces[:, [0, 2, 1]]
    rep = diagnose(m)
    assert rep.inverted_winding and rep.inward == 0 and rep.inward_vs_winding == 6
    m.normals = -m.normals
    assert diagnose(m).inward == 6


def test_normal_matrices_against_the_exact_ellipsoid():
    mesh = g.sphere(0.5, 48)
    world = compose(scale=(1.0, 1.0, 3.0), rotate=(0.0, 0.0, 25.0))
    s = Surface("sphere")
    exact, defined = surface_world_normals(mesh, s, world)
    # independent: the gradient of x'^2/a^2 + ... at the transformed point, in the frame
    local = mesh.points * np.array([1.0, 1.0, 3.0])
    grad = local / np.array([0.25, 0.25, 2.25])
    rot = compose(rotate=(0.0, 0.0, 25.0))[:3, :3]
    assert angle_between_deg(exact, grad @ rot.T).max() < 1e-9
    errs = normal_matrix_errors(mesh, s, world)
    assert np.nanmax(errs["inverse-transpose"]) < 1e-9
    # the naive mat3(M): worst where tan(phi) = 1/sqrt(3): 2 atan(3) - 90 degrees
    assert np.nanmax(errs["model"]) == pytest.approx(2 * np.degrees(np.arctan(3.0)) - 90, abs=0.2)
    # a cylinder scaled along its axis keeps its normals even under the naive matrix
    cyl = normal_matrix_errors(g.cylinder(0.5, 1.0, 16), Surface("cylinder"), compose(scale=(1, 1, 3)))
    assert np.nanmax(cyl["model"]) < 1e-9
    sheared = normal_matrix_errors(g.cylinder(0.5, 1.0, 16), Surface("cylinder"),
                                   compose(shear=(0.0, 0.6, 0.0)))
    assert np.nanmax(sheared["model"]) > 10 and np.nanmax(sheared["inverse-transpose"]) < 1e-9


def _write_scene(tmp_path, body: str):
    p = tmp_path / "scene.toml"
    p.write_text(body)
    return p


def test_normals_command_json_shape(tmp_path, capsys):
    from vislight.cli import main

    scene = _write_scene(tmp_path, """
[window]
size = [200, 150]
[[objects]]
shape = "sphere"
resolution = 24
transform = { scale = [1.0, 1.0, 2.0] }
[[objects]]
shape = "cone"
resolution = 16
apex = "zero"
center = [1.0, 0.0, 0.0]
""")
    assert main(["normals", str(scene), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    sph, cone = out["objects"]
    assert sph["shape"] == "sphere" and set(sph["normal_matrix"]) == {"inverse-transpose", "model"}
    it = sph["normal_matrix"]["inverse-transpose"]["angle_error_deg"]
    model = sph["normal_matrix"]["model"]["angle_error_deg"]
    assert it["max"] < 1e-9 < 5 < model["mean"] < model["max"]
    assert sph["computed"]["angle"]["angle_error_deg"]["mean"] < sph["computed"]["area"][
        "angle_error_deg"]["mean"]
    assert cone["diagnostics"]["zero_length"] == 1 and cone["diagnostics"]["undefined"] == 1
    assert main(["normals", str(scene)]) == 0
    text = capsys.readouterr().out
    assert "inverse-transpose" in text and "1 normals have zero length" in text


def test_mesh_file_diagnostics(tmp_path, capsys):
    import pyvista as pv

    from vislight.cli import main
    from vislight.mesh.read import read_mesh

    sph = pv.Sphere(radius=0.5, theta_resolution=16, phi_resolution=12)
    normals = np.asarray(sph.point_normals).copy()
    normals[:5] *= -1  # five inward normals
    sph.point_data["Normals"] = normals
    ply = tmp_path / "bad.ply"
    sph.save(ply)
    mesh = read_mesh(ply)
    rep = diagnose(mesh)
    assert mesh.normals is not None and rep.inward == 5 and rep.closed
    stl = tmp_path / "plain.stl"
    pv.Sphere(radius=0.5, theta_resolution=16, phi_resolution=12).save(stl)
    assert diagnose(read_mesh(stl)).inward == 0
    scene = _write_scene(tmp_path, '[[objects]]\nshape = "mesh"\npath = "bad.ply"\nnormals = "file"\n')
    assert main(["normals", str(scene), "--json"]) == 0
    obj = json.loads(capsys.readouterr().out)["objects"][0]
    assert obj["reference"] == "faces" and obj["diagnostics"]["inward"] == 5
    assert obj["normal_matrix"]["inverse-transpose"]["angle_error_deg"]["max"] > 90
    (tmp_path / "broken.ply").write_text("ply\nthis is not a mesh\n")
    scene2 = _write_scene(tmp_path, '[[objects]]\nshape = "mesh"\npath = "broken.ply"\n')
    assert main(["normals", str(scene2)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "broken.ply" in err and len(err.strip().splitlines()) == 1


def _reference_edges(faces):
    """Edges -> list of (face, corner) by a plain dict (the oracle for the sorted version)."""
    edges: dict = {}
    for fi, f in enumerate(faces.tolist()):
        for k in range(3):
            a, b = f[k], f[(k + 1) % 3]
            edges.setdefault((min(a, b), max(a, b)), []).append((fi, k, a))
    return edges


@pytest.mark.parametrize("seed", range(6))
def test_sorted_edge_helpers_agree_with_a_dictionary(seed):
    """is_closed, edge_pairs and _components (vectorised for 5M-triangle meshes) against
    plain-Python versions on random meshes, open, closed and non-manifold."""
    from vislight.core.geometry import sphere
    from vislight.mesh.checks import is_closed
    from vislight.normals.computed import _components, edge_pairs, weld

    rng = np.random.default_rng(seed)
    if seed % 2:
        m = sphere(resolution=8)
        first, inverse = weld(m.points)
        faces = inverse[m.faces]
        if seed == 3:
            faces = faces[1:]  # a hole: open
        if seed == 5:
            faces = np.vstack([faces, faces[:1]])  # an edge of three faces
    else:
        faces = rng.integers(0, 12, size=(40, 3))
        faces = faces[(faces[:, 0] != faces[:, 1]) & (faces[:, 1] != faces[:, 2])
                      & (faces[:, 0] != faces[:, 2])]
    edges = _reference_edges(faces)
    assert is_closed(faces) == all(len(v) == 2 for v in edges.values())
    f, k, same = edge_pairs(faces)
    got = {tuple(sorted([(int(a), int(b)), (int(c), int(d))])): bool(s)
           for (a, c), (b, d), s in zip(f, k, same)}
    want = {tuple(sorted([(v[0][0], v[0][1]), (v[1][0], v[1][1])])): v[0][2] == v[1][2]
            for v in edges.values() if len(v) == 2}
    assert got == want
    n = 30
    a, b = rng.integers(0, n, 20), rng.integers(0, n, 20)
    lab = _components(n, a, b)
    parent = list(range(n))

    def root(x):
        while parent[x] != x:
            x = parent[x]
        return x

    for x, y in zip(a.tolist(), b.tolist()):
        parent[root(x)] = root(y)
    for x in range(n):
        for y in range(n):
            assert (lab[x] == lab[y]) == (root(x) == root(y))


def test_weld_by_hash_gives_the_same_groups_as_the_ordered_weld():
    from vislight.normals.computed import weld

    rng = np.random.default_rng(1)
    p = rng.random((1000, 3))
    p = np.vstack([p, p[:300] + 1e-12, p[:50]])
    ordered, fast = weld(p), weld(p, ordered=False)
    groups = [{tuple(np.flatnonzero(w[1] == g)) for g in range(len(w[0]))} for w in (ordered, fast)]
    assert groups[0] == groups[1] and len(groups[0]) == 1000
    assert sorted(ordered[0].tolist()) == sorted(fast[0].tolist())
    assert np.all(fast[0] == [min(g) for g in sorted(groups[1], key=lambda g: fast[1][g[0]])])

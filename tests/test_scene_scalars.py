"""A scene's mesh coloured by a data array of its file (issue 24, section 1: the GUI part).

The oracle is VTK's own lighting of the same scalars: a plain pyvista plotter,
``add_mesh(scalars=..., cmap=..., clim=...)`` on the same file (``pv.read``), pyvista's
material keywords for the scene's grey material (``ka = 0.2``, ``kd = 0.7``, ``ks = 0.3``;
``color="white"``, since pyvista's specular colour is ``color``) and one VTK scene light
for the scene's directional light; compared on interior pixels (the outline and two
pixels inside it left out). Measured (200x200, llvmpipe): max 1/255, mean below 0.003/255
for point, cell and vector (magnitude) arrays, per fragment and flat. VTK has no per-vertex
lighting, so Gouraud is checked on a plane lit evenly (there it is VTK's picture with
colours per vertex), and the other models against the same scene with the data colour
folded into the material (``ka * c``, ``kd * c``: the documented formula, through the
uniforms instead of the data path; measured max 1/255, mean at most 0.12/255, ``c`` being
read back in 8 bits). The colormap itself is checked against matplotlib's table (an
ambient-only picture shows ``c``).
"""

from __future__ import annotations

import numpy as np
import pytest
from gui_support import choose, without_handles
from test_api_keywords import _interior

GREY = {"ka": [0.2, 0.2, 0.2], "kd": [0.7, 0.7, 0.7], "ks": [0.3, 0.3, 0.3], "shininess": 20}
CAMERA = {"position": [0.3, 0.4, 2.5], "focal_point": [0.0, 0.0, 0.0],
          "view_up": [0.0, 1.0, 0.0], "view_angle": 30.0}
DIRECTION = [-0.5, -0.4, -1.0]


def _sphere_file(path):
    """An icosphere with file normals, point scalars, a vector array and cell scalars."""
    import pyvista as pv

    s = pv.Icosphere(radius=0.6, nsub=4).compute_normals(cell_normals=False)
    p = s.points
    s["Elevation"] = p[:, 2] + 0.3 * p[:, 0]
    s["wind"] = p * [1.0, 2.0, 3.0]
    c = s.cell_centers().points
    s.cell_data["band"] = np.floor(4 * (c[:, 1] + 0.6))
    s.save(path)
    return path


def _scene(path, interpolation="fragment", material=None, **obj):
    return {"window": {"size": [200, 200], "background": [1.0, 1.0, 1.0]},
            "camera": CAMERA,
            "lights": [{"type": "directional", "direction": DIRECTION}],
            "shading": {"interpolation": interpolation},
            "objects": [{"shape": "mesh", "path": str(path), "normals": "file",
                         "material": material or GREY, **obj}]}


def _ours(scene: dict) -> np.ndarray:
    from vislight.rendering.scene_view import SceneView
    from vislight.scene import parse_scene

    view = SceneView(parse_scene(scene))
    try:
        return view.image().astype(int)
    finally:
        view.close()


def _vtk_own(path, flat=False, camera=CAMERA, direction=DIRECTION, material=None, **kw):
    """VTK's own lighting of the file's scalars, pyvista as a user calls it."""
    import pyvista as pv

    m = {"ambient": 0.2, "diffuse": 0.7, "specular": 0.3, "specular_power": 20, **(material or {})}
    pl = pv.Plotter(off_screen=True, window_size=[200, 200], lighting="none")
    pl.ren_win.SetMultiSamples(0)
    pl.set_background("white")
    actor = pl.add_mesh(pv.read(path), show_scalar_bar=False, color="white", **m, **kw)
    actor.prop.interpolation = "flat" if flat else "phong"
    light = pv.Light(position=tuple(-np.asarray(direction)), focal_point=(0.0, 0.0, 0.0),
                     light_type="scene light")
    light.positional = False
    pl.add_light(light)
    cam = pl.camera
    cam.position, cam.focal_point, cam.up = camera["position"], camera["focal_point"], \
        camera["view_up"]
    cam.view_angle = camera["view_angle"]
    cam.OrthogonalizeViewUp()
    pl.renderer.ResetCameraClippingRange()
    pl.render()
    img = np.asarray(pl.screenshot(return_img=True)).astype(int)
    pl.close()
    return img


def _diff(ours, theirs):
    inside = _interior(ours, theirs)
    d = np.abs(ours - theirs).max(-1)[inside]
    return d.max(), d.mean(), int(inside.sum())


# == drawing: against VTK's own lighting ==========================================================
CASES = {
    "point scalars": ({"scalars": "Elevation"}, {"scalars": "Elevation", "cmap": "viridis"}),
    "point scalars, plasma, clim": (
        {"scalars": "Elevation", "cmap": "plasma", "clim": [-0.2, 0.5]},
        {"scalars": "Elevation", "cmap": "plasma", "clim": [-0.2, 0.5]}),
    "cell scalars, coolwarm": ({"scalars": "band", "cmap": "coolwarm"},
                               {"scalars": "band", "cmap": "coolwarm", "preference": "cell"}),
    "vectors: the magnitude": ({"scalars": "wind"}, {"scalars": "wind", "cmap": "viridis"}),
}


@pytest.mark.render
@pytest.mark.parametrize("interpolation", ["fragment", "flat"])
@pytest.mark.parametrize("case", CASES)
def test_a_mesh_files_scalars_are_lit_as_vtk_lights_them(case, interpolation, tmp_path):
    """A scene's mesh with ``scalars`` was drawn in its material colour (no such key)."""
    path = _sphere_file(tmp_path / "sphere.vtk")
    obj, kw = CASES[case]
    ours = _ours(_scene(path, interpolation, **obj))
    theirs = _vtk_own(path, flat=interpolation == "flat", **kw)
    top, mean, pixels = _diff(ours, theirs)
    assert pixels > 20000
    assert top <= 1 and mean < 0.01, (top, mean)
    # and the colours are the map's: the grey material alone would give one hue
    assert len(np.unique(ours[_interior(ours, ours)] // 16, axis=0)) > 20


@pytest.mark.render
def test_vislight_render_draws_the_scalars_of_a_scene_file(tmp_path, capfd):
    import tomli_w
    from PIL import Image
    from vislight_ui.main import main

    path = _sphere_file(tmp_path / "sphere.vtk")
    scene = tmp_path / "scalars.toml"
    # the mesh path relative to the scene file, as a user writes it
    scene.write_text(tomli_w.dumps(_scene("sphere.vtk", scalars="Elevation", cmap="magma")))
    out = tmp_path / "out.png"
    assert main(["render", str(scene), "-o", str(out)]) == 0, capfd.readouterr().err
    ours = np.asarray(Image.open(out).convert("RGB")).astype(int)
    top, mean, pixels = _diff(ours, _vtk_own(path, scalars="Elevation", cmap="magma"))
    assert pixels > 20000 and top <= 1, (top, mean)


@pytest.mark.render
def test_gouraud_lights_each_vertex_with_its_own_colour(tmp_path):
    """Lit evenly (a plane facing a directional light, no highlight), Gouraud is VTK's
    picture with colours per vertex (``interpolate_before_map=False``)."""
    import pyvista as pv

    plane = pv.Plane(i_size=1.2, j_size=1.2, i_resolution=8, j_resolution=8).triangulate()
    x, y = plane.points[:, 0], plane.points[:, 1]
    plane["wave"] = np.sin(4 * x) + y
    path = tmp_path / "plane.vtk"
    plane.save(path)
    camera = {**CAMERA, "position": [0.3, -0.4, 2.0]}
    flat_light = {**GREY, "ks": [0.0, 0.0, 0.0]}
    scene = _scene(path, "vertex", material=flat_light, scalars="wave")
    scene["camera"] = camera
    scene["lights"] = [{"type": "directional", "direction": [0.0, 0.0, -1.0]}]
    ours = _ours(scene)
    theirs = _vtk_own(path, camera=camera, direction=[0.0, 0.0, -1.0],
                      material={"specular": 0.0}, scalars="wave", interpolate_before_map=False)
    top, mean, pixels = _diff(ours, theirs)
    assert pixels > 15000 and top <= 1, (top, mean)
    # per fragment, the colour texture is looked up per fragment: another picture
    scene["shading"]["interpolation"] = "fragment"
    assert np.abs(_ours(scene) - ours).max() > 5


def _uniform_file(path, value=0.5):
    import pyvista as pv

    s = pv.Icosphere(radius=0.6, nsub=3).compute_normals(cell_normals=False)
    s["same"] = np.full(s.n_points, value)
    s.save(path)
    return path


@pytest.mark.render
@pytest.mark.parametrize("model", ["lambert", "phong", "blinn-phong", "lecture"])
def test_the_data_colour_stands_in_for_the_colour_of_ka_and_kd(model, tmp_path):
    """Every model and interpolation: one value everywhere (one colour c) draws as the
    material ``ka * c``, ``kd * c`` without data (the highlight stays ks's)."""
    path = _uniform_file(tmp_path / "same.vtk")
    data = {"scalars": "same", "cmap": "viridis", "clim": [0.0, 1.0]}
    # an ambient-only picture shows c itself: I = c * ka * Ia with ka = Ia = 1
    shown = _ours({**_scene(path, material={**GREY, "ka": [1.0, 1.0, 1.0]}, **data),
                   "shading": {"terms": ["ambient"]}})
    inside = _interior(shown, shown)
    c = np.median(shown[inside], axis=0) / 255
    assert np.abs(shown[inside] / 255 - c).max() <= 1 / 255
    import matplotlib

    assert np.abs(c - matplotlib.colormaps["viridis"](0.5)[:3]).max() < 2.5 / 255
    tinted = {**GREY, "ka": list(np.multiply(GREY["ka"], c)), "kd": list(np.multiply(GREY["kd"], c))}
    for interpolation in ("flat", "vertex", "fragment"):
        with_data = _scene(path, interpolation, **data)
        without = _scene(path, interpolation, material=tinted)
        for s in (with_data, without):
            s["shading"]["model"] = model
        ours, folded = _ours(with_data), _ours(without)
        top, mean, pixels = _diff(ours, folded)
        assert pixels > 20000 and top <= 1, (model, interpolation, top, mean)


@pytest.mark.render
def test_the_colormap_and_clim_are_matplotlibs_table(tmp_path):
    """Cells of known values, ambient only: each shows matplotlib's colour of its bin."""
    import matplotlib
    import pyvista as pv

    plane = pv.Plane(i_size=2.0, j_size=0.5, i_resolution=4, j_resolution=1)
    order = np.argsort(plane.cell_centers().points[:, 0])  # left to right
    values = np.empty(4)
    values[order] = [0.5, 1.5, 2.5, 3.5]  # the middle of bins 32, 96, 160, 224 of 256
    plane.cell_data["step"] = values
    path = tmp_path / "steps.vtk"
    plane.save(path)
    scene = _scene(path, material={**GREY, "ka": [1.0, 1.0, 1.0]}, scalars="step",
                   cmap="plasma", clim=[0.0, 4.0])
    scene["shading"]["terms"] = ["ambient"]
    scene["camera"] = {**CAMERA, "position": [0.0, 0.0, 4.0]}
    img = _ours(scene)
    row = img[100]
    xs = np.flatnonzero(row.sum(-1) < 750)
    table = matplotlib.colormaps["plasma"].resampled(256)
    for k, b in enumerate((32, 96, 160, 224)):
        x = xs[0] + int((k + 0.5) * len(xs) / 4)
        assert np.abs(row[x] - 255 * np.asarray(table(b)[:3])).max() <= 1, (k, row[x])
    # clim widened: the same cells fall into the lower half of the map
    scene["objects"][0]["clim"] = [0.0, 8.0]
    assert np.abs(_ours(scene)[100][xs[-1] - 5] - 255 * np.asarray(table(112)[:3])).max() <= 1


# == reading: the arrays follow the faces ==========================================================
def _write_legacy(path, points, polys, point_data=None, cell_data=None):
    """A legacy ASCII VTK polydata file, written by hand (no VTK writer)."""
    lines = ["# vtk DataFile Version 3.0", "vislight test", "ASCII", "DATASET POLYDATA",
             f"POINTS {len(points)} float", *(" ".join(map(str, p)) for p in points),
             f"POLYGONS {len(polys)} {sum(len(f) + 1 for f in polys)}",
             *(" ".join(map(str, [len(f), *f])) for f in polys)]
    for kind, n, arrays in (("POINT_DATA", len(points), point_data),
                            ("CELL_DATA", len(polys), cell_data)):
        if arrays:
            lines.append(f"{kind} {n}")
            for name, values in arrays.items():
                lines += [f"SCALARS {name} float 1", "LOOKUP_TABLE default",
                          " ".join(map(str, values))]
    path.write_text("\n".join(lines) + "\n")
    return path


def test_cell_data_follows_the_triangulation_and_the_faces_dropped(tmp_path):
    """A quad's value goes to both its triangles; a zero-area face takes its value along."""
    from vislight.mesh.read import read_mesh

    points = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [2, 0, 0], [2, 1, 0], [3, 0, 0]]
    polys = [[0, 1, 2, 3], [1, 4, 5, 2], [4, 6, 6]]  # two quads, a degenerate triangle
    path = _write_legacy(tmp_path / "quads.vtk", points, polys,
                         point_data={"x": [p[0] for p in points]},
                         cell_data={"id": [10, 20, 30]})
    mesh = read_mesh(path)
    assert mesh.n_faces == 4
    ids = mesh.info["cell_data"]["id"]
    centres = mesh.points[mesh.faces].mean(axis=1)
    # each triangle carries the value of the quad it lies in
    assert np.array_equal(ids, np.where(centres[:, 0] < 1, 10, 20))
    assert np.array_equal(mesh.info["point_data"]["x"], mesh.points[:, 0])


def test_cell_data_of_triangles_after_vertex_cells_is_the_triangles(tmp_path):
    """A polydata's cell data holds its vertex cells first: the triangles' rows follow."""
    from vislight.mesh.read import read_mesh

    path = tmp_path / "verts.vtk"
    path.write_text("# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\n"
                    "POINTS 4 float\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n"
                    "VERTICES 2 4\n1 0\n1 3\n"
                    "POLYGONS 2 8\n3 0 1 2\n3 1 3 2\n"
                    "CELL_DATA 4\nSCALARS id float 1\nLOOKUP_TABLE default\n5 6 7 8\n")
    mesh = read_mesh(path)
    assert mesh.n_faces == 2 and mesh.info["cell_data"]["id"].tolist() == [7, 8]


def test_cell_data_of_faces_dropped_for_zero_area(tmp_path):
    from vislight.mesh.read import read_mesh

    points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [2, 2, 0]]
    polys = [[0, 1, 2], [1, 3, 2], [0, 3, 4]]  # the last is flat: 0, 3 and 4 on a line
    path = _write_legacy(tmp_path / "flat.vtk", points, polys, cell_data={"id": [1, 2, 3]})
    mesh = read_mesh(path)
    assert any("zero area" in w for w in mesh.info["warnings"])
    assert mesh.info["cell_data"]["id"].tolist() == [1, 2]


def test_the_read_cache_counts_the_arrays_and_hands_out_copies(tmp_path):
    from vislight.mesh import read

    n = 2000
    points = np.c_[np.arange(n), np.arange(n) % 7, np.zeros(n)].tolist()
    polys = [[i, i + 1, i + 2] for i in range(0, n - 2, 2)]
    path = _write_legacy(tmp_path / "strip.vtk", points, polys,
                         point_data={"a": range(n), "b": range(n)}, cell_data={"c": range(len(polys))})
    mesh = read.read_mesh(path)
    arrays = sum(a.nbytes for k in read.DATA_KEYS for a in mesh.info[k].values())
    assert arrays > 0
    geometry = mesh.points.nbytes + mesh.faces.nbytes
    assert read._nbytes(mesh) == geometry + arrays
    mesh.info["point_data"]["a"][:] = -1  # the caller's copy
    assert read.read_mesh(path).info["point_data"]["a"][5] == 5
    assert read.file_arrays(path) == {"point_data": ["a", "b"], "cell_data": ["c"]}


def test_computed_normals_keep_each_corners_own_data():
    """Welding merges coincident vertices whose data differ (a seam): the vertex is split
    again by them, so every corner keeps its vertex's value."""
    from vislight.core.geometry import TriMesh, build
    from vislight.normals.computed import compute_normals
    from vislight.scene.schema import SceneObject

    m = build(SceneObject(shape="sphere"), 16)  # a seam: theta = 0 and 2 pi, same points
    ident = np.arange(m.n_points, dtype=float)
    mesh = TriMesh(m.points, m.faces, None, {"point_data": {"id": ident}})
    out = compute_normals(mesh, "angle", 30.0)
    got = out.info["point_data"]["id"][out.faces]
    assert np.array_equal(got, ident[m.faces])  # corner by corner
    assert np.allclose(out.points[out.faces], m.points[m.faces])
    plain = compute_normals(TriMesh(m.points, m.faces), "angle", 30.0)
    assert out.n_points > plain.n_points  # the seam split again
    # the normals are those of the welded mesh: the shading does not change
    assert np.allclose(out.normals[out.faces], plain.normals[plain.faces])


# == errors: one line, the file and the field =====================================================
def _error(scene: dict, base=None) -> str:
    from vislight.core.errors import VislightError
    from vislight.rendering.preflight import check_scene
    from vislight.scene import parse_scene

    with pytest.raises(VislightError) as info:
        check_scene(parse_scene(scene, "x.toml"), "x.toml", base)
    return info.value.one_line()


def test_errors_name_the_file_and_the_field(tmp_path):
    path = _write_legacy(tmp_path / "tri.vtk", [[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]],
                         point_data={"height": [0, 1, 2]}, cell_data={"face_id": [7]})
    one = {"shape": "mesh", "path": str(path)}
    cases = [
        ({**one, "scalars": "heigth"}, "[[objects]][0].scalars",
         'has no array "heigth" (point arrays: height; cell arrays: face_id)'),
        ({"shape": "sphere", "scalars": "height"}, "[[objects]][0].scalars", 'needs shape = "mesh"'),
        ({**one, "scalars": "height", "cmap": "viridi"}, "[[objects]][0].cmap",
         'unknown colormap "viridi"; did you mean "viridis"?'),
        ({**one, "scalars": "height", "clim": [3, 1]}, "[[objects]][0].clim", "lo < hi"),
        ({**one, "scalars": "height", "clim": [1, 1]}, "[[objects]][0].clim", "lo < hi"),
        ({**one, "scalars": "height", "clim": [float("nan"), 1]}, "[[objects]][0].clim",
         "expected a finite number, got nan"),
        ({**one, "scalars": "height", "clim": [0, 1, 2]}, "[[objects]][0].clim", "expected 2 numbers"),
        ({**one, "cmap": "plasma"}, "[[objects]][0].cmap", "only used with scalars"),
        ({**one, "scalars": 3}, "[[objects]][0].scalars", "a string"),
    ]
    for obj, field, text in cases:
        line = _error({"objects": [obj]})
        assert line.startswith(f"x.toml: {field}: ") and text in line, line
        assert "\n" not in line


def test_vislight_render_refuses_a_missing_array_in_one_line(tmp_path, capfd):
    import tomli_w
    from vislight_ui.main import main

    _write_legacy(tmp_path / "tri.vtk", [[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]],
                  point_data={"height": [0, 1, 2]})
    scene = tmp_path / "s.toml"
    scene.write_text(tomli_w.dumps({"objects": [{"shape": "mesh", "path": "tri.vtk",
                                                 "scalars": "Height"}]}))
    out = tmp_path / "o.png"
    assert main(["render", str(scene), "-o", str(out)]) == 2
    err = capfd.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"error: {scene}: [[objects]][0].scalars: "), err
    assert '"Height"' in err[0] and "point arrays: height" in err[0]
    assert not out.exists()


def test_an_array_with_no_finite_value_and_a_ply_without_arrays_say_why(tmp_path):
    path = _write_legacy(tmp_path / "nan.vtk", [[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]],
                         point_data={"empty": ["nan", "nan", "nan"]})
    line = _error({"objects": [{"shape": "mesh", "path": str(path), "scalars": "empty"}]})
    assert 'the array "empty" holds no finite value' in line
    ply = tmp_path / "t.ply"
    ply.write_text("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                   "property float z\nproperty float height\nelement face 1\n"
                   "property list uchar int vertex_indices\nend_header\n"
                   "0 0 0 1\n1 0 0 2\n0 1 0 3\n3 0 1 2\n")
    line = _error({"objects": [{"shape": "mesh", "path": str(ply), "scalars": "height"}]})
    assert "has no data arrays to colour by" in line and "VTK's PLY reader keeps only" in line


def test_a_scene_with_scalars_saves_and_loads_back(tmp_path):
    from vislight.scene import SceneDocument, load_scene, parse_scene

    path = _write_legacy(tmp_path / "tri.vtk", [[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]],
                         point_data={"height": [0, 1, 2]})
    scene = parse_scene({"objects": [{"shape": "mesh", "path": str(path), "scalars": "height",
                                      "cmap": "cividis", "clim": [0, 4]}]})
    doc = SceneDocument(scene)
    doc.save(tmp_path / "s.toml")
    back = load_scene(tmp_path / "s.toml").objects[0]
    assert (back.scalars, back.cmap, back.clim) == ("height", "cividis", [0.0, 4.0])


# == the GUI ========================================================================================
def _hues(img: np.ndarray, mask) -> int:
    return len(np.unique(img[mask] // 24, axis=0))


@pytest.mark.gui
def test_the_scene_panel_colours_a_mesh_by_an_array_and_undo_brings_the_material_back(
        gui_window, qtbot, tmp_path):
    path = _sphere_file(tmp_path / "sphere.vtk")
    scene = _scene(path)
    scene["window"]["size"] = [320, 240]
    scene["objects"][0]["material"] = {**GREY, "kd": [0.8, 0.8, 0.8]}
    win = gui_window(scene)
    vp, rows = win.viewport, win.scene_panel.data_colors
    combo = rows.scalars
    assert [combo.itemText(i) for i in range(combo.count())] == [
        "material colour", "Elevation", "wind", "band"]
    assert not rows.cmap.isEnabled()
    before = vp.image()
    mask = without_handles(win, _interior(before.astype(int), before.astype(int)), False)
    assert mask.sum() > 5000 and _hues(before, mask) < 12  # grey, shaded
    steps = len(win.doc._undo)
    choose(qtbot, combo, "Elevation")
    assert win.doc.scene.objects[0].scalars == "Elevation"
    assert len(win.doc._undo) == steps + 1  # one undo step
    coloured = vp.image()
    assert _hues(coloured, mask) > 25
    chroma = coloured[mask].astype(int).max(-1) - coloured[mask].astype(int).min(-1)
    assert np.median(chroma) > 60  # viridis's colours, not grey
    bar = next(ov for ov in vp.view.overlays if type(ov).__name__ == "ColorBar")
    assert bar.index == 0 and bar.bar.GetVisibility() and bar.bar.GetTitle() == "Elevation"
    assert rows.cmap.isEnabled()
    choose(qtbot, rows.cmap, "plasma")
    assert win.doc.scene.objects[0].cmap == "plasma"
    plasma = vp.image()
    assert np.abs(plasma[mask].astype(int) - coloured[mask].astype(int)).max() > 40
    choose(qtbot, combo, "band")  # a cell array (the arrow keys pass "wind": a step too)
    assert win.doc.scene.objects[0].scalars == "band"
    assert np.abs(vp.image()[mask].astype(int) - plasma[mask].astype(int)).max() > 40
    assert len(win.doc._undo) == steps + 4
    for _ in range(4):
        win.undo_action.trigger()
    assert win.doc.scene.objects[0].scalars is None and win.doc.scene.objects[0].cmap is None
    assert combo.currentText() == "material colour"
    after = vp.image()
    assert np.abs(after.astype(int) - before.astype(int))[mask].max() <= 1
    assert not bar.bar.GetVisibility()
    choose(qtbot, combo, "Elevation")
    choose(qtbot, combo, "material colour")  # back: cmap and clim go with the array
    assert win.doc.scene.objects[0].scalars is None
    assert np.abs(vp.image().astype(int) - before.astype(int))[mask].max() <= 1

"""The input side: the whole bad-input corpus through every entry point, limits.

Every command that reads a scene (render, compare, normals, transforms, run, gui, paraview) goes
through :func:`vislight.rendering.preflight.load_checked`; each corpus file must give the same
one line and exit 2 through each of them, in-process and (a sample of every class) as a
real subprocess. Then the inputs the corpus cannot hold as files: FIFOs, /dev/zero, a 50 MB
path, a BOM, an empty file; and the limits themselves (triangle budget, nesting, ranges).
"""

from __future__ import annotations

import os
import subprocess
import sys
import warnings
from pathlib import Path

import pytest
from test_bad_input import CORPUS, SCENES, check_error

VISLIGHT = Path(sys.executable).parent / "vislight"
GOOD = '[window]\nsize = [200, 150]\n[[objects]]\nresolution = 16\n'


def argv_for(command: str, scene: str, out: Path) -> list[str]:
    """The command line of one entry point, writing (if it ever did) into ``out``."""
    return {
        "render": ["render", scene, "-o", str(out / "o.png")],
        "compare": ["compare", scene, "--heatmap", str(out / "h.png")],
        "normals": ["normals", scene, "-o", str(out / "n.png")],
        "transforms": ["transforms", scene, "--quick", "-o", str(out / "t")],
        "run": ["run", "--headless", scene, "-o", str(out / "r")],
        "gui": ["gui", scene, "--screenshot", str(out / "g.png")],
        "paraview": ["paraview", scene, "-o", str(out / "p.py")],
    }[command]


#: (the GUI's needs the X server: marked gui, so the no-OpenGL run leaves it out)
ENTRY_POINTS = ["render", "compare", "normals", "transforms", "run",
                pytest.param("gui", marks=pytest.mark.gui), "paraview"]


@pytest.mark.parametrize("command", ENTRY_POINTS)
def test_the_whole_corpus_through_every_entry_point(command, tmp_path, capfd):
    """In-process: every corpus file, every entry point: one line, exit 2, nothing written."""
    from vislight_ui.main import main

    failures = []
    for path in SCENES:
        out = tmp_path / path.stem
        out.mkdir()
        before = path.read_bytes()
        rc = main(argv_for(command, str(path), out))
        err = capfd.readouterr().err
        try:
            check_error(path, rc, err, out, before)
        except AssertionError as exc:
            failures.append(f"{path.name}: {exc}")
    assert not failures, f"{len(failures)} of {len(SCENES)} mishandled:\n" + "\n".join(failures)


#: one corpus file per class of bad input (and a few older ones)
SAMPLE = ["resolution_inf", "shininess_huge_int", "nested_600", "preset_list",
          "light_specular_1e39", "light_position_1e20", "zero_width_space_bare_key",
          "long_string_value", "budget_eight_spheres", "mesh_huge_grid_vtk",
          "mesh_huge_points_vtp", "mesh_index_zero_obj", "mesh_overflow_double_ply",
          "mesh_truncated_vtk", "mesh_symlink_loop", "mesh_dev_zero", "mesh_path_too_long",
          "light_on_surface", "sphere_radius_zero", "plane_negative_size"]


def _subprocess(argv: list[str], cwd: Path, timeout: float = 120, **env) -> subprocess.CompletedProcess:
    environ = {k: v for k, v in os.environ.items() if k != "VISLIGHT_TRACEBACK"}
    environ.update(env)
    return subprocess.run([str(VISLIGHT), *argv], capture_output=True, text=True,
                          timeout=timeout, env=environ, cwd=cwd)


@pytest.mark.parametrize("name", SAMPLE)
def test_a_sample_of_every_class_as_a_real_subprocess(name, tmp_path):
    path = CORPUS / "scenes" / f"{name}.toml"
    out = tmp_path / "out"
    out.mkdir()
    proc = _subprocess(argv_for("render", str(path), out), tmp_path)
    check_error(path, proc.returncode, proc.stderr, out, path.read_bytes())


@pytest.mark.parametrize("command", ["compare", "normals", "transforms", "run",
                                     pytest.param("gui", marks=pytest.mark.gui), "paraview"])
def test_the_scenes_run_and_gui_used_to_draw_are_refused_by_real_subprocesses(command, tmp_path):
    """A light on the surface, a sphere of radius 0, a plane of negative size: every command."""
    for name in ("light_on_surface", "sphere_radius_zero", "plane_negative_size",
                 "mesh_huge_grid_vtk"):
        path = CORPUS / "scenes" / f"{name}.toml"
        out = tmp_path / name
        out.mkdir()
        proc = _subprocess(argv_for(command, str(path), out), tmp_path)
        check_error(path, proc.returncode, proc.stderr, out, path.read_bytes())


# -- inputs the corpus cannot hold as files ------------------------------------------------

def _one_line(rc: int, err: str, *parts: str) -> str:
    lines = err.strip("\n").splitlines()
    assert rc == 2 and len(lines) == 1 and "Traceback" not in err, err
    for part in parts:
        assert part in lines[0], lines[0]
    return lines[0]


@pytest.mark.parametrize("command", ["render", pytest.param("gui", marks=pytest.mark.gui)])
def test_a_fifo_as_the_scene_is_refused_at_once(command, tmp_path):
    fifo = tmp_path / "scene.toml"
    os.mkfifo(fifo)
    out = tmp_path / "out"
    out.mkdir()
    proc = _subprocess(argv_for(command, str(fifo), out), tmp_path, timeout=60)
    _one_line(proc.returncode, proc.stderr, f"error: {fifo}: is a FIFO (named pipe), "
              "not a regular file")
    assert list(out.iterdir()) == []


def test_a_fifo_as_a_mesh_is_refused_at_once(tmp_path):
    os.mkfifo(tmp_path / "m.ply")
    scene = tmp_path / "s.toml"
    scene.write_text('[[objects]]\nshape = "mesh"\npath = "m.ply"\n')
    proc = _subprocess(["render", str(scene), "-o", str(tmp_path / "o.png")], tmp_path, timeout=60)
    _one_line(proc.returncode, proc.stderr, "[[objects]][0].path", "is a FIFO")


@pytest.mark.parametrize("path,want", [("/dev/zero", "is a character device"),
                                       ("/dev/null", "is a character device"),
                                       ("/", "is a folder"),
                                       ("/proc/self/mem", "no permission")])
def test_devices_and_folders_as_the_scene(path, want, tmp_path, capfd):
    from vislight_ui.main import main

    if path == "/proc/self/mem" and os.geteuid() == 0:
        want = "not a regular file" if not Path(path).is_file() else ""
    rc = main(["render", path, "-o", str(tmp_path / "o.png")])
    _one_line(rc, capfd.readouterr().err, f"error: {path}: ", want)


def test_a_symlink_loop_as_the_scene(tmp_path, capfd):
    from vislight_ui.main import main

    (tmp_path / "a.toml").symlink_to("b.toml")
    (tmp_path / "b.toml").symlink_to("a.toml")
    rc = main(["render", str(tmp_path / "a.toml")])
    _one_line(rc, capfd.readouterr().err, "a symlink loop")


def test_a_50_mb_path_gives_a_short_line(tmp_path, capfd):
    from vislight_ui.main import main

    rc = main(["render", "x" * 50_000_000 + ".toml"])
    line = _one_line(rc, capfd.readouterr().err, "too long")
    assert len(line) < 700


def test_a_50_mb_value_gives_a_short_line(tmp_path, capfd):
    from vislight_ui.main import main

    scene = tmp_path / "s.toml"
    scene.write_text(GOOD)
    rc = main(["render", str(scene), "--set", "shading.model=" + "p" * 5_000_000])
    line = _one_line(rc, capfd.readouterr().err, "[shading].model")
    assert len(line) < 700


def test_a_scene_over_the_size_limit(tmp_path, capfd):
    from vislight_ui.main import main

    from vislight.scene.load import MAX_SCENE_BYTES

    scene = tmp_path / "s.toml"
    scene.write_text(GOOD + "#" * MAX_SCENE_BYTES)
    rc = main(["render", str(scene)])
    _one_line(rc, capfd.readouterr().err, "larger than the limit")


def test_a_utf8_bom_is_skipped(tmp_path):
    from vislight.rendering.preflight import load_checked

    scene = tmp_path / "s.toml"
    scene.write_bytes(b"\xef\xbb\xbf" + GOOD.encode())
    loaded, warns = load_checked(scene)
    assert loaded.window.size == [200, 150] and warns == []
    scene.write_bytes(b"\xef\xbb\xbf[window]\nsizee = [200, 150]\n")
    with pytest.raises(Exception, match='unknown key "sizee"; did you mean "size"'):
        load_checked(scene)


@pytest.mark.parametrize("text", ["", "\n\n", "# only a comment\n"])
def test_an_empty_scene_file_warns(text, tmp_path, capfd):
    from vislight.rendering.preflight import load_checked

    scene = tmp_path / "s.toml"
    scene.write_text(text)
    _, warns = load_checked(scene)
    assert len(warns) == 1 and "empty" in warns[0]


@pytest.mark.render
def test_an_empty_scene_file_renders_the_defaults_with_a_warning(tmp_path, capfd):
    from vislight_ui.main import main

    scene = tmp_path / "s.toml"
    scene.write_text("")
    rc = main(["render", str(scene), "--size", "64x48", "-o", str(tmp_path / "o.png")])
    err = capfd.readouterr().err.splitlines()
    assert rc == 0 and err == [f"warning: {scene}: the file is empty (it sets nothing): "
                               "drawing the default scene"]


def test_transforms_on_a_scene_without_objects(tmp_path, capfd):
    from vislight_ui.main import main

    scene = tmp_path / "s.toml"
    scene.write_text("objects = []\n")
    out = tmp_path / "charts"
    rc = main(["transforms", str(scene), "--quick", "--no-images", "-o", str(out)])
    _one_line(rc, capfd.readouterr().err, f"error: {scene}: objects: ", "has none")
    assert not out.exists(), "an empty output folder was left"


@pytest.mark.parametrize("value", ["[1,2]", "{a=1}", "3", "true"])
def test_a_preset_override_that_is_not_a_name(value, tmp_path, capfd):
    from vislight_ui.main import main

    scene = tmp_path / "s.toml"
    scene.write_text(GOOD)
    rc = main(["render", str(scene), "--set", f"objects.0.material.preset={value}"])
    _one_line(rc, capfd.readouterr().err, "[[objects]][0].material.preset",
              "expected the name of a preset")


def test_a_deeply_nested_override(tmp_path, capfd):
    from vislight_ui.main import main

    scene = tmp_path / "s.toml"
    scene.write_text(GOOD)
    rc = main(["render", str(scene), "--set", "light.position=" + "[" * 900 + "]" * 900])
    _one_line(rc, capfd.readouterr().err, "--set light.position", "nested")


# -- the limits -------------------------------------------------------------------------

def test_the_triangle_budget_counts_the_whole_scene(tmp_path, monkeypatch):
    from vislight.core.errors import SceneError
    from vislight.core.geometry import sphere
    from vislight.rendering.preflight import load_checked

    one = sphere(resolution=32).n_faces
    scene = tmp_path / "s.toml"
    scene.write_text("[[objects]]\nresolution = 32\n" * 3)
    monkeypatch.setenv("VISLIGHT_MAX_TRIANGLES", str(3 * one))
    load_checked(scene)  # exactly at the budget: fine
    monkeypatch.setenv("VISLIGHT_MAX_TRIANGLES", str(3 * one - 1))
    with pytest.raises(SceneError, match=r"\[\[objects\]\]\[2\].resolution: the scene would have"):
        load_checked(scene)
    with pytest.raises(SceneError, match=r"\[\[objects\]\]\[1\].resolution"):
        load_checked(scene, ["objects.1.resolution=2048"])


def test_the_budget_counts_meshes_with_shapes(tmp_path, monkeypatch):
    import pyvista as pv

    from vislight.core.errors import SceneError
    from vislight.core.geometry import sphere
    from vislight.rendering.preflight import load_checked

    mesh = pv.Sphere(theta_resolution=24, phi_resolution=16)
    mesh.save(tmp_path / "m.ply")
    scene = tmp_path / "s.toml"
    scene.write_text('[[objects]]\nresolution = 16\n[[objects]]\nshape = "mesh"\npath = "m.ply"\n')
    monkeypatch.setenv("VISLIGHT_MAX_TRIANGLES", str(mesh.n_cells + sphere(resolution=16).n_faces))
    load_checked(scene)
    monkeypatch.setenv("VISLIGHT_MAX_TRIANGLES", str(mesh.n_cells + 10))
    with pytest.raises(SceneError, match=r"\[\[objects\]\]\[1\].path: the scene would have"):
        load_checked(scene)


def test_the_budget_is_checked_before_anything_is_built(tmp_path, monkeypatch):
    """Eight spheres at 2048 are refused without building a single vertex."""
    from vislight.core import geometry
    from vislight.core.errors import SceneError
    from vislight.rendering.preflight import load_checked

    def no_build(*_a, **_k):
        raise AssertionError("a shape was built")

    monkeypatch.setattr(geometry, "sphere", no_build)
    with pytest.raises(SceneError, match="VISLIGHT_MAX_TRIANGLES"):
        load_checked(CORPUS / "scenes" / "budget_eight_spheres.toml")


@pytest.mark.parametrize("shape", ["sphere", "cylinder", "cone", "torus", "plane"])
def test_the_triangle_estimate_is_what_is_built(shape):
    from vislight.core.geometry import build, estimate_triangles
    from vislight.scene import SceneObject

    for kw in ({}, {"radius": 0.1, "height": 3.0, "size": [3.0, 0.2], "tube_radius": 0.05}):
        for res in (3, 4, 7, 16, 33, 64):
            obj = SceneObject(shape=shape, resolution=res, **kw)
            assert build(obj).n_faces <= estimate_triangles(obj, res) <= build(obj).n_faces + 8


@pytest.mark.parametrize("angle,ok", [(0.5, True), (179.0, True), (0.49, False), (179.01, False)])
def test_view_angle_bounds_are_inclusive_as_documented(angle, ok):
    from vislight.core.errors import SceneError
    from vislight.scene import parse_scene

    doc = (Path(__file__).parent.parent / "docs" / "scene-format.md").read_text()
    assert "| `view_angle` | `30.0` | degrees, 0.5..179 (inclusive) |" in doc
    if ok:
        assert parse_scene({"camera": {"view_angle": angle}}).camera.view_angle == angle
    else:
        with pytest.raises(SceneError, match="view_angle"):
            parse_scene({"camera": {"view_angle": angle}})


def test_documented_ranges_match_the_schema():
    """Every `a..b` range in docs/scene-format.md is the schema's: both ends in, beyond out."""
    from vislight.core.errors import SceneError
    from vislight.scene import parse_scene
    from vislight.scene.schema import MAX_COLOR, MAX_COORD

    cases = [({"light": {"specular": [MAX_COLOR, 0, 0]}}, {"light": {"specular": [MAX_COLOR * 1.01, 0, 0]}}),
             ({"light": {"position": [MAX_COORD, 0, 0]}}, {"light": {"position": [MAX_COORD * 1.01, 0, 0]}}),
             ({"window": {"background": [0, 0, MAX_COLOR]}}, {"window": {"background": [0, 0, -0.1]}}),
             ({"window": {"size": [16, 8192]}}, {"window": {"size": [15, 8192]}}),
             ({"objects": [{"resolution": 2048}]}, {"objects": [{"resolution": 2049}]}),
             ({"objects": [{"radius": 1e6}]}, {"objects": [{"radius": 1.01e6}]}),
             ({"objects": [{"material": {"shininess": 10000}}]},
              {"objects": [{"material": {"shininess": 10001}}]})]
    for good, bad in cases:
        parse_scene(good)
        with pytest.raises(SceneError):
            parse_scene(bad)
    doc = (Path(__file__).parent.parent / "docs" / "scene-format.md").read_text()
    for text in ("-1e12..1e12", "0..1e6", "16..8192", "3..2048", "0..1e6 (radius)", "0 < shininess <= 10000"):
        assert text in doc, text


def test_error_lines_clip_and_escape_user_text():
    from vislight.core.errors import MAX_ECHO, VislightError, clip, visible

    assert visible("posi\u200btion") == "posi\\u200btion" and visible("a b") == "a b"
    assert clip("x" * 10_000).count("x") == MAX_ECHO - 1
    line = VislightError("m" * 10_000, "f" * 10_000, "k\u200b" * 10_000).one_line()
    assert len(line) < 4 * MAX_ECHO + 10 and "\u200b" not in line


@pytest.mark.render
def test_huge_but_allowed_values_print_no_numpy_warning(tmp_path):
    """A light at the edge of the range, a big but allowed scale: no RuntimeWarning on stderr."""
    scene = tmp_path / "s.toml"
    scene.write_text(GOOD + "[objects.transform]\nscale = [1e5, 1e-5, 1]\n"
                     "[light]\nposition = [1e12, -1e12, 1e12]\n")
    proc = _subprocess(["render", str(scene), "-o", str(tmp_path / "o.png")], tmp_path)
    assert proc.returncode == 0 and proc.stderr == "", proc.stderr


@pytest.mark.render
def test_a_light_at_the_edge_of_the_range_renders_as_the_reference_does(tmp_path):
    """Positions up to 1e12 hold in float32: the render stays within a few 1/255 of exact."""
    import json

    scene = tmp_path / "s.toml"
    scene.write_text('[window]\nsize = [160, 120]\n[[objects]]\nresolution = 32\n'
                     "[light]\nposition = [1e12, 1e12, 1e12]\n")
    proc = _subprocess(["compare", str(scene), "--json", "--no-terms"], tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout)["error_mean"] < 2.0


def test_numpy_warnings_are_silenced_inside_the_checks():
    import numpy as np

    from vislight.mesh.checks import check_mesh

    pts = np.array([[0, 0, 0], [3e38, 0, 0], [0, 3e38, 0]], float)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_mesh(pts, np.array([[0, 1, 2]]), None, "t.obj", 10)

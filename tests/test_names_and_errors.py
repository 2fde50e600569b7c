"""A shipped scene's name wherever a scene path is taken; what needs no VTK imports none;
the errors of the API's edges (issue 24, section 5)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import vislight as vl
from vislight.core.errors import SceneError, VislightError
from vislight.core.resources import SCENES_DIR, find_scene, shipped_scenes

PY = sys.executable
SHIPPED = sorted(p.stem for p in SCENES_DIR.glob("*.toml"))
SMALL_SCENE = '[window]\nsize = [64, 48]\n[[objects]]\nshape = "cone"\n'


def _vislight(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    """``python -m vislight ARGS`` (the core commands); ``gui`` through the console script."""
    command = [str(Path(PY).parent / "vislight")] if args[0] == "gui" else [PY, "-m", "vislight"]
    return subprocess.run([*command, *args], cwd=cwd, capture_output=True, text=True,
                          timeout=300)


# -- find_scene: the one place a name becomes a file ------------------------------------------
def test_a_bare_name_is_a_shipped_scene_and_a_file_there_wins(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert shipped_scenes() == SHIPPED == vl.examples.scenes()
    assert find_scene("three_spheres") == SCENES_DIR / "three_spheres.toml"
    assert find_scene("cone.toml") == SCENES_DIR / "cone.toml"
    assert find_scene(Path("cone")) == SCENES_DIR / "cone.toml"
    shipped = vl.load_scene("three_spheres")
    assert shipped == vl.examples.scene("three_spheres")
    (tmp_path / "three_spheres").write_text(SMALL_SCENE)  # the working folder's file wins
    assert find_scene("three_spheres") == Path("three_spheres")
    mine = vl.load_scene("three_spheres")
    assert mine.window.size == [64, 48] and mine != shipped
    (tmp_path / "cone").mkdir()  # whatever is there wins, and reading says what it is
    with pytest.raises(SceneError, match=r"^cone: is a folder"):
        vl.load_scene("cone")
    # a path with a folder in it, or another suffix, is never a shipped name
    with pytest.raises(SceneError, match=r"^sub/cone\.toml: no such file$"):
        vl.load_scene("sub/cone.toml")
    with pytest.raises(SceneError, match=r"^cone\.txt: no such file$"):
        vl.load_scene("cone.txt")


def test_an_unknown_name_says_no_such_file_or_shipped_scene_and_lists_them(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(SceneError) as err:
        vl.load_scene("three_sphere")
    msg = str(err.value)
    assert msg.startswith('three_sphere: no such file or shipped scene; did you mean '
                          '"three_spheres"? (shipped scenes: ')
    assert all(name in msg for name in SHIPPED) and "\n" not in msg
    with pytest.raises(SceneError, match=r"^zzz: no such file or shipped scene \(shipped"):
        vl.load_scene("zzz")


def test_ints_and_other_types_are_refused_naming_the_argument():
    """load_scene(42) stat'ed and read file descriptor 42."""
    with pytest.raises(TypeError, match=r"^load_scene: path: expected a scene file's path "
                                        r"\(str or os\.PathLike\) .*got int 42$"):
        vl.load_scene(42)  # type: ignore[arg-type]
    with pytest.raises(TypeError, match=r"^load_scene: path: .*got bytes"):
        vl.load_scene(b"cone.toml")  # type: ignore[arg-type]
    for call in (vl.render, vl.render_reference, vl.compare):
        with pytest.raises(TypeError, match=rf"^{call.__name__}: scene_or_path: expected a "
                                            r"vislight\.scene\.Scene, .* got int$"):
            call(0)  # type: ignore[arg-type]
    from vislight.scene.load import read_scene

    with pytest.raises(TypeError, match=r"^path: expected"):
        read_scene(0)  # type: ignore[arg-type]  # fd 0 is stdin: it was read


def test_scene_error_is_a_value_error_and_still_one_line(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[light]\nposition = [1, 2]\n")
    with pytest.raises(ValueError) as err:  # what a pyvista user catches for a bad value
        vl.load_scene(bad)
    assert isinstance(err.value, SceneError) and isinstance(err.value, VislightError)
    assert str(err.value) == f"{bad}: [light].position: expected 3 numbers, got 2"
    # the CLI still prints it as one line, exit 2 (not a traceback from a ValueError path)
    res = _vislight("render", str(bad), "-o", str(tmp_path / "x.png"), cwd=tmp_path)
    assert res.returncode == 2 and res.stderr == f"error: {err.value}\n", res.stderr


# -- the commands and the API take the names -----------------------------------------------------
@pytest.mark.render
def test_render_compare_and_run_take_a_shipped_name(tmp_path):
    res = _vislight("render", "three_spheres", "--size", "120x60", "-o", "a.png", cwd=tmp_path)
    assert res.returncode == 0, res.stderr
    cli = np.asarray(Image.open(tmp_path / "a.png").convert("RGB"))
    with pytest.warns(UserWarning):  # the scene's known failure regimes, as the CLI warns
        api = vl.render("three_spheres", size=(120, 60))
    assert np.array_equal(cli, api)
    res = _vislight("compare", "cone", "--size", "80x60", "--no-terms", "--json", cwd=tmp_path)
    assert res.returncode == 0, res.stderr
    figures = json.loads(res.stdout)
    assert figures["scene"] == str(SCENES_DIR / "cone.toml") and figures["error_mean"] < 1.0
    assert vl.compare("cone", size=(80, 60), terms=False)["error_mean"] == figures["error_mean"]
    res = _vislight("run", "cone", "--headless", "-o", "OUT", cwd=tmp_path)
    assert res.returncode == 0, res.stderr
    assert sorted(p.name for p in (tmp_path / "OUT").iterdir()) == ["cone.png"]
    res = _vislight("render", "cone", "-o", "b.png", cwd=tmp_path)
    assert res.returncode == 0 and (tmp_path / "b.png").exists()
    (tmp_path / "cone").write_text(SMALL_SCENE.replace("cone", "torus"))  # the local file wins
    res = _vislight("render", "cone", "-o", "c.png", cwd=tmp_path)
    assert res.returncode == 0, res.stderr
    assert Image.open(tmp_path / "c.png").size == (64, 48)


def test_an_unknown_name_is_one_line_for_every_command(tmp_path):
    for args in (["render", "three_sphere", "-o", "x.png"], ["compare", "three_sphere"],
                 ["run", "three_sphere", "--headless"], ["normals", "three_sphere"],
                 ["gui", "three_sphere"]):
        res = _vislight(*args, cwd=tmp_path)
        assert res.returncode == 2, (args, res.stderr)
        assert res.stderr.startswith('error: three_sphere: no such file or shipped scene; did '
                                     'you mean "three_spheres"?'), (args, res.stderr)
        assert res.stderr.count("\n") == 1, res.stderr
    assert not list(tmp_path.iterdir())  # nothing written


def test_help_says_a_name_works_and_a_file_wins():
    from vislight.cli import build_parser

    parser = build_parser()
    for command in ("render", "compare", "normals", "run"):
        sub = parser._subparsers._group_actions[0].choices[command]  # type: ignore[union-attr]
        text = " ".join(sub.format_help().split())
        assert "shipped scene's name" in text and "working folder wins" in text, command


def test_the_gui_opens_a_shipped_name_as_its_file():
    import argparse

    from vislight_ui.app import startup_inputs

    files = startup_inputs(argparse.Namespace(scene="three_spheres"))
    assert files[0] == SCENES_DIR / "three_spheres.toml"


# -- what needs no VTK imports none ----------------------------------------------------------------
def test_materials_and_scenes_by_name_import_no_vtk():
    code = ("import sys, time\n"
            "t = time.perf_counter()\n"
            "import vislight as vl\n"
            "names = vl.examples.materials()\n"
            "ms = (time.perf_counter() - t) * 1000\n"
            "gold = vl.examples.material('gold'); scene = vl.load_scene('cone')\n"
            "scenes = vl.examples.scenes()\n"
            "print(len(names), gold.shininess, scene.objects[0].shape, len(scenes), round(ms))\n"
            "print(sorted(m for m in ('vtkmodules', 'vtk', 'pyvista') if m in sys.modules))\n")
    # (the no-OpenGL run's blocker imports VTK to block it: not in this interpreter)
    env = {k: v for k, v in os.environ.items() if k != "VISLIGHT_BLOCK_OPENGL"}
    out = subprocess.run([PY, "-c", code], capture_output=True, text=True, check=True,
                         timeout=120, env=env).stdout.splitlines()
    n, shininess, shape, scenes, _ms = out[0].split()
    assert (int(n), float(shininess), shape, int(scenes)) == (25, 51.2, "cone", len(SHIPPED))
    assert out[1] == "[]"


# -- add_lit_mesh's errors -----------------------------------------------------------------------
@pytest.mark.render
def test_an_unknown_preset_lists_every_preset_and_leaves_nothing():
    import pyvista as pv

    pl = pv.Plotter(off_screen=True)
    with pytest.raises(ValueError) as err:
        vl.add_lit_mesh(pl, pv.Sphere(), preset="unobtanium")
    msg = str(err.value)
    assert msg.startswith('add_lit_mesh: [[objects]][0].material.preset: unknown preset '
                          '"unobtanium"; the presets (data/materials.toml): brass, bronze, ')
    assert all(name in msg for name in vl.examples.materials()) and "\n" not in msg
    assert not pl.renderer.actors
    with pytest.raises(ValueError, match=r'unknown preset "gld"; did you mean "gold"\? The '
                                         r"presets \(data/materials\.toml\): brass"):
        vl.add_lit_mesh(pl, pv.Sphere(), preset="gld")
    pl.close()


@pytest.mark.render
@pytest.mark.parametrize(("mesh", "error", "words"), [
    ("no_such_mesh.vtk", FileNotFoundError, "plotter.add_mesh refused it: File ("),
    (42, TypeError, "plotter.add_mesh refused it: Unable to wrap"),
])
def test_what_add_mesh_itself_refuses_is_one_line_named_add_lit_mesh(mesh, error, words,
                                                                     tmp_path, monkeypatch):
    import pyvista as pv

    monkeypatch.chdir(tmp_path)
    pl = pv.Plotter(off_screen=True)
    with pytest.raises(error) as err:
        vl.add_lit_mesh(pl, mesh)
    assert str(err.value).startswith(f"add_lit_mesh: {words}") and "\n" not in str(err.value)
    assert not pl.renderer.actors
    pl.close()


# -- the GUI package without its extra -----------------------------------------------------------
BLOCK = (
    "import sys, importlib.abc\n"
    "class Block(importlib.abc.MetaPathFinder):\n"
    "    def find_spec(self, name, path=None, target=None):\n"
    "        if name.split('.')[0] in ('PySide6', 'shiboken6'):\n"
    "            raise ModuleNotFoundError(f'No module named {name!r}', name=name)\n"
    "sys.meta_path.insert(0, Block())\n"
)


@pytest.mark.render  # the command renders
def test_import_vislight_ui_without_pyside6_names_the_extra_in_one_line(tmp_path):
    code = BLOCK + (
        "try:\n"
        "    import vislight_ui\n"
        "except ImportError as exc:\n"
        "    print(type(exc).__name__, exc.name); print(exc)\n"
        "else:\n"
        "    print('imported')\n"
        "import vislight as vl; print(len(vl.examples.materials()))\n")
    out = subprocess.run([PY, "-c", code], capture_output=True, text=True, check=True,
                         timeout=120).stdout.splitlines()
    assert out == ["ModuleNotFoundError PySide6",
                   "vislight_ui is vislight's GUI and needs PySide6, which is not installed: "
                   'pip install "vislight[gui]" (the core, vislight, works without it)',
                   "25"]
    # the vislight command (its console script lives in vislight_ui) still runs the core
    code = BLOCK + ("sys.argv[0] = '/usr/bin/vislight'\n"
                    "from vislight_ui.main import main\n"
                    "rc = main(['render', 'cone', '--size', '64x48', '-o', 'a.png'])\n"
                    "print(rc, 'PySide6' in sys.modules)\n")
    res = subprocess.run([PY, "-c", code], cwd=tmp_path, capture_output=True, text=True,
                         timeout=300)
    assert res.stdout.splitlines()[-1] == "0 False", res.stderr
    assert (tmp_path / "a.png").exists()

"""The bad-input corpus through the real command line: one clean line, exit 2, no output.

Each file in ``tests/bad_input/scenes/`` starts with ``# expect: FIELD`` and may have
``# expect-message: TEXT``. Every file runs in-process through the console script's
``ui.main.main`` (stderr captured at the file-descriptor level, so anything VTK prints
counts); a few run as a real subprocess of ``.venv/bin/vislight``.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).parent
CORPUS = HERE / "bad_input"
SCENES = sorted((CORPUS / "scenes").glob("*.toml"))
WARN_SCENES = sorted((CORPUS / "warn_scenes").glob("*.toml"))
VISLIGHT = Path(sys.executable).parent / "vislight"


def expectations(path: Path) -> tuple[str, str | None]:
    """The ``# expect:`` field and the optional ``# expect-message:`` of a corpus file."""
    lines = path.read_bytes().split(b"\n")
    head = lines[0].decode()
    assert head.startswith("# expect: "), f"{path.name} lacks its '# expect:' line"
    msg = None
    if len(lines) > 1 and lines[1].startswith(b"# expect-message: "):
        msg = lines[1].decode()[len("# expect-message: "):]
    return head[len("# expect: "):], msg


def check_error(path: Path, rc: int, stderr: str, out_dir: Path, before: bytes) -> None:
    field, message = expectations(path)
    lines = stderr.strip("\n").splitlines()
    assert rc == 2, f"exit code {rc}, stderr: {stderr!r}"
    assert "Traceback" not in stderr
    assert len(lines) == 1, f"expected one line on stderr, got {len(lines)}: {stderr!r}"
    assert lines[0].startswith(f"error: {path}: {field}"), lines[0]
    if message:
        assert message in lines[0]
    assert list(out_dir.iterdir()) == [], "an output or temporary file was left behind"
    assert path.read_bytes() == before, "the scene file was changed"


def test_corpus_size():
    mesh_cases = [p for p in SCENES if p.name.startswith("mesh_")]
    assert len(SCENES) >= 30
    assert len(mesh_cases) >= 10
    assert len(list((CORPUS / "meshes").glob("*.*"))) >= 10


@pytest.mark.parametrize("path", SCENES, ids=[p.stem for p in SCENES])
def test_bad_scene_in_process(path, tmp_path, capfd):
    from vislight_ui.main import main

    out_dir = tmp_path / "out"
    out_dir.mkdir()
    before = path.read_bytes()
    rc = main(["render", str(path), "-o", str(out_dir / "OUT.png")])
    captured = capfd.readouterr()
    check_error(path, rc, captured.err, out_dir, before)
    assert captured.out == ""


SUBPROCESS_CASES = ["not_toml", "binary_junk", "mesh_noise_stl", "transform_scale_two_zero",
                    "light_on_surface", "unknown_material_key"]


@pytest.mark.parametrize("name", SUBPROCESS_CASES)
def test_bad_scene_subprocess(name, tmp_path):
    path = CORPUS / "scenes" / f"{name}.toml"
    out_dir = tmp_path / "out"
    out_dir.mkdir()
    before = path.read_bytes()
    env = {k: v for k, v in os.environ.items() if k != "VISLIGHT_TRACEBACK"}
    proc = subprocess.run(
        [str(VISLIGHT), "render", str(path), "-o", str(out_dir / "OUT.png")],
        capture_output=True, text=True, timeout=120, env=env, cwd=tmp_path,
    )
    check_error(path, proc.returncode, proc.stderr, out_dir, before)


def test_code_in_a_scene_is_not_run(tmp_path, capfd):
    """Scene files are data: a string that looks like Python is only a string."""
    from vislight_ui.main import main

    marker = tmp_path / "HACKED"
    scene = tmp_path / "evil.toml"
    scene.write_text(
        '[window]\nsize = [200, 150]\n[[objects]]\n'
        f'shape = "__import__(\'os\').system(\'touch {marker}\')"\n'
    )
    rc = main(["render", str(scene), "-o", str(tmp_path / "o.png")])
    err = capfd.readouterr().err
    assert rc == 2 and "[[objects]][0].shape" in err
    assert not marker.exists()
    assert not (Path.cwd() / "HACKED").exists()


def test_a_string_field_keeps_code_as_text(tmp_path):
    """A free-text field (a mesh path) holding code is kept verbatim, never evaluated."""
    from vislight.scene import load_scene

    code = "__import__('os').system('touch HACKED')"
    scene = tmp_path / "s.toml"
    scene.write_text(f'[[objects]]\nshape = "mesh"\npath = "{code}"\n')
    assert load_scene(scene).objects[0].path == code
    assert not (tmp_path / "HACKED").exists() and not Path("HACKED").exists()


def test_internal_error_is_one_line(monkeypatch, tmp_path, capfd):
    """A bug (not bad input) still gives one line, exit code 1, unless VISLIGHT_TRACEBACK."""
    from vislight_ui.main import main

    from vislight.cli import render

    def boom(_args):
        raise RuntimeError("something broke\nover two lines")

    monkeypatch.setattr(render, "run", boom)
    monkeypatch.delenv("VISLIGHT_TRACEBACK", raising=False)
    rc = main(["render", str(CORPUS / "scenes" / "not_toml.toml")])
    err = capfd.readouterr().err
    assert rc == 1
    assert err.count("\n") == 1 and err.startswith("error: internal error (RuntimeError")
    assert "-vv" in err  # says how to get the traceback
    monkeypatch.setenv("VISLIGHT_TRACEBACK", "1")  # a log level now: the traceback, then the line
    rc = main(["render", str(CORPUS / "scenes" / "not_toml.toml")])
    err = capfd.readouterr().err
    assert rc == 1 and "Traceback (most recent call last)" in err and "in boom" in err
    assert err.startswith("error: internal error (RuntimeError: something broke over two lines)")


@pytest.mark.render
@pytest.mark.parametrize("path", WARN_SCENES, ids=[p.stem for p in WARN_SCENES])
def test_repairable_mesh_warns_and_renders(path, tmp_path, capfd):
    """Meshes we repair (quads, zero-area faces, inward winding) render, with a warning."""
    import numpy as np
    from PIL import Image
    from vislight_ui.main import main

    text, _ = expectations(path)
    out = tmp_path / "out.png"
    rc = main(["render", str(path), "-o", str(out)])
    err = capfd.readouterr().err
    assert rc == 0, err
    warnings = [ln for ln in err.splitlines() if ln.startswith(f"warning: {path}:")]
    assert len(warnings) == 1 and text in warnings[0], err
    img = np.asarray(Image.open(out).convert("RGB"))
    assert img.shape == (150, 200, 3)
    lit = img.max(axis=2) > 40
    assert lit.mean() > 0.05, "the mesh did not show up lit"


BAD_ARGUMENTS = [
    (["--set", "objects.0.radius=abc"], "--set objects.0.radius: [[objects]][0].radius"),
    (["--set", "objects.5.radius=1"], "--set objects.5.radius: [[objects]][5]"),
    (["--set", "nosuch.key=1"], "--set nosuch.key: nosuch"),
    (["--set", "light.position=[nan,0,0]"], "--set light.position: [light].position"),
    (["--set", "objects.0.transform.scale=[0,0,1]"],
     "--set objects.0.transform.scale: [[objects]][0].transform.scale"),
    (["--set", "=3"], "--set: expected section.key=value"),
    (["--size", "0x0"], "--size: [window].size"),
    (["--size", "abc"], "--size: expected WIDTHxHEIGHT"),
    (["--frames", "0"], "--frames: expected at least 1 frame"),
]


@pytest.mark.parametrize("extra,start", BAD_ARGUMENTS, ids=[" ".join(a) for a, _ in BAD_ARGUMENTS])
def test_bad_arguments_are_one_line(extra, start, tmp_path, capfd):
    from vislight_ui.main import main

    scene = tmp_path / "s.toml"
    scene.write_text('[window]\nsize = [200, 150]\n[[objects]]\nresolution = 16\n')
    out_dir = tmp_path / "out"
    out_dir.mkdir()
    rc = main(["render", str(scene), *extra, "-o", str(out_dir / "o.png")])
    err = capfd.readouterr().err
    assert rc == 2 and err.count("\n") == 1 and err.startswith(f"error: {start}"), err
    assert list(out_dir.iterdir()) == []


@pytest.mark.render
def test_a_good_render_without_a_display_prints_nothing_on_stderr(tmp_path):
    """No "bad X server connection" line: stderr is kept for errors and warnings."""
    scene = tmp_path / "s.toml"
    scene.write_text('[window]\nsize = [200, 150]\n[[objects]]\nresolution = 16\n')
    env = {k: v for k, v in os.environ.items()
           if k not in ("DISPLAY", "WAYLAND_DISPLAY", "VTK_DEFAULT_OPENGL_WINDOW")}
    proc = subprocess.run([str(VISLIGHT), "render", str(scene), "-o", str(tmp_path / "o.png")],
                          capture_output=True, text=True, timeout=120, env=env)
    assert proc.returncode == 0 and proc.stderr == "", proc.stderr
    assert (tmp_path / "o.png").stat().st_size > 0


@pytest.mark.parametrize("name", ["light_on_surface", "sphere_radius_zero", "mesh_noise_stl",
                                  "not_toml"])
def test_load_checked_refuses_what_the_cli_refuses(name):
    from vislight.core.errors import SceneError
    from vislight.rendering.preflight import load_checked

    path = CORPUS / "scenes" / f"{name}.toml"
    field, _ = expectations(path)
    with pytest.raises(SceneError) as info:
        load_checked(path)
    assert info.value.one_line().startswith(f"{path}: {field}")


def test_load_checked_returns_the_warnings():
    from vislight.rendering.preflight import load_checked

    scene, warnings = load_checked(CORPUS / "warn_scenes" / "quads.toml")
    assert scene.objects[0].shape == "mesh"
    assert len(warnings) == 1 and "triangulated 6 polygons" in warnings[0]


OUTPUT_MISTAKES = [
    (["render", "{scene}", "-o", "{dir}"], "error: -o: {dir} is a folder; expected a file name"),
    (["render", "{scene}", "-o", "{file}/x.png"], "error: -o: {file} is a file, not a folder"),
    (["compare", "{scene}", "--heatmap", "{dir}"], "error: --heatmap: {dir} is a folder"),
    (["normals", "{scene}", "-o", "{dir}"], "error: -o: {dir} is a folder"),
    (["transforms", "{scene}", "-o", "{file}"], "error: -o: {file} is a file; expected a folder"),
    (["bench", "--quick", "-o", "{file}"], "error: -o: {file} is a file; expected a folder"),
    # --headless: under pytest-xvfb there is a display, where `run` would open the GUI
    (["run", "--headless", "{scene}", "-o", "{file}"],
     "error: -o: {file} is a file; expected a folder"),
]


@pytest.mark.parametrize("argv,start", OUTPUT_MISTAKES, ids=[a[0] + " " + a[-1] for a, _ in
                                                             OUTPUT_MISTAKES])
def test_an_output_path_that_cannot_be_written_is_one_line_before_any_work(argv, start,
                                                                           tmp_path, capfd):
    from vislight_ui.main import main

    scene = tmp_path / "s.toml"
    scene.write_text('[window]\nsize = [200, 150]\n[[objects]]\nresolution = 16\n')
    folder = tmp_path / "a_folder"
    folder.mkdir()
    names = {"scene": str(scene), "dir": str(folder), "file": str(scene)}
    rc = main([a.format(**names) for a in argv])
    err = capfd.readouterr().err
    assert rc == 2 and err.count("\n") == 1 and err.startswith(start.format(**names)), err
    assert list(folder.iterdir()) == [] and scene.is_file()

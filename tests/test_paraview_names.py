"""User text is data: no file name becomes code in a script of ``vislight paraview``.

Names with quotes, triple quotes, backslashes, newlines, ``$(...)`` and unicode, given as
``-o`` and as the scene file's own name. Each generated script must be the same text for
every name (it carries none of it), compile, and run to its screenshot: under a stand-in
``paraview.simple`` (tests/_fake_paraview, which checks every file it is handed) always,
and under the real pvbatch where ParaView is installed. Nothing a name says is ever run
(no ``PWNED`` file appears).
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from vislight.cli import main as cli_main

pytestmark = pytest.mark.render  # the generator tessellates the objects through VTK

FAKE_PARAVIEW = Path(__file__).parent / "_fake_paraview"
SCENE = ('[window]\nsize = [120, 90]\n[[objects]]\nshape = "sphere"\nresolution = 12\n'
         '[[objects]]\nshape = "cone"\nresolution = 8\n[objects.transform]\n'
         'translate = [1.5, 0.0, 0.0]\n')
HOSTILE = {
    "triple-quotes": 'x"""; __import__("os").system("touch PWNED"); """',
    "single-quotes": "x'''; __import__('os').system('touch PWNED'); '''",
    "backslash-N": "a\\N",
    "windows-path": "C:\\Users\\me",
    "unicode": "scène 😀",
    "shell": "$(touch PWNED)`touch PWNED`",
    "newline": "two\nlines; import os; os.system('touch PWNED')",
    "braces-percent": "{__import__}%s%(x)d @SIZE@",
    "hash-and-tab": "#\tcomment",
}


def _generate(folder: Path, scene_name: str, out_name: str | None) -> Path:
    folder.mkdir()
    scene = folder / f"{scene_name}.toml"
    scene.write_text(SCENE)
    args = ["paraview", str(scene)]
    if out_name is not None:
        args += ["-o", str(folder / f"{out_name}.py")]
    cwd = os.getcwd()
    os.chdir(folder)  # the default output is SCENE_paraview.py in the working folder
    try:
        assert cli_main(args) == 0
    finally:
        os.chdir(cwd)
    scripts = sorted(folder.glob("*.py"))
    assert len(scripts) == 1, scripts
    return scripts[0]


def _run_with_stand_in(script: Path) -> dict:
    env = {**os.environ, "PYTHONPATH": str(FAKE_PARAVIEW)}
    r = subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                       timeout=120, env=env, cwd=script.parent)
    assert r.returncode == 0, r.stderr[-2000:]
    return json.loads(r.stdout.strip().splitlines()[-1])


@pytest.mark.parametrize("where", ["output", "scene"])
def test_hostile_names_never_become_code(where, tmp_path):
    texts = set()
    for label, name in HOSTILE.items():
        folder = tmp_path / label
        if where == "output":
            script = _generate(folder, "plain", name)
        else:
            script = _generate(folder, name, None)
            assert script.name == f"{name}_paraview.py"
        text = script.read_text(encoding="utf-8")
        # the one line that differs: where the script was written, as the bytes of its path
        # (for the ParaView GUI, which runs a script without __file__): numbers only
        origin = re.search(r"^ORIGIN = (.*)$", text, re.M)
        assert re.fullmatch(r"\[\d+(, \d+)*\]", origin[1]), origin[1]
        assert os.fsdecode(bytes(json.loads(origin[1]))) == str(script.resolve())
        texts.add(text.replace(origin[0], "ORIGIN = ..."))
        compile(text, str(script), "exec")  # a name can no longer break the syntax
        report = _run_with_stand_in(script)
        shot = Path(report["screenshot"])
        assert shot == script.with_suffix(".png") and shot.read_bytes()[:4] == b"\x89PNG"
        # the script found its own files, with the name as it is on disk
        assert (script.parent / f"{script.stem}_object0_shaders.json").is_file()
        assert (script.parent / f"{script.stem}_data" / "object1.pvtp").is_file()
        assert not list(tmp_path.rglob("PWNED")) and not Path("PWNED").exists()
    # the scripts carry no user text at all: one and the same text for every name, but
    # for the numbers of ORIGIN
    assert len(texts) == 1


def test_a_renamed_script_says_what_it_misses(tmp_path):
    script = _generate(tmp_path / "s", "plain", "p")
    moved = script.with_name("q.py")
    script.rename(moved)
    env = {**os.environ, "PYTHONPATH": str(FAKE_PARAVIEW)}
    r = subprocess.run([sys.executable, str(moved)], capture_output=True, text=True,
                       timeout=120, env=env)
    assert r.returncode == 2 and r.stderr.count("\n") == 1, r.stderr
    assert "q_object0_shaders.json" in r.stderr and "is missing" in r.stderr
    # what it looks for, each name quoted whole
    assert "'q_data/' and 'q_objectI_shaders.json' beside it" in r.stderr, r.stderr


def test_without_file_the_script_finds_itself_where_it_was_written(tmp_path):
    """ParaView's GUI runs a script with no ``__file__`` (so does ``exec(open(...).read())``
    in pvpython): the script finds its files at the path it was written to (ORIGIN), run
    from any folder; moved, it names the file it misses (one line, exit 2)."""
    script = _generate(tmp_path / "s", "plain", "p")
    env = {**os.environ, "PYTHONPATH": str(FAKE_PARAVIEW)}
    run = ("import sys; text = open(sys.argv[1], encoding='utf-8').read(); sys.argv = ['']; "
           "exec(compile(text, '<string>', 'exec'), {'__name__': '__main__'})")
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    r = subprocess.run([sys.executable, "-c", run, str(script)], capture_output=True,
                       text=True, timeout=120, env=env, cwd=elsewhere)
    assert r.returncode == 0, r.stderr[-2000:]
    assert json.loads(r.stdout.strip().splitlines()[-1])["screenshot"] == str(
        script.with_suffix(".png"))
    copy = tmp_path / "copy.py"
    copy.write_text(script.read_text(encoding="utf-8"), encoding="utf-8")
    (tmp_path / "s").rename(tmp_path / "t")
    r = subprocess.run([sys.executable, "-c", run, str(copy)], capture_output=True,
                       text=True, timeout=120, env=env, cwd=elsewhere)
    assert r.returncode == 2 and r.stderr.count("\n") == 1, r.stderr
    assert "s/p_object0_shaders.json' is missing" in r.stderr, r.stderr


def test_a_missing_piece_is_an_error_not_a_black_picture(tmp_path):
    """Locally the script finds the piece missing; through a pvserver (which reads the data
    on its side) it counts the triangles read against the object's."""
    script = _generate(tmp_path / "s", "plain", "p")
    (script.parent / "p_data" / "object1_1.vtp").unlink()
    env = {**os.environ, "PYTHONPATH": str(FAKE_PARAVIEW)}
    for extra, says in (([], "object1_1.vtp' is missing"),
                        (["--server", "localhost:11111"], "holds 24 of the object's 48 "
                                                          "triangles")):
        r = subprocess.run([sys.executable, str(script), *extra], capture_output=True,
                           text=True, timeout=120, env=env, cwd=script.parent)
        assert r.returncode == 2 and r.stderr.count("\n") == 1, r.stderr
        assert says in r.stderr and not (script.parent / "p.png").exists(), r.stderr
        assert "screenshot" not in r.stdout


def test_no_server_is_one_line_not_a_local_picture(tmp_path):
    """``paraview.simple.Connect`` returns None when no pvserver answers (or one with
    another ``--connect-id``): the script says so, rather than drawing with no session."""
    script = _generate(tmp_path / "s", "plain", "p")
    env = {**os.environ, "PYTHONPATH": str(FAKE_PARAVIEW), "FAKE_PARAVIEW_REFUSE": "1"}
    for extra, says in ((["--server", "localhost:11111"], "could not connect to a pvserver "
                                                         "at 'localhost:11111'"),
                        (["--reverse", "11111"], "no pvserver connected back on port 11111")):
        r = subprocess.run([sys.executable, str(script), *extra], capture_output=True,
                           text=True, timeout=120, env=env, cwd=script.parent)
        assert r.returncode == 2 and r.stderr.count("\n") == 1, r.stderr
        assert says in r.stderr and not (script.parent / "p.png").exists(), r.stderr


@pytest.mark.skipif(shutil.which("pvbatch") is None, reason="ParaView is not installed")
@pytest.mark.slow
def test_pvbatch_runs_a_script_with_a_hostile_name(tmp_path):
    from test_paraview import PVBATCH, _pvbatch

    name = HOSTILE["triple-quotes"] + " " + HOSTILE["unicode"] + HOSTILE["backslash-N"]
    script = _generate(tmp_path / "s", "plain", name)
    out = _pvbatch([PVBATCH, str(script)], script.parent)
    shot = Path(out["screenshot"])
    assert shot == script.with_suffix(".png") and shot.stat().st_size > 1000
    assert not list(tmp_path.rglob("PWNED"))


def test_every_file_it_writes_is_checked_against_every_input(tmp_path, capsys):
    """The script, each object's shaders and each data piece: none may replace an input."""
    mesh_scene = ('[[objects]]\nshape = "mesh"\npath = "p_data/object0_0.vtp"\n')
    import pyvista as pv

    (tmp_path / "p_data").mkdir()
    pv.Sphere(theta_resolution=8, phi_resolution=8).save(tmp_path / "p_data" / "object0_0.vtp")
    cases = {
        # a scene file named as the shaders of object 0 would be
        "p_object0_shaders.json": SCENE,
        # a mesh where the first data piece would go
        "uses_mesh.toml": mesh_scene,
    }
    for name, text in cases.items():
        scene = tmp_path / name
        scene.write_text(text)
        before = {p: p.read_bytes() for p in tmp_path.rglob("*") if p.is_file()}
        assert cli_main(["paraview", str(scene), "-o", str(tmp_path / "p.py")]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and "an input of this command" in err, err
        after = {p: p.read_bytes() for p in tmp_path.rglob("*") if p.is_file()}
        assert after == before, f"{name}: something was written"
        scene.unlink()
    # a file where the data folder goes: one line, nothing written
    (tmp_path / "q_data").write_text("mine")
    (tmp_path / "s.toml").write_text(SCENE)
    assert cli_main(["paraview", str(tmp_path / "s.toml"), "-o", str(tmp_path / "q.py")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "q_data" in err and "is a file" in err, err
    assert (tmp_path / "q_data").read_text() == "mine" and not (tmp_path / "q.py").exists()


def test_a_full_disk_is_one_line_and_leaves_nothing(small_fs, tmp_path, capsys):
    """A 64 KiB tmpfs: VTK's own file output aborted (free(): invalid pointer) or printed 20
    lines of errors; now one line, exit 2, and no folder or file of this run left."""
    (tmp_path / "big.toml").write_text("[[objects]]\nresolution = 256\n")
    for _ in range(3):
        assert cli_main(["paraview", str(tmp_path / "big.toml"), "-o", str(small_fs / "p.py")]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and "no space left" in err, err
        assert list(small_fs.iterdir()) == []

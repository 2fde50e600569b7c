"""A command that writes several files checks each one against every input, first.

Issue 22 §2. ``vislight run``, ``bench``, ``transforms``, ``paraview``, ``lesson``/``gui
--screenshot`` and the GUI's exports list every file they will write
(:class:`vislight.core.outputs.OutputPlan`) and check all of them before the work: none may
be a file the command reads (any scene it loads, their mesh files, a lesson's own file),
also through a symlink; none may be a FIFO or a folder; no two may be one file. A failure
while writing (a full disk, a signal) leaves none of the files this run made.

The commands run as subprocesses; where the check must come before minutes of work, the
work (the renders, the sweep) is replaced by a stand-in that fails loudly if it is reached.
"""

from __future__ import annotations

import contextlib
import json
import os
import signal
import stat
import subprocess
import sys
from pathlib import Path

import pytest

VISLIGHT = Path(sys.executable).parent / "vislight"
SCENE = '[window]\nsize = [64, 48]\n[[objects]]\nresolution = 12\n'
MESH_SCENE = '[window]\nsize = [64, 48]\n[[objects]]\nshape = "mesh"\npath = "tet.obj"\n'
SPHERE_AND_MESH = SCENE + '[[objects]]\nshape = "mesh"\npath = "tet.obj"\n'
TET = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"

#: ``vislight run`` on the scenes of a folder of ours (not the shipped ones: a regression
#: would overwrite them), with SceneView replaced: rendering anything is a failure
RUN = """
import sys
from pathlib import Path
import vislight.cli.run as run_command
import vislight.rendering.scene_view as scene_view

class NoRender:
    def __init__(self, *args, **kwargs):
        raise SystemExit("rendered before every output was checked")

scene_view.SceneView = NoRender
run_command.SCENES_DIR = Path(sys.argv[1])
run_command.DEFAULT_SCENE = run_command.SCENES_DIR / "a.toml"
from vislight.cli import main
sys.exit(main(["run", "--headless", "-o", sys.argv[2]]))
"""

#: ``vislight bench --quick -o DIR`` with the sweep replaced: ``fail`` (reaching it is a
#: failure), ``empty`` (an empty result at once), ``slow-charts`` (the tables are written,
#: then the charts hang: a signal arrives there)
BENCH = """
import sys, time, warnings
warnings.simplefilter("ignore")  # matplotlib: an empty chart has no legend entries
import vislight.lab.bench as bench
import vislight.lab.bench_charts as bench_charts

how = sys.argv[2]

def sweep(cfg, progress=None):
    if how == "fail":
        raise SystemExit("the sweep ran before every output was checked")
    return bench.BenchResult(rows=[], seconds=0.0, versions={}, config=cfg)

def slow_charts(result, out_dir):
    print("charts", flush=True)
    time.sleep(60)

bench.run_bench = sweep
if how == "slow-charts":
    bench_charts.write_charts = slow_charts
from vislight.cli import main
sys.exit(main(["bench", "--quick", "-o", sys.argv[1]]))
"""


def python(*args, cwd, timeout=120) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, *map(str, args)], cwd=cwd, capture_output=True,
                          text=True, timeout=timeout)


def one_line(r: subprocess.CompletedProcess, *words: str) -> None:
    """Exit 2 and one line on stderr holding ``words``."""
    assert r.returncode == 2 and r.stderr.count("\n") == 1, (r.returncode, r.stderr[-2000:])
    for w in words:
        assert w in r.stderr, r.stderr


def files(folder: Path) -> dict[str, bytes | str]:
    """Every entry under ``folder``: a file's bytes, else what it is."""
    out: dict[str, bytes | str] = {}
    for p in sorted(folder.rglob("*")):
        rel = str(p.relative_to(folder))
        if p.is_symlink():
            out[rel] = f"-> {os.readlink(p)}"
        elif stat.S_ISFIFO(p.lstat().st_mode):
            out[rel] = "fifo"
        elif p.is_dir():
            out[rel] = "folder"
        else:
            out[rel] = p.read_bytes()
    return out


@contextlib.contextmanager
def kept(path: Path):
    """Assert ``path``'s bytes unchanged at the end, and put them back if they were not."""
    before = path.read_bytes()
    try:
        yield
    finally:
        after = path.read_bytes()
        if after != before:
            path.write_bytes(before)  # a regression overwrote an installed file: undo it
        assert after == before, f"{path} was overwritten"


# -- an output that is an input of another part of the command -------------------------

def test_run_checks_every_picture_against_every_scene_before_rendering(tmp_path):
    """Each picture was checked against its own scene only, and only when saved: a
    ``out/b.png`` linked to ``a.toml`` (or to the mesh ``b.toml`` reads) overwrote it
    after ``a`` was rendered."""
    scenes = tmp_path / "scenes"
    scenes.mkdir()
    (scenes / "a.toml").write_text(SCENE)
    (scenes / "b.toml").write_text(MESH_SCENE)
    (scenes / "tet.obj").write_text(TET)
    for picture, target in (("b.png", "a.toml"), ("a.png", "tet.obj")):
        out = tmp_path / f"out-{picture}"
        out.mkdir()
        (out / picture).symlink_to(scenes / target)
        before = files(tmp_path)
        r = python("-c", RUN, scenes, out, cwd=tmp_path)
        one_line(r, f"-o {out / picture}", "an input of this command", target)
        assert files(tmp_path) == before, "something was written"


def test_transforms_checks_its_charts_and_json_against_the_scene_before_sweeping(tmp_path):
    """The charts and transforms.json were written with no inputs at all: a chart linked
    to the scene file, or transforms.json to a mesh the scene reads, overwrote it."""
    (tmp_path / "s.toml").write_text(SPHERE_AND_MESH)
    (tmp_path / "tet.obj").write_text(TET)
    for name, target in (("angle_error_shear.png", "s.toml"), ("transforms.json", "tet.obj")):
        out = tmp_path / f"out-{name}"
        out.mkdir()
        (out / name).symlink_to(tmp_path / target)
        before = files(tmp_path)
        r = python("-m", "vislight", "transforms", "s.toml", "--quick", "--no-images", "-o",
                   out, cwd=tmp_path)
        one_line(r, name, "an input of this command")
        assert r.stdout == "", "the report and the sweeps ran before the check"
        assert files(tmp_path) == before


@pytest.mark.gui
@pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="needs the X server of pytest-xvfb")
def test_a_screenshot_may_not_replace_the_lesson_or_a_mesh_before_any_window(tmp_path):
    """``vislight lesson N --screenshot`` had no inputs at all (a link to the lesson's
    ``.toml`` overwrote it), ``gui SCENE --screenshot`` only the scene file before the
    window. ``QT_QPA_PLATFORM=nowhere``: making a Qt application at all would abort."""
    from vislight.lessons import lesson_by_number

    env = {**os.environ, "QT_QPA_PLATFORM": "nowhere"}
    lesson = lesson_by_number(1).path
    (tmp_path / "s.toml").write_text(MESH_SCENE)
    (tmp_path / "tet.obj").write_text(TET)
    (tmp_path / "lesson.png").symlink_to(lesson)
    (tmp_path / "mesh.png").symlink_to(tmp_path / "tet.obj")
    for args in (["lesson", "1", "--screenshot", "lesson.png"],
                 ["gui", "--lesson", "1", "--screenshot", "lesson.png"],
                 ["gui", "s.toml", "--screenshot", "mesh.png"]):
        with kept(lesson), kept(tmp_path / "tet.obj"):
            r = subprocess.run([str(VISLIGHT), *args], cwd=tmp_path, capture_output=True,
                               text=True, timeout=120, env=env)
        one_line(r, f"--screenshot {args[-1]}", "an input of this command")


# -- what is in an output's place: a FIFO, a folder, another output -------------------------

def test_bench_refuses_a_fifo_or_a_folder_before_the_sweep(tmp_path):
    """bench checked only its folder: a FIFO at results.csv or a folder at failure_map.png
    was found after the sweep (minutes), and the tables before it were written."""
    for name, make, says in (("results.csv", os.mkfifo, "a FIFO"),
                             ("failure_map.png", os.mkdir, "is a folder")):
        out = tmp_path / f"out-{name}"
        out.mkdir()
        make(out / name)
        before = files(tmp_path)
        r = python("-c", BENCH, out, "fail", cwd=tmp_path)
        one_line(r, f"{out / name}", says)
        assert files(tmp_path) == before


def test_two_outputs_may_not_be_one_file(tmp_path):
    """results.json linked to results.csv: the second write replaced the first."""
    out = tmp_path / "out"
    out.mkdir()
    (out / "results.json").symlink_to("results.csv")
    before = files(tmp_path)
    r = python("-c", BENCH, out, "fail", cwd=tmp_path)
    one_line(r, "results.json", "results.csv", "another output of this command")
    assert files(tmp_path) == before


# -- a failure while writing: nothing of this run is left --------------------------------

def test_bench_on_a_full_disk_leaves_none_of_its_files(small_fs, tmp_path):
    """The tables fit, a chart does not: results.csv, results.json and the folder stayed."""
    out = small_fs / "bench"
    r = python("-c", BENCH, out, "empty", cwd=tmp_path)
    last = r.stderr.strip().splitlines()[-1]  # (after the progress bar's line)
    assert r.returncode == 2 and "Traceback" not in r.stderr, r.stderr[-2000:]
    assert last.startswith("error: ") and "no space left" in last, r.stderr
    assert list(small_fs.iterdir()) == []


def test_a_signal_while_writing_removes_what_this_run_made(tmp_path):
    """SIGTERM between the tables and the charts: the new results.csv goes, an old
    results.json (replaced, whole) stays, and so does the folder, which was there."""
    out = tmp_path / "out"
    out.mkdir()
    (out / "results.json").write_text("old\n")
    proc = subprocess.Popen([sys.executable, "-c", BENCH, str(out), "slow-charts"],
                            cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)
    try:
        assert proc.stdout.readline() == "charts\n", proc.stderr.read()
        assert (out / "results.csv").is_file()
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 143 and err.endswith("interrupted (SIGTERM)\n"), err
    assert sorted(p.name for p in out.iterdir()) == ["results.json"]
    json.loads((out / "results.json").read_text())  # the new one, whole


# -- the GUI: every writer passes the document's own files -------------------------------

@pytest.mark.gui
def test_the_window_never_writes_over_the_files_its_document_reads(gui_window, tmp_path,
                                                                   monkeypatch):
    """Export view, window and chart passed no inputs (a link to the scene's mesh or its
    .toml was overwritten), and Save As said only "does not load as a scene"; a lesson's
    own file was not known at all."""
    from PySide6 import QtWidgets

    from vislight.lessons import lesson_by_number

    (tmp_path / "s.toml").write_text(MESH_SCENE)
    (tmp_path / "tet.obj").write_text(TET)
    (tmp_path / "mesh.png").symlink_to("tet.obj")
    (tmp_path / "scene.png").symlink_to("s.toml")
    asked: list[str] = []
    monkeypatch.setattr(QtWidgets.QFileDialog, "getSaveFileName",
                        staticmethod(lambda *a, **k: (asked[-1], "")))
    win = gui_window(path=tmp_path / "s.toml")
    slots = {"view": win._on_export_view_click, "window": win._on_export_window_click,
             "chart": win._on_export_chart_click, "save as": win._on_save_as_click}
    cases = [(slot, "mesh.png", "tet.obj") for slot in slots]
    cases += [(slot, "scene.png", "s.toml") for slot in ("view", "window", "chart")]
    for slot, name, target in cases:
        before = files(tmp_path)
        win.last_error = None
        asked.append(str(tmp_path / name))
        slots[slot]()
        assert win.last_error and "an input of this command" in win.last_error, (slot, name)
        assert target in win.last_error, win.last_error
        assert files(tmp_path) == before, (slot, name)
    # a lesson's scene: its own file is one of the document's
    assert win.show_lessons(1)
    lesson = lesson_by_number(1).path
    (tmp_path / "lesson.png").symlink_to(lesson)
    asked.append(str(tmp_path / "lesson.png"))
    for slot in slots.values():
        win.last_error = None
        with kept(lesson):
            slot()
        assert win.last_error and "an input of this command" in win.last_error, slot
    # and a picture elsewhere is written as before
    asked.append(str(tmp_path / "fine.png"))
    win.last_error = None
    win._on_export_view_click()
    assert win.last_error is None and (tmp_path / "fine.png").read_bytes()[:4] == b"\x89PNG"

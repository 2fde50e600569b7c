"""Shared test set-up: real offscreen OpenGL (EGL) for renders, image baselines.

Render tests use VTK's EGL window (Mesa llvmpipe here), even while pytest-xvfb provides an
X server for the Qt tests. Image baselines live in ``tests/baselines/<name>.png``; run
``pytest --regen-baselines`` to rewrite them; failed comparisons are kept in
``tests/_failed_images/`` (render, baseline and difference) for a look.
"""

from __future__ import annotations

import os

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

if os.environ.get("VISLIGHT_BLOCK_OPENGL") == "1":
    # prove that the unmarked tests need no OpenGL: every VTK render window fails, here
    # and (through sitecustomize on PYTHONPATH) in the subprocesses the tests start; EGL
    # and X are taken away too, in case something reaches OpenGL another way
    import sys

    _block_dir = os.path.join(os.path.dirname(__file__), "_block_opengl")
    sys.path.insert(0, _block_dir)
    os.environ["PYTHONPATH"] = os.pathsep.join(
        [_block_dir, *filter(None, [os.environ.get("PYTHONPATH")])])
    os.environ["__EGL_VENDOR_LIBRARY_FILENAMES"] = "/nonexistent"
    os.environ.pop("DISPLAY", None)
    import no_opengl

    no_opengl.block()

import subprocess  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import pytest  # noqa: E402
from image_compare import compare_images  # noqa: E402

TESTS = Path(__file__).parent
BASELINES = TESTS / "baselines"
FAILED = TESTS / "_failed_images"
DATA = TESTS.parent / "data"
SCENES = DATA / "scenes"


def pytest_addoption(parser):
    parser.addoption(
        "--regen-baselines", action="store_true", help="rewrite the image baselines"
    )


#: fixtures that open an OpenGL window (marker "render") or a Qt window ("gui"): a test
#: using one is marked for it here. Every other test that opens a window marks itself
#: (``@pytest.mark.render`` / ``gui``, or ``pytestmark``): ``make test-no-opengl`` runs
#: ``-m "not render and not gui"`` with every render window made to fail, so a test that
#: renders without its marker fails there.
RENDER_FIXTURES = {"render", "image_baseline"}
GUI_FIXTURES = {"qtbot", "qapp"}
#: docstring examples (--doctest-modules) in these vislight folders may draw
RENDER_DOCTEST_DIRS = ("rendering", "api", "lab", "cli")


def pytest_collection_modifyitems(config, items):
    """Mark every test that uses a window fixture ``render`` (or ``gui``), so that
    ``-m "not render and not gui"`` runs with no OpenGL at all."""
    for item in items:
        names = set(getattr(item, "fixturenames", ()))
        own = item.get_closest_marker
        if names & GUI_FIXTURES and not own("gui"):
            item.add_marker(pytest.mark.gui)
        if isinstance(item, pytest.DoctestItem) and item.path.parent.name in RENDER_DOCTEST_DIRS \
                and not own("render"):
            item.add_marker(pytest.mark.render)
            continue
        if names & RENDER_FIXTURES and not own("render") and not own("gui"):
            item.add_marker(pytest.mark.render)


@pytest.fixture(scope="session", autouse=True)
def _offscreen():
    import pyvista as pv

    pv.OFF_SCREEN = True
    yield


@pytest.fixture(autouse=True)
def _recovery_dir(tmp_path_factory, monkeypatch):
    """Recovery copies of unsaved scenes go to a temporary folder, never the user's cache."""
    if "VISLIGHT_RECOVERY_DIR" not in os.environ:
        monkeypatch.setenv("VISLIGHT_RECOVERY_DIR", str(tmp_path_factory.mktemp("recovery")))
    yield


@pytest.fixture
def scene_dict():
    """A small valid scene as a dict (a sphere, 200x150, fast to render)."""
    return {
        "window": {"size": [200, 150]},
        "objects": [{"shape": "sphere", "resolution": 32}],
    }


@pytest.fixture
def render():
    """Render a Scene (or scene dict) offscreen; returns (image uint8 HxWx3, view figures)."""
    from vislight.lab.autores import auto_resolutions
    from vislight.rendering.scene_view import SceneView
    from vislight.scene import Scene, parse_scene

    views = []

    def _render(scene, base_dir=None, **options):
        if not isinstance(scene, Scene):
            scene = parse_scene(scene)
        view = SceneView(scene, base_dir=base_dir, resolutions=auto_resolutions(scene),
                         **options)
        views.append(view)
        img = view.image()
        return img, view

    yield _render
    for v in views:
        v.close()


def _save(path: Path, img: np.ndarray) -> None:
    from PIL import Image

    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(img).save(path)


#: what the baselines were made with (written by ``--regen-baselines``): a failed comparison
#: names it beside this run's, so that a new VTK, pyvista or Mesa shows as the likely cause
STACK_FILE = BASELINES / "STACK.json"
_STACK: dict = {}


def render_stack() -> dict:
    """The versions a render depends on: VTK, pyvista, numpy, and the OpenGL driver."""
    if not _STACK:
        import numpy
        import pyvista
        import vtk

        rw = vtk.vtkRenderWindow()
        rw.SetOffScreenRendering(1)
        rw.AddRenderer(vtk.vtkRenderer())
        rw.SetSize(8, 8)
        rw.Render()
        info = {}
        for line in rw.ReportCapabilities().splitlines():
            key, _, value = line.partition(":")
            if key.strip() in ("OpenGL renderer string", "OpenGL version string"):
                info[key.strip().split()[1]] = value.strip()
        rw.Finalize()
        _STACK.update({"vtk": vtk.vtkVersion.GetVTKVersion(), "pyvista": pyvista.__version__,
                       "numpy": numpy.__version__, "opengl_renderer": info.get("renderer", "?"),
                       "opengl_version": info.get("version", "?")})
    return dict(_STACK)


def stack_note() -> str:
    """'baselines made with ...; this run ...', naming what differs."""
    import json

    made = json.loads(STACK_FILE.read_text()) if STACK_FILE.exists() else {}
    now = render_stack()
    show = lambda d: ", ".join(f"{k} {d.get(k, '?')}" for k in now)  # noqa: E731
    differs = [k for k in now if made.get(k) != now[k]]
    note = f"baselines made with {show(made)}; this run: {show(now)}"
    if differs:
        note += (f" (differs: {', '.join(differs)}: pin it back with constraints.txt, or "
                 "regenerate the baselines deliberately, docs/testing.md)")
    return note


@pytest.fixture
def image_baseline(request):
    """Compare an image with ``tests/baselines/<name>.png`` (see :func:`compare_images`).

    A missing baseline fails; ``pytest --regen-baselines`` writes it (as pytest-pyvista
    does) and records the versions it was made with in ``tests/baselines/STACK.json``.
    ``covered``: the pixels to compare (e.g. the render's depth-buffer coverage); default,
    those not black in either image. A failure names the versions the baselines expect.
    """
    import json

    from PIL import Image

    regen = request.config.getoption("--regen-baselines")

    def _check(name, img, covered=None):
        path = BASELINES / f"{name}.png"
        if regen:
            _save(path, img)
            STACK_FILE.write_text(json.dumps(render_stack(), indent=1) + "\n")
            return
        if not path.exists():
            _save(FAILED / f"{name}.png", img)
            pytest.fail(f"missing baseline {path}: look at {FAILED / (name + '.png')}, "
                        "then run pytest --regen-baselines")
        ref = np.asarray(Image.open(path).convert("RGB"))
        if covered is not None and ref.shape == img.shape:
            covered = covered | ref.any(-1)
        ok, summary = compare_images(img, ref, covered)
        if not ok:
            _save(FAILED / f"{name}.png", img)
            _save(FAILED / f"{name}-baseline.png", ref)
            if ref.shape == img.shape:
                diff = np.abs(img.astype(int) - ref.astype(int))
                _save(FAILED / f"{name}-diff.png", np.clip(diff * 8, 0, 255).astype(np.uint8))
            pytest.fail(f"{name}: {summary}; see {FAILED}; {stack_note()}")

    return _check


@pytest.fixture
def small_fs(tmp_path):
    """A 64 KiB tmpfs (root and a mount namespace that allows it; skipped otherwise)."""
    mnt = tmp_path / "small"
    mnt.mkdir()
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(mnt)],
                       capture_output=True, text=True)
    if r.returncode != 0:
        pytest.skip(f"cannot mount a small tmpfs here: {r.stderr.strip() or r.returncode}")
    try:
        yield mnt
    finally:
        subprocess.run(["umount", "-l", str(mnt)], check=False)


# -- the GUI tests' window factory (tests/test_gui_*.py) ----------------------------------

@pytest.fixture
def gui_window(qtbot, tmp_path):
    """Factory: ``gui_window(scene_dict=None, path=None, size=(1040, 400))`` -> a shown window.

    Every window is closed at teardown without asking about unsaved edits (they are kept
    as a recovery, as when the session ends), and the test fails if a plotter is left open.
    """
    from gui_support import GUI_SCENE, live_interactors
    from PySide6 import QtCore, QtWidgets
    from vislight_ui.main_window import QtMainWindow

    from vislight.scene import SceneDocument, parse_scene

    windows = []
    unanswered = []

    def _guard():  # a dialog no test answers would hang the run: close it and fail
        box = QtWidgets.QApplication.activeModalWidget()
        if box is not None and box.isVisible():
            if box.property("seen_by_guard"):
                unanswered.append(getattr(box, "text", box.windowTitle)())
                box.reject()
            else:
                box.setProperty("seen_by_guard", True)

    guard = QtCore.QTimer(interval=3000)
    guard.timeout.connect(_guard)
    guard.start()

    def _make(scene=None, path=None, size=(1040, 400), hide=("Probe", "Shader", "Vectors")):
        if path is not None:
            doc = SceneDocument.open(path)
        else:
            doc = SceneDocument(parse_scene(scene or GUI_SCENE))
        settings = QtCore.QSettings(str(tmp_path / "settings.ini"),
                                    QtCore.QSettings.Format.IniFormat)
        win = QtMainWindow(doc, settings=settings)
        for name in hide:  # keep the view small and the window fast
            win.docks[name].hide()
        win.resize(*size)
        # pytest-qt closes it before this fixture's teardown: not asked, kept as a recovery
        qtbot.addWidget(win, before_close_func=lambda w: setattr(w, "ask_on_close", False))
        win.show()
        qtbot.waitExposed(win)
        win.activateWindow()  # keyboard focus needs an active window (Xvfb has no manager)
        qtbot.waitUntil(win.isActiveWindow, timeout=3000)
        win.render_all()
        windows.append(win)
        return win

    yield _make
    guard.stop()
    for w in windows:
        w.ask_on_close = False
        w.close()
    assert live_interactors() == [], "a QtInteractor was left open"
    assert unanswered == [], f"a dialog nobody answered: {unanswered}"

"""Shared test set-up: real offscreen OpenGL (EGL) for renders, image baselines.

Render tests use VTK's EGL window (Mesa llvmpipe here), even while pytest-xvfb provides an
X server for the Qt tests. Image baselines live in ``tests/baselines/<name>.png``; run
``pytest --regen-baselines`` to rewrite them; failed comparisons are kept in
``tests/_failed_images/`` (render, baseline and difference) for a look.
"""

from __future__ import annotations

import os

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import pytest  # noqa: E402

TESTS = Path(__file__).parent
BASELINES = TESTS / "baselines"
FAILED = TESTS / "_failed_images"
DATA = TESTS.parent / "data"
SCENES = DATA / "scenes"


def pytest_addoption(parser):
    parser.addoption(
        "--regen-baselines", action="store_true", help="rewrite the image baselines"
    )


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
    from vislight.render.scene_view import SceneView
    from vislight.scene import Scene, parse_scene

    views = []

    def _render(scene, base_dir=None):
        if not isinstance(scene, Scene):
            scene = parse_scene(scene)
        view = SceneView(scene, base_dir=base_dir, resolutions=auto_resolutions(scene))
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


@pytest.fixture
def image_baseline(request):
    """Compare an image with ``tests/baselines/<name>.png``.

    Fails when more than ``max_bad_fraction`` of the pixels differ by more than
    ``pixel_tol`` (in 0..255, any channel), or the mean difference exceeds ``mean_tol``.
    """
    from PIL import Image

    regen = request.config.getoption("--regen-baselines")

    def _check(name, img, pixel_tol=8, max_bad_fraction=0.002, mean_tol=1.0):
        path = BASELINES / f"{name}.png"
        if regen or not path.exists():
            if not regen and os.environ.get("CI"):
                pytest.fail(f"missing baseline {path}; run pytest --regen-baselines")
            _save(path, img)
            return
        ref = np.asarray(Image.open(path).convert("RGB"))
        if ref.shape != img.shape:
            _save(FAILED / f"{name}.png", img)
            pytest.fail(f"{name}: size {img.shape} differs from the baseline's {ref.shape}")
        diff = np.abs(img.astype(int) - ref.astype(int))
        bad = float(np.mean(diff.max(axis=2) > pixel_tol))
        mean = float(diff.mean())
        if bad > max_bad_fraction or mean > mean_tol:
            _save(FAILED / f"{name}.png", img)
            _save(FAILED / f"{name}-baseline.png", ref)
            _save(FAILED / f"{name}-diff.png", np.clip(diff * 8, 0, 255).astype(np.uint8))
            pytest.fail(
                f"{name}: {bad:.2%} of pixels differ by more than {pixel_tol}/255 "
                f"(allowed {max_bad_fraction:.2%}), mean difference {mean:.3f}/255; "
                f"see {FAILED}"
            )

    return _check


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

    def _make(scene=None, path=None, size=(1040, 400), hide=("Probe", "Shader")):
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

"""Fixtures of the GUI tests: a small main window on a small scene, closed and checked.

Imported by ``tests/test_gui_*.py`` (``from gui_support import gui_window``), so the shared
conftest stays as it is.
"""

from __future__ import annotations

import numpy as np
import pytest

#: a small sphere scene; the view in a 1040x400 window is about 370x360 pixels
SMALL_SCENE = {
    "window": {"size": [320, 240]},
    "camera": {"position": [0.0, 0.0, 2.6]},
    "light": {"position": [1.5, 1.2, 2.0]},
    "objects": [{"shape": "sphere", "resolution": 48}],
}


def live_interactors() -> list:
    """QtInteractors that were created and not closed."""
    from PySide6 import QtWidgets
    from pyvistaqt import QtInteractor

    return [w for w in QtWidgets.QApplication.allWidgets()
            if isinstance(w, QtInteractor) and not getattr(w, "_closed", True)]


@pytest.fixture
def gui_window(qtbot, tmp_path):
    """Factory: ``gui_window(scene_dict=None, path=None)`` -> a shown QtMainWindow.

    Every window is closed at teardown, and the test fails if a plotter is left open.
    """
    from PySide6 import QtCore
    from vislight_ui.main_window import QtMainWindow

    from vislight.scene import SceneDocument, parse_scene

    windows = []

    def _make(scene=None, path=None, size=(1040, 400)):
        if path is not None:
            doc = SceneDocument.open(path)
        else:
            doc = SceneDocument(parse_scene(scene or SMALL_SCENE))
        settings = QtCore.QSettings(str(tmp_path / "settings.ini"),
                                    QtCore.QSettings.Format.IniFormat)
        win = QtMainWindow(doc, settings=settings)
        win.docks["Probe"].hide()  # keep the view small and the window fast
        win.docks["Shader"].hide()
        win.resize(*size)
        qtbot.addWidget(win)
        win.show()
        qtbot.waitExposed(win)
        win.render_all()
        windows.append(win)
        return win

    yield _make
    for w in windows:
        w.close()
    assert live_interactors() == [], "a QtInteractor was left open"


def centre(img: np.ndarray, r: int = 3) -> np.ndarray:
    """Mean colour of the pixels around the image centre, float."""
    h, w = img.shape[:2]
    return img[h // 2 - r:h // 2 + r, w // 2 - r:w // 2 + r].reshape(-1, 3).mean(axis=0)


def covered(img: np.ndarray, background=(0, 0, 0)) -> np.ndarray:
    """Pixels that differ from the background."""
    return np.any(np.abs(img.astype(int) - np.asarray(background)) > 3, axis=2)

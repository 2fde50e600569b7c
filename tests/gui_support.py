"""Helpers of the GUI tests: pixel measures, real input, dialogs answered by a click.

The window factory itself is the ``gui_window`` fixture in ``tests/conftest.py``.
"""

from __future__ import annotations

import numpy as np

#: a small sphere scene; the view in a 1040x400 window is about 370x360 pixels
GUI_SCENE = {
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


def centre(img: np.ndarray, r: int = 3) -> np.ndarray:
    """Mean colour of the pixels around the image centre, float."""
    h, w = img.shape[:2]
    return img[h // 2 - r:h // 2 + r, w // 2 - r:w // 2 + r].reshape(-1, 3).mean(axis=0)


def covered(img: np.ndarray, background=(0, 0, 0)) -> np.ndarray:
    """Pixels that differ from the background."""
    return np.any(np.abs(img.astype(int) - np.asarray(background)) > 3, axis=2)


def answer_dialog(button: str, seen: list | None = None, timeout_ms: int = 5000) -> None:
    """Click ``button`` (its text, e.g. "Save", "Discard", "Cancel") on the next message box.

    Call it *before* the action that opens the modal dialog: a timer waits for the box,
    keeps its text in ``seen`` (text, informative text, default button's text) and clicks
    the button with a real mouse click.
    """
    from PySide6 import QtCore, QtTest, QtWidgets

    deadline = QtCore.QDeadlineTimer(timeout_ms)

    def _poll():
        box = QtWidgets.QApplication.activeModalWidget()
        if isinstance(box, QtWidgets.QMessageBox) and box.isVisible():
            if seen is not None:
                default = box.defaultButton()
                seen.append((box.text(), box.informativeText(),
                             default.text().replace("&", "") if default else None))
            for b in box.buttons():
                if b.text().replace("&", "") == button:
                    QtTest.QTest.mouseClick(b, QtCore.Qt.MouseButton.LeftButton)
                    return
            raise AssertionError(f"no {button!r} in {[b.text() for b in box.buttons()]}")
        if not deadline.hasExpired():
            QtCore.QTimer.singleShot(20, _poll)

    QtCore.QTimer.singleShot(20, _poll)


def type_value(qtbot, box, text: str) -> None:
    """Type ``text`` into a spin box as a user does: focus, select all, type, Enter."""
    from PySide6 import QtCore

    box.setFocus()
    box.selectAll()
    qtbot.keyClicks(box, text)
    qtbot.keyClick(box, QtCore.Qt.Key.Key_Return)


def wheel(widget, notches: int = 1) -> None:
    """Turn the mouse wheel over ``widget`` (positive: away from the user)."""
    from PySide6 import QtCore, QtGui, QtWidgets

    pos = QtCore.QPointF(widget.rect().center())
    ev = QtGui.QWheelEvent(pos, QtCore.QPointF(widget.mapToGlobal(pos)), QtCore.QPoint(0, 0),
                           QtCore.QPoint(0, 120 * notches), QtCore.Qt.MouseButton.NoButton,
                           QtCore.Qt.KeyboardModifier.NoModifier,
                           QtCore.Qt.ScrollPhase.NoScrollPhase, False)
    QtWidgets.QApplication.sendEvent(widget, ev)
    QtWidgets.QApplication.processEvents()


def choose(qtbot, combo, text: str) -> None:
    """Pick ``text`` in a combo box with the arrow keys, as a keyboard user does."""
    from PySide6 import QtCore

    target = combo.findText(text)
    assert target >= 0, (text, [combo.itemText(i) for i in range(combo.count())])
    combo.setFocus()
    while combo.currentIndex() != target:
        before = combo.currentIndex()
        key = QtCore.Qt.Key.Key_Down if target > before else QtCore.Qt.Key.Key_Up
        qtbot.keyClick(combo, key)
        assert combo.currentIndex() != before, f"{text}: the combo box did not move"


def vtk_to_qt(widget, x: float, y: float):
    """A VTK display position (origin bottom left) as the widget's ``QPoint``."""
    from PySide6 import QtCore

    return QtCore.QPoint(int(round(x)), widget.height() - 1 - int(round(y)))


def mouse_drag(widget, points, on_step=None, button=None) -> None:
    """Press a button (the left one by default) at ``points[0]``, move through the rest,
    release at the last.

    Real ``QTest`` events on ``widget``; ``points`` are ``QPoint``. ``on_step(point)`` is
    called after each move (the release included). In the 3D view the left button
    rotates, the middle one pans, the right one zooms.
    """
    from PySide6 import QtCore, QtTest, QtWidgets

    left = QtCore.Qt.MouseButton.LeftButton if button is None else button
    none = QtCore.Qt.KeyboardModifier.NoModifier
    QtTest.QTest.mousePress(widget, left, none, points[0])
    for p in points[1:]:
        QtTest.QTest.mouseMove(widget, p)
        QtWidgets.QApplication.processEvents()
        if on_step is not None:
            on_step(p)
    QtTest.QTest.mouseRelease(widget, left, none, points[-1])
    QtWidgets.QApplication.processEvents()
    if on_step is not None:
        on_step(points[-1])


def drag_across(widget, dx: int, dy: int = 0, steps: int = 12, button=None) -> None:
    """A real mouse drag from the middle of ``widget`` by ``(dx, dy)`` pixels (Qt's axes)."""
    from PySide6 import QtCore

    c = widget.rect().center()
    points = [QtCore.QPoint(c.x() + round(dx * k / steps), c.y() + round(dy * k / steps))
              for k in range(steps + 1)]
    mouse_drag(widget, points, button=button)


def without_handles(win, img: np.ndarray, fill=0) -> np.ndarray:
    """``img`` (a picture or a coverage mask of the main view) with the light handles'
    disks blanked: they are drawn over the view, not lit by the scene."""
    out = img.copy()
    h = out.shape[0]
    for handle in win.light_handles.handles:
        if handle.visible:
            x, y = (int(round(c)) for c in handle.spot)
            y, r = h - 1 - y, int(handle.radius) + 6
            out[max(y - r, 0):y + r + 1, max(x - r, 0):x + r + 1] = fill
    return out

"""Start the GUI: ``vislight gui [SCENE] [--screenshot OUT.png] [--size WxH]``."""

from __future__ import annotations

import argparse
import logging
import sys
import time
from pathlib import Path

from vislight.core.errors import VislightError

LOG = logging.getLogger(__name__)

DEFAULT_SIZE = (1400, 900)


def parse_size(text: str | None) -> tuple[int, int]:
    """``"1400x900"`` -> ``(1400, 900)``; raises VislightError naming ``--size``."""
    if not text:
        return DEFAULT_SIZE
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise VislightError(f"expected WIDTHxHEIGHT like 1400x900, got {text!r}",
                            "--size") from None
    if not (200 <= w <= 8192 and 150 <= h <= 8192):
        raise VislightError(f"expected 200..8192 x 150..8192 pixels, got {w}x{h}", "--size")
    return w, h


def application():
    """The QApplication (created once)."""
    from PySide6 import QtWidgets

    app = QtWidgets.QApplication.instance()
    if app is None:
        app = QtWidgets.QApplication(sys.argv[:1])
        app.setApplicationName("vislight")
        app.setOrganizationName("vislight")
    return app


def make_window(scene_path: str | None = None, size=DEFAULT_SIZE, settings=None):
    """Build the main window on a scene file (the default scene without one)."""
    from vislight_ui.main_window import QtMainWindow

    from vislight.core.resources import DEFAULT_SCENE, find_scene
    from vislight.rendering.preflight import load_checked
    from vislight.scene import SceneDocument

    # a shipped scene's name too (a file of that name here wins): the document holds the file
    path = find_scene(scene_path) if scene_path else DEFAULT_SCENE
    scene, warnings = load_checked(path)  # the one load path: what `vislight render` accepts
    for warning in warnings:
        LOG.warning(f"{path}: {warning}")
    doc = SceneDocument(scene, path)
    if scene_path is None:
        doc.path = None  # edits of the default scene are saved somewhere else
    win = QtMainWindow(doc, settings=settings)
    for warning in warnings:  # kept in the message log, as File > Open keeps its warnings
        win.message_log.add("warning", f"{path}: {warning}")
    win.resize(*size)
    return win


def screenshot(win, out: str | Path, inputs=()) -> None:
    """Render every view, let Qt paint, and save a grab of the whole window (atomically)."""
    from PySide6 import QtCore, QtWidgets

    app = QtWidgets.QApplication.instance()
    deadline = QtCore.QDeadlineTimer(300)
    while not deadline.hasExpired():  # let the docks and tab bars settle
        app.processEvents(QtCore.QEventLoop.ProcessEventsFlag.AllEvents, 50)
    win.hide_stray_tab_bars()
    win.render_all()
    from vislight_ui.grab import save_widget

    save_widget(win, out, inputs=inputs, option="--screenshot")


def startup_inputs(args: argparse.Namespace) -> list[Path]:
    """The files ``vislight gui``/``lesson`` reads at start: no ``--screenshot`` may be one.

    The scene file (the default scene without one) and its mesh files, and with a lesson
    (``--lesson N``, ``vislight lesson N``) the lesson's own file and the files it reads.
    """
    from vislight.core.resources import DEFAULT_SCENE, find_scene
    from vislight.rendering.preflight import scene_inputs
    from vislight.scene import load_scene

    files: list[Path] = []
    scene_path = Path(getattr(args, "scene", None) or DEFAULT_SCENE)
    try:
        scene_path = find_scene(scene_path)
        files += scene_inputs(load_scene(scene_path), scene_path)
    except VislightError:  # the window's load says what is wrong, in its words
        files.append(scene_path)
    lesson = getattr(args, "lesson", None)
    if lesson is not None:
        from vislight.lessons import lesson_by_number

        found = lesson_by_number(lesson)
        files.append(found.path)
        try:
            files += scene_inputs(found.scene(), found.path)[1:]
        except VislightError:
            pass
    return files


def run_app(args: argparse.Namespace) -> int:
    """Open the main window; with ``--screenshot`` render, save and exit."""
    t0 = time.perf_counter()
    size = parse_size(getattr(args, "size", None))
    shot = getattr(args, "screenshot", None)
    lesson = getattr(args, "lesson", None)
    if lesson is not None:
        from vislight.lessons import lesson_by_number

        lesson_by_number(lesson)  # a lesson that does not exist: one line, before any window
    inputs = startup_inputs(args) if shot else []
    if shot:  # refused before any window is made: a device, a FIFO, the scene, the lesson...
        from vislight.core.outputs import check_output_file

        check_output_file(shot, "--screenshot", inputs=inputs)
    app = application()
    from PySide6 import QtCore
    from vislight_ui import translation

    translation.install(app, getattr(args, "lang", None))

    settings = None
    if shot:
        # a screenshot uses the default layout, not the user's remembered one
        settings = QtCore.QSettings(QtCore.QSettings.Format.IniFormat,
                                    QtCore.QSettings.Scope.UserScope, "vislight", "screenshot")
        settings.clear()
    win = make_window(getattr(args, "scene", None), size, settings)
    from vislight.core import interrupt as signals
    from vislight.scene import autosave

    # Ctrl-C / SIGTERM: keep the unsaved scene first, then leave with one line
    forget = signals.on_signal(lambda: autosave.keep_document(win.doc))
    wake = QtCore.QTimer(win)  # Python's handlers run only when Python runs: wake it
    wake.timeout.connect(lambda: None)
    wake.start(200)
    try:
        win.show()
        app.processEvents()
        if lesson is not None:
            win.show_lessons(lesson)
        if not shot:
            asked = time.perf_counter()
            win.offer_recovery()  # unsaved work a previous session kept on exit
            t0 += time.perf_counter() - asked  # the time a dialog was open is not start-up
        win.render_all()
        win.statusBar().showMessage(
            translation.tr("first frame after {0} s").format(f"{time.perf_counter() - t0:.2f}"), 8000)
        if not shot:
            return int(app.exec())
        try:
            screenshot(win, shot, [*inputs, *win.input_files()])
        finally:
            win.close()
        print(f"wrote {shot}")
        return 0
    finally:
        wake.stop()
        forget()

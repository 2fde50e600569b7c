"""The main window: the 3D view in the middle, dock panels around it, menus, status bar.

One :class:`~vislight.scene.SceneDocument` is the model. Panels edit it through
``doc.set``; the window listens to ``doc.changed`` and hands each change to the viewport(s),
which render once per event-loop turn however many edits arrive.

The camera has one owner too, the document: the end of each camera interaction in any view
(a drag, a wheel notch, a split pane's) and View > Reset camera go through
:meth:`~vislight.scene.SceneDocument.set_camera` (one change, no undo step); a split view
starts from the document's camera, and the views, the lights' cones, the probe and the
Metrics panel follow its ``camera`` change.
No loop: applying the document's camera to VTK fires no interaction event, and a camera
equal to the stored one is no change.
"""

from __future__ import annotations

import time
from pathlib import Path

from PySide6 import QtCore, QtGui, QtWidgets
from PySide6.QtCore import QT_TR_NOOP
from vislight_ui.dock_layout import DockLayout
from vislight_ui.light_handles import LightHandles
from vislight_ui.lobe import QtLobePlot
from vislight_ui.menus import build_menus, shortcuts_text
from vislight_ui.message_log import QtMessageLog, button_text
from vislight_ui.model_notes import object_name
from vislight_ui.panels.base import QtSelection
from vislight_ui.panels.light import QtLightPanel
from vislight_ui.panels.material import QtMaterialPanel
from vislight_ui.panels.metrics import QtMetricsPanel
from vislight_ui.panels.normals import QtNormalsPanel
from vislight_ui.panels.scene import QtScenePanel
from vislight_ui.panels.shading import QtShadingPanel
from vislight_ui.panels.transform import QtTransformPanel
from vislight_ui.probe import QtProbePanel
from vislight_ui.shader_inspector import QtShaderInspector
from vislight_ui.split_view import QtSplitView
from vislight_ui.translation import tr
from vislight_ui.vector_diagram import QtVectorDiagram
from vislight_ui.view_marks import ViewMarks
from vislight_ui.viewport import QtViewport
from vislight_ui.widgets import QtInputManners, plain_label, plain_message_box

from vislight.core.errors import VislightError
from vislight.rendering.arrows import NormalArrows
from vislight.rendering.preflight import check_scene as preflight_check
from vislight.scene import SceneDocument
from vislight.scene.changes import Change, Kind
from vislight.session import FileSession, Question, RecentFiles
from vislight.session.files import describe_error

SCENE_FILTER = "Scenes (*.toml);;All files (*)"
PNG_FILTER = "PNG images (*.png)"
#: the questions and answers of the "unsaved changes" dialogs (one place, for tr())
#: the dialogs' texts, marked for lupdate here and translated where they are shown
ASK = {
    "title": QT_TR_NOOP("Unsaved changes"),
    "unsaved": QT_TR_NOOP("{name} has unsaved changes.\n{action} replaces them."),
    "detail": QT_TR_NOOP("Save them first, discard them, or cancel and keep working?"),
    "open": QT_TR_NOOP("Opening {path}"),
    "open_another": QT_TR_NOOP("Opening another scene"),
    "new": QT_TR_NOOP("A new scene"),
    "quit": QT_TR_NOOP("Quitting vislight"),
    "untitled": QT_TR_NOOP("The untitled scene"),
    "untitled_object": QT_TR_NOOP("the untitled scene"),
    "restore_title": QT_TR_NOOP("Restore unsaved work"),
    "restore": QT_TR_NOOP("Restore {what}?"),
    "restore_replaces": QT_TR_NOOP("It replaces {current} in this window (no file is changed "
                                   "until you save). Declining forgets the kept copy."),
    "restore_what": QT_TR_NOOP("unsaved changes to {what} from {when}"),
    "an_untitled": QT_TR_NOOP("an untitled scene"),
    "restore_yes": QT_TR_NOOP("Restore"),
    "restore_no": QT_TR_NOOP("Discard the copy"),
    "kept": QT_TR_NOOP("Discarded, they stay one Undo away, and a copy is kept for recovery."),
}


class QtMainWindow(QtWidgets.QMainWindow):
    """The vislight window.

    Parameters
    ----------
    doc : SceneDocument
        The scene being worked on.
    settings : QSettings, optional
        Where the layout and recent files are kept (the user's settings by default).
    """

    def __init__(self, doc: SceneDocument, settings: QtCore.QSettings | None = None,
                 parent=None):
        super().__init__(parent)
        self.doc = doc
        self.settings = settings or QtCore.QSettings("vislight", "vislight")
        self.selection = QtSelection(self)
        self.setObjectName("vislight-main")
        self.resize(1400, 900)

        self.stack = QtWidgets.QStackedWidget()
        self.setCentralWidget(self.stack)
        self.viewport = QtViewport(doc.scene, doc.base_dir)
        self.viewport.error.connect(self.show_error)
        self.viewport.camera_moved.connect(lambda: self.store_camera(self.viewport))
        self.stack.addWidget(self.viewport)
        self._home_camera = doc.get("camera")  # View > Reset camera: the file's camera
        self.split: QtSplitView | None = None
        self._pane_clicks: list = []  # the split panes' click-to-select (view_select.py)
        self.split_mode = "single"
        # every SceneView carries its normals overlay, driven by the scene's [arrows] table
        self.arrows = NormalArrows.of(self.viewport.view)
        if self.arrows is not None:  # the colour bar's title in the GUI's language
            self.arrows.bar.SetTitle(tr("error (deg)"))
        self.marks = ViewMarks()  # selection outline, object labels, "all terms off"
        self.marks.attach(self.viewport.view)

        self._first_frame_done = False
        self.ask_on_close = True  # False: close keeps unsaved work as a recovery, silently
        #: ``ask_unsaved(text) -> "save" | "discard" | "cancel"`` (a dialog by default)
        self.ask_unsaved = self._ask_unsaved_dialog
        #: open / new / save / recovery: the rules, without Qt (the dialogs are callbacks)
        self.files = FileSession(
            doc, ask=self._ask, save_as=self._ask_save_path,
            extra_inputs=lambda: [f for f in [getattr(getattr(self, "lessons", None),
                                                      "lesson_file", None)] if f is not None],
            recent=RecentFiles(lambda: self.settings.value("recent", []),
                               lambda v: self.settings.setValue("recent", v)))
        # validate, commit, then draw: an edit is checked as a pure function of the new
        # scene (the transforms, the sizes, the mesh files, the budget: what the command
        # line checks before it draws), so no edit is committed and then taken back, and no
        # uncommitted scene is drawn
        self.doc.checks.append(
            lambda scene, _change: preflight_check(scene, "edit", self.doc.base_dir))
        self.doc.saved.connect(self._on_doc_saved)
        self.doc.history_changed.connect(self._update_title)
        self.light_handles = LightHandles(self.viewport, doc, self.show_error)
        self.light_handles.select_by_click(self.selection)  # a click on an object selects it

        self.panels = []
        self.layout_ = DockLayout(self, self.settings)  # the docks' places: dock_layout.py
        self.docks = self.layout_.docks
        self.headers = self.layout_.headers
        # the views follow the document before the panels do (a panel may show what the
        # view chose, e.g. an "auto" resolution)
        self.doc.changed.connect(self._on_doc_change)
        self._build_panels()
        self._build_log()
        self.layout_.arrange()
        self._build_menus()
        self._build_status()
        self.viewport.rendered.connect(self._on_frame)
        self._hook_slider_drags()
        self.selection.changed.connect(self._on_selection_change)
        self._update_dock_titles()
        self.layout_.restore()  # the user's own layout, when one is remembered
        self._update_title()
        self._keep_timer = QtCore.QTimer(self)  # a crash loses at most a minute of edits
        self._keep_timer.setInterval(60_000)
        self._keep_timer.timeout.connect(lambda: self.doc.dirty and self.keep_unsaved())
        self._keep_timer.start()
        self._manners = QtInputManners(self)
        QtWidgets.QApplication.instance().installEventFilter(self._manners)

    # -- building -----------------------------------------------------------------------
    def scroll_area(self, name: str) -> QtWidgets.QScrollArea | None:
        """The scroll area around a dock's panel (None for a dock without one)."""
        return self.layout_.scroll_area(name)

    def _build_panels(self) -> None:
        vp = self.viewport
        self.scene_panel = QtScenePanel(
            self.doc, self.selection, lambda i: _object_attr(vp, i, "resolution"))
        vp.auto_changed.connect(lambda _objects: self.scene_panel.refresh())
        self.shading_panel = QtShadingPanel(self.doc, self.selection)
        self.material_panel = QtMaterialPanel(self.doc, self.selection)
        self.light_panel = QtLightPanel(self.doc, self.selection)
        self.transform_panel = QtTransformPanel(
            self.doc, self.selection, lambda i: _object_attr(vp, i, "mesh"))
        self.normals_panel = QtNormalsPanel(self.doc, self.selection,
                                            available=self.arrows is not None)
        if self.arrows is not None:
            vp.rendered.connect(lambda _ms: self.normals_panel.show_count(self.arrows.count))
        self.metrics_panel = QtMetricsPanel(self.doc, self.selection, self.viewport)
        self.lobe = QtLobePlot(self.doc, self.selection)
        self.probe = QtProbePanel(self.doc, self.selection, self.viewport)
        self.vectors = QtVectorDiagram(self.doc, self.selection, self.probe,
                                       lambda: self.light_panel.current)
        self.light_panel.list.currentRowChanged.connect(lambda _row: self.vectors.redraw())
        self.inspector = QtShaderInspector(self.doc, self.selection, self.viewport)
        for p in (self.scene_panel, self.shading_panel, self.material_panel, self.light_panel,
                  self.transform_panel, self.normals_panel, self.metrics_panel, self.lobe,
                  self.vectors, self.probe, self.inspector):
            p.error.connect(self.show_error)
            self.panels.append(p)
        lay = self.layout_
        for name, panel in (("Scene", self.scene_panel), ("Shading", self.shading_panel),
                            ("Material", self.material_panel), ("Light", self.light_panel),
                            ("Transform", self.transform_panel), ("Normals", self.normals_panel),
                            ("Metrics", self.metrics_panel), ("Specular lobe", self.lobe),
                            ("Vectors", self.vectors), ("Probe", self.probe)):
            lay.add(name, panel)
        lay.add("Shader", self.inspector, scroll=False)
        self.shading_panel.scope.currentTextChanged.connect(
            lambda _t: self._update_dock_titles())

    def fit_docks_to_height(self) -> None:
        """In a short window: every panel keeps a column's whole height (see dock_layout)."""
        self.layout_.fit_to_height()

    def hide_stray_tab_bars(self) -> None:
        """Hide dock tab bars Qt left over from layout passes (see dock_layout)."""
        self.layout_.hide_stray_tab_bars()

    def resizeEvent(self, event) -> None:  # noqa: N802 - Qt's name
        """Lay the docks out again for the new size (compact below 820 px, the view kept)."""
        super().resizeEvent(event)
        if self.isVisible():
            QtCore.QTimer.singleShot(0, self.layout_.on_resize)

    def showEvent(self, event) -> None:  # noqa: N802 - Qt's name
        """Size a first start's columns and tidy Qt's dock tab bars once shown."""
        super().showEvent(event)
        self.layout_.on_show()

    def _build_menus(self) -> None:
        build_menus(self)  # menus.py; the slots are the window's
        self._update_recent_menu()

    def shortcuts_text(self) -> str:
        """Every menu action with a shortcut, one per line (Help > Keyboard shortcuts)."""
        return shortcuts_text(self)

    def _build_log(self) -> None:
        self.message_log = QtMessageLog()
        self.layout_.add("Messages", self.message_log, header=False)

    def _build_status(self) -> None:
        self.frame_label = plain_label("")
        self.statusBar().addPermanentWidget(self.frame_label)
        self.log_button = QtWidgets.QToolButton()
        self.log_button.setText(button_text(0))
        self.log_button.setToolTip(tr("Errors and warnings of this session (View > Messages)"))
        self.log_button.setAutoRaise(True)
        self.log_button.clicked.connect(self.show_messages)
        self.statusBar().addPermanentWidget(self.log_button)
        self.message_log.count_changed.connect(
            lambda n, _e: self.log_button.setText(button_text(n)))

    def show_messages(self) -> None:
        """Open the message log."""
        dock = self.docks["Messages"]
        dock.show()
        dock.raise_()

    # -- model -> views -----------------------------------------------------------------
    def _on_doc_change(self, key: str) -> None:
        change = Change(key)
        # the document checked the scene before committing it; a view that still cannot
        # draw it (a mesh file deleted since) says so and keeps what it showed
        ok = self.viewport.set_scene(self.doc.scene, key, self.doc.base_dir)
        if self.split is not None:
            self.split.set_scene(self.doc.scene, key, self.doc.base_dir)
        if change.whole_scene:
            self._home_camera = self.doc.get("camera")
        if change.kind in (Kind.SCENE, Kind.LIGHTS, Kind.CAMERA):
            # the spot cones reach to the document's focal point
            self.light_handles.place(self.doc.scene.lights)
        if ok and change.whole_scene:
            self.selection.set(min(self.selection.index, len(self.doc.scene.objects) - 1))
        if change.whole_scene or change.kind is Kind.OBJECTS or change.index is not None:
            self._update_dock_titles()
            self.marks.select(self._selected())
        self._update_title()

    def _selected(self) -> int:
        return max(0, min(self.selection.index, len(self.doc.scene.objects) - 1))

    def _on_selection_change(self, _index: int) -> None:
        self.marks.select(self._selected())
        self._update_dock_titles()
        self.viewport.request_render()

    def _update_dock_titles(self) -> None:
        """Per-object panels say which object they edit, in a header line."""
        name = object_name(self.doc.scene, self._selected())
        for dock in ("Scene", "Material", "Transform", "Specular lobe"):
            self.headers[dock].setText(tr("editing {0}").format(name) if dock != "Specular lobe"
                                       else tr("the highlight of {0}").format(name))
            self.headers[dock].show()
        shading = self.shading_panel
        self.headers["Shading"].setText(
            tr("editing {0}'s own shading").format(name) if shading.per_object
            else tr("editing the shading of all objects"))
        self.headers["Shading"].show()

    def marks_labels(self, on: bool) -> None:
        """View > Object labels: each object's name as text in the view."""
        self.marks.show_labels(on)
        self.viewport.request_render()

    def reset_layout(self) -> None:
        """View > Reset layout: every dock back where a first start puts it."""
        self.layout_.reset()

    def _hook_slider_drags(self) -> None:
        """Any panel slider drag draws the coarser level of detail (see QtViewport.begin_drag)."""
        for slider in self.findChildren(QtWidgets.QAbstractSlider):
            if isinstance(slider, QtWidgets.QScrollBar):
                continue  # scrolling a panel changes nothing drawn
            slider.sliderPressed.connect(lambda: self._views_drag(True))
            slider.sliderReleased.connect(lambda: self._views_drag(False))

    def _views_drag(self, on: bool) -> None:
        views = [self.viewport] + (list(self.split.panes) if self.split is not None else [])
        for vp in views:
            (vp.begin_drag if on else vp.end_drag)("slider")

    def _on_frame(self, ms: float) -> None:
        if not self._first_frame_done:  # the charts come after the first 3D frame
            self._first_frame_done = True
            QtCore.QTimer.singleShot(0, self.lobe.build)
        vp = self.viewport
        text = tr("{0} ms   {1} triangles   {2} shader builds").format(
            f"{ms:6.1f}", f"{vp.drawn_triangles:,}", vp.view.builds.builds)
        if vp.previewing:  # a drag on a big scene: the coarser level of detail
            text = tr("preview") + "   " + text
        self.frame_label.setText(text)

    def _update_title(self) -> None:
        name = self.doc.path.name if self.doc.path else tr("untitled")
        self.setWindowTitle(f"{name}{' *' if self.doc.dirty else ''} - vislight")
        self.undo_action.setEnabled(self.doc.can_undo)
        self.redo_action.setEnabled(self.doc.can_redo)

    def show_error(self, message: str) -> None:
        """Show a one-line error in the status bar (10 s) and keep it in the message log."""
        self.statusBar().showMessage(f"error: {message}", 10000)
        self.last_error = message
        self.message_log.add("error", message)

    def show_warning(self, message: str) -> None:
        """Show a warning in the status bar (8 s) and keep it in the message log."""
        self.statusBar().showMessage(f"warning: {message}", 8000)
        self.message_log.add("warning", message)

    # -- files --------------------------------------------------------------------------
    def _ask_unsaved_dialog(self, text: str) -> str:
        box = plain_message_box(self, QtWidgets.QMessageBox.Icon.Warning, tr(ASK["title"]), text,
                                tr(ASK["detail"]))  # the text names the file: plain text
        b = QtWidgets.QMessageBox.StandardButton
        box.setStandardButtons(b.Save | b.Discard | b.Cancel)
        box.setDefaultButton(b.Save)  # Enter keeps the work
        box.setEscapeButton(b.Cancel)
        answer = box.exec()
        return {b.Save: "save", b.Discard: "discard"}.get(b(answer), "cancel")

    def _ask(self, question: Question) -> str:
        """The session's unsaved-work question, as the window's dialog (``ask_unsaved``)."""
        name = str(question.source) if question.source else tr(ASK["untitled"])
        text = tr(ASK["unsaved"]).format(name=name, action=question.action)
        return self.ask_unsaved(text + ("\n" + tr(ASK["kept"]) if question.keep else ""))

    def _ask_save_path(self) -> str | None:
        name = self.doc.path.name if self.doc.path else "scene.toml"
        path, _ = QtWidgets.QFileDialog.getSaveFileName(self, tr("Save the scene"),
                                                        self.dialog_dir(name), SCENE_FILTER)
        return path or None

    def maybe_save(self, action: str, *, keep: bool = False, leaving: bool = False) -> bool:
        """Before ``action`` replaces unsaved edits: ask Save / Discard / Cancel.

        See :meth:`vislight.session.FileSession.maybe_save`; a save or a recovery copy that
        fails is shown, and the action does not go on. Returns True when it may.
        """
        try:
            return self.files.maybe_save(action, keep=keep, leaving=leaving)
        except (OSError, VislightError) as exc:
            what = tr("cannot keep a recovery copy: {0}") if keep else tr("cannot save {0}: {1}")
            self.show_error(what.format(describe_error(exc)) if keep else
                            what.format(self.doc.path or "", describe_error(exc)))
            return False

    def open_file(self, path: str | Path, *, ask: bool = True) -> bool:
        """Open a scene file (one undo step); on any error the current scene stays, shown.

        Unsaved edits are not replaced without asking (``ask=False``: the caller asked).
        """
        try:
            opened = self.files.open(path, ask=ask, action=tr(ASK["open"]).format(path=path))
        except (VislightError, OSError) as exc:  # a broken file: nothing asked or replaced
            self.show_error(describe_error(exc))
            return False
        if opened is None:
            return False
        self._update_recent_menu()
        for w in opened.warnings:
            self.message_log.add("warning", f"{path}: {w}")
        note = f" ({'; '.join(opened.warnings)})" if opened.warnings else ""
        self.statusBar().showMessage(tr("opened {0}{1}").format(path, note), 8000)
        return True

    def new_scene(self, *, ask: bool = True) -> bool:
        """Start an untitled default scene, one undo step (asks first about unsaved edits)."""
        try:
            done = self.files.new(ask=ask, action=tr(ASK["new"]))
        except (VislightError, OSError) as exc:
            self.show_error(describe_error(exc))
            return False
        self._update_title()
        return done

    def save_file(self, path: str | Path | None = None) -> bool:
        """Save the scene to ``path`` or its own file (Save As when it has none).

        Its camera is the document's: where the user left the view.
        """
        try:
            saved = self.files.save(path)
        except (OSError, VislightError) as exc:
            self.show_error(tr("cannot save {0}: {1}").format(path or self.doc.path or "", exc))
            return False
        if saved is None:  # Save As cancelled
            return False
        self._update_recent_menu()
        self._update_title()
        self.statusBar().showMessage(tr("saved {0}").format(saved), 5000)
        return True

    def store_camera(self, viewport: QtViewport) -> bool:
        """Put the camera ``viewport`` shows into the document (a camera interaction ended).

        One document change per interaction, none when the camera did not move; not an undo
        step. Returns whether the stored camera changed.
        """
        try:
            return self.doc.set_camera(viewport.camera_value())
        except VislightError as exc:  # e.g. rolled onto the view direction: not a camera
            self.show_error(exc.one_line())
            for vp in self.views():
                vp.show_camera()  # back to the document's
            return False

    def views(self) -> list[QtViewport]:
        """Every 3D view: the main one and the split view's panes."""
        return [self.viewport, *(self.split.panes if self.split is not None else [])]

    def _add_recent(self, path) -> None:
        self.files.recent.add(path)
        self._update_recent_menu()

    def recent_files(self) -> list[str]:
        """Recently opened or saved scenes, newest first."""
        return self.files.recent.files()

    def _update_recent_menu(self) -> None:
        self.recent_menu.clear()
        for p in self.recent_files():
            act = self.recent_menu.addAction(p)
            act.triggered.connect(lambda _c=False, path=p: self.open_file(path))  # asks
        self.recent_menu.setEnabled(bool(self.recent_files()))

    def dialog_dir(self, name: str = "") -> str:
        """Where file dialogs open: the current scene's folder (with ``name`` in it)."""
        folder = self.doc.path.parent if self.doc.path else None
        if folder is None:
            try:
                folder = Path.cwd()
            except FileNotFoundError:  # the working folder was removed: the home folder
                folder = Path.home()
        return str(folder / name) if name else str(folder)

    def _on_new_click(self) -> None:
        self.new_scene()

    def _on_open_click(self) -> None:
        if not self.maybe_save(tr(ASK["open_another"])):
            return
        path, _ = QtWidgets.QFileDialog.getOpenFileName(self, tr("Open a scene"), self.dialog_dir(),
                                                        SCENE_FILTER)
        if path:
            self.open_file(path, ask=False)

    def _on_save_click(self) -> None:
        self.save_file()

    def _on_save_as_click(self) -> bool:
        path = self._ask_save_path()
        return bool(path) and self.save_file(path)

    def _on_doc_saved(self, _path) -> None:
        self._home_camera = self.doc.get("camera")  # the file's camera now

    def input_files(self, *, own_file: bool = True) -> list[Path]:
        """The files the current document reads: nothing the window writes may be one."""
        return self.files.input_files(own_file=own_file)

    def export_view(self, path: str | Path) -> None:
        """Save the 3D view (the split panes side by side in split mode) as a PNG."""
        from vislight.core.atomic_write import resolve_output
        from vislight.core.outputs import save_png

        inputs = self.input_files()
        resolve_output(path, inputs=inputs)  # the scene's own files: refused before the grab
        img = self.split.image() if self.split is not None else self.viewport.image()
        save_png(Path(path), img, inputs=inputs)

    def export_window(self, path: str | Path) -> bool:
        """Save a picture of the whole window (PNG, JPEG or TIFF by the name), atomically."""
        from vislight_ui.grab import save_widget

        from vislight.core.atomic_write import resolve_output

        inputs = self.input_files()
        resolve_output(path, inputs=inputs)
        self.render_all()
        save_widget(self, path, inputs=inputs)
        return True

    def _on_export_view_click(self) -> None:
        path, _ = QtWidgets.QFileDialog.getSaveFileName(self, tr("Export the view"), self.dialog_dir(),
                                                        PNG_FILTER)
        if path:
            self._export(self.export_view, path)

    def _on_export_window_click(self) -> None:
        path, _ = QtWidgets.QFileDialog.getSaveFileName(self, tr("Export the window"), self.dialog_dir(),
                                                        PNG_FILTER)
        if path:
            self._export(self.export_window, path)

    def _export(self, write, path) -> None:
        """Write a picture; an output the writer refuses is shown, not raised in the slot."""
        try:
            write(path)
        except (OSError, VislightError) as exc:
            self.show_error(exc.one_line() if isinstance(exc, VislightError) else str(exc))

    def _on_export_chart_click(self) -> None:
        path, _ = QtWidgets.QFileDialog.getSaveFileName(
            self, tr("Export the chart"), self.dialog_dir(),
            tr("PNG images (*.png);;SVG (*.svg);;PDF (*.pdf)"))
        if path:
            self._export(lambda p: self.lobe.export(p, inputs=self.input_files()), path)

    # -- edit / view ----------------------------------------------------------------------
    def _on_undo_click(self) -> None:
        try:
            if not self.doc.undo():
                self.statusBar().showMessage(tr("nothing to undo"), 2000)
        except VislightError as exc:  # e.g. a mesh file deleted since
            self.show_error(f"cannot undo: {exc.one_line()}")
        self._update_title()

    def _on_redo_click(self) -> None:
        try:
            if not self.doc.redo():
                self.statusBar().showMessage(tr("nothing to redo"), 2000)
        except VislightError as exc:
            self.show_error(f"cannot redo: {exc.one_line()}")
        self._update_title()

    def _on_reset_camera_click(self) -> None:
        """View > Reset camera: the camera of the file as opened (or last saved)."""
        self.doc.set_camera(self._home_camera)  # one change; the views follow it
        for vp in self.views():
            vp.show_camera()  # drawn again even when the document had it already

    def _on_probe_toggle(self, on: bool) -> None:
        self.probe.set_active(on)
        self.docks["Probe"].raise_()

    @property
    def light_handle(self):
        """The handle of the first light (``light_handles`` holds one per light)."""
        return self.light_handles.handles[0]

    def set_split_mode(self, mode: str) -> None:
        """Show one view (``"single"``) or a split view of ``SPLIT_MODES``."""
        if mode == self.split_mode:
            return
        if self.split is not None:
            self.probe.set_views([self.viewport])  # off the panes before they close
            for click in self._pane_clicks:
                click.close()
            self._pane_clicks = []
            self.stack.removeWidget(self.split)
            self.split.close_views()
            self.split.deleteLater()
            self.split = None
        if mode != "single":
            # the panes start from the document's camera (one for all of them), and write
            # it back at the end of each of their interactions
            self.split = QtSplitView(self.doc.scene, mode, self.doc.base_dir)
            self.split.error.connect(self.show_error)
            for pane in self.split.panes:
                pane.camera_moved.connect(lambda p=pane: self.store_camera(p))
            self.stack.addWidget(self.split)
            self.stack.setCurrentWidget(self.split)
            self.probe.set_views(self.split.panes)  # a click probes the pane clicked
            from vislight_ui.view_select import ClickSelect

            # a click on an object in any pane selects it, as in the single view
            self._pane_clicks = [ClickSelect(p, self.selection) for p in self.split.panes]
            self.split.request_render()
        else:
            self.stack.setCurrentWidget(self.viewport)
            self.viewport.request_render()
        self.split_mode = mode
        self.split_actions[mode].setChecked(True)

    def render_all(self) -> None:
        """Render every view now and let Qt paint (before a screenshot)."""
        self.viewport.render_now()
        if self.split is not None:
            self.split.render_now()
        for p in self.panels:
            flush = getattr(p, "flush", None)
            if flush:
                flush()
        QtWidgets.QApplication.processEvents()

    def show_lessons(self, number: int | None = None) -> bool:
        """Open the Lessons dock on lesson ``number`` (the last one seen when None)."""
        from vislight_ui.lessons import attach

        return attach(self).show_lesson(number)

    # -- layout -----------------------------------------------------------------------------
    def save_layout(self) -> None:
        """Remember the window geometry and dock layout."""
        self.layout_.save()

    # -- nothing lost ------------------------------------------------------------------------
    def keep_unsaved(self) -> Path | None:
        """Keep unsaved edits in the recovery folder (on exit, and every minute)."""
        try:
            return self.files.keep_unsaved()
        except (OSError, VislightError) as exc:
            self.show_error(tr("cannot keep a recovery copy: {0}").format(exc))
            return None

    def keep_replaced(self) -> Path | None:
        """Keep the unsaved scene in a recovery slot of its own before a lesson replaces it."""
        try:
            return self.files.keep_replaced()
        except (OSError, VislightError) as exc:
            self.show_error(tr("cannot keep a recovery copy: {0}").format(exc))
            return None

    def offer_recovery(self, ask=None) -> bool:
        """Offer back the newest unsaved scene a previous session kept.

        ``ask(recovery) -> bool`` decides (a dialog by default); restored or declined, the
        recovery is forgotten. Returns True when a scene was restored.
        """
        rec = self.files.pending_recovery()
        if rec is None:
            return False
        if not (ask or self._ask_restore_dialog)(rec):
            self.files.decline(rec)
            return False
        try:
            self.files.restore(rec)
        except VislightError as exc:
            self.show_error(f"cannot restore {rec.describe()}: {exc.one_line()}")
            return False  # kept: it may draw on another day (a mesh file back)
        self._update_title()
        self.statusBar().showMessage(tr("restored {0}").format(self.describe_recovery(rec)), 8000)
        return True

    @staticmethod
    def describe_recovery(rec) -> str:
        """A recovery copy in the GUI's language: ``unsaved changes to FILE from DATE``."""
        when = time.strftime("%Y-%m-%d %H:%M", time.localtime(rec.saved_at))
        what = str(rec.source) if rec.source else tr(ASK["an_untitled"])
        return tr(ASK["restore_what"]).format(what=what, when=when)

    def restore_question(self, rec) -> tuple[str, str]:
        """The restore dialog's question and what it says the restore replaces."""
        current = str(self.doc.path) if self.doc.path else tr(ASK["untitled_object"])
        return (tr(ASK["restore"]).format(what=self.describe_recovery(rec)),
                tr(ASK["restore_replaces"]).format(current=current))

    def _ask_restore_dialog(self, rec) -> bool:
        text, detail = self.restore_question(rec)
        box = plain_message_box(self, QtWidgets.QMessageBox.Icon.Question, tr(ASK["restore_title"]),
                                text, detail)
        yes = box.addButton(tr(ASK["restore_yes"]), QtWidgets.QMessageBox.ButtonRole.AcceptRole)
        no = box.addButton(tr(ASK["restore_no"]), QtWidgets.QMessageBox.ButtonRole.DestructiveRole)
        box.setDefaultButton(yes)  # Enter keeps the work
        box.setEscapeButton(yes)
        box.exec()
        return box.clickedButton() is not no

    def closeEvent(self, event: QtGui.QCloseEvent) -> None:  # noqa: N802 - Qt's name
        """Ask about unsaved work (or keep it), save the layout and release every plotter."""
        if getattr(self, "_shut", False):
            super().closeEvent(event)
            return
        if self.ask_on_close and not self.maybe_save(tr(ASK["quit"]), leaving=True):
            event.ignore()
            return
        self.keep_unsaved()  # not asked (the session ends): kept for the next start
        self.save_layout()
        self.shutdown()
        super().closeEvent(event)

    def shutdown(self) -> None:
        """Detach the panels from the document and close the plotters (idempotent)."""
        if getattr(self, "_shut", False):
            return
        self._shut = True
        self._keep_timer.stop()
        QtWidgets.QApplication.instance().removeEventFilter(self._manners)
        self.doc.changed.disconnect(self._on_doc_change)
        self.doc.history_changed.disconnect(self._update_title)
        self.doc.saved.disconnect(self._on_doc_saved)
        self.files.close()
        self.doc.checks.clear()
        for p in self.panels:
            p.detach()
        for click in self._pane_clicks:
            click.close()
        if self.split is not None:
            self.split.close_views()
        self.light_handles.close()
        self.viewport.close_view()


def _object_attr(viewport: QtViewport, index: int, name: str):
    objs = viewport.view.objects
    return getattr(objs[index], name) if 0 <= index < len(objs) else None

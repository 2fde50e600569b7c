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
from vislight_ui.light_handles import LightHandles
from vislight_ui.lobe import QtLobePlot
from vislight_ui.message_log import QtMessageLog, button_text
from vislight_ui.model_notes import EQUATION, object_name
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
from vislight_ui.split_view import SPLIT_MODES, QtSplitView
from vislight_ui.translation import tr
from vislight_ui.view_marks import ViewMarks
from vislight_ui.viewport import QtViewport
from vislight_ui.widgets import QtInputManners, plain_label, plain_message_box

from vislight.core.errors import VislightError
from vislight.rendering.arrows import NormalArrows
from vislight.rendering.preflight import check_scene as preflight_check
from vislight.rendering.preflight import load_checked
from vislight.scene import SceneDocument, autosave
from vislight.scene.changes import Change, Kind

SCENE_FILTER = "Scenes (*.toml);;All files (*)"
PNG_FILTER = "PNG images (*.png)"
MAX_RECENT = 8
#: the docks' names (keys of ``QtMainWindow.docks``), shown through tr()
DOCK_NAMES = (QT_TR_NOOP("Scene"), QT_TR_NOOP("Shading"), QT_TR_NOOP("Material"),
              QT_TR_NOOP("Light"), QT_TR_NOOP("Transform"), QT_TR_NOOP("Normals"),
              QT_TR_NOOP("Metrics"), QT_TR_NOOP("Specular lobe"), QT_TR_NOOP("Probe"),
              QT_TR_NOOP("Shader"))
#: the left column's width at a first start (the Light panel's rows need about 352 px)
LEFT_WIDTH = 360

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
        self.split_mode = "single"
        # every SceneView carries its normals overlay, driven by the scene's [arrows] table
        self.arrows = NormalArrows.of(self.viewport.view)
        self.marks = ViewMarks()  # selection outline, object labels, "all terms off"
        self.marks.attach(self.viewport.view)

        self._first_frame_done = False
        self.ask_on_close = True  # False: close keeps unsaved work as a recovery, silently
        #: ``ask_unsaved(text) -> "save" | "discard" | "cancel"`` (a dialog by default)
        self.ask_unsaved = self._ask_unsaved_dialog
        self._kept_sources: set = set()  # recovery slots this window wrote
        # validate, commit, then draw: an edit is checked as a pure function of the new
        # scene (the transforms, the sizes, the mesh files, the budget: what the command
        # line checks before it draws), so no edit is committed and then taken back, and no
        # uncommitted scene is drawn
        self.doc.checks.append(
            lambda scene, _change: preflight_check(scene, "edit", self.doc.base_dir))
        self.doc.saved.connect(self._on_doc_saved)
        self.doc.history_changed.connect(self._update_title)
        self.light_handles = LightHandles(self.viewport, doc, self.show_error)

        self.panels = []
        self.docks: dict[str, QtWidgets.QDockWidget] = {}
        self.headers: dict[str, QtWidgets.QLabel] = {}
        self._compact = False
        # the views follow the document before the panels do (a panel may show what the
        # view chose, e.g. an "auto" resolution)
        self.doc.changed.connect(self._on_doc_change)
        self._build_panels()
        self._build_log()
        self._build_menus()
        self._build_status()
        self.viewport.rendered.connect(self._on_frame)
        self._hook_slider_drags()
        self.selection.changed.connect(self._on_selection_change)
        self._update_dock_titles()
        self._default_state = self.saveState()  # View > Reset layout
        self._restore_layout()
        self._update_title()
        self._keep_timer = QtCore.QTimer(self)  # a crash loses at most a minute of edits
        self._keep_timer.setInterval(60_000)
        self._keep_timer.timeout.connect(lambda: self.doc.dirty and self.keep_unsaved())
        self._keep_timer.start()
        self._manners = QtInputManners(self)
        QtWidgets.QApplication.instance().installEventFilter(self._manners)

    # -- building -----------------------------------------------------------------------
    def _dock(self, name: str, widget: QtWidgets.QWidget, area,
              scroll: bool = True) -> QtWidgets.QDockWidget:
        """A dock holding ``widget`` under a header line (which object it edits).

        The panel sits in a scroll area; ``scroll=False``: the widget scrolls its own parts,
        and its buttons stay in sight.
        """
        dock = QtWidgets.QDockWidget(tr(name), self)  # the name: one of DOCK_NAMES
        dock.setObjectName(f"dock-{name.lower().replace(' ', '-')}")
        body = QtWidgets.QWidget()
        lay = QtWidgets.QVBoxLayout(body)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.setSpacing(0)
        header = plain_label("")
        header.setObjectName("panel-header")
        header.setStyleSheet("QLabel { font-weight: bold; padding: 2px 6px; }")
        header.hide()
        lay.addWidget(header)
        if scroll:
            area_ = QtWidgets.QScrollArea()
            area_.setWidgetResizable(True)
            area_.setFrameShape(QtWidgets.QFrame.Shape.NoFrame)
            area_.setWidget(widget)
            lay.addWidget(area_, 1)
        else:
            lay.addWidget(widget, 1)
        dock.setWidget(body)
        self.addDockWidget(area, dock)
        self.docks[name] = dock
        self.headers[name] = header
        return dock

    def scroll_area(self, name: str) -> QtWidgets.QScrollArea | None:
        """The scroll area around a dock's panel (None for a dock without one)."""
        return self.docks[name].widget().findChild(QtWidgets.QScrollArea)

    def _build_panels(self) -> None:
        left = QtCore.Qt.DockWidgetArea.LeftDockWidgetArea
        right = QtCore.Qt.DockWidgetArea.RightDockWidgetArea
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
        self.inspector = QtShaderInspector(self.doc, self.selection, self.viewport)
        for p in (self.scene_panel, self.shading_panel, self.material_panel, self.light_panel,
                  self.transform_panel, self.normals_panel, self.metrics_panel, self.lobe,
                  self.probe, self.inspector):
            p.error.connect(self.show_error)
            self.panels.append(p)
        # the left column: what the scene is and how it is lit, one panel at a time (each
        # gets the column's whole height: nothing cut off at 1024x700); the right column:
        # the transform and the measures above, the lobe below; the probe's table and the
        # shader editor in a short strip under the view
        d_scene = self._dock("Scene", self.scene_panel, left)
        d_shading = self._dock("Shading", self.shading_panel, left)
        d_material = self._dock("Material", self.material_panel, left)
        d_light = self._dock("Light", self.light_panel, left)
        d_transform = self._dock("Transform", self.transform_panel, right)
        d_normals = self._dock("Normals", self.normals_panel, right)
        d_metrics = self._dock("Metrics", self.metrics_panel, right)
        d_lobe = self._dock("Specular lobe", self.lobe, right)
        bottom = QtCore.Qt.DockWidgetArea.BottomDockWidgetArea
        corner = QtCore.Qt.Corner
        self.setCorner(corner.BottomLeftCorner, left)  # the strip is under the view only
        self.setCorner(corner.BottomRightCorner, right)
        d_probe = self._dock("Probe", self.probe, bottom)
        d_shader = self._dock("Shader", self.inspector, bottom, scroll=False)
        for a, b in ((d_scene, d_shading), (d_shading, d_material), (d_material, d_light),
                     (d_transform, d_normals), (d_normals, d_metrics), (d_probe, d_shader)):
            self.tabifyDockWidget(a, b)
        for d in (d_scene, d_transform, d_lobe, d_shader):
            d.raise_()
        self._default_sizes = ([d_transform, d_lobe, d_shader], [480, 230, 270],
                               [d_scene, d_transform], [LEFT_WIDTH, 330])
        self._layout_sizes = self._default_sizes
        self.shading_panel.scope.currentTextChanged.connect(
            lambda _t: self._update_dock_titles())

    def fit_docks_to_height(self) -> None:
        """In a short window (under 820 px): the right column one tab group, the probe left.

        The Transform panel and the lobe do not both fit the right column's height; the
        strip under the view is too short for the probe's point and terms (about 20 lines
        in a column 360 px wide).
        """
        if self.height() >= 820 or self._compact:
            return
        self._compact = True
        d = self.docks
        right = QtCore.Qt.DockWidgetArea.RightDockWidgetArea
        left = QtCore.Qt.DockWidgetArea.LeftDockWidgetArea
        for name, area, beside in (("Specular lobe", right, "Metrics"), ("Probe", left, "Light")):
            hidden = d[name].isHidden()  # closed by the user (or a test): stays closed
            self.removeDockWidget(d[name])
            self.addDockWidget(area, d[name])
            self.tabifyDockWidget(d[beside], d[name])
            d[name].setHidden(hidden)
        d["Transform"].raise_()
        d["Scene"].raise_()
        d["Shader"].raise_()
        d["Specular lobe"].setWindowTitle(tr("Lobe"))  # four tab names in a narrow column
        self._default_sizes = ([d["Shader"]], [190], [d["Scene"], d["Transform"]],
                               [LEFT_WIDTH, 305])

    def hide_stray_tab_bars(self) -> None:
        """Hide dock tab bars Qt left over from layout passes (drawn over the status bar).

        Qt 6 can keep an unused QTabBar of a tabified dock group visible at a stale place;
        a used tab bar sits right under one of its group's docks.
        """
        docks = [d for d in self.docks.values() if d.isVisible() and not d.isFloating()]
        for tb in self.findChildren(QtWidgets.QTabBar, options=QtCore.Qt.FindChildOption.
                                    FindDirectChildrenOnly):
            r = tb.geometry()
            names = {tb.tabText(i) for i in range(tb.count())}
            used = any(d.windowTitle() in names and abs(d.geometry().bottom() + 1 - r.top()) <= 3
                       and d.geometry().left() <= r.center().x() <= d.geometry().right()
                       for d in docks)
            tb.setVisible(used)

    def showEvent(self, event) -> None:  # noqa: N802 - Qt's name
        """Tidy Qt's dock tab bars once the layout has settled."""
        super().showEvent(event)
        if self._default_sizes is not None:  # a first start: no remembered layout
            self.fit_docks_to_height()
            v, vs, h, hs = self._default_sizes
            self.resizeDocks(v, vs, QtCore.Qt.Orientation.Vertical)
            self.resizeDocks(h, hs, QtCore.Qt.Orientation.Horizontal)
            self._default_sizes = None
        QtCore.QTimer.singleShot(0, self.hide_stray_tab_bars)

    def _action(self, menu, text: str, slot, shortcut=None, checkable=False) -> QtGui.QAction:
        act = QtGui.QAction(text, self)
        if shortcut is not None:
            act.setShortcut(QtGui.QKeySequence(shortcut))
        act.setCheckable(checkable)
        act.triggered.connect(slot)
        menu.addAction(act)
        return act

    def _build_menus(self) -> None:
        bar = self.menuBar()
        keys = QtGui.QKeySequence.StandardKey
        m = bar.addMenu(tr("&File"))
        self._action(m, tr("&New"), self._on_new_click, keys.New)
        self._action(m, tr("&Open..."), self._on_open_click, keys.Open)
        self.recent_menu = m.addMenu(tr("Open &recent"))
        self._action(m, tr("&Save"), self._on_save_click, keys.Save)
        self._action(m, tr("Save &as..."), self._on_save_as_click, keys.SaveAs)
        m.addSeparator()
        self._action(m, tr("Export &view as PNG..."), self._on_export_view_click, "Ctrl+E")
        self._action(m, tr("Export &window as PNG..."), self._on_export_window_click, "Ctrl+Shift+E")
        self._action(m, tr("Export the specular lobe &chart..."), self._on_export_chart_click)
        m.addSeparator()
        self._action(m, tr("&Quit"), self.close, keys.Quit)
        e = bar.addMenu(tr("&Edit"))
        self.undo_action = self._action(e, tr("&Undo"), self._on_undo_click, keys.Undo)
        self.redo_action = self._action(e, tr("&Redo"), self._on_redo_click, keys.Redo)
        v = bar.addMenu(tr("&View"))
        self._action(v, tr("&Reset camera"), self._on_reset_camera_click, "R")
        self.probe_action = self._action(v, tr("&Probe a point (click the surface)"),
                                         self._on_probe_toggle, "P", checkable=True)
        sm = v.addMenu(tr("&Split view"))
        group = QtGui.QActionGroup(self)
        self.split_actions = {}
        for i, mode in enumerate([QT_TR_NOOP("single"), *SPLIT_MODES]):
            act = self._action(sm, tr(mode), lambda _c=False, md=mode: self.set_split_mode(md),
                               f"Ctrl+{i + 1}", checkable=True)
            group.addAction(act)
            self.split_actions[mode] = act
        self.split_actions["single"].setChecked(True)
        self.labels_action = self._action(v, tr("Object &labels in the view"),
                                          self.marks_labels, "L", checkable=True)
        self._action(v, tr("Reset &layout"), self.reset_layout)
        v.addSeparator()
        for dock in self.docks.values():
            v.addAction(dock.toggleViewAction())
        h = bar.addMenu(tr("&Help"))
        self._action(h, tr("&Lessons"), lambda: self.show_lessons(), "F1")
        self._action(h, tr("&Keyboard shortcuts"), self._on_shortcuts_click, "Ctrl+F1")
        self._action(h, tr("&Documentation"), self._on_docs_click)
        self._action(h, tr("&About vislight"), self._on_about_click)
        self._update_recent_menu()

    def _build_log(self) -> None:
        self.message_log = QtMessageLog()
        dock = QtWidgets.QDockWidget(tr("Messages"), self)
        dock.setObjectName("dock-messages")
        dock.setWidget(self.message_log)
        self.addDockWidget(QtCore.Qt.DockWidgetArea.BottomDockWidgetArea, dock)
        self.docks["Messages"] = dock
        self.tabifyDockWidget(self.docks["Shader"], dock)
        dock.hide()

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
        for dock in self.docks.values():
            dock.setFloating(False)
        self.restoreState(self._default_state)
        self.docks["Messages"].hide()
        self._compact = False
        self._default_sizes = self._layout_sizes
        self.fit_docks_to_height()
        v, vs, h, hs = self._default_sizes
        self._default_sizes = None
        self.resizeDocks(v, vs, QtCore.Qt.Orientation.Vertical)
        self.resizeDocks(h, hs, QtCore.Qt.Orientation.Horizontal)
        QtCore.QTimer.singleShot(0, self.hide_stray_tab_bars)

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

    def _scene_name(self) -> str:
        return str(self.doc.path) if self.doc.path else tr(ASK["untitled"])

    def maybe_save(self, action: str, *, keep: bool = False) -> bool:
        """Before ``action`` replaces unsaved edits: ask Save / Discard / Cancel.

        ``keep=True``: the action is one undo step (a lesson's scene), and Discard keeps a
        recovery copy of the edits (:meth:`keep_replaced`); the question says so.
        Returns True when the action may go on (saved, discarded, or nothing unsaved).
        """
        if not self.doc.dirty:
            return True
        text = tr(ASK["unsaved"]).format(name=self._scene_name(), action=action)
        answer = self.ask_unsaved(text + ("\n" + tr(ASK["kept"]) if keep else ""))
        if answer == "save":
            return self.save_file()
        if answer == "discard":
            if keep:
                self.keep_replaced()
                return True
            self._forget_recoveries()
            self.doc.mark_clean()  # nothing is kept of it on the way out
            return True
        return False

    def open_file(self, path: str | Path, *, ask: bool = True) -> bool:
        """Open a scene file; on any error the current scene stays and the error is shown.

        Unsaved edits are not replaced without asking (``ask=False``: the caller asked).
        """
        try:
            scene, warnings = load_checked(path)  # what the CLI accepts, and no more
        except (VislightError, OSError) as exc:  # a broken file: nothing to ask about
            self.show_error(exc.one_line() if isinstance(exc, VislightError) else str(exc))
            return False
        if ask and not self.maybe_save(tr(ASK["open"]).format(path=path)):
            return False
        try:
            # the document asks the view first: a file it cannot draw (a missing mesh
            # file...) is refused and the current scene stays
            self.doc.replace(scene, path)
        except (VislightError, OSError) as exc:
            self.show_error(exc.one_line() if isinstance(exc, VislightError) else str(exc))
            return False
        self._add_recent(path)
        for w in warnings:
            self.message_log.add("warning", f"{path}: {w}")
        note = f" ({'; '.join(warnings)})" if warnings else ""
        self.statusBar().showMessage(tr("opened {0}{1}").format(path, note), 8000)
        return True

    def new_scene(self, *, ask: bool = True) -> bool:
        """Start an untitled default scene (asks first about unsaved edits)."""
        from vislight.core.resources import DEFAULT_SCENE
        from vislight.scene import load_scene

        if ask and not self.maybe_save(tr(ASK["new"])):
            return False
        try:
            self.doc.replace(load_scene(DEFAULT_SCENE), untitled=True)
        except VislightError as exc:
            self.show_error(exc.one_line())
            return False
        self._update_title()
        return True

    def save_file(self, path: str | Path | None = None) -> bool:
        """Save the scene to ``path`` or its own file.

        Its camera is the document's: where the user left the view.
        """
        target = path or self.doc.path
        if target is None:
            return self._on_save_as_click()
        try:
            saved = self.doc.save(target, inputs=self.input_files(own_file=False))
        except (OSError, VislightError) as exc:
            self.show_error(tr("cannot save {0}: {1}").format(target, exc))
            return False
        self._add_recent(saved)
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
        path = str(Path(path).resolve())
        recent = [p for p in self.recent_files() if p != path]
        self.settings.setValue("recent", [path, *recent][:MAX_RECENT])
        self._update_recent_menu()

    def recent_files(self) -> list[str]:
        """Recently opened or saved scenes, newest first."""
        value = self.settings.value("recent", [])
        if isinstance(value, str):
            value = [value]
        return [str(v) for v in (value or [])]

    def _update_recent_menu(self) -> None:
        self.recent_menu.clear()
        for p in self.recent_files():
            act = self.recent_menu.addAction(p)
            act.triggered.connect(lambda _c=False, path=p: self.open_file(path))  # asks
        self.recent_menu.setEnabled(bool(self.recent_files()))

    def dialog_dir(self, name: str = "") -> str:
        """Where file dialogs open: the current scene's folder (with ``name`` in it)."""
        folder = self.doc.path.parent if self.doc.path else Path.cwd()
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
        name = self.doc.path.name if self.doc.path else "scene.toml"
        path, _ = QtWidgets.QFileDialog.getSaveFileName(self, tr("Save the scene"),
                                                        self.dialog_dir(name), SCENE_FILTER)
        return bool(path) and self.save_file(path)

    def _on_doc_saved(self, path) -> None:
        self._home_camera = self.doc.get("camera")  # the file's camera now
        # the work is in a file now: no recovery of it (under any name) is offered again
        self._forget_recoveries()
        autosave.discard(path)

    def _forget_recoveries(self) -> None:
        for source in self._kept_sources:
            autosave.discard(source)
        self._kept_sources.clear()

    def input_files(self, *, own_file: bool = True) -> list[Path]:
        """The files the current document reads: nothing the window writes may be one.

        Its scene file (with ``own_file``; Save writes it, of course), each mesh file of the
        scene, and the file of the lesson whose scene it holds.
        """
        from vislight.mesh.read import resolve_path

        files = [self.doc.path] if own_file and self.doc.path is not None else []
        files += [resolve_path(o.path, self.doc.base_dir) for o in self.doc.scene.objects
                  if getattr(o, "shape", None) == "mesh" and getattr(o, "path", None)]
        lesson = getattr(getattr(self, "lessons", None), "lesson_file", None)
        return files + ([lesson] if lesson is not None else [])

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

    def _on_about_click(self) -> None:
        from vislight import __version__

        QtWidgets.QMessageBox.about(
            self, tr("About vislight"),
            f"vislight {__version__}: a lab for the Phong illumination model.\n\n"
            f"{EQUATION}\n\n"
            "Our GLSL lighting in VTK, exact reference renders, normals and transforms.")

    def shortcuts_text(self) -> str:
        """Every menu action with a shortcut, one per line."""
        rows = []
        for menu in self.menuBar().findChildren(QtWidgets.QMenu):
            for act in menu.actions():
                key = act.shortcut().toString(QtGui.QKeySequence.SequenceFormat.NativeText)
                if key and not act.isSeparator():
                    rows.append(f"{key:>16}   {act.text().replace('&', '')}")
        mouse = ["", "In the view:", "  left drag   rotate", "  wheel       zoom",
                 "  shift drag  pan", "  drag the yellow ball   move the light",
                 "  click (probe mode, P)   the equation's terms at that point"]
        return "\n".join([*dict.fromkeys(rows), *mouse])

    def _on_shortcuts_click(self) -> None:
        box = QtWidgets.QMessageBox(self)
        box.setWindowTitle(tr("Keyboard shortcuts"))
        box.setText("<pre>" + self.shortcuts_text() + "</pre>")
        box.exec()

    def _on_docs_click(self) -> None:
        from vislight.core.resources import SCENES_DIR

        docs = Path(SCENES_DIR).resolve().parents[1] / "docs" / "gui.md"
        url = QtCore.QUrl.fromLocalFile(str(docs)) if docs.exists() else QtCore.QUrl(
            "https://pypi.org/project/vislight/")
        if not QtGui.QDesktopServices.openUrl(url):
            self.show_warning(f"cannot open {url.toString()}: see docs/gui.md")

    # -- layout -----------------------------------------------------------------------------
    def _restore_layout(self) -> None:
        geom = self.settings.value("geometry")
        state = self.settings.value("state")
        if geom is not None:
            self.restoreGeometry(geom)
        if state is not None and self.restoreState(state):
            self._default_sizes = None

    def save_layout(self) -> None:
        """Remember the window geometry and dock layout."""
        self.settings.setValue("geometry", self.saveGeometry())
        self.settings.setValue("state", self.saveState())
        self.settings.sync()

    # -- nothing lost ------------------------------------------------------------------------
    def keep_unsaved(self) -> Path | None:
        """Keep unsaved edits in the recovery folder (on exit, and every minute)."""
        try:
            if self.doc.dirty:
                self._kept_sources.add(self.doc.path)
            return autosave.keep_document(self.doc)
        except (OSError, VislightError) as exc:
            self.show_error(tr("cannot keep a recovery copy: {0}").format(exc))
            return None

    def keep_replaced(self) -> Path | None:
        """Keep the unsaved scene in a recovery slot of its own before a lesson replaces it.

        The window's later copies (of the lesson's scene) do not overwrite it, nor does a
        save of another scene forget it; it is offered on the next start like any other.
        """
        try:
            return autosave.keep(self.doc.scene, self.doc.path, tag="replaced")
        except (OSError, VislightError) as exc:
            self.show_error(tr("cannot keep a recovery copy: {0}").format(exc))
            return None

    def offer_recovery(self, ask=None) -> bool:
        """Offer back the newest unsaved scene a previous session kept.

        ``ask(recovery) -> bool`` decides (a dialog by default); restored or declined, the
        recovery is forgotten. Returns True when a scene was restored.
        """
        kept = autosave.pending()
        if not kept:
            return False
        rec = kept[0]
        restore = bool((ask or self._ask_restore_dialog)(rec))
        if restore:
            try:
                # the restored scene keeps its own origin: an untitled one stays untitled
                self.doc.replace(rec.scene, rec.source, untitled=rec.source is None,
                                 unsaved=True)
            except VislightError as exc:
                self.show_error(f"cannot restore {rec.describe()}: {exc.one_line()}")
                return False  # kept: it may draw on another day (a mesh file back)
            self._update_title()
            self.statusBar().showMessage(tr("restored {0}").format(self.describe_recovery(rec)), 8000)
        autosave.discard(rec)
        return restore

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
        if self.ask_on_close and not self.maybe_save(tr(ASK["quit"])):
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
        self.doc.checks.clear()
        for p in self.panels:
            p.detach()
        if self.split is not None:
            self.split.close_views()
        self.light_handles.close()
        self.viewport.close_view()


def _object_attr(viewport: QtViewport, index: int, name: str):
    objs = viewport.view.objects
    return getattr(objs[index], name) if 0 <= index < len(objs) else None

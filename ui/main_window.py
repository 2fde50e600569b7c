"""The main window: the 3D view in the middle, dock panels around it, menus, status bar.

One :class:`~vislight.scene.SceneDocument` is the model. Panels edit it through
``doc.set``; the window listens to ``doc.changed`` and hands each change to the viewport(s),
which render once per event-loop turn however many edits arrive.
"""

from __future__ import annotations

from pathlib import Path

from PySide6 import QtCore, QtGui, QtWidgets
from PySide6.QtCore import QT_TR_NOOP
from vislight_ui.light_handles import LightHandles
from vislight_ui.lobe import QtLobePlot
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
from vislight_ui.viewport import QtViewport

from vislight.core.errors import VislightError
from vislight.render.arrows import NormalArrows
from vislight.render.preflight import load_checked
from vislight.scene import SceneDocument, autosave, get_value

SCENE_FILTER = "Scenes (*.toml);;All files (*)"
PNG_FILTER = "PNG images (*.png)"
MAX_RECENT = 8
#: the docks' names (keys of ``QtMainWindow.docks``), shown through tr()
DOCK_NAMES = (QT_TR_NOOP("Scene"), QT_TR_NOOP("Shading"), QT_TR_NOOP("Material"),
              QT_TR_NOOP("Light"), QT_TR_NOOP("Transform"), QT_TR_NOOP("Normals"),
              QT_TR_NOOP("Metrics"), QT_TR_NOOP("Specular lobe"), QT_TR_NOOP("Probe"),
              QT_TR_NOOP("Shader"))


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
        self.stack.addWidget(self.viewport)
        self.split: QtSplitView | None = None
        self.split_mode = "single"
        # every SceneView carries its normals overlay, driven by the scene's [arrows] table
        self.arrows = NormalArrows.of(self.viewport.view)

        self._view_ok = True
        self._good_scene = doc.scene
        self._first_frame_done = False
        self.light_handles = LightHandles(self.viewport, doc, self.show_error)

        self.panels = []
        self.docks: dict[str, QtWidgets.QDockWidget] = {}
        # the views follow the document before the panels do (a panel may show what the
        # view chose, e.g. an "auto" resolution)
        self.doc.changed.connect(self._on_doc_change)
        self._build_panels()
        self._build_menus()
        self._build_status()
        self.viewport.rendered.connect(self._on_frame)
        self._restore_layout()
        self._update_title()
        self._keep_timer = QtCore.QTimer(self)  # a crash loses at most a minute of edits
        self._keep_timer.setInterval(60_000)
        self._keep_timer.timeout.connect(lambda: self.doc.dirty and self.keep_unsaved())
        self._keep_timer.start()

    # -- building -----------------------------------------------------------------------
    def _dock(self, name: str, widget: QtWidgets.QWidget, area) -> QtWidgets.QDockWidget:
        dock = QtWidgets.QDockWidget(tr(name), self)  # the name: one of DOCK_NAMES
        dock.setObjectName(f"dock-{name.lower().replace(' ', '-')}")
        scroll = QtWidgets.QScrollArea()
        scroll.setWidgetResizable(True)
        scroll.setWidget(widget)
        dock.setWidget(scroll)
        self.addDockWidget(area, dock)
        self.docks[name] = dock
        return dock

    def _build_panels(self) -> None:
        left = QtCore.Qt.DockWidgetArea.LeftDockWidgetArea
        right = QtCore.Qt.DockWidgetArea.RightDockWidgetArea
        bottom = QtCore.Qt.DockWidgetArea.BottomDockWidgetArea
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
        d_scene = self._dock("Scene", self.scene_panel, left)
        self._dock("Shading", self.shading_panel, left)
        d_material = self._dock("Material", self.material_panel, left)
        d_light = self._dock("Light", self.light_panel, left)
        d_transform = self._dock("Transform", self.transform_panel, right)
        d_normals = self._dock("Normals", self.normals_panel, right)
        d_metrics = self._dock("Metrics", self.metrics_panel, right)
        d_lobe = self._dock("Specular lobe", self.lobe, right)
        d_probe = self._dock("Probe", self.probe, bottom)
        d_shader = self._dock("Shader", self.inspector, bottom)
        for a, b in ((d_material, d_light), (d_transform, d_normals), (d_metrics, d_lobe),
                     (d_probe, d_shader)):
            self.tabifyDockWidget(a, b)
            a.raise_()
        d_lobe.raise_()
        self._default_sizes = ([d_probe], [235], [d_scene, d_transform], [360, 330])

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
        v.addSeparator()
        for dock in self.docks.values():
            v.addAction(dock.toggleViewAction())
        h = bar.addMenu(tr("&Help"))
        self._action(h, tr("&Lessons"), lambda: self.show_lessons(), "Ctrl+L")
        self._action(h, tr("&About"), self._on_about_click)
        self._update_recent_menu()

    def _build_status(self) -> None:
        self.frame_label = QtWidgets.QLabel("")
        self.statusBar().addPermanentWidget(self.frame_label)

    # -- model -> views -----------------------------------------------------------------
    def _on_doc_change(self, key: str) -> None:
        ok = self.viewport.set_scene(self.doc.scene, key, self.doc.base_dir)
        self._view_ok = ok
        if ok:
            self._good_scene = self.doc.scene
        elif key and self._good_scene is not None:
            # valid as data but not drawable (a mesh file that does not read, a matrix
            # that flattens the object to a line): the last good value comes back
            self.doc.set(key, get_value(self._good_scene, key), record=False)
            return
        if self.split is not None:
            self.split.set_scene(self.doc.scene, key, self.doc.base_dir)
        if not key or key.startswith("light") or key.startswith("camera"):
            self.light_handles.place(self.doc.scene.lights)
        if ok and not key:
            self.selection.set(min(self.selection.index, len(self.doc.scene.objects) - 1))
        self._update_title()

    def _on_frame(self, ms: float) -> None:
        if not self._first_frame_done:  # the charts come after the first 3D frame
            self._first_frame_done = True
            QtCore.QTimer.singleShot(0, self.lobe.build)
        self.frame_label.setText(
            tr("{0} ms   {1} triangles   {2} shader builds").format(
                f"{ms:6.1f}", f"{self.viewport.view.triangles:,}", self.viewport.view.builds.builds)
        )

    def _update_title(self) -> None:
        name = self.doc.path.name if self.doc.path else tr("untitled")
        self.setWindowTitle(f"{name}{' *' if self.doc.dirty else ''} - vislight")
        self.undo_action.setEnabled(bool(self.doc._undo))
        self.redo_action.setEnabled(bool(self.doc._redo))

    def show_error(self, message: str) -> None:
        """Show a one-line error in the status bar (kept 10 s) and in the log."""
        self.statusBar().showMessage(tr("error: {0}").format(message), 10000)
        self.last_error = message

    # -- files --------------------------------------------------------------------------
    def open_file(self, path: str | Path) -> bool:
        """Open a scene file; on any error the current scene stays and the error is shown."""
        try:
            scene, warnings = load_checked(path)  # what the CLI accepts, and no more
        except (VislightError, OSError) as exc:
            self.show_error(exc.one_line() if isinstance(exc, VislightError) else str(exc))
            return False
        old_scene, old_path = self.doc.scene, self.doc.path
        self.doc.replace(scene, path)
        if not self._view_ok:
            # the view could not draw it (a missing mesh file...): back to the last good one
            self.doc.replace(old_scene, old_path)
            return False
        self._add_recent(path)
        note = f" ({'; '.join(warnings)})" if warnings else ""
        self.statusBar().showMessage(tr("opened {0}{1}").format(path, note), 8000)
        return True

    def save_file(self, path: str | Path | None = None) -> bool:
        """Save the scene (with the current camera) to ``path`` or its own file."""
        target = path or self.doc.path
        if target is None:
            return self._on_save_as_click()
        self._store_camera()
        try:
            saved = self.doc.save(target)
        except (OSError, VislightError) as exc:
            self.show_error(tr("cannot save {0}: {1}").format(target, exc))
            return False
        self._add_recent(saved)
        self._update_title()
        self.statusBar().showMessage(tr("saved {0}").format(saved), 5000)
        return True

    def _store_camera(self) -> None:
        cam = self.viewport.view.renderer.GetActiveCamera()
        # the view angle stays the scene's: the view only widens it to fit its own shape
        value = {"position": list(cam.GetPosition()), "focal_point": list(cam.GetFocalPoint()),
                 "view_up": list(cam.GetViewUp()),
                 "view_angle": self.doc.scene.camera.view_angle}
        try:
            self.doc.set("camera", value, record=False)
        except VislightError:
            pass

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
            act.triggered.connect(lambda _c=False, path=p: self.open_file(path))
        self.recent_menu.setEnabled(bool(self.recent_files()))

    def _on_open_click(self) -> None:
        path, _ = QtWidgets.QFileDialog.getOpenFileName(self, tr("Open a scene"), "", SCENE_FILTER)
        if path:
            self.open_file(path)

    def _on_save_click(self) -> None:
        self.save_file()

    def _on_save_as_click(self) -> bool:
        path, _ = QtWidgets.QFileDialog.getSaveFileName(self, tr("Save the scene"), "", SCENE_FILTER)
        return bool(path) and self.save_file(path)

    def export_view(self, path: str | Path) -> None:
        """Save the 3D view (the split panes side by side in split mode) as a PNG."""
        from vislight.cli.common import save_png

        img = self.split.image() if self.split is not None else self.viewport.image()
        save_png(Path(path), img)

    def export_window(self, path: str | Path) -> bool:
        """Save a picture of the whole window (PNG, JPEG or TIFF by the name), atomically."""
        from vislight_ui.grab import save_widget

        self.render_all()
        save_widget(self, path)
        return True

    def _on_export_view_click(self) -> None:
        path, _ = QtWidgets.QFileDialog.getSaveFileName(self, tr("Export the view"), "", PNG_FILTER)
        if path:
            self._export(self.export_view, path)

    def _on_export_window_click(self) -> None:
        path, _ = QtWidgets.QFileDialog.getSaveFileName(self, tr("Export the window"), "",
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
            self, tr("Export the chart"), "", tr("PNG images (*.png);;SVG (*.svg);;PDF (*.pdf)"))
        if path:
            self._export(self.lobe.export, path)

    # -- edit / view ----------------------------------------------------------------------
    def _on_undo_click(self) -> None:
        if not self.doc.undo():
            self.statusBar().showMessage(tr("nothing to undo"), 2000)
        self._update_title()

    def _on_redo_click(self) -> None:
        if not self.doc.redo():
            self.statusBar().showMessage(tr("nothing to redo"), 2000)
        self._update_title()

    def _on_reset_camera_click(self) -> None:
        self.viewport.view.apply_camera()
        self.viewport.fit_camera()
        self.viewport.request_render()
        if self.split is not None:
            self.split.reset_camera()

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
            self.stack.removeWidget(self.split)
            self.split.close_views()
            self.split.deleteLater()
            self.split = None
        if mode != "single":
            cam = self.viewport.view.renderer.GetActiveCamera()
            self.split = QtSplitView(self.doc.scene, mode, self.doc.base_dir, camera=cam)
            self.split.error.connect(self.show_error)
            self.stack.addWidget(self.split)
            self.stack.setCurrentWidget(self.split)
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
        QtWidgets.QMessageBox.about(
            self, "vislight",
            tr("vislight: a lab for the Phong illumination model.\n"
            "Our GLSL lighting in VTK, exact reference renders, normals and transforms."))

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
            return autosave.keep_document(self.doc)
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
        if ask is None:
            def ask(r):
                answer = QtWidgets.QMessageBox.question(
                    self, "vislight", tr("Restore {0}?").format(r.describe()))
                return answer == QtWidgets.QMessageBox.StandardButton.Yes
        restore = bool(ask(rec))
        if restore:
            self.doc.replace(rec.scene, rec.source)
            self.doc.dirty = True
            self._update_title()
            self.statusBar().showMessage(tr("restored {0}").format(rec.describe()), 8000)
        autosave.discard(rec)
        return restore

    def closeEvent(self, event: QtGui.QCloseEvent) -> None:  # noqa: N802 - Qt's name
        """Keep unsaved work, save the layout and release every plotter."""
        self.keep_unsaved()
        self.save_layout()
        self.shutdown()
        super().closeEvent(event)

    def shutdown(self) -> None:
        """Detach the panels from the document and close the plotters (idempotent)."""
        if getattr(self, "_shut", False):
            return
        self._shut = True
        self._keep_timer.stop()
        self.doc.changed.disconnect(self._on_doc_change)
        for p in self.panels:
            p.detach()
        if self.split is not None:
            self.split.close_views()
        self.light_handles.close()
        self.viewport.close_view()


def _object_attr(viewport: QtViewport, index: int, name: str):
    objs = viewport.view.objects
    return getattr(objs[index], name) if 0 <= index < len(objs) else None

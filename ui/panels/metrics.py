"""The Metrics panel: frame time, triangles, shader builds, regime warnings, error.

The error is against the exact reference: live for small windows, on demand otherwise.
The numbers shown are of one picture: once the picture changes (the camera, an edit, the
shader snippet) they are marked STALE; a new scene, or an object's new shape or mesh file,
clears them and the heatmap (they were of something no longer there).
"""

from __future__ import annotations

from collections import deque

from PySide6 import QtCore, QtWidgets
from PySide6.QtCore import QT_TR_NOOP
from vislight_ui.panels.base import QtPanel
from vislight_ui.translation import tr
from vislight_ui.widgets import mono_label, plain_label, set_silently

from vislight.core.errors import VislightError
from vislight.core.regimes import regime_warnings
from vislight.scene.changes import Change, Kind
from vislight.scene.document import same_view

#: the largest view (pixels) for which the error is recomputed after every change
LIVE_PIXELS = 320 * 240
#: the heatmap's choices (shown through tr()): index 0 "same", 1 "correct"
MAP_CHOICES = (QT_TR_NOOP("heatmap: vs the exact surface, lit the same way"),
               QT_TR_NOOP("heatmap: vs the correct lighting"))


class QtMetricsPanel(QtPanel):
    """Numbers about the current frame and scene."""

    title = "Metrics"
    kinds = frozenset(Kind)  # every change

    def __init__(self, doc, selection, viewport, parent=None):
        super().__init__(doc, selection, parent)
        self.viewport = viewport
        self.frames: deque[float] = deque(maxlen=30)
        lay = QtWidgets.QVBoxLayout(self)
        lay.setContentsMargins(6, 6, 6, 6)
        lay.setSpacing(3)  # with the heatmap it fits the column at 1400x900 unscrolled
        self.numbers = mono_label()
        lay.addWidget(self.numbers)
        lay.addWidget(QtWidgets.QLabel(tr("<b>Known failure regimes</b>")))
        self.warnings = plain_label("")
        self.warnings.setWordWrap(True)
        lay.addWidget(self.warnings)
        lay.addWidget(QtWidgets.QLabel(tr("<b>Error against the exact reference</b>")))
        row = QtWidgets.QHBoxLayout()
        self.compare_button = QtWidgets.QPushButton(tr("Compare now"))
        self.compare_button.clicked.connect(self.compare_now)
        self.live = QtWidgets.QCheckBox(tr("live (reduced size above {0}k px)").format(
            LIVE_PIXELS // 1000))
        self.live.toggled.connect(lambda on: on and self._error_timer.start())
        self.overlay_box = QtWidgets.QCheckBox(tr("over the view"))
        self.overlay_box.setToolTip(tr("draw the heatmap over the 3D view (until it changes)"))
        self.overlay_box.toggled.connect(self._on_overlay_change)
        row.addWidget(self.compare_button)
        row.addWidget(self.overlay_box)
        lay.addLayout(row)
        lay.addWidget(self.live)
        # which error the heatmap and the overlay show: with the naive normal matrix the
        # scene "lit the same way" is nearly exact (max 1/255) while the real damage, against
        # the correct lighting, is tens of 1/255: the learner chooses, the real one first
        self.map_choice = QtWidgets.QComboBox()
        for text in MAP_CHOICES:
            self.map_choice.addItem(tr(text))
        self.map_choice.setToolTip(tr("the error the heatmap shows: against the exact surface "
                                      "lit the scene's way, or against the correct lighting "
                                      "(inverse-transpose normals)"))
        self.map_choice.currentIndexChanged.connect(lambda _i: self._show_chosen_map())
        self.map_choice.hide()  # shown when the two differ (some object's normals are naive)
        lay.addWidget(self.map_choice)
        self.error_text = mono_label()
        lay.addWidget(self.error_text)
        self.hover_text = mono_label()  # the pixel under the mouse, on the heatmap or the view
        lay.addWidget(self.hover_text)
        self.maps: dict[str, object] = {}  # "same" / "correct" -> the error image
        self.error_map = None  # made on the first comparison (it imports matplotlib)
        self._layout = lay
        lay.addStretch(1)
        self._error_timer = QtCore.QTimer(self, singleShot=True, interval=300)
        self._error_timer.timeout.connect(self._on_live_timer)
        viewport.rendered.connect(self._on_frame)
        self.comparison = None
        self.correct_comparison = None
        self._measured_pose = None
        self._measured = None  # (scene, snippet) of the picture measured
        self._result_text = ""
        self._stale_shown: str | None = None  # the STALE line shown
        self.overlay = None
        self.refresh()

    def _on_frame(self, ms: float) -> None:
        self.frames.append(ms)
        self._show_numbers()
        self._show_stale()  # a snippet changes the picture without changing the document

    def _on_doc_change(self, key: str) -> None:
        if self._measured is not None and (Change(key).whole_scene or self._new_objects()):
            self.clear_error()  # numbers of another scene, or of shapes no longer there
        super()._on_doc_change(key)

    def _new_objects(self) -> bool:
        def shapes(scene):
            return [(o.shape, getattr(o, "path", None)) for o in scene.objects]

        return shapes(self.doc.scene) != shapes(self._measured[0])

    def clear_error(self) -> None:
        """Forget the numbers and the heatmap measured (a new scene is shown)."""
        self.comparison = self.correct_comparison = None
        self.maps = {}
        self.hover_text.setText("")
        self._measured_pose = self._measured = None
        self._result_text = ""
        self._stale_shown = None
        self.error_text.setText(tr("not measured yet: Compare now"))
        if self.error_map is not None:
            self.error_map.hide()
            self.error_map.last = None
        if self.overlay is not None:
            self.overlay.hide()

    def _snippet(self) -> str:
        from vislight.rendering.snippets import SnippetSlot

        slot = next((ov for ov in self.viewport.view.overlays if isinstance(ov, SnippetSlot)),
                    None)
        return slot.good if slot is not None else ""

    def stale_reason(self) -> str | None:
        """Why the numbers shown are no longer of the picture on screen (None: they are)."""
        if self._measured is None:
            return None
        if not same_view(self.doc.get("camera"), self._measured_pose):
            return tr("STALE: the camera moved since\n")
        scene, snippet = self._measured
        if self.doc.scene.model_copy(update={"camera": scene.camera}) != scene:
            return tr("STALE: the scene changed since\n")
        if self._snippet() != snippet:
            return tr("STALE: the shader snippet changed since\n")
        return None

    def _show_stale(self) -> None:
        """Mark the numbers shown STALE once the picture left the measured one."""
        reason = self.stale_reason() if self._result_text else None
        if reason is not None and reason != self._stale_shown:
            self._stale_shown = reason
            self.error_text.setText(reason + self._result_text)
        elif self._stale_shown and reason is None:
            self._stale_shown = None
            self.error_text.setText(self._result_text)

    def _show_numbers(self) -> None:
        view = self.viewport.view
        mean = sum(self.frames) / len(self.frames) if self.frames else 0.0
        last = self.frames[-1] if self.frames else 0.0
        self.numbers.setText(
            tr("frame time     {0} ms\n  mean of {1}   {2} ms\ntriangles      {3}\n"
               "shader builds  {4}").format(f"{last:7.1f}", f"{len(self.frames):2d}",
                                            f"{mean:7.1f}", f"{view.triangles:>10,}",
                                            f"{view.builds.builds:>10}")
        )

    def refresh(self) -> None:
        """Recompute the warnings (cheap) and schedule the live error."""
        warns = regime_warnings(self.doc.scene)
        self.warnings.setText("\n".join(f"- {w}" for w in warns) if warns else tr("none"))
        self._show_numbers()
        self._show_stale()  # a camera change is a change of the document like any other
        if self.live.isChecked():
            self._error_timer.start()

    def _on_live_timer(self) -> None:
        self.compare_now(live=True)  # a large view is measured at a reduced size

    @property
    def stale(self) -> bool:
        """Whether the numbers shown were measured of another picture (see :meth:`stale_reason`)."""
        return self.stale_reason() is not None

    def compare_now(self, live: bool = False) -> bool:
        """Measure the view against both references and show the heatmap.

        ``live``: at a reduced size when the view has more than ``LIVE_PIXELS`` pixels.
        """
        from vislight_ui.error_map import QtErrorMap, measure_view

        if self.error_map is None:
            self.error_map = QtErrorMap()
            self.error_map.hovered.connect(self._on_map_hover)
            self._layout.insertWidget(self._layout.count() - 1, self.error_map)
        self.error_map.show()
        if self.overlay is not None:
            self.overlay.hide()  # measure the scene, not the heatmap
        from vislight_ui.error_map import shrink_factor, uses_model_matrix

        view = self.viewport.view
        limit = LIVE_PIXELS if live else None
        try:
            err, comp = measure_view(view, max_pixels=limit)
            naive = uses_model_matrix(view.scene)
            err_correct, correct = (measure_view(view, max_pixels=limit, correct=True) if naive
                                    else (None, None))
        except (VislightError, ValueError) as exc:
            msg = exc.one_line() if isinstance(exc, VislightError) else str(exc)
            self.error_text.setText(tr("no reference: {0}").format(msg))
            return False
        self.comparison, self.correct_comparison = comp, correct
        self._measured_pose = self.doc.get("camera")
        self._measured = (self.doc.scene, self._snippet())
        k = shrink_factor(tuple(view.plotter.ren_win.GetSize()), limit)
        size_note = tr("  (at 1/{0} size)").format(k) if k > 1 else ""

        def stats(e) -> str:
            return tr("  mean {0}  rmse {1}\n  p99 {2}  max {3}").format(
                f"{e.mean:.2f}", f"{e.rmse:.2f}", f"{e.p99:.1f}", f"{e.max:.0f}")

        lines = [tr("in 1/255, {0} px{1}").format(f"{comp.error.pixels:,}", size_note),
                 tr("vs the exact surface, lit the same way"),
                 tr("(tessellation, interpolation error):"), stats(comp.error),
                 tr("vs the correct lighting"), tr("(inverse-transpose normals):"),
                 stats(correct.error) if correct is not None
                 else tr("  the same: every object uses"),
                 "" if correct is not None else tr("  the inverse transpose")]
        self._result_text = "\n".join(x for x in lines if x)
        self._stale_shown = None
        self.error_text.setText(self._result_text)
        self.maps = {"same": err}
        if correct is not None:
            self.maps["correct"] = err_correct
        self._shrink = k
        self.map_choice.setVisible(correct is not None)
        if correct is not None and not self.map_choice.property("chosen"):
            set_silently(self.map_choice, self.map_choice.setCurrentIndex, 1)  # the real error
        self._show_chosen_map()
        self.viewport.request_render()
        return True

    @property
    def shown_map(self) -> str:
        """Which error the heatmap shows: ``"same"`` or ``"correct"``."""
        if "correct" in self.maps and self.map_choice.currentIndex() == 1:
            return "correct"
        return "same"

    def _show_chosen_map(self) -> None:
        if not self.maps or self.error_map is None:
            return
        if self.sender() is self.map_choice:
            self.map_choice.setProperty("chosen", True)  # the user's choice is kept
        err = self.maps[self.shown_map]
        title = (tr("vs the correct lighting") if self.shown_map == "correct"
                 else tr("vs the exact surface, lit the same way"))
        self.error_map.show_map(err, title)
        if self.overlay_box.isChecked():
            self._show_overlay(err)

    def pixel_text(self, row: int, col: int) -> str:
        """The hover read-out of the shown map's pixel (row 0 at the top)."""
        err = self.maps.get(self.shown_map)
        if err is None or not (0 <= row < err.shape[0] and 0 <= col < err.shape[1]):
            return ""
        e = float(err[row, col])
        if e != e:  # NaN: not compared (background, the silhouette band)
            return tr("pixel ({0}, {1}): not compared").format(col, row)
        return tr("pixel ({0}, {1}): error {2}/255").format(col, row, f"{e:.1f}")

    def _show_overlay(self, err) -> None:
        from vislight_ui.error_map import ViewHeatmapOverlay

        if self.overlay is None:
            self.overlay = ViewHeatmapOverlay(self.viewport)
            self.viewport.view.overlays.append(self.overlay)
            self.overlay.hovered.append(self._on_view_hover)
        vmax = self.error_map._image.get_clim()[1] if self.error_map._image else 1.0
        self.overlay.show(err, float(vmax))

    def _on_overlay_change(self, on: bool) -> None:
        if on and self.error_map is not None and self.error_map.last is not None:
            self._show_overlay(self.error_map.last)
        elif not on and self.overlay is not None:
            self.overlay.hide()

    def _on_map_hover(self, row: int, col: int) -> None:
        self.hover_text.setText(self.pixel_text(row, col) if row >= 0 else "")

    def _on_view_hover(self, x: float, y: float) -> None:
        """The mouse over the view's overlay at (x, y) VTK display pixels (y up)."""
        err = self.maps.get(self.shown_map)
        if err is None:
            return
        k = getattr(self, "_shrink", 1)
        h = self.viewport.view.plotter.ren_win.GetSize()[1]
        text = self.pixel_text(int((h - 1 - y) // k), int(x // k))
        self.hover_text.setText(text)
        if text:
            from PySide6 import QtGui

            QtWidgets.QToolTip.showText(QtGui.QCursor.pos(), text, self.viewport)

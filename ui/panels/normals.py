"""The Normals panel: arrows on/off, which normals, where, density, length, colour."""

from __future__ import annotations

from PySide6 import QtWidgets
from vislight_ui.panels.base import QtPanel, form
from vislight_ui.translation import tr
from vislight_ui.widgets import QtSliderEdit, combo, plain_label, set_combo, set_silently

from vislight.scene.changes import Kind

WHICH = ("model", "inverse-transpose", "both")
AT = ("vertices", "faces")


class QtNormalsPanel(QtPanel):
    """The scene's ``[arrows]`` table (drawn by the arrows overlay when it is available)."""

    title = "Normals"
    kinds = frozenset({Kind.ARROWS})

    def __init__(self, doc, selection, available: bool = True, parent=None):
        super().__init__(doc, selection, parent)
        f = form(self)
        self.show_arrows = QtWidgets.QCheckBox(tr("show normals as arrows"))
        self.show_arrows.toggled.connect(self._on_show_change)
        f.addRow(self.show_arrows)
        self.which = combo(WHICH)
        self.which.value_changed.connect(self._on_which_change)
        f.addRow(tr("which"), self.which)
        self.at = combo(AT)
        self.at.value_changed.connect(self._on_at_change)
        f.addRow(tr("at"), self.at)
        self.all = QtWidgets.QCheckBox(tr("all (no thinning)"))
        self.all.toggled.connect(self._on_all_change)
        f.addRow(self.all)
        self.density = QtSliderEdit(2.0, 200.0, log=True, decimals=1)
        self.density.setToolTip(tr("pixels between arrows on screen"))
        self.bind_slider(self.density, lambda: "arrows.density")
        f.addRow(tr("spacing (px)"), self.density)
        self.length = QtSliderEdit(0.01, 2.0, log=True, decimals=3)
        self.bind_slider(self.length, lambda: "arrows.length")
        f.addRow(tr("length"), self.length)
        self.color_by_error = QtWidgets.QCheckBox(tr("colour by angle error"))
        self.color_by_error.toggled.connect(self._on_color_by_error_change)
        f.addRow(self.color_by_error)
        self.note = QtWidgets.QLabel(
            "" if available else tr("(the arrows overlay, vislight/rendering/arrows.py, is not "
                                    "installed yet: these settings are saved with the scene)"))
        self.note.setWordWrap(True)
        f.addRow(self.note)
        self.count = plain_label("")
        f.addRow(tr("drawn"), self.count)
        self.refresh()

    def show_count(self, n: int) -> None:
        """Show how many arrows the overlay drew in the last frame."""
        self.count.setText(tr("{0} arrows").format(f"{n:,}") if self.doc.scene.arrows.show else "")

    def refresh(self) -> None:
        """Show the arrows settings."""
        a = self.doc.scene.arrows
        set_silently(self.show_arrows, self.show_arrows.setChecked, a.show)
        set_combo(self.which, a.which)
        set_combo(self.at, a.at)
        set_silently(self.all, self.all.setChecked, a.density == "all")
        self.density.setEnabled(a.density != "all")
        if a.density != "all":
            self.density.set_value(a.density)
        self.length.set_value(a.length)
        set_silently(self.color_by_error, self.color_by_error.setChecked, a.color_by_error)
        both = a.which == "both"  # two matrices: coloured by matrix, with a legend
        self.color_by_error.setEnabled(not both)
        self.color_by_error.setToolTip(
            tr("off while both matrices are drawn: the arrows are coloured by matrix "
               "(legend in the view); pick one matrix to colour by angle error") if both
            else tr("colour each arrow by its angle to the exact normal (colour bar in "
                    "the view)"))

    def _on_show_change(self, on: bool) -> None:
        self.edit("arrows.show", bool(on))

    def _on_which_change(self, v: str) -> None:
        self.edit("arrows.which", v)

    def _on_at_change(self, v: str) -> None:
        self.edit("arrows.at", v)

    def _on_all_change(self, on: bool) -> None:
        self.edit("arrows.density", "all" if on else float(self.density.value()))

    def _on_color_by_error_change(self, on: bool) -> None:
        self.edit("arrows.color_by_error", bool(on))

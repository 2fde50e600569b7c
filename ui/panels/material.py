"""The Material panel: ka, kd, ks per channel, shininess (log slider), presets."""

from __future__ import annotations

from PySide6.QtCore import QT_TR_NOOP
from vislight_ui.model_notes import TOOLTIPS, ignored
from vislight_ui.panels.base import QtPanel, form
from vislight_ui.translation import tr
from vislight_ui.widgets import QtColorEdit, QtSliderEdit, combo, plain_label, set_combo

from vislight.scene.changes import Kind
from vislight.scene.materials import load_presets

CUSTOM = QT_TR_NOOP("(custom)")  # shown through tr()


class QtMaterialPanel(QtPanel):
    """The current object's material."""

    title = "Material"
    kinds = frozenset({Kind.MATERIAL, Kind.SHADING, Kind.OBJECT_SHADING})

    def __init__(self, doc, selection, parent=None):
        super().__init__(doc, selection, parent)
        f = form(self)
        self.presets = load_presets()
        self.preset = combo([tr(CUSTOM), *self.presets])
        self.preset.value_changed.connect(self._on_preset_change)
        f.addRow(tr("preset"), self.preset)
        self.colors = {}
        for name, label in (("ka", tr("ka ambient")), ("kd", tr("kd diffuse")),
                            ("ks", tr("ks specular"))):
            edit = QtColorEdit(hi=1.0)
            edit.value_changed.connect(lambda v, n=name: self._on_coefficient_change(n, v))
            f.addRow(label, edit)
            self.colors[name] = edit
        self.shininess = QtSliderEdit(1.0, 10000.0, log=True, decimals=1)
        self.bind_slider(self.shininess, lambda: f"{self.obj_key}.material.shininess")
        f.addRow(tr("shininess n"), self.shininess)
        self.preset.setToolTip(TOOLTIPS["preset"])
        self.note = plain_label("")
        self.note.setWordWrap(True)
        f.addRow(self.note)
        self.refresh()

    def refresh(self) -> None:
        """Show the current object's material."""
        m = self.doc.scene.objects[self.index].material
        for name, edit in self.colors.items():
            edit.set_value(getattr(m, name))
        self.shininess.set_value(m.shininess)
        # what the object's lighting model ignores is disabled, and says why
        model = self.doc.scene.shading_for(self.index).model
        notes = []
        for name, w in (*self.colors.items(), ("shininess", self.shininess)):
            why = ignored(model, name)
            w.setEnabled(why is None)
            w.setToolTip(f"{TOOLTIPS[name]}\n(disabled: {why})" if why else TOOLTIPS[name])
            if why and why not in notes:
                notes.append(why)
        self.note.setText("; ".join(notes))
        self.note.setVisible(bool(notes))
        set_combo(self.preset, m.preset if m.preset in self.presets and self._is_preset(m)
                  else tr(CUSTOM))

    def _is_preset(self, m) -> bool:
        p = self.presets[m.preset]
        return all(list(getattr(m, k)) == list(p[k]) for k in ("ka", "kd", "ks")) and (
            m.shininess == p["shininess"]
        )

    def _on_preset_change(self, name: str) -> None:
        if name in self.presets:
            # the whole table, so undo brings the old coefficients back too
            self.edit(f"{self.obj_key}.material", {**self.presets[name], "preset": name})

    def _on_coefficient_change(self, name: str, v: list) -> None:
        self.edit(f"{self.obj_key}.material.{name}", v)

"""The Shading panel: lighting model, interpolation, terms and normal matrix.

Edits go to the scene's ``[shading]`` table, or, with the scope set to the current object,
to that object's override (``[[objects]].shading``), as the scene file allows.
"""

from __future__ import annotations

from PySide6 import QtWidgets
from PySide6.QtCore import QT_TR_NOOP
from vislight_ui.model_notes import TOOLTIPS, ignored, object_name
from vislight_ui.panels.base import QtPanel, form
from vislight_ui.translation import tr
from vislight_ui.value_names import value_name
from vislight_ui.widgets import combo, plain_label, set_combo, set_silently

from vislight.scene.changes import OF_AN_OBJECT, Kind
from vislight.scene.schema import INTERPOLATIONS, MODELS, NORMAL_MATRICES, TERMS

SCOPES = (QT_TR_NOOP("all objects"), QT_TR_NOOP("this object"))  # shown through tr()


class QtShadingPanel(QtPanel):
    """Model, interpolation, terms on/off and normal matrix."""

    title = "Shading"
    kinds = frozenset({Kind.SHADING}) | OF_AN_OBJECT

    def __init__(self, doc, selection, parent=None):
        super().__init__(doc, selection, parent)
        f = form(self)
        self.scope = combo([tr(s) for s in SCOPES])
        self.scope.setToolTip(TOOLTIPS["scope"])
        self.scope.currentTextChanged.connect(lambda _t: self.refresh())
        f.addRow(tr("applies to"), self.scope)
        self.model = combo(MODELS)
        self.model.value_changed.connect(self._on_model_change)
        f.addRow(tr("model"), self.model)
        self.interpolation = combo(INTERPOLATIONS)
        self.interpolation.value_changed.connect(self._on_interpolation_change)
        f.addRow(tr("interpolation"), self.interpolation)
        self.terms = {}
        row = QtWidgets.QHBoxLayout()
        for t in TERMS:
            cb = QtWidgets.QCheckBox(value_name(t))
            cb.toggled.connect(self._on_terms_change)
            row.addWidget(cb)
            self.terms[t] = cb
        f.addRow(tr("terms"), row)
        self.normal_matrix = combo(NORMAL_MATRICES)
        self.normal_matrix.value_changed.connect(self._on_normal_matrix_change)
        f.addRow(tr("normal matrix"), self.normal_matrix)
        self.note = plain_label("")
        self.note.setWordWrap(True)
        f.addRow(self.note)
        self.clear_button = QtWidgets.QPushButton(tr("Apply to every object (clear overrides)"))
        self.clear_button.setToolTip(tr("remove the objects' own shading settings, so the "
                                     "scene's [shading] applies to all of them"))
        self.clear_button.clicked.connect(self._on_clear_click)
        f.addRow(self.clear_button)
        for name in ("model", "interpolation", "normal_matrix"):
            getattr(self, name).setToolTip(TOOLTIPS[name])
        self.refresh()

    @property
    def per_object(self) -> bool:
        """True when edits go to the current object's override."""
        return self.scope.currentIndex() == 1

    def refresh(self) -> None:
        """Show the effective shading (of the current object in object scope)."""
        sh = self.doc.scene.shading_for(self.index) if self.per_object else self.doc.scene.shading
        set_combo(self.model, sh.model)
        set_combo(self.interpolation, sh.interpolation)
        for t, cb in self.terms.items():
            set_silently(cb, cb.setChecked, t in sh.terms)
            why = ignored(sh.model, f"term.{t}")
            cb.setEnabled(why is None)
            tip = TOOLTIPS[f"term.{t}"]
            cb.setToolTip(f"{tip}\n(disabled: {why})" if why else tip)
        set_combo(self.normal_matrix, sh.normal_matrix)
        scene = self.doc.scene
        overrides = [(i, sorted(o.shading.model_dump(exclude_none=True)))
                     for i, o in enumerate(scene.objects)
                     if o.shading.model_dump(exclude_none=True)]
        if self.per_object:
            own = dict(overrides).get(self.index, [])
            text = (tr("editing {0}'s own shading").format(object_name(scene, self.index))
                    + (" " + tr("(it overrides {0})").format(
                        ", ".join(f.replace("_", " ") for f in own)) if own else ""))
        elif overrides:
            text = tr("not for every object: ") + "; ".join(
                tr("{0} keeps its own {1}").format(
                    object_name(scene, i), ", ".join(f.replace("_", " ") for f in fs))
                for i, fs in overrides)
        else:
            text = tr("applies to every object")
        self.note.setText(text)
        self.note.setStyleSheet("color: #b35900;" if overrides and not self.per_object else "")
        self.clear_button.setVisible(bool(overrides) and not self.per_object)

    def _key(self, field: str) -> str:
        return f"{self.obj_key}.shading.{field}" if self.per_object else f"shading.{field}"

    def _on_clear_click(self) -> None:
        with self.doc.record():  # one undo step
            for i, o in enumerate(self.doc.scene.objects):
                if o.shading.model_dump(exclude_none=True):
                    if not self.edit(f"objects.{i}.shading", {}):
                        return

    def _on_model_change(self, v: str) -> None:
        self.edit(self._key("model"), v)

    def _on_interpolation_change(self, v: str) -> None:
        self.edit(self._key("interpolation"), v)

    def _on_terms_change(self, _on: bool) -> None:
        self.edit(self._key("terms"), [t for t, cb in self.terms.items() if cb.isChecked()])

    def _on_normal_matrix_change(self, v: str) -> None:
        self.edit(self._key("normal_matrix"), v)

"""The Light panel: type, position or direction, and the Ia, Id, Is colours.

The position can also be dragged with the handle in the 3D view (see
:class:`ui.viewport.LightHandle`); both edit ``light.position`` on the document.
"""

from __future__ import annotations

from vislight_ui.model_notes import TOOLTIPS, ignored
from vislight_ui.panels.base import QtPanel, form
from vislight_ui.widgets import QtColorEdit, QtVectorEdit, combo, set_combo

LIGHT_TYPES = ("point", "directional")


class QtLightPanel(QtPanel):
    """The scene's light."""

    title = "Light"
    watches = ("light", "shading", "objects")

    def __init__(self, doc, selection, parent=None):
        super().__init__(doc, selection, parent)
        f = form(self)
        self.type = combo(LIGHT_TYPES)
        self.type.currentTextChanged.connect(self._on_type_change)
        f.addRow("type", self.type)
        self.position = QtVectorEdit(3, -1000, 1000, 0.1)
        self.position.value_changed.connect(self._on_position_change)
        f.addRow("position", self.position)
        self.direction = QtVectorEdit(3, -1, 1, 0.05)
        self.direction.value_changed.connect(self._on_direction_change)
        f.addRow("direction", self.direction)
        self.colors = {}
        for name, label in (("ambient", "Ia ambient"), ("diffuse", "Id diffuse"),
                            ("specular", "Is specular")):
            edit = QtColorEdit(hi=4.0)
            edit.value_changed.connect(lambda v, n=name: self._on_color_change(n, v))
            f.addRow(label, edit)
            self.colors[name] = edit
        for name in ("type", "position", "direction"):
            getattr(self, name).setToolTip(TOOLTIPS[f"light.{name}"])
        self.refresh()

    def refresh(self) -> None:
        """Show the light."""
        li = self.doc.scene.light
        set_combo(self.type, li.type)
        self.position.set_value(li.position)
        self.direction.set_value(li.direction)
        self.position.setEnabled(li.type == "point")
        self.direction.setEnabled(li.type == "directional")
        for name, edit in self.colors.items():
            edit.set_value(getattr(li, name))
        # a term no object's model uses is disabled, with the reason as its tooltip
        models = {self.doc.scene.shading_for(i).model
                  for i in range(len(self.doc.scene.objects))}
        for name, edit in self.colors.items():
            whys = {ignored(m, f"light.{name}") for m in models}
            why = whys.pop() if len(whys) == 1 else None
            edit.setEnabled(why is None)
            tip = TOOLTIPS[f"light.{name}"]
            edit.setToolTip(f"{tip}\n(disabled: {why})" if why else tip)

    def _on_type_change(self, v: str) -> None:
        self.edit("light.type", v)

    def _on_position_change(self, v: list) -> None:
        self.edit("light.position", v)

    def _on_direction_change(self, v: list) -> None:
        self.edit("light.direction", v)

    def _on_color_change(self, name: str, v: list) -> None:
        self.edit(f"light.{name}", v)

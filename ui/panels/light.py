"""The Light panel: the scene's lights (up to 8), the selected one, and ``[lighting]``.

A list shows every light with a check box (``enabled``); Add and Remove change the list.
The form below edits the selected light: type (point, directional, spot), position,
direction, the Ia, Id, Is colours, attenuation ``[kc, kl, kq]``, spot cutoff and exponent;
a field the light's type ignores is disabled, and switching the type puts the fields the
new type ignores back to their defaults (one undo step).
The ``[lighting]`` group holds the global ambient light, the local or infinite viewer and
two-sided lighting. Every edit is a uniform: adding or removing a light compiles nothing.

Each point or spot light's position can also be dragged with its handle in the 3D view
(:class:`vislight_ui.light_handles.LightHandles`); both edit ``lights.<j>.position``. A
directional light's handle (an arrow on a sphere round the scene) and a spot's aim handle
edit ``lights.<j>.direction``.

Add places the new light by a key / fill / rim kit (:func:`vislight_ui.placement.kit_light`:
apart from the others and dimmed, so the objects do not saturate). Each light of the list
has a swatch of its diffuse colour. The **solo** switch lights the scene with the selected
light only; it is a scene edit (the lights' ``enabled`` flags, one undo step), so what is
drawn, probed, measured, checked by a lesson and saved is one scene; turning it off gives
every light back the flag it had before (another step). The switch shows whether the
flags are the solo's: an undo of the solo ends it, a redo (or an undo of turning it off)
brings it back; a light switched on or off by hand, a light added or removed, or another
scene ends it.
"""

from __future__ import annotations

from PySide6 import QtCore, QtGui, QtWidgets
from PySide6.QtCore import QT_TR_NOOP
from vislight_ui.model_notes import TOOLTIPS, ignored
from vislight_ui.panels.base import QtPanel, form
from vislight_ui.placement import kit_light
from vislight_ui.translation import tr
from vislight_ui.widgets import QtColorEdit, QtVectorEdit, combo, set_combo, set_silently

from vislight.scene.changes import OF_AN_OBJECT, Change, Kind
from vislight.scene.schema import IGNORED_BY_TYPE, LIGHT_TYPES, MAX_LIGHTS, Light

TWO_SIDED = ("auto", QT_TR_NOOP("on"), QT_TR_NOOP("off"))  # shown through tr()
_TWO_SIDED_VALUES = ("auto", True, False)  # [lighting].two_sided, by the combo's index


#: the light types' names, shown through tr()
TYPE_NAMES = {"point": QT_TR_NOOP("point"), "directional": QT_TR_NOOP("directional"),
              "spot": QT_TR_NOOP("spot")}
#: the largest direction component the boxes take (a direction need not be unit length)
DIRECTION_MAX = 1000.0


def describe(j: int, light) -> str:
    """One line of the light list: index, type and where it is.

    A directional light's ``direction`` is the way its light travels (l = -direction
    points towards it): ``0: directional along (-0.5, -0.4, -1)``.
    """
    where = (tr("along {0}").format(_vec(light.direction)) if light.type == "directional"
             else tr("at {0}").format(_vec(light.position)))
    return f"{j}: {tr(TYPE_NAMES[light.type])} {where}"


def describe_l(light) -> str:
    """A directional light's l, spelled out: ``l = -direction = (0.5, 0.4, 1)``."""
    return tr("travels along {0}; l = -direction = {1} points towards the light").format(
        _vec(light.direction), _vec([-x for x in light.direction]))


def _vec(v) -> str:
    return "(" + ", ".join(f"{x:.2g}" for x in v) + ")"


#: the side of a light list's colour swatch, in pixels
SWATCH_PX = 14


def swatch(color) -> QtGui.QIcon:
    """A square of a light's colour (each channel clipped to [0, 1]) with a grey frame."""
    pix = QtGui.QPixmap(SWATCH_PX, SWATCH_PX)
    pix.fill(QtGui.QColor(128, 128, 128))
    painter = QtGui.QPainter(pix)
    rgb = [max(0, min(255, round(255 * float(c)))) for c in color]
    painter.fillRect(1, 1, SWATCH_PX - 2, SWATCH_PX - 2, QtGui.QColor(*rgb))
    painter.end()
    return QtGui.QIcon(pix)


def soloed(flags: list[bool], j: int) -> bool:
    """Whether ``flags`` (the lights' ``enabled``) light the scene with light ``j`` only."""
    return 0 <= j < len(flags) and all(on == (i == j) for i, on in enumerate(flags))


class QtLightPanel(QtPanel):
    """The scene's lights and light model."""

    title = "Light"
    kinds = frozenset({Kind.LIGHTS, Kind.LIGHTING, Kind.SHADING}) | OF_AN_OBJECT

    def __init__(self, doc, selection, parent=None):
        super().__init__(doc, selection, parent)
        self.current = 0  # the light the form edits
        outer = QtWidgets.QVBoxLayout(self)
        outer.setContentsMargins(0, 0, 0, 0)
        self.list = QtWidgets.QListWidget()
        self.list.setMaximumHeight(110)
        self.list.currentRowChanged.connect(self._on_row_change)
        self.list.itemChanged.connect(self._on_item_change)
        outer.addWidget(self.list)
        row = QtWidgets.QHBoxLayout()
        self.add_button = QtWidgets.QPushButton(tr("Add"))
        self.add_button.clicked.connect(self.add_light)
        self.remove_button = QtWidgets.QPushButton(tr("Remove"))
        self.remove_button.clicked.connect(self.remove_light)
        self.solo = QtWidgets.QCheckBox(tr("solo"))
        self.solo.setToolTip(tr("light the scene with the selected light only (one undo step); "
                                "off gives every light back its on/off state"))
        self.solo.toggled.connect(self.set_solo)
        self._solo: tuple[int, list[bool]] | None = None  # (light, the flags before solo)
        row.addWidget(self.add_button)
        row.addWidget(self.remove_button)
        row.addWidget(self.solo)
        outer.addLayout(row)

        box = QtWidgets.QWidget()
        f = form(box)
        self.type = combo(LIGHT_TYPES)
        self.type.value_changed.connect(self._on_type_change)
        f.addRow(tr("type"), self.type)
        self.position = QtVectorEdit(3, -1000, 1000, 0.1)
        self.position.value_changed.connect(lambda v: self._edit_light("position", v))
        f.addRow(tr("position"), self.position)
        # not unit length: a file's [1, -2, -3] is shown and kept as it is
        self.direction = QtVectorEdit(3, -DIRECTION_MAX, DIRECTION_MAX, 0.05)
        self.direction.value_changed.connect(lambda v: self._edit_light("direction", v))
        f.addRow(tr("direction"), self.direction)
        self.colors = {}
        for name, label in (("ambient", tr("Ia ambient")), ("diffuse", tr("Id diffuse")),
                            ("specular", tr("Is specular"))):
            edit = QtColorEdit(hi=4.0)
            edit.value_changed.connect(lambda v, n=name: self._edit_light(n, v))
            f.addRow(label, edit)
            self.colors[name] = edit
        self.attenuation = QtVectorEdit(3, 0, 100, 0.05, labels=("kc", "kl", "kq"))
        self.attenuation.value_changed.connect(lambda v: self._edit_light("attenuation", v))
        f.addRow(tr("attenuation"), self.attenuation)
        self.cutoff = QtWidgets.QDoubleSpinBox()
        self.cutoff.setRange(0.0, 90.0)
        self.cutoff.setDecimals(1)
        self.cutoff.setSuffix(" deg")
        self.cutoff.valueChanged.connect(lambda v: self._edit_light("spot_cutoff", float(v)))
        f.addRow(tr("spot cutoff"), self.cutoff)
        self.exponent = QtWidgets.QDoubleSpinBox()
        self.exponent.setRange(0.0, 128.0)
        self.exponent.setDecimals(1)
        self.exponent.valueChanged.connect(lambda v: self._edit_light("spot_exponent", float(v)))
        f.addRow(tr("spot exponent"), self.exponent)
        outer.addWidget(box)
        self.light_form = box

        model = QtWidgets.QGroupBox(tr("light model"))
        g = form(model)
        self.global_ambient = QtColorEdit(hi=4.0)
        self.global_ambient.value_changed.connect(
            lambda v: self.edit("lighting.global_ambient", v))
        g.addRow(tr("global ambient"), self.global_ambient)
        self.local_viewer = QtWidgets.QCheckBox(tr("local viewer (off: at infinity)"))
        self.local_viewer.toggled.connect(lambda on: self.edit("lighting.local_viewer", on))
        g.addRow(self.local_viewer)
        self.two_sided = combo([tr(t) for t in TWO_SIDED])
        self.two_sided.currentIndexChanged.connect(
            lambda i: i >= 0 and self.edit("lighting.two_sided", _TWO_SIDED_VALUES[i]))
        g.addRow(tr("two-sided"), self.two_sided)
        outer.addWidget(model)
        outer.addStretch(1)
        for name in ("type", "position", "direction", "attenuation", "cutoff", "exponent",
                     "global_ambient", "local_viewer", "two_sided"):
            getattr(self, name).setToolTip(TOOLTIPS[f"light.{name}"])
        self.refresh()

    # -- model -> widgets -------------------------------------------------------------
    def refresh(self) -> None:
        """Show the lights, the selected one, and the light model."""
        lights = self.doc.scene.lights
        self.current = max(0, min(self.current, len(lights) - 1))
        widgets = [self.list, self.type, self.position, self.direction, self.attenuation,
                   self.cutoff, self.exponent, self.global_ambient, self.local_viewer,
                   self.two_sided, self.solo, *self.colors.values()]
        blocked = [w.blockSignals(True) for w in widgets]
        try:
            self.list.clear()
            for j, li in enumerate(lights):
                item = QtWidgets.QListWidgetItem(swatch(li.diffuse), describe(j, li))
                if li.type == "directional":
                    item.setToolTip(describe_l(li))
                item.setFlags(item.flags() | QtCore.Qt.ItemFlag.ItemIsUserCheckable)
                item.setCheckState(QtCore.Qt.CheckState.Checked if li.enabled
                                   else QtCore.Qt.CheckState.Unchecked)
                self.list.addItem(item)
            if lights:
                self.list.setCurrentRow(self.current)
            full = len(lights) >= MAX_LIGHTS
            self.add_button.setEnabled(not full)
            self.add_button.setToolTip(
                tr("no more lights: a scene holds at most {0} (our shader's light arrays, "
                   "as OpenGL's GL_MAX_LIGHTS and VTK's lights)").format(MAX_LIGHTS) if full
                else tr("add a light, apart from the others and dimmed: a fill on the other "
                        "side, then a rim behind, then where the others leave room"))
            self.solo.setEnabled(len(lights) > 1 or self.is_solo())
            self.solo.setChecked(self.is_solo() and self._solo[0] == self.current)
            self.remove_button.setEnabled(bool(lights))
            self.light_form.setEnabled(bool(lights))
            if lights:
                li = lights[self.current]
                set_combo(self.type, li.type)
                self.position.set_value(li.position)
                self.direction.set_value(li.direction)
                self.attenuation.set_value(li.attenuation)
                self.cutoff.setValue(min(li.spot_cutoff, 90.0))
                self.exponent.setValue(li.spot_exponent)
                for name, edit in self.colors.items():
                    edit.set_value(getattr(li, name))
                self.position.setEnabled(li.type != "directional")
                self.direction.setEnabled(li.type != "point")
                self.attenuation.setEnabled(li.type != "directional")
                self.cutoff.setEnabled(li.type == "spot")
                self.exponent.setEnabled(li.type == "spot")
            lm = self.doc.scene.lighting
            self.global_ambient.set_value(lm.global_ambient)
            self.local_viewer.setChecked(lm.local_viewer)
            set_silently(self.two_sided, self.two_sided.setCurrentIndex,
                         {True: 1, False: 2}.get(lm.two_sided, 0))
        finally:
            for w, b in zip(widgets, blocked):
                w.blockSignals(b)
        # a term no object's model uses is disabled, with the reason as its tooltip
        models = {self.doc.scene.shading_for(i).model
                  for i in range(len(self.doc.scene.objects))}
        for name, edit in self.colors.items():
            whys = {ignored(m, f"light.{name}") for m in models}
            why = whys.pop() if len(whys) == 1 else None
            edit.setEnabled(why is None and bool(lights))
            tip = TOOLTIPS[f"light.{name}"]
            edit.setToolTip(f"{tip}\n(disabled: {why})" if why else tip)

    def _on_doc_change(self, key: str) -> None:
        if Change(key).whole_scene:  # another scene: a solo of the old one is no solo here
            self._solo = None
        super()._on_doc_change(key)

    # -- widgets -> model -------------------------------------------------------------
    def _key(self, name: str) -> str:
        return f"lights.{self.current}.{name}"

    def _edit_light(self, name: str, value) -> None:
        if self.doc.scene.lights:
            self.edit(self._key(name), value)

    def _on_type_change(self, v: str) -> None:
        """A new type: the fields it ignores go back to their defaults, in the same edit.

        A spot that became a point light kept its cone and direction, which the file then
        carried with nothing on screen to show for them (and a load warning). As one edit
        of the light list, the switch is one undo step, which brings them back. A spot
        made from a light without a cone gets a 30 degree one.
        """
        if not self.doc.scene.lights:
            return
        li = self.doc.scene.lights[self.current]
        new = {"type": v}
        defaults = Light.model_fields
        for name in IGNORED_BY_TYPE.get(v, ()):
            default = defaults[name].get_default(call_default_factory=True)
            if getattr(li, name) != default:
                new[name] = default
        if v == "spot" and li.spot_cutoff == 180.0:
            new["spot_cutoff"] = 30.0  # a spot needs a cone
        if len(new) == 1:
            self._edit_light("type", v)
            return
        data = [x.model_dump() for x in self.doc.scene.lights]
        data[self.current] |= new
        self.edit("lights", data)

    def _on_row_change(self, row: int) -> None:
        if row >= 0 and row != self.current:
            self.current = row
            self.refresh()

    def _on_item_change(self, item) -> None:
        j = self.list.row(item)
        on = item.checkState() == QtCore.Qt.CheckState.Checked
        if 0 <= j < len(self.doc.scene.lights) and self.doc.scene.lights[j].enabled != on:
            self.edit(f"lights.{j}.enabled", on)

    def is_solo(self) -> bool:
        """Whether the last solo is in force: the scene lit by its light alone.

        The solo is remembered after it is turned off, so that an undo that brings its
        flags back brings the switch back too (and turning it off again restores them).
        """
        if self._solo is None:
            return False
        j, before = self._solo
        flags = [li.enabled for li in self.doc.scene.lights]
        return len(before) == len(flags) and soloed(flags, j) and not soloed(before, j)

    def set_solo(self, on: bool) -> None:
        """Light the scene with the selected light only, or give the others back their state.

        One undo step each way. Soloing another light while one is soloed keeps the state
        from before the first solo to give back.
        """
        lights = [li.model_dump() for li in self.doc.scene.lights]
        if not lights:
            return
        if on:
            before = self._solo[1] if self.is_solo() else [li["enabled"] for li in lights]
            for j, li in enumerate(lights):
                li["enabled"] = j == self.current
            self._solo = (self.current, before)
        elif self.is_solo():
            for li, was in zip(lights, self._solo[1]):
                li["enabled"] = was
        else:
            self.refresh()
            return
        if not self.edit("lights", lights) and on:
            self._solo = None
        self.refresh()

    def add_light(self) -> None:
        """Add a light of the kit (:func:`~vislight_ui.placement.kit_light`), and select it."""
        lights = [li.model_dump() for li in self.doc.scene.lights]
        if len(lights) >= MAX_LIGHTS:
            return
        new = kit_light(self.doc.scene)
        if self.edit("lights", [*lights, new]):
            self.current = len(lights)
            self.refresh()

    def remove_light(self) -> None:
        """Remove the selected light."""
        lights = [li.model_dump() for li in self.doc.scene.lights]
        if not lights:
            return
        del lights[self.current]
        if self.edit("lights", lights):
            self.current = max(0, self.current - 1)
            self.refresh()

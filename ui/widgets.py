"""Small editors the panels are built from: vectors, colours and a logarithmic slider.

Each editor emits ``value_changed`` when the *user* edits it, and has ``set_value`` for the
model to update it without echo (signals blocked), which breaks the panel <-> model loop.
Sliders also emit ``drag_started`` / ``drag_finished`` so a panel can record one undo step
per drag instead of one per tick.
"""

from __future__ import annotations

import math

from PySide6 import QtCore, QtGui, QtWidgets
from vislight_ui.translation import tr

#: slider positions between the ends of a QtSliderEdit's range
SLIDER_STEPS = 1000


class QtFloatSlider(QtWidgets.QSlider):
    """A QSlider over a float range (``SLIDER_STEPS`` positions).

    superqt's QDoubleSlider does the same; importing superqt costs about half a second at
    start-up here, which counts against the cold-start target.
    """

    float_changed = QtCore.Signal(float)

    def __init__(self, orientation=QtCore.Qt.Orientation.Horizontal, parent=None):
        super().__init__(orientation, parent)
        super().setRange(0, SLIDER_STEPS)
        self._lo, self._hi = 0.0, 1.0
        self.valueChanged.connect(lambda i: self.float_changed.emit(self._to_float(i)))

    #: value change per pixel of a mouse drag (None: Qt's, the slider's width spans the range)
    gain: float | None = None

    def set_float_range(self, lo: float, hi: float) -> None:
        """The values at the two ends."""
        self._lo, self._hi = float(lo), float(hi)

    def mousePressEvent(self, event) -> None:  # noqa: N802 - Qt's name
        """With a ``gain``: a drag anywhere on the slider changes the value by gain per px."""
        if self.gain is None or event.button() != QtCore.Qt.MouseButton.LeftButton:
            super().mousePressEvent(event)
            return
        self._drag_from = (event.position().x(), self._to_float(self.value()))
        self.setSliderDown(True)  # emits sliderPressed
        event.accept()

    def mouseMoveEvent(self, event) -> None:  # noqa: N802 - Qt's name
        """Follow the drag at ``gain`` per pixel."""
        start = getattr(self, "_drag_from", None)
        if self.gain is None or start is None:
            super().mouseMoveEvent(event)
            return
        x0, v0 = start
        self.set_float(v0 + (event.position().x() - x0) * self.gain)
        event.accept()

    def mouseReleaseEvent(self, event) -> None:  # noqa: N802 - Qt's name
        """End the drag (emits sliderReleased)."""
        if self.gain is None or getattr(self, "_drag_from", None) is None:
            super().mouseReleaseEvent(event)
            return
        self._drag_from = None
        self.setSliderDown(False)
        event.accept()

    def _to_float(self, i: int) -> float:
        return self._lo + (self._hi - self._lo) * i / SLIDER_STEPS

    def set_float(self, v: float) -> None:
        """Move to the position nearest ``v``."""
        t = (float(v) - self._lo) / ((self._hi - self._lo) or 1.0)
        self.setValue(round(min(max(t, 0.0), 1.0) * SLIDER_STEPS))


def set_silently(widget: QtWidgets.QWidget, setter, *args) -> None:
    """Call ``setter(*args)`` with the widget's signals blocked."""
    blocker = QtCore.QSignalBlocker(widget)
    try:
        setter(*args)
    finally:
        blocker.unblock()


def spin_box(lo: float, hi: float, step: float = 0.05, decimals: int = 3) -> QtWidgets.QDoubleSpinBox:
    """A compact QDoubleSpinBox with range, step and decimals."""
    s = QtWidgets.QDoubleSpinBox()
    s.setRange(lo, hi)
    s.setSingleStep(step)
    s.setDecimals(decimals)
    s.setKeyboardTracking(False)
    s.setMinimumWidth(60)
    return s


class QtVectorEdit(QtWidgets.QWidget):
    """``n`` spin boxes side by side editing one vector.

    The vector is kept as it was set, exactly: a component the boxes cannot show (more
    decimals than they have, or outside their range) is sent back unchanged when the user
    edits another one. Only the component the user touched changes.

    Signals
    -------
    value_changed(list)
        The whole vector, after the user changed any component.
    """

    value_changed = QtCore.Signal(list)

    def __init__(self, n: int = 3, lo: float = -100.0, hi: float = 100.0, step: float = 0.05,
                 decimals: int = 3, labels: str = "xyz", parent=None):
        super().__init__(parent)
        lay = QtWidgets.QHBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.setSpacing(2)
        self.boxes = []
        for i in range(n):
            s = spin_box(lo, hi, step, decimals)
            s.setPrefix(f"{labels[i]} " if labels else "")
            s.valueChanged.connect(lambda v, i=i: self._on_component_change(i, v))
            lay.addWidget(s)
            self.boxes.append(s)
        self._value = [s.value() for s in self.boxes]

    def value(self) -> list[float]:
        """The vector: as set, with the components the user changed since."""
        return list(self._value)

    def set_value(self, v) -> None:
        """Show ``v`` without emitting ``value_changed`` (kept exactly, see the class)."""
        self._value = [float(x) for x in v]
        for s, x in zip(self.boxes, self._value):
            set_silently(s, s.setValue, x)

    def _on_component_change(self, i: int, v: float) -> None:
        self._value[i] = float(v)
        self.value_changed.emit(self.value())


class QtColorEdit(QtWidgets.QWidget):
    """An RGB coefficient: a swatch that opens a colour picker, and per-channel spin boxes.

    Values may exceed 1 (a light brighter than white); the swatch shows them clamped.
    """

    value_changed = QtCore.Signal(list)

    def __init__(self, hi: float = 4.0, parent=None):
        super().__init__(parent)
        lay = QtWidgets.QHBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.setSpacing(2)
        self.swatch = QtWidgets.QPushButton()
        self.swatch.setFixedSize(28, 22)
        self.swatch.setToolTip(tr("pick a colour"))
        self.swatch.clicked.connect(self._on_swatch_click)
        lay.addWidget(self.swatch)
        self.channels = QtVectorEdit(3, 0.0, hi, 0.02, 3, labels="RGB")
        self.channels.value_changed.connect(self._on_channels_change)
        lay.addWidget(self.channels, 1)

    def value(self) -> list[float]:
        """The colour shown."""
        return self.channels.value()

    def set_value(self, v) -> None:
        """Show ``v`` without emitting ``value_changed``."""
        self.channels.set_value(v)
        self._paint(v)

    def _paint(self, v) -> None:
        r, g, b = (max(0, min(255, round(255 * float(x)))) for x in v)
        self.swatch.setStyleSheet(f"background-color: rgb({r},{g},{b}); border: 1px solid #888;")

    def _on_channels_change(self, v: list) -> None:
        self._paint(v)
        self.value_changed.emit(v)

    def _on_swatch_click(self) -> None:
        r, g, b = (max(0, min(255, round(255 * x))) for x in self.value())
        c = QtWidgets.QColorDialog.getColor(QtGui.QColor(r, g, b), self, tr("Colour"))
        if c.isValid():
            v = [c.redF(), c.greenF(), c.blueF()]
            self.set_value(v)
            self.value_changed.emit(v)


class QtSliderEdit(QtWidgets.QWidget):
    """A slider with a spin box beside it (linear, or logarithmic with ``log=True``).

    Signals
    -------
    value_changed(float)
        While dragging (every tick) and after typing.
    drag_started(), drag_finished()
        Around a slider drag, so an owner can make the drag one undo step.
    """

    value_changed = QtCore.Signal(float)
    drag_started = QtCore.Signal()
    drag_finished = QtCore.Signal()

    def __init__(self, lo: float, hi: float, log: bool = False, decimals: int = 2,
                 gain: float | None = None, parent=None):
        super().__init__(parent)
        self.log = log
        self.lo, self.hi = lo, hi
        lay = QtWidgets.QHBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        self.slider = QtFloatSlider(QtCore.Qt.Orientation.Horizontal)
        self.slider.gain = gain
        if log:
            self.slider.set_float_range(math.log10(lo), math.log10(hi))
        else:
            self.slider.set_float_range(lo, hi)
        self.slider.float_changed.connect(self._on_slider_change)
        self.slider.sliderPressed.connect(self.drag_started.emit)
        self.slider.sliderReleased.connect(self.drag_finished.emit)
        lay.addWidget(self.slider, 1)
        self.box = spin_box(lo, hi, 1.0 if log else (hi - lo) / 100, decimals)
        self.box.valueChanged.connect(self._on_box_change)
        lay.addWidget(self.box)

    def _to_slider(self, v: float) -> float:
        return math.log10(max(v, self.lo)) if self.log else v

    def value(self) -> float:
        """The value shown."""
        return self.box.value()

    def set_value(self, v: float) -> None:
        """Show ``v`` without emitting ``value_changed``."""
        set_silently(self.slider, self.slider.set_float, self._to_slider(float(v)))
        set_silently(self.box, self.box.setValue, float(v))

    def _on_slider_change(self, s: float) -> None:
        v = 10.0 ** s if self.log else s
        v = float(f"{v:.{self.box.decimals()}f}")
        set_silently(self.box, self.box.setValue, v)
        self.value_changed.emit(v)

    def _on_box_change(self, v: float) -> None:
        set_silently(self.slider, self.slider.set_float, self._to_slider(v))
        self.value_changed.emit(v)


class QtValueCombo(QtWidgets.QComboBox):
    """A combo box of scene-file values, each shown in the GUI's language.

    An item's data is the value the scene file holds (``"vertex"``); its text is the
    value's name (:func:`~vislight_ui.value_names.value_name`: ``po vrhovima (vertex)`` in
    Croatian), its tooltip the file's word. :meth:`value` and ``value_changed`` give the
    value, never the text; :meth:`setCurrentText` takes a value (or a shown name).

    Signals
    -------
    value_changed(str)
        The user (or code) chose another item: its value.
    """

    value_changed = QtCore.Signal(str)

    def __init__(self, values, parent=None):
        from vislight_ui.value_names import value_name

        super().__init__(parent)
        # a long Croatian name does not widen the panel: the list shows it whole
        self.setSizeAdjustPolicy(
            QtWidgets.QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
        self.setMinimumContentsLength(10)
        for v in values:
            self.addItem(value_name(v), v)
            self.setItemData(self.count() - 1, tr("in a scene file: \"{0}\"").format(v),
                             QtCore.Qt.ItemDataRole.ToolTipRole)
        self.currentIndexChanged.connect(lambda _i: self.value_changed.emit(self.value()))

    def value(self) -> str:
        """The scene-file value of the current item."""
        data = self.currentData()
        return str(data) if data is not None else self.currentText()

    def setCurrentText(self, text: str) -> None:  # noqa: N802 - Qt's name
        """Select the item of the value ``text`` (or, failing that, the one showing it)."""
        i = self.findData(text)
        if i < 0:
            i = self.findText(text)
        if i >= 0:
            self.setCurrentIndex(i)


def combo(items, parent=None) -> QtValueCombo:
    """A :class:`QtValueCombo` of the scene-file values ``items``."""
    return QtValueCombo(list(items), parent)


def set_combo(c: QtWidgets.QComboBox, text: str) -> None:
    """Select the value ``text`` in a combo box without emitting signals."""
    set_silently(c, c.setCurrentText, str(text))


def plain_label(text: str = "") -> QtWidgets.QLabel:
    """A label that shows its text as text: never rich text, whatever it looks like.

    A QLabel guesses (Qt.AutoText) and renders anything that looks like HTML, so a file
    name or an object label such as ``<b>x</b><img src=...>`` would become markup. Every
    label that can show user text (file names, labels, messages, compiler output) is one
    of these (docs/reliability.md, "user text is data").
    """
    lab = QtWidgets.QLabel(text)
    lab.setTextFormat(QtCore.Qt.TextFormat.PlainText)
    return lab


def plain_message_box(parent, icon, title: str, text: str,
                      detail: str | None = None) -> QtWidgets.QMessageBox:
    """A QMessageBox whose text and informative text are plain text (see :func:`plain_label`)."""
    box = QtWidgets.QMessageBox(parent)
    box.setIcon(icon)
    box.setWindowTitle(title)
    box.setTextFormat(QtCore.Qt.TextFormat.PlainText)
    box.setText(text)
    if detail is not None:
        box.setInformativeText(detail)
    for lab in box.findChildren(QtWidgets.QLabel):  # the informative label has its own format
        if lab.objectName() in ("qt_msgbox_label", "qt_msgbox_informativelabel"):
            lab.setTextFormat(QtCore.Qt.TextFormat.PlainText)
    return box


def mono_label(text: str = "") -> QtWidgets.QLabel:
    """A selectable label in a fixed-width font (matrices, numbers), shown as plain text."""
    lab = plain_label(text)
    lab.setFont(QtGui.QFontDatabase.systemFont(QtGui.QFontDatabase.SystemFont.FixedFont))
    lab.setTextInteractionFlags(QtCore.Qt.TextInteractionFlag.TextSelectableByMouse)
    return lab


class QtInputManners(QtCore.QObject):
    """Application-wide input manners of the panels (install on the QApplication).

    - The mouse wheel changes a spin box, slider or combo box only when it has the keyboard
      focus (the user clicked it); otherwise the wheel scrolls the panel under it, so
      scrolling a panel never edits a value in passing.
    - Undo and redo (Ctrl+Z, Ctrl+Shift+Z / Ctrl+Y) reach the window's Edit menu while a
      spin box has the focus, instead of the spin box's own text undo.
    """

    def __init__(self, window: QtWidgets.QWidget):
        super().__init__(window)
        self.window = window

    def eventFilter(self, obj, event) -> bool:  # noqa: N802 - Qt's name
        """Redirect unfocused wheel events; let undo/redo shortcuts through spin boxes."""
        kind = event.type()
        if kind == QtCore.QEvent.Type.Wheel and isinstance(obj, _VALUE_WIDGETS) \
                and not isinstance(obj, QtWidgets.QScrollBar):
            if not obj.hasFocus() and obj.window() is self.window:
                area = _scroll_area_of(obj)
                if area is not None:
                    QtWidgets.QApplication.sendEvent(area.verticalScrollBar(), event)
                return True  # not a value change
        elif kind == QtCore.QEvent.Type.ShortcutOverride and isinstance(
                obj, QtWidgets.QAbstractSpinBox | QtWidgets.QLineEdit):
            if _is_undo_redo(event) and _in_spin_box(obj):
                return True  # not the line edit's: the window's shortcut takes it
        return False


_VALUE_WIDGETS = (QtWidgets.QAbstractSpinBox, QtWidgets.QAbstractSlider, QtWidgets.QComboBox)


def _scroll_area_of(w: QtWidgets.QWidget):
    p = w.parentWidget()
    while p is not None and not isinstance(p, QtWidgets.QScrollArea):
        p = p.parentWidget()
    return p


def _in_spin_box(w: QtWidgets.QWidget) -> bool:
    return isinstance(w, QtWidgets.QAbstractSpinBox) or isinstance(
        w.parentWidget(), QtWidgets.QAbstractSpinBox)


def _is_undo_redo(event) -> bool:
    keys = QtGui.QKeySequence.StandardKey
    return event.matches(keys.Undo) or event.matches(keys.Redo)

"""What every panel shares: the document, the current object, edits with error reporting."""

from __future__ import annotations

from typing import Any

from PySide6 import QtCore, QtWidgets

from vislight.core.errors import VislightError
from vislight.scene import SceneDocument
from vislight.scene.changes import Change, Kind


class QtSelection(QtCore.QObject):
    """The object the panels edit (an index into ``scene.objects``)."""

    changed = QtCore.Signal(int)

    def __init__(self, parent=None):
        super().__init__(parent)
        self.index = 0

    def set(self, index: int) -> None:
        """Select object ``index``."""
        if index != self.index:
            self.index = index
            self.changed.emit(index)


class QtPanel(QtWidgets.QWidget):
    """A panel: builds its widgets, edits ``doc`` and refreshes when the model changes.

    Subclasses implement :meth:`refresh` (model -> widgets, with signals blocked) and list the
    :class:`~vislight.scene.Kind` s of change they show in ``kinds``; a new scene, objects
    added or removed, and a change of no known kind always refresh.

    Signals
    -------
    error(str)
        A rejected edit, as one line (the main window shows it in the status bar).
    """

    error = QtCore.Signal(str)
    title = "Panel"
    kinds: frozenset[Kind] = frozenset()
    #: the changes every panel follows
    ALWAYS = frozenset({Kind.SCENE, Kind.OBJECTS, Kind.OTHER})

    def __init__(self, doc: SceneDocument, selection: QtSelection, parent=None):
        super().__init__(parent)
        self.doc = doc
        self.selection = selection
        self._drag_start: dict[str, Any] = {}
        doc.changed.connect(self._on_doc_change)
        selection.changed.connect(self._on_selection_change)

    # -- model -> widgets -------------------------------------------------------------
    def _on_doc_change(self, key: str) -> None:
        if self.wants(key):
            self.refresh()

    def wants(self, key: str) -> bool:
        """Whether a change can change what the panel shows.

        ``key``: a :class:`~vislight.scene.Change` (or a key); its kind decides, never the
        key string.
        """
        kind = Change(key).kind
        return kind in self.ALWAYS or kind in self.kinds

    def detach(self) -> None:
        """Stop following the document (before the panel is destroyed)."""
        self.doc.changed.disconnect(self._on_doc_change)

    def _on_selection_change(self, _index: int) -> None:
        self.refresh()

    def refresh(self) -> None:
        """Show the model's values (override)."""

    @property
    def index(self) -> int:
        """The current object, clamped to the scene."""
        return max(0, min(self.selection.index, len(self.doc.scene.objects) - 1))

    @property
    def obj_key(self) -> str:
        """``objects.<i>`` for the current object."""
        return f"objects.{self.index}"

    # -- widgets -> model -------------------------------------------------------------
    def edit(self, key: str, value: Any) -> bool:
        """Set ``key`` on the document; a rejected value is reported and the panel reset.

        The document refuses an edit it cannot validate or the view cannot draw, before
        committing it: a False here leaves no undo step.
        """
        try:
            self.doc.set(key, value)
        except VislightError as exc:
            self.error.emit(exc.one_line())
            self.refresh()
            return False
        return True

    def begin_drag(self, key: str) -> None:
        """A slider drag on ``key`` starts: its edits until :meth:`end_drag` are one step."""
        if self.doc.begin_record():
            self._drag_start[key] = True

    def end_drag(self, key: str) -> None:
        """The drag ends: its edits become one undo step."""
        if self._drag_start.pop(key, None):
            self.doc.end_record()

    def bind_slider(self, slider, key_fn, on_value=None) -> None:
        """Connect a :class:`~ui.widgets.QtSliderEdit` to the key ``key_fn()`` returns.

        A drag becomes one undo step; ``on_value(v)`` replaces the plain ``edit(key, v)``.
        """
        slider.drag_started.connect(lambda: self.begin_drag(key_fn()))
        slider.drag_finished.connect(lambda: self.end_drag(key_fn()))
        slider.value_changed.connect(on_value or (lambda v: self.edit(key_fn(), v)))


#: the widest a form's label gets (px): a longer one wraps onto a second line, so a long
#: Croatian label ("eksponent reflektora") does not squeeze the fields' numbers
LABEL_WIDTH = 104


class QtForm(QtWidgets.QFormLayout):
    """A form whose text labels wrap at :data:`LABEL_WIDTH` instead of widening the column."""

    def addRow(self, *args):  # noqa: N802 - Qt's name
        """``addRow(text, field)`` makes a wrapping plain-text label; other forms as Qt's."""
        if len(args) == 2 and isinstance(args[0], str):
            from vislight_ui.widgets import plain_label

            label = plain_label(args[0])
            if label.fontMetrics().horizontalAdvance(args[0]) > LABEL_WIDTH:
                label.setWordWrap(True)  # only a label too long for one line wraps
                label.setFixedWidth(LABEL_WIDTH)
            return super().addRow(label, args[1])
        return super().addRow(*args)


def form(parent: QtWidgets.QWidget) -> QtWidgets.QFormLayout:
    """A compact form layout on ``parent`` (labels wrap at :data:`LABEL_WIDTH`)."""
    lay = QtForm(parent)
    lay.setContentsMargins(6, 6, 6, 6)
    lay.setFieldGrowthPolicy(QtWidgets.QFormLayout.FieldGrowthPolicy.AllNonFixedFieldsGrow)
    return lay

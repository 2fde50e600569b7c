"""The message log: every error and warning of the session, kept until the user clears it.

The status bar shows a message for a few seconds; this list keeps it (like napari's
notifications or ParaView's output window). A button in the status bar shows how many
messages there are and opens the log.
"""

from __future__ import annotations

import time

from PySide6 import QtCore, QtWidgets
from PySide6.QtCore import QT_TR_NOOP
from vislight_ui.translation import tr


class _Translated(dict):
    """A table whose texts come out translated (``tr``)."""

    def __getitem__(self, key):
        return tr(super().__getitem__(key))


#: the user-visible strings of this widget
TEXT = _Translated({
    "clear": QT_TR_NOOP("Clear"),
    "copy": QT_TR_NOOP("Copy all"),
    "button": QT_TR_NOOP("{n} messages"),
    "button_one": QT_TR_NOOP("1 message"),
    "button_none": QT_TR_NOOP("no messages"),
    "button_tip": QT_TR_NOOP("Errors and warnings of this session (View > Messages)"),
    "empty": QT_TR_NOOP("No errors or warnings so far."),
})

LEVELS = ("error", "warning", "info")


class QtMessageLog(QtWidgets.QWidget):
    """A list of ``[time] level: message`` lines, newest last.

    Signals
    -------
    count_changed(int, int)
        The number of messages and how many of them are errors.
    """

    count_changed = QtCore.Signal(int, int)

    def __init__(self, parent=None):
        super().__init__(parent)
        self.entries: list[tuple[float, str, str]] = []
        lay = QtWidgets.QVBoxLayout(self)
        lay.setContentsMargins(4, 4, 4, 4)
        self.list = QtWidgets.QListWidget()
        self.list.setWordWrap(True)
        self.list.setAlternatingRowColors(True)
        self.list.setSelectionMode(QtWidgets.QAbstractItemView.SelectionMode.ExtendedSelection)
        lay.addWidget(self.list, 1)
        row = QtWidgets.QHBoxLayout()
        self.empty = QtWidgets.QLabel(TEXT["empty"])
        row.addWidget(self.empty, 1)
        self.copy_button = QtWidgets.QPushButton(TEXT["copy"])
        self.copy_button.clicked.connect(self._on_copy_click)
        self.clear_button = QtWidgets.QPushButton(TEXT["clear"])
        self.clear_button.clicked.connect(self.clear)
        row.addWidget(self.copy_button)
        row.addWidget(self.clear_button)
        lay.addLayout(row)

    def add(self, level: str, message: str) -> None:
        """Keep one message (``level`` is ``"error"``, ``"warning"`` or ``"info"``)."""
        now = time.time()
        self.entries.append((now, level, message))
        stamp = time.strftime("%H:%M:%S", time.localtime(now))
        item = QtWidgets.QListWidgetItem(f"[{stamp}] {level}: {message}")
        if level == "error":
            item.setForeground(self.palette().brush(self.palette().ColorRole.Highlight))
        self.list.addItem(item)
        self.list.scrollToBottom()
        self.empty.setVisible(False)
        self._emit_count()

    def texts(self, level: str | None = None) -> list[str]:
        """The messages kept (of one level, or all)."""
        return [m for _t, lv, m in self.entries if level is None or lv == level]

    def clear(self) -> None:
        """Forget every message."""
        self.entries.clear()
        self.list.clear()
        self.empty.setVisible(True)
        self._emit_count()

    def _emit_count(self) -> None:
        self.count_changed.emit(len(self.entries), len(self.texts("error")))

    def _on_copy_click(self) -> None:
        QtWidgets.QApplication.clipboard().setText(
            "\n".join(self.list.item(i).text() for i in range(self.list.count())))


def button_text(n: int) -> str:
    """The status bar button's text for ``n`` messages."""
    if n == 0:
        return TEXT["button_none"]
    return TEXT["button_one"] if n == 1 else TEXT["button"].format(n=n)

"""The shader inspector: our GLSL, the full source VTK assembled, and a snippet editor.

The snippet is GLSL appended to our fragment lighting code (``install_replacements(actor,
extra_fragment=...)``), after ``fragOutput0`` is written, so it can post-process the colour
(``fragOutput0.rgb = vec3(1.0) - fragOutput0.rgb;``). The compiling is
:class:`vislight.rendering.snippets.SnippetSlot`'s: it renders once with VTK's output captured,
and on a compile error puts the last good snippet back (so the picture stays) and raises a
ShaderError naming the snippet line, which the inspector shows.
"""

from __future__ import annotations

import re

from PySide6 import QtGui, QtWidgets
from PySide6.QtCore import QT_TR_NOOP
from vislight_ui.panels.base import QtPanel
from vislight_ui.translation import tr
from vislight_ui.widgets import plain_label

from vislight.core.errors import ShaderError
from vislight.core.resources import SHADER_DIR
from vislight.rendering.snippets import SnippetSlot

#: the snippet box's first text: a GLSL comment, in the GUI's language (the code stays)
EXAMPLE_NOTE = QT_TR_NOOP("e.g. show the lighting as a negative:")
EXAMPLE_CODE = "// fragOutput0.rgb = vec3(1.0) - fragOutput0.rgb;\n"
_LINE = re.compile(r"line (\d+)")


def our_source() -> str:
    """Our GLSL: every file of ``vislight/shaders``, each under its name."""
    parts = []
    for path in sorted(SHADER_DIR.glob("*.glsl")):
        parts.append(f"// ===== {path.name}\n")
        parts.append(path.read_text(encoding="utf-8"))
    return "\n".join(parts)


class QtShaderInspector(QtPanel):
    """Tabs: our GLSL, VTK's vertex and fragment source, and the snippet editor."""

    title = "Shader"

    def __init__(self, doc, selection, viewport, parent=None):
        super().__init__(doc, selection, parent)
        self.viewport = viewport
        self.slot = SnippetSlot(viewport.view)  # also in view.overlays
        lay = QtWidgets.QVBoxLayout(self)
        lay.setContentsMargins(2, 2, 2, 2)
        self.tabs = QtWidgets.QTabWidget()
        lay.addWidget(self.tabs)
        font = QtGui.QFontDatabase.systemFont(QtGui.QFontDatabase.SystemFont.FixedFont)
        self.ours = self._text(font, our_source())
        self.vtk_vertex = self._text(font, "")
        self.vtk_fragment = self._text(font, "")
        editor = QtWidgets.QWidget()
        el = QtWidgets.QVBoxLayout(editor)
        el.setContentsMargins(2, 2, 2, 2)
        self.snippet = QtWidgets.QPlainTextEdit(f"// {tr(EXAMPLE_NOTE)}\n{EXAMPLE_CODE}")
        self.snippet.setFont(font)
        el.addWidget(self.snippet, 1)
        row = QtWidgets.QHBoxLayout()
        self.apply_button = QtWidgets.QPushButton(tr("Apply snippet"))
        self.apply_button.clicked.connect(lambda: self.apply_snippet(self.snippet.toPlainText()))
        self.clear_button = QtWidgets.QPushButton(tr("Remove snippet"))
        self.clear_button.clicked.connect(lambda: self.apply_snippet(""))
        row.addWidget(self.apply_button)
        row.addWidget(self.clear_button)
        el.addLayout(row)
        self.status = plain_label("")
        self.status.setWordWrap(True)
        el.addWidget(self.status)
        self.tabs.addTab(editor, tr("Snippet"))
        self.tabs.addTab(self.ours, tr("Our GLSL"))
        self.tabs.addTab(self.vtk_vertex, tr("VTK vertex"))
        self.tabs.addTab(self.vtk_fragment, tr("VTK fragment"))
        self.tabs.currentChanged.connect(lambda _i: self.show_assembled())
        self.last_error: tuple[int | None, str] | None = None

    @staticmethod
    def _text(font, text: str) -> QtWidgets.QPlainTextEdit:
        w = QtWidgets.QPlainTextEdit(text)
        w.setReadOnly(True)
        w.setFont(font)
        w.setLineWrapMode(QtWidgets.QPlainTextEdit.LineWrapMode.NoWrap)
        return w

    def show_assembled(self) -> None:
        """Show the last program VTK compiled and drew with."""
        b = self.viewport.view.builds
        self.vtk_vertex.setPlainText(b.last_vertex or tr("(not rendered yet)"))
        self.vtk_fragment.setPlainText(b.last_fragment or tr("(not rendered yet)"))

    @property
    def good_snippet(self) -> str:
        """The snippet on screen (the last that compiled)."""
        return self.slot.good

    def apply_snippet(self, snippet: str) -> bool:
        """Compile ``snippet`` into every object; on an error the last good one stays."""
        try:
            self.slot.set(snippet)
        except ShaderError as exc:
            m = _LINE.search(exc.field or "")
            line = int(m.group(1)) if m else None
            self.last_error = (line, exc.message)
            where = (tr("line {0} of the snippet").format(line) if line is not None
                     else tr("the shader"))
            self.status.setText(tr("compile error at {0}: {1}\n(the last good shader stays)")
                                .format(where, exc.message))
            self.status.setStyleSheet("color: #c33;")
            self.error.emit(exc.one_line())
            self.viewport.request_render()
            return False
        self.last_error = None
        self.status.setText(tr("compiled and applied") if snippet.strip() else tr("no snippet"))
        self.status.setStyleSheet("")
        self.viewport.request_render()
        self.show_assembled()
        return True

    def refresh(self) -> None:
        """Nothing to do: the slot, a view overlay, re-installs the snippet after rebuilds."""

"""The shader inspector: our GLSL, the full source VTK assembled, and a snippet editor.

The snippet is GLSL appended to our fragment lighting code (``install_replacements(actor,
extra_fragment=...)``), after ``fragOutput0`` is written, so it can post-process the colour
(``fragOutput0.rgb = vec3(1.0) - fragOutput0.rgb;``). Applying it renders once with VTK's
error output captured: a compile error is shown with its line in the snippet, and the last
good shader goes back on screen.
"""

from __future__ import annotations

import re

from PySide6 import QtGui, QtWidgets
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow

from ui.panels.base import QtPanel
from vislight.paths import SHADER_DIR
from vislight.render.shader import install_replacements

SNIPPET_MARK = "// user snippet"
EXAMPLE = ("// e.g. show the lighting as a negative:\n"
           "// fragOutput0.rgb = vec3(1.0) - fragOutput0.rgb;\n")
_ERROR_LINE = re.compile(r"(?:^|\s)\d+:(\d+)\(\d+\):\s*(error[^\n]*)", re.M)
_NUMBERED = re.compile(r"^\s*(\d+):\s*" + re.escape(SNIPPET_MARK), re.M)


def our_source() -> str:
    """Our GLSL: every file of ``vislight/shaders``, each under its name."""
    parts = []
    for path in sorted(SHADER_DIR.glob("*.glsl")):
        parts.append(f"// ===== {path.name}\n")
        parts.append(path.read_text(encoding="utf-8"))
    return "\n".join(parts)


def parse_compile_error(log: str) -> tuple[int | None, str]:
    """Find the first GLSL error in VTK's log; return (line in the snippet or None, text)."""
    found = _ERROR_LINE.findall(log)
    if not found:
        lines = [ln for ln in log.splitlines() if "error" in ln.lower()]
        return None, lines[0].strip() if lines else log.strip()[:200]
    src_line = int(found[0][0])
    msg = "; ".join(dict.fromkeys(m for n, m in found if int(n) == src_line))
    mark = _NUMBERED.search(log)
    if mark:
        return src_line - int(mark.group(1)), msg
    return None, f"source line {src_line}: {msg}"


class QtShaderInspector(QtPanel):
    """Tabs: our GLSL, VTK's vertex and fragment source, and the snippet editor."""

    title = "Shader"
    watches = ("",)

    def __init__(self, doc, selection, viewport, parent=None):
        super().__init__(doc, selection, parent)
        self.viewport = viewport
        self.good_snippet = ""
        self._snippet_actors: set[int] = set()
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
        self.snippet = QtWidgets.QPlainTextEdit(EXAMPLE)
        self.snippet.setFont(font)
        el.addWidget(self.snippet, 1)
        row = QtWidgets.QHBoxLayout()
        self.apply_button = QtWidgets.QPushButton("Apply snippet")
        self.apply_button.clicked.connect(lambda: self.apply_snippet(self.snippet.toPlainText()))
        self.clear_button = QtWidgets.QPushButton("Remove snippet")
        self.clear_button.clicked.connect(lambda: self.apply_snippet(""))
        row.addWidget(self.apply_button)
        row.addWidget(self.clear_button)
        el.addLayout(row)
        self.status = QtWidgets.QLabel("")
        self.status.setWordWrap(True)
        el.addWidget(self.status)
        self.tabs.addTab(editor, "Snippet")
        self.tabs.addTab(self.ours, "Our GLSL")
        self.tabs.addTab(self.vtk_vertex, "VTK vertex")
        self.tabs.addTab(self.vtk_fragment, "VTK fragment")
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
        self.vtk_vertex.setPlainText(b.last_vertex or "(not rendered yet)")
        self.vtk_fragment.setPlainText(b.last_fragment or "(not rendered yet)")

    def _install(self, snippet: str) -> None:
        self._snippet_actors = set()
        for oa in self.viewport.view.objects:
            install_replacements(oa.actor, extra_fragment=snippet)
            self._snippet_actors.add(id(oa.actor))

    def apply_snippet(self, snippet: str) -> bool:
        """Install ``snippet`` on every object; on a compile error keep the last good one."""
        log = vtkStringOutputWindow()
        previous = vtkOutputWindow.GetInstance()
        vtkOutputWindow.SetInstance(log)
        try:
            self._install(snippet)
            self.viewport.render_now()
        finally:
            vtkOutputWindow.SetInstance(previous)
        text = log.GetOutput()
        if "error" in text.lower():
            line, msg = parse_compile_error(text)
            self.last_error = (line, msg)
            where = f"line {line} of the snippet" if line is not None else "the shader"
            self.status.setText(f"compile error at {where}: {msg}\n(the last good shader stays)")
            self.status.setStyleSheet("color: #c33;")
            self.error.emit(f"shader snippet: {where}: {msg}")
            self._install(self.good_snippet)
            self.viewport.render_now()
            return False
        self.last_error = None
        self.good_snippet = snippet
        self.status.setText("compiled and applied" if snippet.strip() else "no snippet")
        self.status.setStyleSheet("")
        self.show_assembled()
        return True

    def refresh(self) -> None:
        """After a rebuild the actors are new: put the snippet back on them."""
        if self.good_snippet.strip():
            if any(id(oa.actor) not in self._snippet_actors for oa in self.viewport.view.objects):
                self._install(self.good_snippet)
                self.viewport.request_render()

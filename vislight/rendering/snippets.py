"""A user's GLSL snippet in the fragment shader: try it, report errors, keep the last good one.

The snippet runs at the end of our fragment lighting (after ``fragOutput0`` is written;
see ``shaders/phong_fs_impl.glsl`` and ``shaders/gouraud_flat_fs_impl.glsl``), so it may
read ``vlColor`` and the ``vl*`` uniforms (and, in the per-fragment program, ``vlPos``,
the camera-relative position) and change ``fragOutput0``. VTK compiles shaders only when it draws, and
prints a failure (with the whole numbered source) to its output window; here that output
is captured instead, the error line is mapped back to the snippet's own line numbers and
raised as one :class:`~vislight.core.errors.ShaderError`, and the last snippet that compiled is
put back, so the view keeps drawing.

Examples
--------
>>> from vislight.rendering.scene_view import SceneView
>>> from vislight.scene import Scene
>>> view = SceneView(Scene.model_validate({"window": {"size": [64, 48]}}))
>>> slot = SnippetSlot(view)
>>> slot.set("fragOutput0.rgb = 1.0 - fragOutput0.rgb;")
>>> slot.set("fragOutput0.rgb = nope;")  # doctest: +ELLIPSIS
Traceback (most recent call last):
vislight.core.errors.ShaderError: snippet: line 1: ...nope...
>>> slot.good
'fragOutput0.rgb = 1.0 - fragOutput0.rgb;'
>>> view.close()
"""

from __future__ import annotations

import contextlib
import re
from dataclasses import dataclass

from vislight import _vtk as vtk
from vislight.core.errors import ShaderError
from vislight.rendering.shader import install_replacements, snippet_of

#: the comment :func:`install_replacements` puts before the snippet
MARKER = "// user snippet"
_NUMBERED = re.compile(r"^\s*(\d+):\s*" + re.escape(MARKER))
_ERROR_LINES = (
    re.compile(r"^\s*\d+:(\d+)\(\d+\):\s*(?:error|ERROR):?\s*(.*)$"),  # Mesa: 0:241(32): error: ...
    re.compile(r"^\s*\d+\((\d+)\)\s*:\s*(?:error|ERROR)\s*\w*:?\s*(.*)$"),  # NVIDIA
    re.compile(r"^\s*ERROR:\s*\d+:(\d+):\s*(.*)$"),  # AMD/Intel: ERROR: 0:241: ...
)


@dataclass
class CompileError:
    """One compile error: the line in the snippet (1-based, ``None`` if outside it)."""

    line: int | None
    message: str


def parse_compile_log(text: str) -> list[CompileError]:
    """Find the compile errors in VTK's output of a failed shader, in snippet lines.

    VTK prints the shader source with numbered lines, then the driver's log. The line of
    :data:`MARKER` in that source gives the offset of the snippet.
    """
    marker = None
    errors: list[CompileError] = []
    for raw in text.splitlines():
        m = _NUMBERED.match(raw)
        if m:
            marker = int(m.group(1))
            continue
        line = raw.split("): ", 1)[-1] if "vtkShaderProgram" in raw else raw
        for pattern in _ERROR_LINES:
            e = pattern.match(line)
            if e:
                src, msg = int(e.group(1)), e.group(2).strip().replace("`", "'")
                inside = marker is not None and src > marker
                errors.append(CompileError(src - marker if inside else None, msg))
                break
    return errors


@contextlib.contextmanager
def captured_vtk_output():
    """Send VTK's output window to a string (yielded as a list, filled on exit); nothing printed."""
    out: list[str] = []
    window = vtk.vtkStringOutputWindow()
    previous = vtk.vtkOutputWindow.GetInstance()
    display = vtk.vtkObject.GetGlobalWarningDisplay()
    vtk.vtkOutputWindow.SetInstance(window)
    vtk.vtkObject.GlobalWarningDisplayOn()
    vtk.vtkLogger.SetStderrVerbosity(vtk.vtkLogger.VERBOSITY_OFF)
    try:
        yield out
    finally:
        vtk.vtkLogger.SetStderrVerbosity(vtk.vtkLogger.VERBOSITY_WARNING)
        vtk.vtkObject.SetGlobalWarningDisplay(display)
        vtk.vtkOutputWindow.SetInstance(previous)
        out.append(window.GetOutput())


class SnippetSlot:
    """The fragment snippet of every object of a :class:`SceneView`.

    Also a view overlay: added to ``view.overlays``, it puts the good snippet back on the
    actors a rebuild makes.

    Parameters
    ----------
    view : SceneView
        The view whose objects get the snippet.
    """

    def __init__(self, view):
        self.view = view
        #: the last snippet that compiled (``""``: none)
        self.good = ""
        if self not in view.overlays:
            view.overlays.append(self)

    def _install(self, code: str) -> None:
        for oa in self.view.objects:
            install_replacements(oa.actor, extra_fragment=code)

    def set(self, code: str) -> None:
        """Compile ``code`` into every object's fragment shader, or keep the last good one.

        Raises
        ------
        ShaderError
            When the snippet does not compile; names the snippet line and the driver's
            message. The view is back on :attr:`good` and has been drawn with it.
        """
        code = code.rstrip()
        failed = []

        def on_error(*_args):
            failed.append(1)

        with captured_vtk_output() as log:
            self._install(code)
            tags = [
                (oa.mapper, oa.mapper.AddObserver(vtk.vtkCommand.ErrorEvent, on_error))
                for oa in self.view.objects
            ]
            try:
                self.view.render()
            finally:
                for mapper, tag in tags:
                    mapper.RemoveObserver(tag)
            if failed:
                self._install(self.good)
                self.view.render()
        if not failed:
            self.good = code
            return
        errors = parse_compile_log(log[0])
        first = next((e for e in errors if e.line is not None), errors[0] if errors else None)
        if first is None:
            raise ShaderError("the snippet does not compile (no compiler message)", "snippet")
        field = f"line {first.line}" if first.line is not None else None
        more = f" (and {len(errors) - 1} more)" if len(errors) > 1 else ""
        raise ShaderError(first.message + more, "snippet", field)

    def clear(self) -> None:
        """Remove the snippet (always compiles)."""
        self.set("")

    def apply(self, view, key: str) -> None:
        """Overlay hook: give actors that a rebuild made the good snippet."""
        for oa in view.objects:
            if snippet_of(oa.actor) != self.good:
                install_replacements(oa.actor, extra_fragment=self.good)

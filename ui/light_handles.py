"""The lights in the 3D view: a draggable handle per point or spot light, and spot cones.

Each enabled point or spot light of ``scene.lights`` gets a
:class:`~vislight_ui.viewport.LightHandle`; dragging it edits ``lights.<j>.position`` on
the document (one undo step per drag). Each enabled spot light also gets its cone drawn as
a wireframe: the apex at the light, the axis along its direction, the half-angle its
``spot_cutoff``.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from vislight_ui.viewport import LightHandle
from vtkmodules.vtkFiltersSources import vtkConeSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper

from vislight.core.errors import VislightError

#: spot cones are drawn no wider than this half-angle (90 degrees would be a flat disk)
MAX_DRAWN_CUTOFF = 80.0


def cone_geometry(light, length: float) -> tuple[np.ndarray, np.ndarray, float, float]:
    """Where a spot light's cone is drawn: (centre, direction, height, radius).

    ``vtkConeSource`` puts the apex at ``centre + direction * height / 2``: here at the
    light, the base ``length`` away along the spot's axis.

    >>> c, d, h, r = cone_geometry(type("L", (), {"position": [0, 0, 2],
    ...     "direction": [0, 0, -1], "spot_cutoff": 45.0})(), 1.0)
    >>> c.tolist(), d.tolist(), h, round(r, 6)
    ([0.0, 0.0, 1.5], [0.0, 0.0, 1.0], 1.0, 1.0)
    """
    axis = np.asarray(light.direction, float)
    axis = axis / np.linalg.norm(axis)
    apex = np.asarray(light.position, float)
    half = min(float(light.spot_cutoff), MAX_DRAWN_CUTOFF)
    return apex + axis * length / 2.0, -axis, float(length), length * math.tan(math.radians(half))


class LightHandles:
    """The handles and cones of every light, kept in step with the document.

    Parameters
    ----------
    viewport : QtViewport
        The view they are drawn in.
    doc : SceneDocument
        Dragging a handle edits its light's position here.
    on_error : callable
        Called with a one-line message when an edit is refused.
    """

    def __init__(self, viewport, doc, on_error: Callable[[str], None]):
        self.viewport = viewport
        self.doc = doc
        self.on_error = on_error
        self.handles: list[LightHandle] = []
        self.cones: list[tuple[vtkConeSource, vtkActor]] = []
        self._drag_start: list[float] | None = None
        self.place(doc.scene.lights)

    def _renderer(self):
        return self.viewport.view.renderer

    def place(self, lights) -> None:
        """Show a handle per point or spot light and a cone per spot light."""
        while len(self.handles) < len(lights):
            j = len(self.handles)
            self.handles.append(LightHandle(
                self.viewport, lambda pos, final, j=j: self._on_move(j, pos, final)))
        while len(self.handles) > len(lights):
            self.handles.pop().close()
        for handle, li in zip(self.handles, lights):
            handle.place(li)
        spots = [li for li in lights if li.enabled and li.type == "spot"
                 and li.spot_cutoff != 180.0]
        while len(self.cones) < len(spots):
            self.cones.append(self._make_cone())
        while len(self.cones) > len(spots):
            self._renderer().RemoveActor(self.cones.pop()[1])
        cam = self.doc.scene.camera
        for (src, _actor), li in zip(self.cones, spots):
            length = float(np.clip(np.linalg.norm(
                np.asarray(li.position, float) - np.asarray(cam.focal_point, float)), 0.3, 3.0))
            centre, direction, height, radius = cone_geometry(li, length)
            src.SetCenter(*centre)
            src.SetDirection(*direction)
            src.SetHeight(height)
            src.SetRadius(radius)
            src.Update()

    def _make_cone(self) -> tuple[vtkConeSource, vtkActor]:
        src = vtkConeSource()
        src.SetResolution(16)
        src.CappingOff()
        mapper = vtkPolyDataMapper()
        mapper.SetInputConnection(src.GetOutputPort())
        actor = vtkActor()
        actor.SetMapper(mapper)
        actor.PickableOff()
        prop = actor.GetProperty()
        prop.SetRepresentationToWireframe()
        prop.SetColor(1.0, 0.9, 0.3)
        prop.LightingOff()
        prop.SetOpacity(0.4)
        self._renderer().AddActor(actor)
        return src, actor

    def _on_move(self, j: int, position: list[float], final: bool) -> None:
        key = f"lights.{j}.position"
        if self._drag_start is None:
            self._drag_start = list(self.doc.scene.lights[j].position)
        try:
            if final:
                start, self._drag_start = self._drag_start, None
                self.doc.set(key, start, record=False)
                self.doc.set(key, position)
            else:
                self.doc.set(key, position, record=False)
        except VislightError as exc:
            self.on_error(exc.one_line())

    def close(self) -> None:
        """Detach the handles and remove the cones."""
        for h in self.handles:
            h.close()
        self.handles = []
        for _src, actor in self.cones:
            self._renderer().RemoveActor(actor)
        self.cones = []

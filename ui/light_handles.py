"""The lights in the 3D view: a draggable handle per point or spot light, and spot cones.

Each enabled point or spot light of ``scene.lights`` gets a :class:`LightHandle`: a disk of
a fixed size in pixels drawn over the view where the light projects (at the view's edge,
pointing the way, when the light is off screen or behind the camera). Dragging it edits
``lights.<j>.position`` on the document (one undo step per drag); the light moves in the
plane through it parallel to the screen, so it stays under the cursor.
Each enabled spot light also gets its cone drawn as a wireframe: the apex at the light,
the axis along its direction, the half-angle its
``spot_cutoff``.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkFiltersSources import vtkConeSource, vtkRegularPolygonSource
from vtkmodules.vtkRenderingCore import (
    vtkActor,
    vtkActor2D,
    vtkPolyDataMapper,
    vtkPolyDataMapper2D,
)

from vislight.core.errors import VislightError

#: spot cones are drawn no wider than this half-angle (90 degrees would be a flat disk)
MAX_DRAWN_CUTOFF = 80.0
#: the handle's radius in pixels, whatever the zoom
HANDLE_RADIUS_PX = 9.0
#: a press this many pixels beyond the disk's edge still grabs it
GRAB_SLACK_PX = 3.0
#: event priority above the camera style and the probe (10)
_PRIORITY = 20.0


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
    return apex + axis * length / 2.0, 0.0 - axis, float(length), length * math.tan(math.radians(half))


def _in_front(renderer, point) -> float:
    """How far ``point`` is in front of the camera, along its view direction."""
    cam = renderer.GetActiveCamera()
    d = np.asarray(cam.GetDirectionOfProjection(), float)
    return float(np.dot(np.asarray(point, float) - np.asarray(cam.GetPosition(), float), d))


def to_display(renderer, point) -> tuple[float, float, float]:
    """World ``point`` -> VTK display ``(x, y, z)`` (origin bottom left, z the depth)."""
    renderer.SetWorldPoint(*[float(v) for v in point], 1.0)
    renderer.WorldToDisplay()
    x, y, z = renderer.GetDisplayPoint()
    return float(x), float(y), float(z)


def from_display(renderer, x: float, y: float, z: float) -> np.ndarray:
    """VTK display ``(x, y, z)`` -> the world point there."""
    renderer.SetDisplayPoint(float(x), float(y), float(z))
    renderer.DisplayToWorld()
    w = np.asarray(renderer.GetWorldPoint(), float)
    return w[:3] / w[3]


def drag_depth(renderer, position) -> float:
    """The display depth a drag moves the light at: the light's own, parallel to the screen.

    A light behind the camera (or almost at it) has no such plane in view: it is dragged
    in the plane of the focal point instead.
    """
    cam = renderer.GetActiveCamera()
    if _in_front(renderer, position) > 0.05 * cam.GetDistance():
        return to_display(renderer, position)[2]
    return to_display(renderer, cam.GetFocalPoint())[2]


def handle_spot(renderer, position, margin: float) -> tuple[float, float, bool]:
    """Where the handle of a light at ``position`` is drawn: ``(x, y, on_edge)``.

    The light's projection if it is in front of the camera and inside the view (``margin``
    pixels in from the edges); otherwise the point of the edge in the light's direction
    from the view's centre (``on_edge`` True), so the handle is always there to grab.
    """
    w, h = renderer.GetSize()
    ox, oy = renderer.GetOrigin()
    cx, cy = ox + w / 2.0, oy + h / 2.0
    if _in_front(renderer, position) > 1e-9:
        x, y, _ = to_display(renderer, position)
        dx, dy = x - cx, y - cy
    else:  # behind the camera: its direction across the screen
        cam = renderer.GetActiveCamera()
        m = cam.GetViewTransformMatrix()
        p = [m.GetElement(i, 0) * position[0] + m.GetElement(i, 1) * position[1]
             + m.GetElement(i, 2) * position[2] + m.GetElement(i, 3) for i in range(2)]
        dx, dy = p[0] or 1e-9, p[1]
        x = y = math.inf
    half_w, half_h = max(w / 2.0 - margin, 1.0), max(h / 2.0 - margin, 1.0)
    if abs(x - cx) <= half_w and abs(y - cy) <= half_h:
        return x, y, False
    s = min(half_w / abs(dx) if dx else math.inf, half_h / abs(dy) if dy else math.inf)
    return cx + dx * s, cy + dy * s, True


class LightHandle:
    """The draggable disk of one point or spot light, a fixed size on screen.

    Parameters
    ----------
    viewport : QtViewport
        The view it is drawn in and takes its mouse events from.
    on_move : callable
        ``on_move(position, final)`` while dragged (``final`` on release).
    radius : float
        In pixels.
    """

    def __init__(self, viewport, on_move: Callable[[list[float], bool], None],
                 radius: float = HANDLE_RADIUS_PX):
        self.viewport = viewport
        self.on_move = on_move
        self.radius = float(radius)
        self.position: np.ndarray | None = None  # None: hidden (directional or off)
        self.spot = (0.0, 0.0)  # display position drawn, VTK's (origin bottom left)
        self.on_edge = False
        self.dragging = False
        self._grab = (0.0, 0.0)  # cursor minus handle at the press
        self._depth = 0.0
        self.actors = [self._disk(radius + 2.0, (0.1, 0.1, 0.1)),
                       self._disk(radius, (1.0, 0.9, 0.3))]
        ren = self._renderer()
        for a in self.actors:
            ren.AddViewProp(a)
        self._ren_observer = ren.AddObserver(vtkCommand.StartEvent, self._follow_camera)
        iren = viewport.interactor.iren.interactor
        self._iren = iren
        self._observers = {ev: iren.AddObserver(ev, fn, _PRIORITY) for ev, fn in (
            (vtkCommand.LeftButtonPressEvent, self._on_press),
            (vtkCommand.MouseMoveEvent, self._on_mouse_move),
            (vtkCommand.LeftButtonReleaseEvent, self._on_release))}

    @staticmethod
    def _disk(radius: float, color) -> vtkActor2D:
        src = vtkRegularPolygonSource()
        src.SetNumberOfSides(32)
        src.SetRadius(radius)
        src.SetCenter(0.0, 0.0, 0.0)
        mapper = vtkPolyDataMapper2D()
        mapper.SetInputConnection(src.GetOutputPort())
        actor = vtkActor2D()
        actor.SetMapper(mapper)
        actor.GetProperty().SetColor(*color)
        actor.PickableOff()
        return actor

    def _renderer(self):
        return self.viewport.view.renderer

    @property
    def visible(self) -> bool:
        """Whether the handle is shown (a point or spot light that is on)."""
        return self.position is not None

    def place(self, light) -> None:
        """Put the handle at the light (hidden for a directional or disabled light)."""
        if light.type == "directional" or not light.enabled:
            self.position = None
        else:
            self.position = np.asarray(light.position, float)
        self._follow_camera()

    def _follow_camera(self, *_a) -> None:
        """Draw the disk where the light projects now (every frame: the camera moves)."""
        if self.position is None:
            for a in self.actors:
                a.VisibilityOff()
            return
        ren = self._renderer()
        if ren.GetSize()[0] < 2:
            return
        x, y, self.on_edge = handle_spot(ren, self.position, self.radius + 2.0)
        self.spot = (x, y)
        for a in self.actors:
            a.SetPosition(x, y)
            a.VisibilityOn()
        self.actors[1].GetProperty().SetOpacity(0.55 if self.on_edge else 1.0)

    def _hit(self, x: float, y: float) -> bool:
        if self.position is None:
            return False
        self._follow_camera()
        return math.hypot(x - self.spot[0], y - self.spot[1]) <= self.radius + GRAB_SLACK_PX

    def _abort(self, event: int) -> None:
        """Keep the event from the camera style (and the probe)."""
        cmd = self._iren.GetCommand(self._observers[event])
        if cmd is not None:
            cmd.SetAbortFlag(1)

    def _on_press(self, iren, _event) -> None:
        x, y = iren.GetEventPosition()
        if not self._hit(x, y):
            return
        self.dragging = True
        # grabbed off centre: keep that offset (none on the edge: the light jumps in view)
        self._grab = (0.0, 0.0) if self.on_edge else (x - self.spot[0], y - self.spot[1])
        self._depth = drag_depth(self._renderer(), self.position)
        self._abort(vtkCommand.LeftButtonPressEvent)  # no camera rotation, no probe

    def _on_mouse_move(self, iren, _event) -> None:
        if not self.dragging:
            return
        self._drag_to(*iren.GetEventPosition())
        self.on_move([float(v) for v in self.position], False)
        self._abort(vtkCommand.MouseMoveEvent)

    def _on_release(self, iren, _event) -> None:
        if not self.dragging:
            return
        self._drag_to(*iren.GetEventPosition())
        self.dragging = False
        self.on_move([float(v) for v in self.position], True)
        self._abort(vtkCommand.LeftButtonReleaseEvent)

    def _drag_to(self, x: float, y: float) -> None:
        """Move the light to the cursor, at the drag's depth (parallel to the screen)."""
        ren = self._renderer()
        self.position = from_display(ren, x - self._grab[0], y - self._grab[1], self._depth)
        self._follow_camera()
        self.viewport.request_render()

    def close(self) -> None:
        """Stop taking mouse events and remove the disk."""
        for tag in self._observers.values():
            self._iren.RemoveObserver(tag)
        self._observers = {}
        ren = self._renderer()
        ren.RemoveObserver(self._ren_observer)
        for a in self.actors:
            ren.RemoveViewProp(a)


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

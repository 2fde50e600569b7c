"""The lights in the 3D view: a draggable handle per light, spot cones, directional arrows.

Each enabled light of ``scene.lights`` gets a :class:`LightHandle`: a disk of a fixed size
in pixels drawn over the view (at the view's edge, pointing the way, when its point is off
screen or behind the camera). Every drag is one undo step on the document.

* A point or spot light's disk is where the light projects. Dragging it edits
  ``lights.<j>.position``: the light moves in the plane through it parallel to the
  screen, so it stays under the cursor.
* A directional light's disk sits on a sphere round the scene (the objects' bounding
  sphere, 1.25 times wider), on the side the light comes from: at ``centre - R
  unit(direction)``, since ``direction`` is the way the light travels. An arrow from there
  points into the scene, the way the light goes, as ParaView's light widget draws it.
  Dragging the disk slides it over the sphere (the cursor's ray met with the sphere, on
  the side the disk was grabbed on; the sphere is drawn while dragging) and edits
  ``lights.<j>.direction`` to point from the disk to the centre, its length kept.
* A spot light also gets an aim disk, smaller and orange, at the end of its drawn cone's
  axis; dragging it slides it over the sphere round the light through that end (as a
  directional light's disk) and turns ``direction`` to point from the light to the disk,
  its length kept.

Each enabled spot light's cone is drawn as a wireframe: the apex at the light, the axis
along its direction, the half-angle its ``spot_cutoff``.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from vislight_ui.placement import bounding_sphere, scene_sphere
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonMath import vtkMatrix4x4
from vtkmodules.vtkFiltersSources import (
    vtkArrowSource,
    vtkConeSource,
    vtkRegularPolygonSource,
    vtkSphereSource,
)
from vtkmodules.vtkRenderingCore import (
    vtkActor,
    vtkActor2D,
    vtkPolyDataMapper,
    vtkPolyDataMapper2D,
)

from vislight.core.errors import VislightError
from vislight.rendering.pick import pick_ray
from vislight.scene.changes import Change, Kind

#: spot cones are drawn no wider than this half-angle (90 degrees would be a flat disk)
MAX_DRAWN_CUTOFF = 80.0
#: the handle's radius in pixels, whatever the zoom
HANDLE_RADIUS_PX = 9.0
#: a press this many pixels beyond the disk's edge still grabs it
GRAB_SLACK_PX = 3.0
#: event priority above the camera style, a click's selection (15) and the probe (10)
_PRIORITY = 20.0
#: the handles' colours: a light's disk, a spot's aim disk
HANDLE_COLOR = (1.0, 0.9, 0.3)
AIM_COLOR = (1.0, 0.55, 0.15)
#: the aim disk's radius in pixels
AIM_RADIUS_PX = 7.0
#: a directional light's handle sphere, this many times the objects' bounding sphere
SPHERE_FACTOR = 1.25
#: a directional light's arrow, this share of the handle sphere's radius long
ARROW_SHARE = 0.3


def _unit(v) -> np.ndarray:
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


def handle_sphere(view) -> tuple[np.ndarray, float]:
    """The sphere a directional light's handle slides on: ``(centre, radius)``.

    Round every object of ``view`` (a mesh file's by its drawn bounds), widened by
    :data:`SPHERE_FACTOR`; no wider than 0.9 times the camera's distance to its centre, so
    the camera stays outside it.
    """
    spheres = []
    for oa in view.objects:
        obj = view.scene.objects[oa.index]
        if obj.shape == "mesh":
            b = np.asarray(oa.actor.GetBounds(), float).reshape(3, 2)
            spheres.append(((b[:, 0] + b[:, 1]) / 2.0, float(np.linalg.norm(b[:, 1] - b[:, 0])) / 2))
        else:
            spheres.append(bounding_sphere(obj))
    centre, radius = scene_sphere(spheres)
    eye = np.asarray(view.renderer.GetActiveCamera().GetPosition(), float)
    return centre, min(SPHERE_FACTOR * radius, 0.9 * float(np.linalg.norm(eye - centre)))


def directional_spot(centre, radius: float, direction) -> np.ndarray:
    """Where a directional light's handle is: on the sphere, on the side the light comes from.

    >>> directional_spot([0, 0, 0], 2.0, [0, 0, -5]).tolist()  # travels along -z: from +z
    [0.0, 0.0, 2.0]
    """
    return np.asarray(centre, float) - float(radius) * _unit(direction)


def ray_on_sphere(near, far, centre, radius: float, front: bool) -> np.ndarray:
    """Where the ray from ``near`` to ``far`` meets the sphere (``front``: first, else second).

    A ray that misses gives the sphere's point nearest to it (on the outline).

    >>> ray_on_sphere([0, 0, 5], [0, 0, -5], [0, 0, 0], 1.0, True).tolist()
    [0.0, 0.0, 1.0]
    >>> ray_on_sphere([0, 0, 5], [0, 0, -5], [0, 0, 0], 1.0, False).tolist()
    [0.0, 0.0, -1.0]
    >>> ray_on_sphere([3, 0, 5], [3, 0, -5], [0, 0, 0], 1.0, True).tolist()
    [1.0, 0.0, 0.0]
    """
    o, c = np.asarray(near, float), np.asarray(centre, float)
    d = _unit(np.asarray(far, float) - o)
    b = float(np.dot(d, o - c))
    disc = b * b - (float(np.dot(o - c, o - c)) - radius * radius)
    if disc >= 0.0:
        root = math.sqrt(disc)
        t = -b - root if front and -b - root >= 0.0 else -b + root
        return o + t * d
    q = o - b * d - c  # the ray's point nearest to the centre
    return c + radius * _unit(q)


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
    """The draggable disk of one light (or a spot's aim), a fixed size on screen.

    What it edits follows the light's type (:attr:`field`): a point or spot light's
    ``position``; a directional light's ``direction`` (the disk on the handle sphere); with
    ``aim``, a spot light's ``direction`` (the disk at the end of its cone's axis).

    Parameters
    ----------
    viewport : QtViewport
        The view it is drawn in and takes its mouse events from.
    on_move : callable
        ``on_move(value, final)`` while dragged (``final`` on release): the new position
        or direction.
    radius : float
        In pixels.
    aim : bool
        A spot light's aim handle (hidden for other lights).
    """

    def __init__(self, viewport, on_move: Callable[[list[float], bool], None],
                 radius: float = HANDLE_RADIUS_PX, aim: bool = False):
        self.viewport = viewport
        self.on_move = on_move
        self.radius = float(radius)
        self.aim = aim
        self.mode = "position"  # "position", "direction" (directional) or "aim" (spot)
        self.position: np.ndarray | None = None  # the disk's world point; None: hidden
        self.origin: np.ndarray | None = None  # aim: the spot light's position
        self.sphere: tuple[np.ndarray, float] | None = None  # direction: the handle sphere
        self.length = 1.0  # |direction|, kept by a drag
        self.spot = (0.0, 0.0)  # display position drawn, VTK's (origin bottom left)
        self.on_edge = False
        self.dragging = False
        self._grab = (0.0, 0.0)  # cursor minus handle at the press
        self._press = (0, 0)
        self._moved = False
        self._front = True  # direction: the disk is on the sphere's side facing the eye
        self._depth = 0.0
        self._value0: list[float] = []
        self.actors = [self._disk(radius + 2.0, (0.1, 0.1, 0.1)),
                       self._disk(radius, AIM_COLOR if aim else HANDLE_COLOR)]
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
        """Whether the handle is shown (a light that is on; a spot light for an aim)."""
        return self.position is not None

    @property
    def field(self) -> str:
        """The light's field a drag edits: ``"position"`` or ``"direction"``."""
        return "position" if self.mode == "position" else "direction"

    def place(self, light, sphere: tuple[np.ndarray, float] | None = None,
              aim_length: float = 1.0) -> None:
        """Put the handle where ``light`` puts it; hidden for a disabled light.

        ``sphere``: the handle sphere of a directional light (:func:`handle_sphere`);
        ``aim_length``: how far along a spot's axis its aim disk is (its cone's length).
        """
        if self.dragging and self.position is not None:
            return  # the drag's own edit: the disk stays under the cursor
        self.position = None
        if light.enabled and light.type != "point":
            self.length = float(np.linalg.norm(light.direction))
        field = "direction" if self.aim or light.type == "directional" else "position"
        self._value0 = [float(v) for v in getattr(light, field)]
        if not light.enabled or (self.aim and light.type != "spot"):
            pass
        elif self.aim:
            self.mode = "aim"
            self.origin = np.asarray(light.position, float)
            self.sphere = (self.origin, float(aim_length))
            self.position = self.origin + aim_length * _unit(light.direction)
        elif light.type == "directional":
            if sphere is not None:
                self.mode = "direction"
                self.sphere = (np.asarray(sphere[0], float), float(sphere[1]))
                self.position = directional_spot(*self.sphere, light.direction)
        else:
            self.mode = "position"
            self.position = np.asarray(light.position, float)
        for a in self.actors:
            a.SetVisibility(self.position is not None)
        self._follow_camera()

    def _follow_camera(self, *_a) -> None:
        """Draw the disk where its point projects now (every frame: the camera moves).

        Only the disk's place changes here: whether it is shown is :meth:`place`'s, so a
        measure that hid it for a frame (``lit_surface_only``) finds it hidden.
        """
        if self.position is None:
            return
        ren = self._renderer()
        if ren.GetSize()[0] < 2:
            return
        x, y, self.on_edge = handle_spot(ren, self.position, self.radius + 2.0)
        self.spot = (x, y)
        for a in self.actors:
            a.SetPosition(x, y)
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
        begin = getattr(self.viewport, "begin_drag", None)
        if begin is not None:  # a big scene draws its preview while the light moves
            begin("light")
        self._press, self._moved = (x, y), False
        # grabbed off centre: keep that offset (none on the edge: the light jumps in view)
        self._grab = (0.0, 0.0) if self.on_edge else (x - self.spot[0], y - self.spot[1])
        self._depth = drag_depth(self._renderer(), self.position)
        if self.mode != "position":  # slide on the side of the sphere it was grabbed on
            eye = np.asarray(self._renderer().GetActiveCamera().GetPosition(), float)
            self._front = float(np.dot(self.position - self.sphere[0], eye - self.position)) >= 0
        self._abort(vtkCommand.LeftButtonPressEvent)  # no camera rotation, no probe

    def value(self) -> list[float]:
        """What the handle says now: the light's position, or its direction."""
        if not self._moved:  # not dragged (yet): the light's own value, not a round trip
            return list(self._value0)
        if self.mode == "position":
            return [float(v) for v in self.position]
        if self.mode == "direction":
            d = self.sphere[0] - self.position
        else:
            d = self.position - self.origin
        return [float(v) for v in self.length * _unit(d)]

    def _on_mouse_move(self, iren, _event) -> None:
        if not self.dragging:
            return
        xy = iren.GetEventPosition()
        if xy == self._press and not self._moved:
            return
        self._moved = True
        self._drag_to(*xy)
        self.on_move(self.value(), False)
        self._abort(vtkCommand.MouseMoveEvent)

    def _on_release(self, iren, _event) -> None:
        if not self.dragging:
            return
        xy = iren.GetEventPosition()
        if self._moved or xy != self._press:  # a click leaves the light as it was
            self._drag_to(*xy)
        self.dragging = False
        self.on_move(self.value(), True)
        end = getattr(self.viewport, "end_drag", None)
        if end is not None:  # the full meshes back in the next frame
            end("light")
        self._abort(vtkCommand.LeftButtonReleaseEvent)

    def _drag_to(self, x: float, y: float) -> None:
        """Move the disk to the cursor (parallel to the screen, or over the handle sphere)."""
        ren = self._renderer()
        x, y = x - self._grab[0], y - self._grab[1]
        if self.mode == "position":
            self.position = from_display(ren, x, y, self._depth)
        else:
            near, far = pick_ray(ren, x, y)
            self.position = ray_on_sphere(near, far, *self.sphere, self._front)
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
    """The handles, cones and arrows of every light, kept in step with the document.

    Parameters
    ----------
    viewport : QtViewport
        The view they are drawn in.
    doc : SceneDocument
        Dragging a handle edits its light's position or direction here.
    on_error : callable
        Called with a one-line message when an edit is refused.

    Attributes
    ----------
    handles : list of LightHandle
        One per light (``handles[j]`` is light ``j``'s): its position or, for a
        directional light, its direction.
    aims : list of LightHandle
        One per light, shown for spot lights: the aim of the cone's axis.
    arrows : list
        ``(light index, actor)`` of each enabled directional light's arrow.
    """

    def __init__(self, viewport, doc, on_error: Callable[[str], None]):
        self.viewport = viewport
        self.doc = doc
        self.on_error = on_error
        self.handles: list[LightHandle] = []
        self.aims: list[LightHandle] = []
        self.cones: list[tuple[vtkConeSource, vtkActor]] = []
        self.arrows: list[tuple[int, vtkActor]] = []
        self._drag_start: list[float] | None = None
        self.sphere_actor = self._make_sphere()
        self.click_select = None
        self.place(doc.scene.lights)
        self._follower = _FollowObjects(self)
        viewport.view.overlays.append(self._follower)

    def select_by_click(self, selection) -> None:
        """Let a click on an object select it (:class:`vislight_ui.view_select.ClickSelect`).

        The view's other mouse tool, kept here so that it goes with the handles: a press
        on a handle is the handle's, and :meth:`close` detaches both.
        """
        from vislight_ui.view_select import ClickSelect

        if self.click_select is None:
            self.click_select = ClickSelect(self.viewport, selection)

    def _renderer(self):
        return self.viewport.view.renderer

    def place(self, lights) -> None:
        """Show a handle per light, an aim and a cone per spot, an arrow per directional."""
        while len(self.handles) < len(lights):
            j = len(self.handles)
            self.handles.append(LightHandle(
                self.viewport, lambda v, final, j=j: self._on_move(j, self.handles[j], v, final)))
            self.aims.append(LightHandle(
                self.viewport, lambda v, final, j=j: self._on_move(j, self.aims[j], v, final),
                AIM_RADIUS_PX, aim=True))
        while len(self.handles) > len(lights):
            self.handles.pop().close()
            self.aims.pop().close()
        sphere = handle_sphere(self.viewport.view)
        cam = self.doc.scene.camera
        lengths = [float(np.clip(np.linalg.norm(
            np.asarray(li.position, float) - np.asarray(cam.focal_point, float)), 0.3, 3.0))
            for li in lights]
        for handle, aim, li, length in zip(self.handles, self.aims, lights, lengths):
            handle.place(li, sphere)
            aim.place(li, aim_length=length)
        spots = [(li, length) for li, length in zip(lights, lengths) if li.enabled
                 and li.type == "spot" and li.spot_cutoff != 180.0]
        while len(self.cones) < len(spots):
            self.cones.append(self._make_cone())
        while len(self.cones) > len(spots):
            self._renderer().RemoveActor(self.cones.pop()[1])
        for (src, _actor), (li, length) in zip(self.cones, spots):
            centre, direction, height, radius = cone_geometry(li, length)
            src.SetCenter(*centre)
            src.SetDirection(*direction)
            src.SetHeight(height)
            src.SetRadius(radius)
            src.Update()
        self._place_arrows(lights, sphere)
        self._place_sphere(sphere)

    def _place_arrows(self, lights, sphere) -> None:
        """An arrow per enabled directional light: from its handle into the scene."""
        directional = [j for j, li in enumerate(lights) if li.enabled and li.type == "directional"]
        while len(self.arrows) < len(directional):
            self.arrows.append((0, self._make_arrow()))
        while len(self.arrows) > len(directional):
            self._renderer().RemoveActor(self.arrows.pop()[1])
        centre, radius = sphere
        length = ARROW_SHARE * radius
        for k, j in enumerate(directional):
            actor = self.arrows[k][1]
            self.arrows[k] = (j, actor)
            d = _unit(lights[j].direction)
            start = directional_spot(centre, radius, d)
            # the arrow source points along +x from 0 to 1: x -> d, scaled to the length
            side = np.cross(d, [0.0, 0.0, 1.0] if abs(d[2]) < 0.9 else [1.0, 0.0, 0.0])
            side = _unit(side)
            up = np.cross(d, side)
            m = vtkMatrix4x4()
            for i in range(3):
                for col, axis in enumerate((d, side, up)):
                    m.SetElement(i, col, float(axis[i]) * length)
                m.SetElement(i, 3, float(start[i]))
            actor.SetUserMatrix(m)

    def _guide_actor(self, src, opacity: float = 1.0, wireframe: bool = False) -> vtkActor:
        """An unlit, unpickable actor in the handles' colour drawing ``src``, added to the view."""
        mapper = vtkPolyDataMapper()
        mapper.SetInputConnection(src.GetOutputPort())
        actor = vtkActor()
        actor.SetMapper(mapper)
        actor.PickableOff()
        prop = actor.GetProperty()
        if wireframe:
            prop.SetRepresentationToWireframe()
        prop.SetColor(*HANDLE_COLOR)
        prop.LightingOff()
        if opacity < 1.0:
            prop.SetOpacity(opacity)
        self._renderer().AddActor(actor)
        return actor

    def _make_cone(self) -> tuple[vtkConeSource, vtkActor]:
        src = vtkConeSource()
        src.SetResolution(16)
        src.CappingOff()
        return src, self._guide_actor(src, opacity=0.4, wireframe=True)

    def _make_arrow(self) -> vtkActor:
        src = vtkArrowSource()
        src.SetTipResolution(16)
        src.SetShaftResolution(12)
        src.SetTipLength(0.35)
        src.SetTipRadius(0.12)
        src.SetShaftRadius(0.04)
        return self._guide_actor(src)

    def _make_sphere(self) -> vtkActor:
        """The handle sphere as a faint wireframe, shown while a directional light is dragged."""
        src = vtkSphereSource()
        src.SetThetaResolution(24)
        src.SetPhiResolution(12)
        src.SetRadius(1.0)
        actor = self._guide_actor(src, opacity=0.12, wireframe=True)
        actor.VisibilityOff()
        return actor

    def _place_sphere(self, sphere) -> None:
        centre, radius = sphere
        self.sphere_actor.SetPosition(*[float(c) for c in centre])
        self.sphere_actor.SetScale(float(radius))

    def _on_move(self, j: int, handle: LightHandle, value: list[float], final: bool) -> None:
        key = f"lights.{j}.{handle.field}"
        if self._drag_start is None:
            self._drag_start = list(getattr(self.doc.scene.lights[j], handle.field))
        self.sphere_actor.SetVisibility(handle.mode == "direction" and not final)
        try:
            if final:
                start, self._drag_start = self._drag_start, None
                self.doc.set(key, start, record=False)
                self.doc.set(key, value)
            else:
                self.doc.set(key, value, record=False)
        except VislightError as exc:
            self._drag_start = None if final else self._drag_start
            self.on_error(exc.one_line())
        if final:
            self.viewport.request_render()

    def close(self) -> None:
        """Detach the handles (and the click selection); remove the cones, arrows and sphere."""
        if self.click_select is not None:
            self.click_select.close()
            self.click_select = None
        for h in self.handles + self.aims:
            h.close()
        self.handles = []
        self.aims = []
        ren = self._renderer()
        for _src, actor in self.cones:
            ren.RemoveActor(actor)
        self.cones = []
        for _j, actor in self.arrows:
            ren.RemoveActor(actor)
        self.arrows = []
        ren.RemoveActor(self.sphere_actor)
        self._follower.detach()


class _FollowObjects:
    """A view overlay that places the handles again when the objects change.

    A directional light's handle sphere is round the objects: an object added, moved or
    reshaped moves it. As an overlay it runs after the view drew the change (its objects'
    bounds are the new ones).
    """

    def __init__(self, handles: LightHandles):
        self.handles = handles
        self.view = handles.viewport.view

    def apply(self, _view, change="") -> None:
        if Change(change).kind in (Kind.OBJECTS, Kind.GEOMETRY, Kind.TRANSFORM):
            self.handles.place(self.handles.doc.scene.lights)

    def detach(self) -> None:
        if self in self.view.overlays:
            self.view.overlays.remove(self)

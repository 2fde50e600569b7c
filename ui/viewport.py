"""One 3D view in the window: a pyvistaqt ``QtInteractor`` drawn by a :class:`SceneView`.

The viewport follows the document: on ``doc.changed(key)`` it hands the new scene to the
view (which does the least work the key needs) and *requests* a render. Requests are
coalesced by a single-shot timer, so a slider drag that emits many edits per frame renders
once per event-loop turn, never a queue of stale frames.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable

import numpy as np
from PySide6 import QtCore, QtWidgets
from pyvistaqt import QtInteractor
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkRenderingCore import vtkTextActor

from vislight.core.errors import VislightError
from vislight.lab.autores import auto_resolutions
from vislight.lab.lod import TRIANGLE_BUDGET, FrameTimes, PreviewLOD
from vislight.rendering.scene_view import SceneView, read_pixels
from vislight.scene.changes import Change

#: how long after the last edit "auto" resolutions are re-chosen (ms)
AUTO_PAUSE_MS = 500
#: how long after the last wheel notch the full meshes come back (ms: notches come in
#: bursts); a button or slider release brings them back in the frame drawn at the release
PREVIEW_RELEASE_MS = 100
#: how long the view is left alone (no edit, no drag) before the programs written for the
#: scene's models and lights are built (ms): an edit draws at once with a program for any
#: lights, and the compile (about 0.1 s each) waits for a pause
PLAN_PAUSE_MS = 400


class QtViewport(QtWidgets.QWidget):
    """A QtInteractor with a SceneView on it.

    Parameters
    ----------
    scene : Scene
        The scene to draw first.
    base_dir : Path, optional
        Where relative mesh paths are resolved.
    variant : callable, optional
        ``scene -> scene`` applied before drawing (the split view's per-pane method).
    title : str
        A caption drawn in the corner of the view (split views).

    Signals
    -------
    rendered(float)
        After each frame, with its time in milliseconds.
    error(str)
        A change the view could not draw (the last good picture stays).
    auto_changed(list)
        After a pause in editing, the objects whose ``"auto"`` resolution was re-chosen.
    preview_changed(bool)
        The coarser level of detail went on (a drag on a scene above
        :data:`vislight.lab.lod.TRIANGLE_BUDGET` triangles whose full frame is slower than
        :data:`vislight.lab.lod.FRAME_TARGET_S`) or off (after the drag).
    camera_moved()
        A camera interaction ended (a drag, a wheel notch): the owner stores
        :meth:`camera_value` in the document, the camera's one owner. VTK's camera runs
        ahead of the document only during the interaction; the view never writes it
        elsewhere (a resize only widens the drawn angle, see :meth:`fit_camera`).
    """

    rendered = QtCore.Signal(float)
    error = QtCore.Signal(str)
    auto_changed = QtCore.Signal(list)
    preview_changed = QtCore.Signal(bool)
    camera_moved = QtCore.Signal()
    #: scenes with more triangles than this get the preview while dragging
    preview_budget = TRIANGLE_BUDGET

    def __init__(self, scene, base_dir=None, variant: Callable | None = None, title: str = "",
                 parent=None):
        super().__init__(parent)
        lay = QtWidgets.QVBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        self.interactor = QtInteractor(self, auto_update=False, multi_samples=0,
                                        off_screen=False)  # also under pyvista.OFF_SCREEN
        lay.addWidget(self.interactor)
        self.variant = variant or (lambda s: s)
        self._scene = scene  # the last scene shown, before the variant
        shown = self.variant(scene)
        self.view = SceneView(shown, plotter=self.interactor, base_dir=base_dir,
                              resolutions=auto_resolutions(shown), interactive=True)
        self.interactor.enable_trackball_style()
        # the window's menus own the keyboard: no pyvista keys ("q" closes the plotter) and
        # no VTK style keys ("w" wireframe, "e"/"q" exit, "r" fit bounds)
        self.interactor.iren.clear_key_event_callbacks()
        self.interactor.iren.interactor.RemoveObservers("CharEvent")
        if title:
            caption = vtkTextActor()
            caption.SetInput(title)
            caption.GetTextProperty().SetFontSize(15)
            caption.GetTextProperty().SetColor(1.0, 1.0, 1.0)
            caption.GetPositionCoordinate().SetCoordinateSystemToNormalizedViewport()
            caption.GetPositionCoordinate().SetValue(0.02, 0.95)
            self.view.renderer.AddViewProp(caption)
        self._timer = QtCore.QTimer(self, singleShot=True, interval=0)
        self._timer.timeout.connect(self.render_now)
        # "auto" resolutions are re-chosen when the user pauses (choosing takes a few
        # tenths of a second: not on every slider event)
        self._auto_timer = QtCore.QTimer(self, singleShot=True, interval=AUTO_PAUSE_MS)
        self._auto_timer.timeout.connect(self._on_auto_pause)
        self._plan_timer = QtCore.QTimer(self, singleShot=True, interval=PLAN_PAUSE_MS)
        self._plan_timer.timeout.connect(self._on_plan_pause)
        self._building_plans = False  # the frame under way compiles: not a frame to size by
        self.last_ms = 0.0
        self._render_count = 0
        # time every frame, also those VTK's interactor renders for a camera drag: the
        # window's Start/End bracket the whole frame (llvmpipe rasterises at the swap,
        # after the renderer's own EndEvent)
        rw = self.interactor.ren_win
        self._t_start = 0.0
        self.fit_camera()
        rw.AddObserver(vtkCommand.StartEvent, self._on_render_begin)
        rw.AddObserver(vtkCommand.EndEvent, self._on_render_end)
        self._init_preview()

    # -- following the document ---------------------------------------------------------
    def set_scene(self, scene, key: str = "", base_dir=None) -> bool:
        """Show a new version of the scene; ``False`` (and ``error``) if it cannot be drawn.

        The document checked the scene before it committed it
        (:func:`vislight.rendering.preflight.check_scene`), so this fails only where the world
        changed since (a mesh file deleted); the view then keeps what it showed.
        """
        old_dir, old_res = self.view.base_dir, dict(self.view.resolutions)
        try:
            self._show(scene, key, base_dir)
        except VislightError as exc:
            self.view.base_dir = old_dir
            if self._scene is not None and self._scene is not scene:
                try:
                    self._show(self._scene, key, old_dir)
                except VislightError:
                    pass
            self.view.resolutions.clear()
            self.view.resolutions.update(old_res)
            self.error.emit(exc.one_line())
            self.request_render()
            return False
        return True

    def _show(self, scene, key: str, base_dir) -> None:
        if base_dir is not None:
            self.view.base_dir = base_dir
        change = Change(key)
        cam = self.view.renderer.GetActiveCamera()
        keep = not change.whole_scene and not change.camera  # an edit, not a new scene
        pose = (cam.GetPosition(), cam.GetFocalPoint(), cam.GetViewUp())
        shown = self.variant(scene)
        if change.whole_scene:  # a new scene: the old choices are not its choices
            self.view.resolutions.clear()
        # objects drawn for the first time need their "auto" chosen now (the others
        # keep the resolution drawn until the edits pause: see _on_auto_pause)
        drawn = set() if change.whole_scene else {oa.index for oa in self.view.objects}
        new = [i for i in range(len(shown.objects))
               if i not in drawn and i not in self.view.resolutions]
        self.view.resolutions.update(auto_resolutions(shown, new))
        self.view.set_scene(shown, key)
        self._sync_preview()
        if keep:  # a rebuild (another object, a new shape) leaves the user's camera
            cam.SetPosition(*pose[0])
            cam.SetFocalPoint(*pose[1])
            cam.SetViewUp(*pose[2])
        self._scene = scene
        self.fit_camera()  # a rebuild (and a camera edit) puts the scene's angle back
        self.request_render()
        if self.view.auto_stale:
            self._auto_timer.start()  # restarted by every edit: runs once the edits stop

    def _on_auto_pause(self) -> None:
        try:
            stale = sorted(self.view.auto_stale)
            chosen = auto_resolutions(self.view.scene, stale)
            changed = [i for i, res in chosen.items() if self.view.set_resolution(i, res)]
        except VislightError as exc:
            self.error.emit(exc.one_line())
            return
        if changed:
            self._sync_preview()
            self.request_render()
            self.auto_changed.emit(changed)

    def _on_plan_pause(self) -> None:
        """The view was left alone: build the programs written for its models and lights."""
        if self._drags or QtWidgets.QApplication.mouseButtons() != QtCore.Qt.MouseButton.NoButton:
            self._plan_timer.start()  # not while the user holds something
            return
        if self.view.build_plans():
            self._building_plans = True
            self.render_now()

    # -- level of detail while dragging ---------------------------------------------------
    def _init_preview(self) -> None:
        self.frame_times = FrameTimes()  # this view's frames, kept across scenes
        self.lod = PreviewLOD(self.view, self.preview_budget, self.frame_times)
        self._wheel = False  # the camera interaction under way is a wheel notch
        self._drag_frame_end = 0.0  # perf_counter() at the end of the drag's last frame
        self._lod_sig: tuple = ()
        self._lod_ready = False
        self._drags: set[str] = set()  # what is being dragged: "camera", "slider"
        self.preview_stopped_at = 0.0  # perf_counter() when the full meshes came back
        self._lod_timer = QtCore.QTimer(self, singleShot=True, interval=PREVIEW_RELEASE_MS)
        self._lod_timer.timeout.connect(self._end_preview)
        # the interactor style fires Start/EndInteraction around a camera drag
        style = self.interactor.iren.interactor.GetInteractorStyle()
        if style is not None:
            style.AddObserver(vtkCommand.StartInteractionEvent,
                              lambda *_a: self.begin_drag("camera"))
            style.AddObserver(vtkCommand.EndInteractionEvent, self._on_camera_interaction_end)
        iren = self.interactor.iren.interactor
        for event in (vtkCommand.MouseWheelForwardEvent, vtkCommand.MouseWheelBackwardEvent):
            iren.AddObserver(event, self._on_wheel, 1.0)  # before the style's own observer
        self._sync_preview()

    def _on_wheel(self, *_a) -> None:
        self._wheel = True

    def _on_camera_interaction_end(self, *_a) -> None:
        # the interactor style ends every drag and every wheel notch with this event; a
        # drag's release then renders a still frame (StopState), which has the full meshes
        wheel, self._wheel = self._wheel, False
        self.end_drag("camera", wait=wheel)
        self.camera_moved.emit()

    def camera_value(self) -> dict:
        """The camera VTK shows now, as the scene's ``[camera]`` table (plain data).

        The view angle is the scene's: the view only widens it to fit its own shape.
        """
        cam = self.view.renderer.GetActiveCamera()
        return {"position": list(cam.GetPosition()), "focal_point": list(cam.GetFocalPoint()),
                "view_up": list(cam.GetViewUp()),
                "view_angle": float(self._scene.camera.view_angle)}

    def show_camera(self) -> None:
        """Draw the scene's own camera again (what the document holds)."""
        self.view.apply_camera()
        self.fit_camera()
        self.request_render()

    def _sync_preview(self) -> None:
        """New previews when the drawn geometry changed (the old ones show a stale shape)."""
        sig = tuple((id(oa), id(oa.mesh), oa.mesh.n_faces) for oa in self.view.objects)
        if sig == self._lod_sig:
            return
        old, was_active = self.lod, self.lod.active
        old.cancel()
        old.stop()  # an unchanged object still drawn coarse: full again
        self.lod = PreviewLOD(self.view, self.preview_budget, self.frame_times)
        self._lod_sig = sig
        self._lod_ready = False
        if self.lod.needed:  # build the previews before the first drag (meshes: a thread)
            QtCore.QTimer.singleShot(0, self._prepare_preview)
            if self._drags:
                self._prepare_preview()
                if self.lod.start():
                    self.preview_changed.emit(True)
        elif was_active:
            self.preview_changed.emit(False)

    def _prepare_preview(self) -> None:
        if not self._lod_ready and self.lod.needed:
            self._lod_ready = True
            try:
                self.lod.prepare()
            except VislightError as exc:
                self.error.emit(exc.one_line())

    def begin_drag(self, what: str = "slider") -> None:
        """A drag began (camera or slider): draw a preview if the full frame is too slow.

        The level is the one :meth:`PreviewLOD.choose` sizes from the measured frame
        times; after each frame of the drag it adapts (:meth:`PreviewLOD.adapt`).
        """
        if not self._drags:
            self._drag_frame_end = 0.0  # a new drag: no frame of it yet
        self._drags.add(what)
        self._lod_timer.stop()
        if not self.lod.needed:
            return
        self._prepare_preview()
        if self.lod.start():
            self.preview_changed.emit(True)

    def end_drag(self, what: str = "slider", wait: bool = False) -> None:
        """A drag ended: the full meshes are back in the next frame.

        ``wait``: a wheel notch; the full meshes come back :data:`PREVIEW_RELEASE_MS`
        after the last one. A camera drag's release is drawn by the interactor style
        (its still frame); a slider's here.
        """
        self._drags.discard(what)
        if self._drags or not self.lod.active:
            return
        if wait:
            self._lod_timer.start()
        else:
            self._end_preview(render=what != "camera")

    def _end_preview(self, render: bool = True) -> None:
        if self._drags or not self.lod.active:
            return
        self.lod.stop()
        self.preview_stopped_at = time.perf_counter()
        self.preview_changed.emit(False)
        if render:
            self.render_now()

    @property
    def previewing(self) -> bool:
        """Whether the coarser level of detail is drawn now."""
        return self.lod.active

    @property
    def drawn_triangles(self) -> int:
        """Triangles the view's actors draw now (fewer than the scene's while previewing)."""
        return sum(oa.actor.GetMapper().GetInput().GetNumberOfCells()
                   for oa, o in zip(self.view.objects, self.view.scene.objects) if o.visible)

    def fit_camera(self) -> None:
        """Keep the scene window's horizontal field of view in a narrower view.

        VTK's view angle is vertical: a view narrower than the scene's ``[window]`` would
        crop the sides of what the scene frames, so the angle is widened to match (a wider
        view keeps the scene's vertical angle, as the headless render does).
        """
        sw, sh = self.view.scene.window.size
        w, h = self.width(), self.height()
        if w < 2 or h < 2:
            return
        va = float(self.view.scene.camera.view_angle)
        aspect, want = w / h, sw / sh
        if aspect < want:
            va = math.degrees(2.0 * math.atan(math.tan(math.radians(va) / 2.0) * want / aspect))
        self.view.renderer.GetActiveCamera().SetViewAngle(min(va, 170.0))

    def resizeEvent(self, event) -> None:  # noqa: N802 - Qt's name
        """Refit the view angle to the new shape."""
        super().resizeEvent(event)
        self.fit_camera()

    def request_render(self) -> None:
        """Render at the next event-loop turn (many requests, one frame)."""
        if not self._timer.isActive():
            self._timer.start()

    def render_now(self) -> float:
        """Render one frame now; return its time in milliseconds."""
        self._timer.stop()
        if getattr(self.interactor, "_closed", False):
            return 0.0
        # the render's WindowFrameEvent schedules the widget's repaint (a blit, no re-render)
        ms = self.view.render()
        if len(self.view.frame_ms) > 2000:  # a long session: keep the recent frames only
            del self.view.frame_ms[:-200]
        return ms

    def _on_render_begin(self, *_a) -> None:
        self._t_start = time.perf_counter()

    def _on_render_end(self, *_a) -> None:
        now = time.perf_counter()
        self.last_ms = (now - self._t_start) * 1e3
        self._render_count += 1
        # what the previews are sized by: each frame's render, and during a drag the time
        # since the drag's previous frame ended (the rest of it is the event loop's)
        interval = (now - self._drag_frame_end) * 1e3 if self._drag_frame_end else None
        self._drag_frame_end = now if self._drags else 0.0
        if self._building_plans:  # a frame that compiled says nothing about frame times
            self._building_plans = False
        else:
            self.lod.record(self.drawn_triangles, self.last_ms, interval)
        if self.view.plans_pending:  # restarted by every frame: runs once they stop
            self._plan_timer.start()
        self.rendered.emit(self.last_ms)
        if self._drags and self.lod.adapt():  # too slow (or room for more): the next frame
            self.preview_changed.emit(True)

    @property
    def render_count(self) -> int:
        """Frames rendered so far."""
        return self._render_count

    def image(self) -> np.ndarray:
        """Render and return the view as ``(H, W, 3)`` uint8, row 0 at the top."""
        self.render_now()
        return read_pixels(self.interactor.ren_win)

    def close_view(self) -> None:
        """Release the plotter and its GL resources (call before the widget goes)."""
        self._timer.stop()
        self._auto_timer.stop()
        self._lod_timer.stop()
        self._plan_timer.stop()
        for ov in list(self.view.overlays):
            close = getattr(ov, "detach", None) or getattr(ov, "close", None)
            if close:
                close()
        self.interactor.close()


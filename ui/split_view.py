"""Two or three viewports side by side, one scene drawn with different methods.

All panes share one ``vtkCamera``, so rotating or zooming any of them moves them all; a
camera change in one requests a (coalesced) render of the others. The camera starts as the
scene's (the document's), and each pane's ``camera_moved`` tells the window to store it back
there at the end of an interaction.
"""

from __future__ import annotations

import numpy as np
from PySide6 import QtCore, QtWidgets
from PySide6.QtCore import QT_TR_NOOP
from vislight_ui.translation import tr
from vislight_ui.viewport import QtViewport
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkRenderingCore import vtkCamera

#: mode -> [(pane title, shading fields forced on every object)]; names shown through tr()
SPLIT_MODES: dict[str, list[tuple[str, dict]]] = {
    QT_TR_NOOP("flat | Gouraud | Phong"): [
        (QT_TR_NOOP("flat"), {"interpolation": "flat"}),
        (QT_TR_NOOP("Gouraud (vertex)"), {"interpolation": "vertex"}),
        (QT_TR_NOOP("Phong (fragment)"), {"interpolation": "fragment"}),
    ],
    QT_TR_NOOP("lecture | corrected"): [
        (QT_TR_NOOP("lecture's shaders"), {"model": "lecture", "interpolation": "vertex",
                               "normal_matrix": "model"}),
        (QT_TR_NOOP("corrected Phong"), {"model": "phong", "interpolation": "fragment",
                             "normal_matrix": "inverse-transpose"}),
    ],
    QT_TR_NOOP("model | inverse-transpose"): [
        (QT_TR_NOOP("normals by M"), {"normal_matrix": "model"}),
        (QT_TR_NOOP("normals by inverse transpose"), {"normal_matrix": "inverse-transpose"}),
    ],
}


def shading_variant(fields: dict):
    """A function ``scene -> scene`` forcing ``fields`` of the shading on every object."""

    def variant(scene):
        objects = [obj.model_copy(update={"shading": obj.shading.model_copy(update=fields)})
                   for obj in scene.objects]
        update: dict = {"objects": objects}
        # each pane's normals arrows show its own normal matrix (one matrix asked for: the
        # pane's; "both" stays both)
        if "normal_matrix" in fields and scene.arrows.which != "both":
            update["arrows"] = scene.arrows.model_copy(
                update={"which": fields["normal_matrix"]})
        return scene.model_copy(update=update)

    return variant


class QtSplitView(QtWidgets.QWidget):
    """The panes of one split mode, with linked cameras.

    Signals
    -------
    error(str)
        From any pane.
    """

    error = QtCore.Signal(str)

    def __init__(self, scene, mode: str, base_dir=None, parent=None):
        super().__init__(parent)
        self.mode = mode
        lay = QtWidgets.QHBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        self.splitter = QtWidgets.QSplitter(QtCore.Qt.Orientation.Horizontal)
        lay.addWidget(self.splitter)
        self.panes: list[QtViewport] = []
        for title, fields in SPLIT_MODES[mode]:
            pane = QtViewport(scene, base_dir, variant=shading_variant(fields), title=tr(title))
            pane.pane_title = tr(title)  # the probe names the pane it probed
            pane.error.connect(self.error.emit)
            self.splitter.addWidget(pane)
            self.panes.append(pane)
        self.camera: vtkCamera = self.panes[0].view.renderer.GetActiveCamera()
        for pane in self.panes[1:]:
            pane.view.renderer.SetActiveCamera(self.camera)
        self._cam_observer = self.camera.AddObserver(vtkCommand.ModifiedEvent,
                                                     self._on_camera_change)
        self._pose = self._camera_pose()

    def _camera_pose(self) -> tuple:
        c = self.camera
        return (*c.GetPosition(), *c.GetFocalPoint(), *c.GetViewUp(), c.GetViewAngle())

    def _on_camera_change(self, *_a) -> None:
        # a render changes the clipping range (a Modified too): react to real moves only
        pose = self._camera_pose()
        if pose != self._pose:
            self._pose = pose
            for pane in self.panes:
                pane.request_render()

    def set_scene(self, scene, key: str = "", base_dir=None) -> None:
        """Follow a change of the document in every pane."""
        for pane in self.panes:
            pane.set_scene(scene, key, base_dir)

    def request_render(self) -> None:
        """Render every pane at the next event-loop turn."""
        for pane in self.panes:
            pane.request_render()

    def render_now(self) -> None:
        """Render every pane now."""
        for pane in self.panes:
            pane.render_now()

    def image(self) -> np.ndarray:
        """The panes' pictures side by side (cropped to the lowest), ``(H, W, 3)`` uint8."""
        imgs = [pane.image() for pane in self.panes]
        h = min(i.shape[0] for i in imgs)
        return np.concatenate([i[:h] for i in imgs], axis=1)

    def close_views(self) -> None:
        """Release the panes' plotters."""
        if self._cam_observer is not None:
            self.camera.RemoveObserver(self._cam_observer)
            self._cam_observer = None
        for pane in self.panes:
            pane.close_view()

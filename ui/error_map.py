"""The error against the exact reference, as a heatmap with a colour bar.

The reference (:mod:`vislight.reference`) is ray-cast at the view's size with the view's
current camera; :mod:`vislight.metrics` gives the per-pixel error (in 1/255) and the
statistics on the pixels both cover, minus a silhouette band.
"""

from __future__ import annotations

import numpy as np
from matplotlib.backends.backend_qtagg import FigureCanvasQTAgg
from matplotlib.figure import Figure
from PySide6 import QtWidgets

from vislight.errors import VislightError


def view_camera_scene(view):
    """The view's scene with the camera VTK is using now and the render window's size."""
    cam = view.renderer.GetActiveCamera()
    w, h = view.plotter.ren_win.GetSize()
    data = {"position": list(cam.GetPosition()), "focal_point": list(cam.GetFocalPoint()),
            "view_up": list(cam.GetViewUp()), "view_angle": cam.GetViewAngle()}
    scene = view.scene.model_copy(deep=True)
    scene.camera = type(scene.camera)(**data)
    return scene, (int(w), int(h))


def measure_view(view, band: int = 2):
    """Compare the view's current frame with the reference.

    Returns
    -------
    (error_map (H, W) float in 1/255 with NaN outside the compared pixels, Comparison)

    Raises
    ------
    VislightError
        When the scene has no exact reference (a triangle mesh, a flattened matrix).
    """
    from vislight.metrics import compare, compared_pixels, error_map
    from vislight.reference import render_reference
    from vislight.render.measure import read_coverage
    from vislight.render.scene_view import read_pixels

    scene, size = view_camera_scene(view)
    reference = render_reference(scene, size=size)
    view.render()
    img = read_pixels(view.plotter.ren_win)
    mask = read_coverage(view.plotter.ren_win)
    comp = compare(img, mask, reference, band)
    err = np.asarray(error_map(img, reference.image), float)
    if err.ndim == 3:
        err = err.max(axis=2)
    where = compared_pixels(mask, reference.mask, band)
    return np.where(where, err, np.nan), comp


class QtErrorMap(QtWidgets.QWidget):
    """A heatmap of |render - reference| (max over channels) with a colour bar."""

    def __init__(self, parent=None):
        super().__init__(parent)
        lay = QtWidgets.QVBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        self.figure = Figure(figsize=(3.2, 2.4), dpi=90, layout="constrained")
        self.canvas = FigureCanvasQTAgg(self.figure)
        self.canvas.setMinimumHeight(160)
        lay.addWidget(self.canvas)
        self.ax = self.figure.add_subplot(111)
        self.ax.set_axis_off()
        self._image = None
        self._bar = None
        self.last = None

    def show_map(self, err: np.ndarray, title: str = "") -> None:
        """Draw an error map (1/255 units; NaN = not compared)."""
        self.last = err
        vmax = max(1.0, float(np.nanpercentile(err, 99.5)) if np.isfinite(err).any() else 1.0)
        if self._image is None:
            self._image = self.ax.imshow(err, cmap="inferno", vmin=0, vmax=vmax,
                                         interpolation="nearest")
            self._bar = self.figure.colorbar(self._image, ax=self.ax, shrink=0.9)
            self._bar.set_label("|render - reference| (1/255)")
        else:
            self._image.set_data(err)
            self._image.set_clim(0, vmax)
        self.ax.set_title(title, fontsize=8)
        self.canvas.draw_idle()


__all__ = ["QtErrorMap", "VislightError", "measure_view", "view_camera_scene"]

"""The error against the exact reference, as a heatmap with a colour bar.

The reference (:mod:`vislight.core.reference`) is ray-cast at the view's size with the view's
current camera; :mod:`vislight.core.metrics` gives the per-pixel error (in 1/255) and the
statistics on the pixels both cover, minus a silhouette band.
"""

from __future__ import annotations

import contextlib

import numpy as np
from matplotlib.backends.backend_qtagg import FigureCanvasQTAgg
from matplotlib.figure import Figure
from PySide6 import QtCore, QtWidgets
from vislight_ui.translation import tr

from vislight.core.errors import VislightError


def view_camera_scene(view):
    """The view's scene with the camera VTK is using now and the render window's size."""
    cam = view.renderer.GetActiveCamera()
    w, h = view.plotter.ren_win.GetSize()
    data = {"position": list(cam.GetPosition()), "focal_point": list(cam.GetFocalPoint()),
            "view_up": list(cam.GetViewUp()), "view_angle": cam.GetViewAngle()}
    scene = view.scene.model_copy(update={"camera": type(view.scene.camera)(**data)})
    return scene, (int(w), int(h))


@contextlib.contextmanager
def lit_surface_only(view):
    """Hide everything drawn that is not a lit object while the view is measured.

    The normals' arrows and their colour bar, the light handles, the probe's arrows, the
    heatmap and any other overlay are no surface of the scene: drawn, they would count
    as rendering error (and as coverage). Each comes back as it was.
    """
    lit = [oa.actor for oa in view.objects]
    hidden = []
    renderers = view.plotter.ren_win.GetRenderers()
    renderers.InitTraversal()
    for _ in range(renderers.GetNumberOfItems()):
        ren = renderers.GetNextItem()
        props = ren.GetViewProps()
        props.InitTraversal()
        for _ in range(props.GetNumberOfItems()):
            prop = props.GetNextProp()
            if prop.GetVisibility() and not any(prop is a for a in lit):
                prop.SetVisibility(False)
                hidden.append(prop)
    try:
        yield
    finally:
        for prop in hidden:
            prop.SetVisibility(True)


def correct_lighting(scene):
    """The scene lit the correct way: every object's normals by the inverse transpose."""
    data = scene.model_dump()
    data["shading"]["normal_matrix"] = "inverse-transpose"
    for obj in data["objects"]:
        obj["shading"]["normal_matrix"] = None
    return type(scene).model_validate(data)


def uses_model_matrix(scene) -> bool:
    """Whether any object's normals go through the naive model matrix."""
    return any(scene.shading_for(i).normal_matrix == "model" for i in range(len(scene.objects)))


def _shrink(img: np.ndarray, mask: np.ndarray, k: int):
    """Average ``k`` x ``k`` blocks (a pixel covered only where its whole block is)."""
    h, w = (img.shape[0] // k) * k, (img.shape[1] // k) * k
    small = img[:h, :w].reshape(h // k, k, w // k, k, 3).astype(float).mean(axis=(1, 3))
    cover = mask[:h, :w].reshape(h // k, k, w // k, k).all(axis=(1, 3))
    return np.round(small).astype(np.uint8), cover


def shrink_factor(size: tuple[int, int], max_pixels: int | None) -> int:
    """The whole-number factor that brings ``size`` under ``max_pixels`` (1: none needed)."""
    if not max_pixels:
        return 1
    w, h = size
    return max(1, int(np.ceil(np.sqrt(w * h / max_pixels))))


def measure_view(view, band: int = 2, max_pixels: int | None = None, correct: bool = False):
    """Compare the view's current frame with the reference.

    Parameters
    ----------
    view : SceneView
        The view (its current camera and size).
    band : int
        Silhouette pixels left out of the statistics.
    max_pixels : int, optional
        Measure at a reduced size (the frame averaged in k x k blocks, the reference ray-cast
        at the reduced size) when the view has more pixels than this.
    correct : bool
        Compare with the correct lighting (every object's normals by the inverse transpose)
        instead of the exact surface lit the scene's way.

    Returns
    -------
    (ndarray, Comparison)
        The per-pixel error map (NaN where not compared) and the statistics.

    Raises
    ------
    VislightError
        When the scene has no exact reference (a triangle mesh, a flattened matrix).
    """
    import contextlib

    from vislight.core.metrics import compare, error_map, pixels_for
    from vislight.core.reference import render_reference
    from vislight.rendering.measure import read_coverage
    from vislight.rendering.scene_view import read_pixels

    scene, size = view_camera_scene(view)
    if correct:
        scene = correct_lighting(scene)
    k = shrink_factor(size, max_pixels)
    with contextlib.ExitStack() as marks:  # the selection outline and labels are not lit
        for ov in view.overlays:
            if hasattr(ov, "measuring"):
                marks.enter_context(ov.measuring())
        marks.enter_context(lit_surface_only(view))  # the arrows, legends, handles too
        view.render()
        img = read_pixels(view.plotter.ren_win)
        mask = read_coverage(view.plotter.ren_win)
    if k > 1:
        img, mask = _shrink(img, mask, k)
        size = (img.shape[1], img.shape[0])
    reference = render_reference(scene, size=size)
    comp = compare(img, mask, reference, band)
    err = np.asarray(error_map(img, reference.image), float)
    if err.ndim == 3:
        err = err.max(axis=2)
    # the pixels the figures count (the outline too, by default): the picture says the same
    where = pixels_for(mask, reference.mask, band, comp.silhouettes)
    return np.where(where, err, np.nan), comp


class QtErrorMap(QtWidgets.QWidget):
    """A heatmap of |render - reference| (max over channels) with a colour bar.

    Signals
    -------
    hovered(int, int)
        The mouse is over the map's pixel (row, column); (-1, -1) when it left the map.
    """

    hovered = QtCore.Signal(int, int)

    def __init__(self, parent=None):
        super().__init__(parent)
        lay = QtWidgets.QVBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        # 288 x 135 px asked for (its size hint): the Metrics panel lays it out at that
        # height, so the panel fits the right column at 1400x900 and 1024x700
        self.figure = Figure(figsize=(3.2, 1.5), dpi=90, layout="constrained")
        self.canvas = FigureCanvasQTAgg(self.figure)
        self.canvas.setMinimumHeight(130)
        lay.addWidget(self.canvas)
        self.ax = self.figure.add_subplot(111)
        self.ax.set_axis_off()
        self._image = None
        self._bar = None
        self.last = None
        self.canvas.mpl_connect("motion_notify_event", self._on_motion)

    def _on_motion(self, event) -> None:
        if event.inaxes is not self.ax or self.last is None or event.xdata is None:
            self.hovered.emit(-1, -1)
            return
        self.hovered.emit(int(round(event.ydata)), int(round(event.xdata)))

    def show_map(self, err: np.ndarray, title: str = "") -> None:
        """Draw an error map (1/255 units; NaN = not compared)."""
        self.last = err
        vmax = max(1.0, float(np.nanpercentile(err, 99.5)) if np.isfinite(err).any() else 1.0)
        if self._image is None:
            self._image = self.ax.imshow(err, cmap="inferno", vmin=0, vmax=vmax,
                                         interpolation="nearest")
            self._bar = self.figure.colorbar(self._image, ax=self.ax, shrink=0.9)
            self._bar.set_label(tr("error (1/255)"), fontsize=7)  # as the overlay's bar
        else:
            self._image.set_data(err)
            self._image.set_clim(0, vmax)
        self.ax.set_title(title, fontsize=8)
        self.canvas.draw_idle()


__all__ = ["QtErrorMap", "VislightError", "measure_view", "view_camera_scene"]


class ViewHeatmapOverlay:
    """The error map drawn over the 3D view itself, with a colour bar.

    It shows one measured frame: any change of the scene or the camera hides it (the Metrics
    panel measures again when live).
    """

    def __init__(self, viewport, cmap: str = "inferno"):
        from matplotlib import colormaps
        from vtkmodules.vtkCommonCore import vtkLookupTable
        from vtkmodules.vtkCommonDataModel import vtkImageData
        from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
        from vtkmodules.vtkRenderingCore import vtkActor2D, vtkImageMapper

        self.viewport = viewport
        self.cmap = colormaps[cmap]
        self.image = vtkImageData()
        mapper = vtkImageMapper()
        mapper.SetInputData(self.image)
        mapper.SetColorWindow(255.0)
        mapper.SetColorLevel(127.5)
        self.actor = vtkActor2D()
        self.actor.SetMapper(mapper)
        self.actor.VisibilityOff()
        self.lut = vtkLookupTable()
        self.lut.SetNumberOfTableValues(256)
        for i in range(256):
            self.lut.SetTableValue(i, *self.cmap(i / 255.0))
        self.lut.Build()
        self.bar = vtkScalarBarActor()
        self.bar.SetLookupTable(self.lut)
        self.bar.SetTitle(tr("error (1/255)"))
        self.bar.SetNumberOfLabels(4)
        self.bar.SetPosition(0.9, 0.1)
        self.bar.SetWidth(0.08)
        self.bar.SetHeight(0.8)
        self.bar.VisibilityOff()
        ren = viewport.view.renderer
        ren.AddViewProp(self.actor)
        ren.AddViewProp(self.bar)
        self.visible = False
        self._pose = None
        self._observer = ren.GetActiveCamera().AddObserver("ModifiedEvent", self._on_camera)
        #: ``f(x, y)`` called with the display pixel (VTK's, y up) under the mouse while shown
        self.hovered: list = []
        self._move = viewport.interactor.AddObserver("MouseMoveEvent", self._on_move, 1.0)

    def _on_move(self, obj, _event) -> None:
        if self.visible:
            x, y = obj.GetEventPosition()
            for f in self.hovered:
                f(float(x), float(y))

    def _camera_pose(self):
        c = self.viewport.view.renderer.GetActiveCamera()
        return (*c.GetPosition(), *c.GetFocalPoint(), *c.GetViewUp(), c.GetViewAngle())

    def show(self, err: np.ndarray, vmax: float) -> None:
        """Draw ``err`` ((H, W) in 1/255, NaN = not compared) over the view."""
        from vtkmodules.util.numpy_support import numpy_to_vtk

        h, w = err.shape
        rgba = (self.cmap(np.clip(np.nan_to_num(err, nan=0.0) / vmax, 0, 1)) * 255).astype(
            np.uint8)
        rgba[..., 3] = np.where(np.isfinite(err), 255, 0)
        self.image.SetDimensions(w, h, 1)
        arr = numpy_to_vtk(np.ascontiguousarray(rgba[::-1]).reshape(-1, 4), deep=True)
        self.image.GetPointData().SetScalars(arr)
        self.image.Modified()
        self.lut.SetTableRange(0.0, vmax)
        self.actor.VisibilityOn()
        self.bar.VisibilityOn()
        self.visible = True
        self._pose = self._camera_pose()
        self.viewport.request_render()

    def hide(self) -> None:
        """Back to the plain view."""
        if self.visible:
            self.actor.VisibilityOff()
            self.bar.VisibilityOff()
            self.visible = False
            self.viewport.request_render()

    def _on_camera(self, *_a) -> None:
        if self.visible and self._camera_pose() != self._pose:
            self.hide()

    def apply(self, view, key: str) -> None:
        """An overlay of the view: a scene change makes the measured map stale."""
        self.hide()

    def detach(self) -> None:
        """Remove the actors and the camera observer."""
        ren = self.viewport.view.renderer
        ren.GetActiveCamera().RemoveObserver(self._observer)
        self.viewport.interactor.RemoveObserver(self._move)
        ren.RemoveViewProp(self.actor)
        ren.RemoveViewProp(self.bar)

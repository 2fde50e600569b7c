"""Reading a rendered frame back from a VTK render window into numpy."""

from __future__ import annotations

import numpy as np

from vislight import _vtk as vtk


def _read_buffer(ren_win: vtk.vtkRenderWindow, zbuffer: bool) -> np.ndarray:
    """The back buffer's colour (or depth) as ``(H, W, C)``, row 0 at the top; no re-render."""
    w2i = vtk.vtkWindowToImageFilter()
    w2i.SetInput(ren_win)
    if zbuffer:
        w2i.SetInputBufferTypeToZBuffer()
    else:
        w2i.SetInputBufferTypeToRGB()
    w2i.ReadFrontBufferOff()
    w2i.ShouldRerenderOff()
    w2i.Update()
    img = w2i.GetOutput()
    w, h, _ = img.GetDimensions()
    arr = vtk.vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, -1)
    return arr[::-1]


def read_pixels(ren_win: vtk.vtkRenderWindow) -> np.ndarray:
    """Read the last frame as ``(height, width, 3)`` uint8 with row 0 at the top.

    Parameters
    ----------
    ren_win : vtk.vtkRenderWindow
        A window that has rendered (the frame is not re-rendered).

    Returns
    -------
    ndarray
        The RGB pixels, C-contiguous.
    """
    return np.ascontiguousarray(_read_buffer(ren_win, zbuffer=False)[:, :, :3])


def read_coverage(ren_win: vtk.vtkRenderWindow) -> np.ndarray:
    """Pixels something was drawn at (depth below the far plane), row 0 at the top.

    Parameters
    ----------
    ren_win : vtk.vtkRenderWindow
        A window that has rendered (the frame is not re-rendered).

    Returns
    -------
    ndarray
        ``(height, width)`` bool.
    """
    return read_depth(ren_win) < 1.0


def read_depth(ren_win: vtk.vtkRenderWindow) -> np.ndarray:
    """The last frame's depth buffer, row 0 at the top: 0 at the near plane, 1 at the far.

    Parameters
    ----------
    ren_win : vtk.vtkRenderWindow
        A window that has rendered (the frame is not re-rendered).

    Returns
    -------
    ndarray
        ``(height, width)`` float32; 1.0 where nothing was drawn. With
        :meth:`vtkRenderer.DisplayToWorld` at ``(column + 0.5, height - 1 - row + 0.5,
        depth)`` it gives the world point a pixel shows.
    """
    return np.ascontiguousarray(_read_buffer(ren_win, zbuffer=True)[:, :, 0])


def read_frame(ren_win: vtk.vtkRenderWindow) -> tuple[np.ndarray, np.ndarray]:
    """The last frame's pixels and coverage: ``(read_pixels(w), read_coverage(w))``.

    Parameters
    ----------
    ren_win : vtk.vtkRenderWindow
        A window that has rendered (the frame is not re-rendered).

    Returns
    -------
    image, mask : ndarray
        ``(H, W, 3)`` uint8 and ``(H, W)`` bool, row 0 at the top.
    """
    return read_pixels(ren_win), read_coverage(ren_win)

"""A click on an object in the 3D view selects it, as in ParaView and napari.

A left press and release within :data:`CLICK_SLOP_PX` pixels of each other is a click:
the object under the cursor becomes the selection the panels edit
(:class:`~vislight_ui.panels.base.QtSelection`, the same one the Scene panel's list sets);
a click on the background keeps the selection. A longer drag is the camera's, untouched:
this listens and never takes an event from the camera style. A press on a light handle is
the handle's (it takes the press first, so no click is seen).

The camera style grabs the interactor's events from a left press to its release (VTK's
``GrabFocus``): the release then reaches the style alone, which ends the interaction
(``EndInteractionEvent``, its position the release's); that is where a click is told from
a drag. When the style did not take the press (probe mode), the release itself is seen.

The object is the one whose surface the pixel shows, nearest to the eye
(:func:`vislight.rendering.pick.pick_surface`, the probe's pick: the visible objects'
triangles in float64). VTK's ``vtkCellPicker`` is not used, as for the probe (a ray
through a vertex could keep a far triangle), nor ``vtkPropPicker``, which would also
return the handles' cones and arrows, the normals' glyphs and the labels, none of them an
object.
"""

from __future__ import annotations

import math

from vtkmodules.vtkCommonCore import vtkCommand

from vislight.rendering.pick import pick_surface

#: a press and release this many pixels apart (at most) is a click, not a drag
CLICK_SLOP_PX = 4.0
#: after the light handles (20), before the probe (10): sees a press the probe takes
_PRIORITY = 15.0


class ClickSelect:
    """Selects the object clicked in ``viewport``.

    Parameters
    ----------
    viewport : QtViewport
        The view whose clicks select.
    selection : QtSelection
        The selection set (the panels follow it).
    """

    def __init__(self, viewport, selection):
        self.viewport = viewport
        self.selection = selection
        self._press: tuple[int, int] | None = None
        self.last_pick = None  # the SurfacePick of the last click (None: background)
        iren = viewport.interactor.iren.interactor
        self._iren = iren
        self._tags = [iren.AddObserver(ev, fn, _PRIORITY) for ev, fn in (
            (vtkCommand.LeftButtonPressEvent, self._on_press),
            (vtkCommand.MouseMoveEvent, self._on_move),
            (vtkCommand.LeftButtonReleaseEvent, self._on_release))]
        self._style = iren.GetInteractorStyle()
        self._style_tag = None
        if self._style is not None:
            self._style_tag = self._style.AddObserver(vtkCommand.EndInteractionEvent,
                                                      self._on_release)

    def _on_press(self, iren, _event) -> None:
        self._press = tuple(iren.GetEventPosition())

    def _on_move(self, iren, _event) -> None:
        if self._press is not None and not _near(iren.GetEventPosition(), self._press):
            self._press = None  # a drag: the camera's

    def _on_release(self, _caller, _event) -> None:
        press, self._press = self._press, None
        if press is None or not _near(self._iren.GetEventPosition(), press):
            return
        self.select_at(*press)

    def select_at(self, x: float, y: float) -> int | None:
        """Select the object at display position ``(x, y)`` (VTK's: origin bottom left).

        Returns its index, or None on the background (the selection stays).
        """
        hit = pick_surface(self.viewport.view, x, y)
        self.last_pick = hit
        if hit is None:
            return None
        self.selection.set(int(hit.index))
        return int(hit.index)

    def close(self) -> None:
        """Stop listening to the view."""
        for tag in self._tags:
            self._iren.RemoveObserver(tag)
        self._tags = []
        if self._style_tag is not None:
            self._style.RemoveObserver(self._style_tag)
            self._style_tag = None


def _near(a, b) -> bool:
    return math.hypot(a[0] - b[0], a[1] - b[1]) <= CLICK_SLOP_PX

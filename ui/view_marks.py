"""What the GUI draws over the scene to say what is what.

- The selected object's outline (its bounding box, in the view's accent colour), when the
  scene has more than one object.
- On a toggle (View > Object labels), each object's label (or ``i: shape``) as text above
  it.
- A notice when every lighting term is off, instead of a black picture that looks broken.

A :class:`ViewMarks` is a SceneView overlay: the view calls :meth:`apply` after each change.
"""

from __future__ import annotations

import contextlib

from vislight_ui.model_notes import ALL_TERMS_OFF, object_name
from vislight_ui.translation import tr
from vtkmodules.vtkFiltersSources import vtkCubeSource
from vtkmodules.vtkRenderingCore import (
    vtkActor,
    vtkBillboardTextActor3D,
    vtkPolyDataMapper,
    vtkTextActor,
)

OUTLINE_RGB = (0.25, 0.85, 1.0)


class ViewMarks:
    """Selection outline, object labels and the "all terms off" notice of one view."""

    def __init__(self):
        self.view = None
        self.selected = 0
        self.labels_on = False
        self._outline = None
        self._labels: list = []
        self._notice = None

    def attach(self, view) -> None:
        """Start drawing on ``view`` (a SceneView)."""
        self.view = view
        view.overlays.append(self)
        self.apply(view, "")

    def apply(self, view, key: str = "") -> None:
        """Follow a change of the scene (SceneView overlay protocol)."""
        self.view = view
        self._update_outline()
        self._update_labels()
        self._update_notice()

    def select(self, index: int) -> None:
        """Outline object ``index``."""
        self.selected = index
        if self.view is not None:
            self._update_outline()

    def show_labels(self, on: bool) -> None:
        """Draw (or hide) each object's label above it."""
        self.labels_on = bool(on)
        if self.view is not None:
            self._update_labels()

    # -- pieces ---------------------------------------------------------------------------
    def _bounds(self, i: int):
        objs = self.view.objects
        if not 0 <= i < len(objs):
            return None
        b = objs[i].actor.GetBounds()
        return None if b[0] > b[1] else b

    def _update_outline(self) -> None:
        ren = self.view.renderer
        if self._outline is not None:
            ren.RemoveActor(self._outline)
            self._outline = None
        if len(self.view.objects) < 2:
            return
        b = self._bounds(self.selected)
        if b is None:
            return
        pad = 0.03 * max(b[1] - b[0], b[3] - b[2], b[5] - b[4], 1e-6)
        cube = vtkCubeSource()
        cube.SetBounds(b[0] - pad, b[1] + pad, b[2] - pad, b[3] + pad, b[4] - pad, b[5] + pad)
        mapper = vtkPolyDataMapper()
        mapper.SetInputConnection(cube.GetOutputPort())
        actor = vtkActor()
        actor.SetMapper(mapper)
        prop = actor.GetProperty()
        prop.SetRepresentationToWireframe()
        prop.SetColor(*OUTLINE_RGB)
        prop.SetLighting(False)
        prop.SetLineWidth(1.5)
        actor.SetPickable(False)
        ren.AddActor(actor)
        self._outline = actor

    def _update_labels(self) -> None:
        ren = self.view.renderer
        for a in self._labels:
            ren.RemoveActor(a)
        self._labels = []
        if not self.labels_on:
            return
        for oa in self.view.objects:
            b = self._bounds(oa.index)
            if b is None:
                continue
            text = vtkBillboardTextActor3D()
            text.SetInput(object_name(self.view.scene, oa.index))
            top = b[3] + 0.05 * (b[3] - b[2] + 1e-6)
            text.SetPosition((b[0] + b[1]) / 2, top, (b[4] + b[5]) / 2)
            tp = text.GetTextProperty()
            tp.SetFontSize(16)
            tp.SetColor(1.0, 1.0, 1.0)
            tp.SetJustificationToCentered()
            tp.SetVerticalJustificationToBottom()
            text.SetPickable(False)
            ren.AddActor(text)
            self._labels.append(text)

    def _update_notice(self) -> None:
        scene = self.view.scene
        off = all(not scene.shading_for(i).terms for i in range(len(scene.objects)))
        if off and self._notice is None:
            t = vtkTextActor()
            t.SetInput(tr(ALL_TERMS_OFF))
            tp = t.GetTextProperty()
            tp.SetFontSize(16)
            tp.SetColor(1.0, 0.8, 0.3)
            tp.SetJustificationToCentered()
            tp.SetVerticalJustificationToCentered()
            t.GetPositionCoordinate().SetCoordinateSystemToNormalizedViewport()
            t.GetPositionCoordinate().SetValue(0.5, 0.5)
            self.view.renderer.AddViewProp(t)
            self._notice = t
        elif not off and self._notice is not None:
            self.view.renderer.RemoveViewProp(self._notice)
            self._notice = None

    @contextlib.contextmanager
    def measuring(self):
        """Hide the marks while the view is measured against the reference."""
        actors = [a for a in (self._outline, *self._labels, self._notice) if a is not None]
        for a in actors:
            a.SetVisibility(False)
        try:
            yield
        finally:
            for a in actors:
                a.SetVisibility(True)

    @property
    def notice(self) -> str | None:
        """The notice drawn, or None."""
        return self._notice.GetInput() if self._notice is not None else None

    @property
    def outlined(self) -> int | None:
        """The index of the outlined object, or None."""
        return self.selected if self._outline is not None else None

    def detach(self) -> None:
        """Remove everything from the view."""
        if self.view is None:
            return
        ren = self.view.renderer
        for a in [self._outline, *self._labels]:
            if a is not None:
                ren.RemoveActor(a)
        if self._notice is not None:
            ren.RemoveViewProp(self._notice)
        self._outline, self._labels, self._notice = None, [], None

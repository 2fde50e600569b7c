"""What the GUI draws over the scene to say what is what.

- The selected object's outline (its bounding box, in the view's accent colour), when the
  scene has more than one object.
- On a toggle (View > Object labels), each object's label (or ``i: shape``) as text above
  it, placed on screen every frame so that no two labels overlap: a label that would cover
  another goes up a row (:func:`place_labels`), and all stay inside the view.
- A notice when every lighting term is off, instead of a black picture that looks broken.

A :class:`ViewMarks` is a SceneView overlay: the view calls :meth:`apply` after each change.
"""

from __future__ import annotations

import contextlib
import itertools

from vislight_ui.model_notes import ALL_TERMS_OFF, object_name
from vislight_ui.translation import tr
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkFiltersSources import vtkCubeSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkTextActor

OUTLINE_RGB = (0.25, 0.85, 1.0)
#: the outline's margin around the object, a fraction of its largest side
OUTLINE_PAD = 0.03
#: the labels' font size (points); the pixels kept between two labels side by side (about
#: two spaces: less reads as one caption) and between two rows
LABEL_FONT = 16
LABEL_GAP = 12.0
ROW_GAP = 3.0


def _top_on_screen(renderer, b) -> tuple[float, float] | None:
    """Where a label of bounds ``b`` is anchored on screen (display coordinates).

    The x of its middle and the y of the highest corner of its outline, so the label clears
    the object and its outline; None when the middle is behind the eye.
    """
    cam = renderer.GetActiveCamera()
    d, p = cam.GetDirectionOfProjection(), cam.GetPosition()
    mid = ((b[0] + b[1]) / 2.0, (b[2] + b[3]) / 2.0, (b[4] + b[5]) / 2.0)
    if sum((t - q) * k for t, q, k in zip(mid, p, d)) <= 0.0:
        return None
    pad = OUTLINE_PAD * max(b[1] - b[0], b[3] - b[2], b[5] - b[4], 1e-6)
    ys = []
    for corner in itertools.product((b[0] - pad, b[1] + pad), (b[2] - pad, b[3] + pad),
                                    (b[4] - pad, b[5] + pad)):
        ys.append(_to_display(renderer, corner)[1])
    return _to_display(renderer, mid)[0], max(ys)


def _to_display(renderer, point) -> tuple[float, float]:
    renderer.SetWorldPoint(*point, 1.0)
    renderer.WorldToDisplay()
    x, y, _ = renderer.GetDisplayPoint()
    return float(x), float(y)


def place_labels(anchors, sizes, view_size, gap: float = LABEL_GAP,
                 row_gap: float = ROW_GAP) -> list:
    """Boxes for labels centred above their anchors, none overlapping another.

    Labels are placed from left to right, each on the lowest row above its anchor where it
    comes no closer than ``gap`` pixels to a label placed before (a row is a label's height
    plus ``row_gap``), shifted inside the view.

    Parameters
    ----------
    anchors : list of (x, y) or None
        Where each label's object is on screen (display coordinates, origin bottom left);
        None: not drawn.
    sizes : list of (width, height)
        Each label's size in pixels.
    view_size : (width, height)

    Returns
    -------
    list of (x, y, width, height) or None
        Each label's bottom-left corner and size.

    >>> place_labels([(50, 10), (60, 10), (150, 10)], [(40, 12)] * 3, (200, 100))
    [(30.0, 13.0, 40, 12), (40.0, 28.0, 40, 12), (130.0, 13.0, 40, 12)]
    """
    w_view, h_view = view_size
    order = sorted((i for i, a in enumerate(anchors) if a is not None),
                   key=lambda i: anchors[i][0])
    boxes: list = [None] * len(anchors)
    placed: list[tuple[float, float, float, float]] = []

    def hits(x, y, w, h) -> bool:
        return any(x < px + pw + gap and px < x + w + gap and y < py + ph + row_gap
                   and py < y + h + row_gap for px, py, pw, ph in placed)

    for i in order:
        (ax, ay), (w, h) = anchors[i], sizes[i]
        x = min(max(ax - w / 2.0, 0.0), max(w_view - w, 0.0))
        y = ay + row_gap
        for _ in range(len(placed) + 1):
            if not hits(x, y, w, h):
                break
            y += h + row_gap
        y = min(max(y, 0.0), max(h_view - h, 0.0))
        boxes[i] = (float(x), float(y), w, h)
        placed.append((x, y, w, h))
    return boxes


class ViewMarks:
    """Selection outline, object labels and the "all terms off" notice of one view."""

    def __init__(self):
        self.view = None
        self.selected = 0
        self.labels_on = False
        self._outline = None
        self._labels: list = []
        self._label_of: list[int] = []  # the object of each label
        #: each label's box on screen (x, y, width, height; VTK's display coordinates), or
        #: None where its object is off screen
        self.label_boxes: list = []
        self._notice = None
        self._observer = None
        self._measuring = False

    def attach(self, view) -> None:
        """Start drawing on ``view`` (a SceneView)."""
        self.view = view
        view.overlays.append(self)
        # the labels are placed on screen before each frame (the camera moves them)
        self._observer = view.renderer.AddObserver(vtkCommand.StartEvent, self._place_labels)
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
        pad = OUTLINE_PAD * max(b[1] - b[0], b[3] - b[2], b[5] - b[4], 1e-6)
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
            ren.RemoveViewProp(a)
        self._labels = []
        self._label_of = []
        if not self.labels_on:
            return
        for oa in self.view.objects:
            if self._bounds(oa.index) is None:
                continue
            text = vtkTextActor()
            text.SetInput(object_name(self.view.scene, oa.index))
            tp = text.GetTextProperty()
            tp.SetFontSize(LABEL_FONT)
            tp.SetColor(1.0, 1.0, 1.0)
            tp.SetShadow(True)  # readable over a lit surface too
            text.SetPickable(False)
            ren.AddViewProp(text)
            self._labels.append(text)
            self._label_of.append(oa.index)
        self._place_labels()

    def _place_labels(self, *_a) -> None:
        """Put each label above its object on screen, none over another (every frame)."""
        if not self._labels or self.view is None or self._measuring:
            return
        ren = self.view.renderer
        w, h = ren.GetSize()
        if w < 2 or h < 2:
            return
        anchors, sizes = [], []
        for text, i in zip(self._labels, self._label_of):
            b = self._bounds(i)
            size = [0.0, 0.0]
            text.GetSize(ren, size)
            sizes.append((size[0], size[1]))
            anchors.append(None if b is None else _top_on_screen(ren, b))
        boxes = place_labels(anchors, sizes, (w, h))
        for text, box in zip(self._labels, boxes):
            text.SetVisibility(box is not None)
            if box is not None:
                text.SetDisplayPosition(int(round(box[0])), int(round(box[1])))
        self.label_boxes = boxes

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
        shown = [a.GetVisibility() for a in actors]
        for a in actors:
            a.SetVisibility(False)
        self._measuring = True  # the frames drawn meanwhile place no label
        try:
            yield
        finally:
            self._measuring = False
            for a, on in zip(actors, shown):
                a.SetVisibility(on)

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
        if self._observer is not None:
            ren.RemoveObserver(self._observer)
            self._observer = None
        if self._outline is not None:
            ren.RemoveActor(self._outline)
        for a in self._labels:
            ren.RemoveViewProp(a)
        if self._notice is not None:
            ren.RemoveViewProp(self._notice)
        self._outline, self._labels, self._notice = None, [], None

"""Normals drawn as arrows: an overlay of a :class:`~vislight.rendering.scene_view.SceneView`.

The scene's ``[arrows]`` table drives it: ``show``; ``which`` normal matrix
(``"inverse-transpose"``, ``"model"`` or ``"both"`` in two colours, so the naive ones are
seen to lean); ``at`` vertices (the mesh's normals) or faces (face normals at face
centres); ``density``, the pixels between arrows (``"all"`` draws every one); ``length``,
relative to the object's size; ``color_by_error``, the angle to the exact normal of the
transformed surface in degrees, with a colour bar.

Drawing no more arrows than the view can show
----------------------------------------------
Once per geometry, the candidate points get a priority order: a random order weighted by
the surface area each point stands for (so any prefix is spread evenly over the surface,
not over the vertices). On a camera change only a prefix is projected (VTK's own camera
matrix, so the interactive camera counts too), back-facing and off-screen points dropped,
and the rest binned into ``density`` x ``density`` pixel cells; each cell keeps the point
nearest its centre, if that is near enough (most cells the silhouette merely clips stay
empty; the count comes out within about 1.1x of the projected area over ``density``
squared). The prefix grows until it holds about four visible points per occupied cell,
so the work is a few times the number of arrows drawn, not the mesh size, and the count
follows zoom. The choice is redone at the start of a render whenever the camera or the
window size changed.

Glyph technique
---------------
``TECHNIQUE`` is what ``benchmarks/bench_glyphs.py`` measured fastest here (see
``docs/normals.md``): ``"lines"`` (a shaft and a two-stroke head per arrow, one line
polydata), ``"geometry"`` (``vtkGlyph3D`` arrows) or ``"instanced"`` (``vtkGlyph3DMapper``).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray

from vislight import _vtk as vtk
from vislight.core.geometry import TriMesh
from vislight.core.transforms import SCENE_NORMAL_MATRIX_MODES, angle_between_deg, normal_matrix, unit
from vislight.normals.computed import Surface, cross
from vislight.normals.diagnostics import normal_matrix_errors
from vislight.scene.changes import Change, Kind

TECHNIQUES = ("lines", "geometry", "instanced")
#: measured fastest on this machine (benchmarks/bench_glyphs.py, docs/normals.md)
TECHNIQUE = "lines"
MODES = SCENE_NORMAL_MATRIX_MODES
#: plain colours of the two normal matrices (``which = "both"``)
COLORS = {"inverse-transpose": (0.2, 0.95, 0.4), "model": (1.0, 0.35, 0.8)}
#: visible candidates per occupied cell at which the screen counts as covered
SATURATION = 4
#: half-width, in cells, of the square around a cell's centre where its arrow must stand
CENTRE = 0.375
#: prefix of the priority order used for the colour bar's range
RANGE_SAMPLE = 16384
#: pixels from the bar's left edge to the window's right edge that its title needs
BAR_TITLE_PX = 72.0


class PriorityOrder:
    """A random order where each item comes early in proportion to its weight, sorted lazily.

    Efraimidis and Spirakis: sorting ``Exp(1) / weight`` samples without replacement with
    probabilities proportional to the weights; zero weights come last. Only the prefix
    asked for is sorted (a partition, then a sort of the head), growing fourfold when a
    longer one is asked for, so a big mesh pays O(n), not O(n log n), up front.
    """

    def __init__(self, weights: np.ndarray, seed: int = 0):
        rng = np.random.default_rng(seed)
        w = np.asarray(weights, float)
        with np.errstate(divide="ignore"):
            key = rng.exponential(size=len(w)) / w
        key[~np.isfinite(key)] = np.inf
        self.key = key
        self.n = len(key)
        self._head = np.zeros(0, np.int64)

    def __len__(self) -> int:
        return self.n

    def prefix(self, k: int) -> np.ndarray:
        """The first ``k`` items of the order."""
        k = min(int(k), self.n)
        if k > len(self._head):
            m = min(self.n, max(k, 4 * len(self._head), 16384))
            if m >= self.n:
                head = np.argsort(self.key, kind="stable")
            else:
                head = np.argpartition(self.key, m - 1)[:m]
                head = head[np.argsort(self.key[head], kind="stable")]
            self._head = head
        return self._head[:k]


def priority_order(weights: np.ndarray, seed: int = 0) -> np.ndarray:
    """The whole weighted random order of :class:`PriorityOrder` as an index array."""
    o = PriorityOrder(weights, seed)
    return o.prefix(len(o))


@dataclass
class Candidates:
    """Where arrows may stand on one object (object space), and in which order."""

    points: np.ndarray
    normals: np.ndarray
    """The normals the arrows show (the mesh's, or face normals), object space."""
    facing: np.ndarray
    """Face-based normals, to drop the points that face away from the camera."""
    order: PriorityOrder
    """The priority order: any prefix is spread evenly over the surface."""
    at: str
    mesh: TriMesh
    bbox: np.ndarray = field(default_factory=lambda: np.zeros((2, 3)))
    _ordered: tuple = (0, None, None)

    def ordered(self, k: int) -> tuple[np.ndarray, np.ndarray]:
        """Points and facing normals of the first ``k`` in priority order (cached)."""
        n, pts, fac = self._ordered
        if k > n or pts is None:
            idx = self.order.prefix(max(k, min(len(self.order), 4 * n)))
            self._ordered = (len(idx), self.points[idx], self.facing[idx].astype(np.float32))
            n, pts, fac = self._ordered
        return pts[:k], fac[:k]


def candidates(mesh: TriMesh, at: str = "vertices", seed: int = 0) -> Candidates:
    """The candidate arrow positions of a mesh, with their priority order.

    The weights and facing normals need only be rough, so they are computed in float32
    (half the memory traffic on a big mesh); the arrows themselves use the mesh's normals.
    """
    pts = np.asarray(mesh.points, float)
    faces = np.asarray(mesh.faces, np.int64)
    p32 = pts.astype(np.float32)
    p0 = p32[faces[:, 0]]
    fn = cross(p32[faces[:, 1]] - p0, p32[faces[:, 2]] - p0)
    area = 0.5 * np.sqrt(np.einsum("ij,ij->i", fn, fn))
    if at == "faces":
        centres = (pts[faces[:, 0]] + pts[faces[:, 1]] + pts[faces[:, 2]]) / 3.0
        un = unit(fn.astype(float))
        c = Candidates(centres, un, un, PriorityOrder(area, seed), at, mesh)
    else:
        w = sum(np.bincount(faces[:, k], area, minlength=len(pts)) for k in range(3)) / 3.0
        facing = np.stack([sum(np.bincount(faces[:, k], fn[:, j], minlength=len(pts))
                               for k in range(3)) for j in range(3)], -1)
        facing = unit(facing)
        nrm = np.asarray(mesh.normals if mesh.normals is not None else facing, float)
        if not np.isfinite(nrm).all():
            nrm = np.where(np.all(np.isfinite(nrm), axis=1)[:, None], nrm, 0.0)
        # a mesh whose normals all disagree with its winding: trust the normals
        if np.sum(np.einsum("ij,ij->i", nrm[: 100000], facing[: 100000])) < 0:
            facing = -facing
        c = Candidates(pts, nrm, facing, PriorityOrder(w, seed), at, mesh)
    if len(pts):
        c.bbox = np.stack([pts.min(0), pts.max(0)])
    return c


def world_size(bbox: np.ndarray, world: np.ndarray) -> float:
    """The object's size: half the diagonal of the world box around its object box.

    About a sphere's radius; arrows are ``length`` times this.
    """
    corners = np.array([[bbox[i, 0], bbox[j, 1], bbox[k, 2]]
                        for i in (0, 1) for j in (0, 1) for k in (0, 1)])
    w = corners @ world[:3, :3].T + world[:3, 3]
    return 0.5 * float(np.linalg.norm(w.max(0) - w.min(0)))


def camera_matrix(renderer: vtk.vtkRenderer) -> tuple[np.ndarray, np.ndarray, tuple[int, int]]:
    """VTK's world-to-clip matrix, the eye position and the renderer's size in pixels."""
    w, h = renderer.GetSize()
    w, h = max(int(w), 1), max(int(h), 1)
    cam = renderer.GetActiveCamera()
    m = cam.GetCompositeProjectionTransformMatrix(w / h, -1, 1)
    mat = np.array([[m.GetElement(i, j) for j in range(4)] for i in range(4)])
    return mat, np.asarray(cam.GetPosition(), float), (w, h)


def select_on_screen(cand: Candidates, world: np.ndarray, clip: np.ndarray, eye: np.ndarray,
                     size: tuple[int, int], density: float | str,
                     start: int = 4096) -> np.ndarray:
    """Indices (into the candidates) of the arrows to draw: at most one per pixel cell.

    Parameters
    ----------
    world : ndarray
        The object's 4x4 model matrix.
    clip, eye, size
        From :func:`camera_matrix`.
    density : float or "all"
        Cell size in pixels; ``"all"`` returns every candidate.
    """
    n = len(cand.points)
    if density == "all" or n == 0:
        return np.arange(n)
    d = float(density)
    w, h = size
    ncols = int(np.ceil(w / d)) + 1
    ncells = ncols * (int(np.ceil(h / d)) + 1)
    world = np.asarray(world, float)
    full = clip @ world  # object space straight to clip space
    a3 = world[:3, :3]
    invertible = abs(np.linalg.det(a3)) > 1e-12 * max(float(np.abs(a3).max()), 1e-300) ** 3
    if invertible:  # (M^-T f) . (eye - M p) = f . (M^-1 eye - p): test in object space
        eye_obj = np.linalg.solve(a3, eye - world[:3, 3])
    else:
        nit = normal_matrix(world, "inverse-transpose")
    k = min(n, start)
    while True:
        p, f = cand.ordered(k)
        x0, y0, z0 = p[:, 0], p[:, 1], p[:, 2]
        ww = full[3, 0] * x0 + full[3, 1] * y0 + full[3, 2] * z0 + full[3, 3]
        with np.errstate(divide="ignore", invalid="ignore"):
            x = (full[0, 0] * x0 + full[0, 1] * y0 + full[0, 2] * z0 + full[0, 3]) / ww
            y = (full[1, 0] * x0 + full[1, 1] * y0 + full[1, 2] * z0 + full[1, 3]) / ww
        if invertible:
            facing = (f[:, 0] * (eye_obj[0] - x0) + f[:, 1] * (eye_obj[1] - y0)
                      + f[:, 2] * (eye_obj[2] - z0)) > 0
        else:
            pw = p @ a3.T + world[:3, 3]
            facing = np.einsum("ij,ij->i", f @ nit.T, eye - pw) > 0
        ok = (ww > 0) & (np.abs(x) <= 1) & (np.abs(y) <= 1) & facing
        px = (x[ok] + 1) * 0.5 * w
        py = (1 - y[ok]) * 0.5 * h
        cx, cy = np.floor(px / d), np.floor(py / d)
        key = (cy * ncols + cx).astype(np.int64)
        per_cell = np.bincount(key, minlength=ncells)
        occupied = int(np.count_nonzero(per_cell))
        if k >= n or len(key) >= SATURATION * occupied:
            break
        k = min(n, k * 4)
    idx = cand.order.prefix(k)
    ox, oy = px - (cx + 0.5) * d, py - (cy + 0.5) * d
    o = np.lexsort((ox * ox + oy * oy, key))
    first = np.ones(len(o), bool)
    first[1:] = key[o][1:] != key[o][:-1]
    best = o[first]
    # a well-sampled cell gets its arrow only if the surface reaches near its centre: cells
    # that the silhouette merely clips stay empty, so the count stays near area / density^2;
    # a cell with few points (a coarse mesh: vertices sparser than cells) keeps its nearest
    central = np.maximum(np.abs(ox[best]), np.abs(oy[best])) <= CENTRE * d
    keep = central | (per_cell[key[best]] < SATURATION)
    return idx[np.flatnonzero(ok)[best[keep]]]


def _nice_ceiling(v: float) -> float:
    """The colour bar's top: the first of 1, 2, 5, 10, 15, 20, 30, 45, 60, 90, 180 >= ``v``."""
    for top in (1.0, 2.0, 5.0, 10.0, 15.0, 20.0, 30.0, 45.0, 60.0, 90.0):
        if v <= top + 1e-9:
            return top
    return 180.0


def arrow_lines(base: np.ndarray, direction: np.ndarray, view_dir: np.ndarray,
                head: float = 0.2) -> tuple[np.ndarray, np.ndarray]:
    """Points and line connectivity of arrows: a shaft and a two-stroke head each.

    The head lies in the plane of the arrow and the screen's side direction, so it is seen.
    """
    tip = base + direction
    side = unit(np.cross(direction, view_dir))
    back = tip - head * direction
    wing = head * 0.4 * np.linalg.norm(direction, axis=1, keepdims=True) * side
    pts = np.stack([base, tip, back + wing, back - wing], 1).reshape(-1, 3)
    i = np.arange(len(base))[:, None] * 4
    lines = np.concatenate([i + np.array([[0, 1]]), i + np.array([[1, 2]]), i + np.array([[1, 3]])])
    return pts, lines


class ArrowSet:
    """One set of arrows (one object, one normal matrix): its VTK pipeline."""

    def __init__(self, technique: str):
        if technique not in TECHNIQUES:
            raise ValueError(f"unknown technique {technique!r}; expected one of {TECHNIQUES}")
        self.technique = technique
        self.poly = vtk.vtkPolyData()
        self.actor = vtk.vtkActor()
        self.count = 0
        if technique == "lines":
            self.mapper = vtk.vtkPolyDataMapper()
            self.mapper.SetInputData(self.poly)
            prop = self.actor.GetProperty()
            # one pixel: VTK draws wider lines by glLineWidth or its own geometry shader, and
            # which one depended on what ran before in the process (2 px or 1 px arrows)
            prop.SetLineWidth(1.0)
            prop.LightingOff()
        else:
            src = vtk.vtkArrowSource()
            src.SetTipResolution(6)
            src.SetShaftResolution(6)
            if technique == "geometry":
                self.glyph = vtk.vtkGlyph3D()
                self.glyph.SetInputData(self.poly)
                self.glyph.SetSourceConnection(src.GetOutputPort())
                self.glyph.SetVectorModeToUseVector()
                self.glyph.SetScaleModeToDataScalingOff()
                self.glyph.OrientOn()
                self.glyph.SetColorModeToColorByScalar()
                self.mapper = vtk.vtkPolyDataMapper()
                self.mapper.SetInputConnection(self.glyph.GetOutputPort())
            else:
                self.mapper = vtk.vtkGlyph3DMapper()
                self.mapper.SetInputData(self.poly)
                self.mapper.SetSourceConnection(src.GetOutputPort())
                self.mapper.SetOrientationArray("vectors")
                self.mapper.OrientOn()
                self.mapper.ScalingOff()
        self.actor.SetMapper(self.mapper)
        self.actor.PickableOff()

    def set_arrows(self, base: np.ndarray, direction: np.ndarray, view_dir: np.ndarray,
                   length: float, scalars: np.ndarray | None) -> None:
        """Replace the arrows: bases, unit directions, world length, optional error values."""
        self.count = len(base)
        poly = vtk.vtkPolyData()
        if self.technique == "lines":
            pts, lines = arrow_lines(base, direction * length, view_dir)
            cells = vtk.vtkCellArray()
            offsets = np.arange(0, 2 * len(lines) + 1, 2, dtype=np.int64)
            cells.SetData(numpy_to_vtkIdTypeArray(offsets, deep=True),
                          numpy_to_vtkIdTypeArray(lines.ravel().astype(np.int64), deep=True))
            vp = vtk.vtkPoints()
            vp.SetData(numpy_to_vtk(np.ascontiguousarray(pts, np.float32), deep=True))
            poly.SetPoints(vp)
            poly.SetLines(cells)
            if scalars is not None:
                arr = numpy_to_vtk(np.repeat(scalars, 4).astype(np.float32), deep=True)
                arr.SetName("error_deg")
                poly.GetPointData().SetScalars(arr)
        else:
            vp = vtk.vtkPoints()
            vp.SetData(numpy_to_vtk(np.ascontiguousarray(base, np.float32), deep=True))
            poly.SetPoints(vp)
            vec = numpy_to_vtk(np.ascontiguousarray(direction, np.float32), deep=True)
            vec.SetName("vectors")
            poly.GetPointData().SetVectors(vec)
            if scalars is not None:
                arr = numpy_to_vtk(scalars.astype(np.float32), deep=True)
                arr.SetName("error_deg")
                poly.GetPointData().SetScalars(arr)
            if self.technique == "geometry":
                self.glyph.SetScaleFactor(length)
            else:
                self.mapper.SetScaleFactor(length)
        self.poly.ShallowCopy(poly)
        self.poly.Modified()

    def set_color(self, color: tuple | None, lut: vtk.vtkLookupTable | None = None,
                  vmax: float = 1.0) -> None:
        """A plain colour, or colours by the error scalars through ``lut``."""
        if color is not None:
            self.mapper.ScalarVisibilityOff()
            self.actor.GetProperty().SetColor(*color)
        else:
            self.mapper.ScalarVisibilityOn()
            self.mapper.SetLookupTable(lut)
            self.mapper.SetScalarRange(0.0, vmax)
            if self.technique == "instanced":
                self.mapper.SetScalarModeToUsePointData()


class NormalArrows:
    """The overlay that draws a scene's normals as arrows; lives in ``view.overlays``.

    Parameters
    ----------
    technique : {"lines", "geometry", "instanced"}, optional
        The glyph technique (default :data:`TECHNIQUE`).
    seed : int
        Seed of the priority order (the choice of arrows is reproducible).

    Notes
    -----
    For a GUI panel: :attr:`count` (arrows drawn), :attr:`counts` per ``(object, mode)``,
    :meth:`error_deg` (per-vertex angle to the exact normals, per normal matrix),
    :attr:`select_ms` (the last choice's cost) and :meth:`of` to find the overlay of a
    view. Every setting comes from the scene's ``[arrows]`` table: change it with
    ``SceneDocument.set("arrows.density", 20)`` and ``view.apply("arrows.density")``.
    """

    def __init__(self, technique: str | None = None, seed: int = 0):
        self.technique = technique or TECHNIQUE
        if self.technique not in TECHNIQUES:
            raise ValueError(f"unknown technique {self.technique!r}; expected one of {TECHNIQUES}")
        self.seed = seed
        self.view = None
        self.sets: dict[tuple[int, str], ArrowSet] = {}
        self.counts: dict[tuple[int, str], int] = {}
        self.select_ms = 0.0
        self.selections = 0
        self._cands: dict[int, Candidates] = {}
        self._errors: dict[tuple, np.ndarray] = {}
        self._state = None
        self._dirty = True
        self._observer = None
        self.lut = vtk.vtkLookupTable()
        self.lut.SetHueRange(0.667, 0.0)
        self.lut.Build()
        self.vmax = 1.0
        self.bar = vtk.vtkScalarBarActor()
        self.bar.SetLookupTable(self.lut)
        self.bar.SetTitle("error (deg)")
        self.bar.SetLabelFormat("%.3g")
        self.bar.SetNumberOfLabels(3)
        self.bar.UnconstrainedFontSizeOn()
        self.bar.GetTitleTextProperty().SetFontSize(12)
        self.bar.GetLabelTextProperty().SetFontSize(11)
        self.bar.SetMaximumWidthInPixels(60)
        self.bar.SetPosition(0.82, 0.1)
        self.bar.SetWidth(0.16)
        self.bar.SetHeight(0.8)
        self.bar.VisibilityOff()
        self.legend = vtk.vtkTextActor()
        self.legend.VisibilityOff()
        self.legend2 = vtk.vtkTextActor()
        self.legend2.VisibilityOff()
        for t, mode in ((self.legend, "inverse-transpose"), (self.legend2, "model")):
            t.SetInput(mode)
            t.GetTextProperty().SetColor(*COLORS[mode])
            t.GetTextProperty().SetFontSize(11)

    # -- the GUI-facing API -------------------------------------------------------------
    @classmethod
    def of(cls, view) -> NormalArrows | None:
        """The arrows overlay that draws in a SceneView (the last one there), or None."""
        return next((ov for ov in reversed(view.overlays) if isinstance(ov, cls)), None)

    @property
    def settings(self):
        """The scene's ``[arrows]`` table."""
        return self.view.scene.arrows

    @property
    def count(self) -> int:
        """Arrows drawn now, over all objects and normal matrices."""
        return int(sum(self.counts.values()))

    def modes(self) -> tuple[str, ...]:
        """The normal matrices drawn (``which``)."""
        w = self.settings.which
        return MODES if w == "both" else (w,)

    def error_deg(self, index: int, mode: str = "inverse-transpose") -> np.ndarray:
        """Per-vertex angle (degrees) to the exact normals of the transformed surface.

        Object ``index``'s normals go through the normal matrix ``mode``; NaN where the
        surface has no normal.
        """
        oa = self.view.objects[index]
        key = (index, mode, id(oa.mesh), oa.world.tobytes())
        if key not in self._errors:
            surf = Surface.of(self.view.scene.objects[index])
            self._errors[key] = normal_matrix_errors(oa.mesh, surf, oa.world, (mode,))[mode]
        return self._errors[key]

    # -- following the scene ---------------------------------------------------------------
    def apply(self, view, key: str) -> None:
        """Follow a change (a :class:`~vislight.scene.Change` or key) of the view's scene.

        One overlay draws per view: when several are in ``view.overlays`` (every SceneView
        brings one; a GUI may append its own), the last one draws and the others stand down.
        """
        mine = [ov for ov in view.overlays if isinstance(ov, NormalArrows)]
        if mine and mine[-1] is not self:
            if self.view is view:
                self.detach()
            return
        for other in mine[:-1]:
            if other.view is view:
                other.detach()
        if self.view is not view:
            self.detach()
            self.view = view
            self._observer = view.renderer.AddObserver(vtk.vtkCommand.StartEvent, self._on_start)
        change = Change(key)
        # the arrows follow the vertices and their own settings; a camera move re-chooses
        # them at the next render; light, material, shading ... edits leave them alone
        if change.moves_vertices or change.kind in (Kind.ARROWS, Kind.VISIBILITY, Kind.WINDOW,
                                                    Kind.OTHER):
            self._sync()

    def _sync(self) -> None:
        view = self.view
        s = self.settings
        wanted = set()
        if s.show:
            for oa in view.objects:
                if view.scene.objects[oa.index].visible:
                    wanted |= {(oa.index, m) for m in self.modes()}
        for k in list(self.sets):
            if k not in wanted:
                view.renderer.RemoveActor(self.sets.pop(k).actor)
                self.counts.pop(k, None)
        for k in sorted(wanted):
            if k not in self.sets:
                self.sets[k] = ArrowSet(self.technique)
                view.renderer.AddActor(self.sets[k].actor)
        live = {oa.index: oa for oa in view.objects}
        for i in list(self._cands):
            oa = live.get(i)
            c = self._cands[i]
            if oa is None or c.mesh is not oa.mesh or c.at != s.at:
                del self._cands[i]
        # keep cached errors only for today's meshes and matrices (a dragged transform
        # slider would otherwise pile up one per-vertex array per step)
        cands = {id(c): i for i, c in self._cands.items()}
        self._errors = {
            k: v for k, v in self._errors.items()
            if (k[0] == "range" and k[3] in cands and k[1] in live
                and k[4] == live[k[1]].world.tobytes())
            or (k[0] in live and k[2] == id(live[k[0]].mesh)
                and k[3] == live[k[0]].world.tobytes())
        }
        self._show_legends(bool(wanted))
        self._dirty = True
        if not wanted:
            self.counts = {}

    def _show_legends(self, on: bool) -> None:
        ren = self.view.renderer
        both = self.settings.which == "both"
        for actor, vis in ((self.bar, on and self.settings.color_by_error and not both),
                           (self.legend, on and both), (self.legend2, on and both)):
            if vis and not ren.HasViewProp(actor):
                ren.AddViewProp(actor)
            actor.SetVisibility(bool(vis))

    def _camera_state(self):
        cam = self.view.renderer.GetActiveCamera()
        return (cam.GetPosition(), cam.GetFocalPoint(), cam.GetViewUp(), cam.GetViewAngle(),
                cam.GetParallelScale(), tuple(self.view.renderer.GetSize()))

    def _on_start(self, *_args) -> None:
        if not self.sets:
            return
        state = self._camera_state()
        if self._dirty or state != self._state:
            self._state = state
            self.refresh()

    def refresh(self) -> None:
        """Choose and build the arrows now, for the current camera and window."""
        t0 = time.perf_counter()
        view, s = self.view, self.settings
        clip, eye, size = camera_matrix(view.renderer)
        self.legend.SetDisplayPosition(6, size[1] - 16)  # top left
        self.legend2.SetDisplayPosition(6, size[1] - 30)
        # the bar's title ("error (deg)", 12 px) needs ~72 px: keep it inside narrow windows
        self.bar.SetPosition(min(0.82, 1.0 - BAR_TITLE_PX / max(size[0], 1)), 0.1)
        cam = view.renderer.GetActiveCamera()
        view_dir = unit(np.asarray(cam.GetFocalPoint()) - np.asarray(cam.GetPosition()))[None, :]
        modes = self.modes()
        plain = (not s.color_by_error) or len(modes) > 1
        pending = []
        vmax = 1.0
        for oa in view.objects:
            if (oa.index, modes[0]) not in self.sets:
                continue
            cand = self._cands.get(oa.index)
            if cand is None:
                cand = self._cands[oa.index] = candidates(oa.mesh, s.at, self.seed)
            sel = select_on_screen(cand, oa.world, clip, eye, size, s.density)
            base = cand.points[sel] @ oa.world[:3, :3].T + oa.world[:3, 3]
            length = s.length * world_size(cand.bbox, oa.world)
            surf = Surface.of(view.scene.objects[oa.index])
            for mode in modes:
                direction = unit(cand.normals[sel] @ normal_matrix(oa.world, mode).T)
                ok = np.linalg.norm(direction, axis=1) > 0  # no arrow for a zero normal
                err = None
                if not plain:
                    err = self._arrow_error(cand, surf, oa.world, mode, sel)
                    vmax = max(vmax, self._range(oa.index, cand, surf, oa.world, mode))
                    err = np.nan_to_num(err[ok], nan=0.0)
                pending.append(((oa.index, mode), base[ok], direction[ok], length, err))
        self.vmax = _nice_ceiling(vmax)
        self.lut.SetTableRange(0.0, self.vmax)
        self.counts = {}
        for key, base, direction, length, err in pending:
            aset = self.sets[key]
            aset.set_arrows(base, direction, view_dir, length, err)
            aset.set_color(COLORS[key[1]] if plain else None, self.lut, self.vmax)
            self.counts[key] = aset.count
        self._dirty = False
        self.selections += 1
        self.select_ms = (time.perf_counter() - t0) * 1e3

    def _range(self, index: int, cand: Candidates, surf, world: np.ndarray, mode: str) -> float:
        """The largest error over a fixed sample (cached: camera moves do not change it)."""
        key = ("range", index, mode, id(cand), world.tobytes())
        if key not in self._errors:
            e = self._arrow_error(cand, surf, world, mode, cand.order.prefix(RANGE_SAMPLE))
            self._errors[key] = float(np.nanmax(e)) if np.isfinite(e).any() else 0.0
        return self._errors[key]

    @staticmethod
    def _arrow_error(cand: Candidates, surf: Surface | None, world: np.ndarray, mode: str,
                     idx: np.ndarray) -> np.ndarray:
        """Angle between the drawn normals and the exact ones at candidates ``idx``."""
        nrm = cand.normals[idx]
        if surf is not None:
            exact, defined = surf.exact_normals(cand.points[idx], near=nrm)
        else:
            exact, defined = cand.facing[idx], np.ones(len(idx), bool)
        ex = unit(exact @ normal_matrix(world, "inverse-transpose").T)
        wn = unit(nrm @ normal_matrix(world, mode).T)
        out = np.full(len(idx), np.nan)
        ok = defined & (np.linalg.norm(wn, axis=1) > 0) & (np.linalg.norm(ex, axis=1) > 0)
        out[ok] = angle_between_deg(wn[ok], ex[ok])
        return out

    def detach(self) -> None:
        """Remove the arrows and the observer from the view."""
        if self.view is None:
            return
        ren = self.view.renderer
        for aset in self.sets.values():
            ren.RemoveActor(aset.actor)
        for a in (self.bar, self.legend, self.legend2):
            ren.RemoveViewProp(a)
        if self._observer is not None:
            ren.RemoveObserver(self._observer)
        self.sets, self.counts, self._cands, self._errors = {}, {}, {}, {}
        self.view = None

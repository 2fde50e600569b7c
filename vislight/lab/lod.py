"""A coarser level of detail to draw while the user drags: the previews, and the swap.

Each big object of a scene gets a small ladder of preview levels, coarsest first:

* an analytic shape: one level, the coarsest tessellation that meets a looser tolerance
  (the scene's ``[quality] tolerance`` times :data:`PREVIEW_FACTOR`), chosen by the
  auto-resolution machinery (:func:`vislight.lab.autores.choose_resolution`, probe only);
* a mesh file: about :data:`COARSEST_TRIANGLES` triangles, then each level about
  :data:`LEVEL_STEP` times finer, up to half the mesh: vertex clustering
  (:func:`cluster_vertices`, O(n), under a second on 5M triangles here), built in a
  background thread, coarsest first, so the first level is ready soon (the full mesh is
  drawn until it is). Its normals follow the object's normal strategy, as the full mesh's
  (:func:`vislight.rendering.scene_view.object_mesh`): the file's averaged per cluster for
  ``normals = "file"``, computed again from the level's faces otherwise.

Which level a drag draws follows the measured frame time, as VTK's LOD actors and
ParaView's LOD threshold do (:class:`FrameTimes`): the full frames' time per triangle
predicts each level's frame at first; the preview frames' own times, measured while
dragging, replace the prediction for their level and refine it for the others. A drag
draws the finest level predicted to meet :data:`FRAME_TARGET_S` (the coarsest if none
does; the full meshes if they meet it) and adapts after every frame
(:meth:`PreviewLOD.adapt`).

:class:`PreviewLOD` draws a level by giving the object's actor a second mapper, the
preview's (:meth:`PreviewLOD.start`), and the full mesh by giving it its own back
(:meth:`PreviewLOD.stop`): the full mapper keeps its vertex buffers and state, so the
frame at the release draws what it drew before the drag, uploading nothing. Uniforms and
replacements are the actor's, so the swap costs no shader build (the preview mapper's
program has the same source: VTK's cache has it).
A level keeps the full mesh's bounding box exactly (:func:`keep_bounds`), so what is
placed by the objects' bounds (the labels, the selection outline, a directional light's
handle sphere) does not move when a preview goes on.
"""

from __future__ import annotations

import logging
import math
import statistics
import threading
import time
from collections import deque

import numpy as np

from vislight import _vtk as vtk
from vislight.core.geometry import TriMesh
from vislight.normals.computed import compute_normals, face_normals

LOG = logging.getLogger(__name__)

#: scenes with more triangles than this get previews built (one is drawn only where the
#: measured full frame is slower than :data:`FRAME_TARGET_S`)
TRIANGLE_BUDGET = 200_000
#: the frame time a drag aims at (seconds): 15 frames a second
FRAME_TARGET_S = 1.0 / 15.0
#: the share of :data:`FRAME_TARGET_S` a drag plans to fill (frame times vary by about
#: 10 % from one frame to the next here: aiming at the target itself misses it half the time)
HEADROOM = 0.9
#: the share of :data:`FRAME_TARGET_S` the render may take until a drag has measured the
#: rest of a frame's interval (the mouse event, the interactor style, Qt composing the
#: window: :meth:`FrameTimes.overhead`)
RENDER_SHARE = 0.85
#: a mesh file's coarsest preview level, about this many triangles
COARSEST_TRIANGLES = 1_000
#: each level has about this many times the triangles of the one below it
LEVEL_STEP = 4.0
#: frames kept per triangle count (their median is the count's measured time)
SAMPLES_KEPT = 5
#: triangle counts remembered (the least recently measured is dropped)
COUNTS_KEPT = 32
#: drag frames whose interval outside the render is kept (their median is the overhead)
OVERHEAD_KEPT = 9
#: the preview's tolerance, as a multiple of the scene's
PREVIEW_FACTOR = 4.0
#: never coarser than this (the mean error leaves the silhouette out: at 24 segments a
#: sphere's outline is visibly polygonal in the window's view, about 1.6 px off for a
#: 190-px radius; at 64 it is 0.2 px, for 4,032 triangles)
MIN_PREVIEW_RESOLUTION = 64


def preview_resolution(scene, index: int, factor: float = PREVIEW_FACTOR) -> int:
    """The coarsest resolution of analytic object ``index`` meeting ``factor`` x tolerance."""
    from vislight.lab.autores import choose_resolution
    from vislight.scene import apply_override

    loose = min(255.0, float(scene.quality.tolerance) * factor)
    loose_scene = apply_override(scene, "quality.tolerance", loose)
    return max(MIN_PREVIEW_RESOLUTION,
               choose_resolution(loose_scene, index, confirm=False).resolution)


def decimate(mesh: TriMesh, triangles: int, feature_angle: float = 30.0) -> TriMesh:
    """A ``vtkQuadricDecimation`` copy of ``mesh`` with about ``triangles`` triangles.

    The normals are computed again on the decimated faces (angle-weighted, split at
    ``feature_angle``), as vislight computes a mesh file's.
    """
    from vislight.rendering.scene_view import to_polydata

    n = mesh.n_faces
    if triangles >= n:
        return mesh
    dec = vtk.vtkQuadricDecimation()
    dec.SetInputData(to_polydata(TriMesh(mesh.points, mesh.faces)))
    dec.SetTargetReduction(1.0 - triangles / n)
    dec.VolumePreservationOn()
    dec.Update()
    out = dec.GetOutput()
    points = vtk.vtk_to_numpy(out.GetPoints().GetData()).astype(float)
    faces = vtk.vtk_to_numpy(out.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    return compute_normals(TriMesh(points, faces.astype(np.int64)), "angle", feature_angle)


def cluster_vertices(points: np.ndarray, faces: np.ndarray, cell: float,
                     normals: np.ndarray | None = None
                     ) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """Vertex clustering: the vertices in each cube of a grid merged into one (O(n)).

    Each occupied cube of side ``cell`` becomes one vertex, at the mean of its vertices;
    triangles are kept with their corners' cubes, those that collapse (two corners in one
    cube) and repeats of a kept one (the same three cubes; the one that still faces the way
    its original did is kept) are dropped, and one turned over by the move (a fold) is
    turned back. Coincident vertices (a seam, a split at a feature edge) fall into one
    cube, so the result is welded.

    Parameters
    ----------
    points : ndarray, shape (N, 3)
    faces : ndarray, shape (M, 3)
    cell : float
        The cubes' side, in the points' units.
    normals : ndarray, shape (N, 3), optional
        Vertex normals to carry over: each cube's normalised sum (the face normal where
        the sum vanishes).

    Returns
    -------
    points, faces, normals
        The clustered mesh (``normals`` None when none were given).
    """
    p = np.asarray(points, float)
    f = np.asarray(faces, np.int64)
    if not cell > 0.0 or len(p) == 0:
        raise ValueError(f"cluster_vertices: cell must be > 0 and the mesh non-empty, not {cell}")
    ijk = np.floor((p - p.min(0)) / cell).astype(np.int64)
    dims = ijk.max(0) + 1
    key = ijk[:, 0] + dims[0] * (ijk[:, 1] + dims[1] * ijk[:, 2])
    _, inverse = np.unique(key, return_inverse=True)
    k = int(inverse.max()) + 1
    count = np.bincount(inverse, minlength=k).astype(float)
    out = np.stack([np.bincount(inverse, p[:, a], k) for a in range(3)], 1) / count[:, None]
    kept = inverse[f]
    alive = (kept[:, 0] != kept[:, 1]) & (kept[:, 1] != kept[:, 2]) & (kept[:, 2] != kept[:, 0])
    kept, f = kept[alive], f[alive]
    # moved to the means, a triangle can turn over (a fold): of the triangles on the same
    # three cubes the one that still faces as its original is kept; one left turned over
    # is turned back
    flipped = np.einsum("ij,ij->i", face_normals(out, kept, normalize=False),
                        face_normals(p, f, normalize=False)) < 0.0
    s = np.sort(kept, axis=1)
    order = np.lexsort((flipped, s[:, 2], s[:, 1], s[:, 0]))
    ss = s[order]
    head = np.ones(len(order), bool)
    head[1:] = (ss[1:] != ss[:-1]).any(axis=1)
    first = np.sort(order[head])
    f, flipped = kept[first], flipped[first]
    f[flipped] = f[flipped][:, [0, 2, 1]]
    used = np.zeros(k, bool)
    used[f.ravel()] = True
    renum = np.cumsum(used) - 1
    out_n = None
    if normals is not None:
        nn = np.asarray(normals, float)
        sums = np.stack([np.bincount(inverse, nn[:, a], k) for a in range(3)], 1)[used]
        length = np.linalg.norm(sums, axis=1)
        weak = length < 1e-9
        if weak.any():  # opposite normals cancelled (a thin sheet): the faces' normal
            from vislight.normals.computed import vertex_normals
            sums[weak] = vertex_normals(out[used], renum[f])[weak]
            length = np.linalg.norm(sums, axis=1)
        out_n = sums / np.maximum(length, 1e-300)[:, None]
    return out[used], renum[f], out_n


def keep_bounds(level: TriMesh, full: TriMesh) -> TriMesh:
    """``level`` with the full mesh's six extreme vertices added as zero-area triangles.

    A triangle with two equal corners covers no pixel, but VTK counts its points in the
    bounds: the level's bounding box is then exactly the full mesh's.
    """
    fp = np.asarray(full.points, float)
    ext = np.unique(np.concatenate([fp.argmin(0), fp.argmax(0)]))
    base = len(level.points)
    points = np.vstack([np.asarray(level.points, float), fp[ext]])
    idx = base + np.arange(len(ext))
    extra = np.stack([idx, idx, np.roll(idx, 1)], 1) if len(ext) > 1 else np.empty((0, 3), int)
    normals = None
    if level.normals is not None:
        normals = np.vstack([level.normals, np.tile([0.0, 0.0, 1.0], (len(ext), 1))])
        if full.normals is not None:
            normals[base:] = np.asarray(full.normals, float)[ext]
    return TriMesh(points, np.vstack([np.asarray(level.faces), extra]).astype(np.int64),
                   normals)


def level_cells(mesh: TriMesh, triangles: float) -> float:
    """The clustering cell that leaves about ``triangles`` triangles of ``mesh``.

    A surface of area A cut by cubes of side h keeps about 2.5 A / h^2 triangles (measured
    on a noisy sphere of 1M triangles: 2.4-2.5 from 1k to 256k).
    """
    fn = face_normals(mesh.points, mesh.faces, normalize=False)
    area = 0.5 * float(np.linalg.norm(fn, axis=1).sum())
    return math.sqrt(2.5 * max(area, 1e-300) / max(triangles, 1.0))


def level_targets(triangles: int) -> list[int]:
    """The ladder's triangle targets for a mesh of ``triangles``: coarsest first, <= half."""
    out, t = [], float(COARSEST_TRIANGLES)
    while t <= triangles / 2.0:
        out.append(int(t))
        t *= LEVEL_STEP
    return out


def mesh_level(mesh: TriMesh, cell: float, normals: str, feature_angle: float) -> TriMesh:
    """One preview level of a mesh file: clustered, normals by the object's strategy.

    ``normals``: the object's ``normals`` key. ``"file"`` carries the file's normals over
    (averaged per cluster); otherwise they are computed from the level's faces
    (angle-weighted, split at ``feature_angle``), as the full mesh's are.
    """
    keep = normals == "file" and mesh.normals is not None
    p, f, n = cluster_vertices(mesh.points, mesh.faces, cell, mesh.normals if keep else None)
    if len(f) == 0:
        raise ValueError(f"every triangle collapsed in cubes of {cell:.3g}")
    level = TriMesh(p, f, n)
    if not keep:
        level = compute_normals(level, "angle", feature_angle)
    return keep_bounds(level, mesh)


class FrameTimes:
    """Measured frame times by the triangles drawn, and the prediction for other counts.

    A count's measured time is the median of its last :data:`SAMPLES_KEPT` frames. A
    count not measured is predicted from the measured ones: between two of them by
    straight-line interpolation; from one alone in proportion (its time per triangle:
    what the full frames give before any preview was drawn); below or above all of them
    along the line through the nearest two (below: never less than in proportion to the
    smallest, as a frame cannot cost less than nothing for its fixed part).
    """

    def __init__(self):
        self._samples: dict[int, deque] = {}
        self._overhead: deque = deque(maxlen=OVERHEAD_KEPT)

    def add_overhead(self, ms: float) -> None:
        """Record the part of one drag frame's interval that was not its render (ms)."""
        if ms >= 0.0:
            self._overhead.append(float(ms))

    def overhead(self) -> float | None:
        """The median time a drag frame spends outside its render (None: none measured)."""
        return statistics.median(self._overhead) if self._overhead else None

    def add(self, triangles: int, ms: float) -> None:
        """Record one frame of ``triangles`` that took ``ms`` milliseconds."""
        n = int(triangles)
        if n <= 0 or not ms > 0.0:
            return
        q = self._samples.pop(n, None) or deque(maxlen=SAMPLES_KEPT)
        q.append(float(ms))
        self._samples[n] = q  # the most recent last
        while len(self._samples) > COUNTS_KEPT:
            self._samples.pop(next(iter(self._samples)))

    def clear(self) -> None:
        """Forget every frame."""
        self._samples.clear()
        self._overhead.clear()

    def measured(self, triangles: int) -> float | None:
        """The median of the frames recorded at exactly ``triangles`` (None: none)."""
        q = self._samples.get(int(triangles))
        return statistics.median(q) if q else None

    def predict(self, triangles: int) -> float | None:
        """The frame time (ms) expected for ``triangles``; None before any frame."""
        n = int(triangles)
        got = self.measured(n)
        if got is not None:
            return got
        pts = sorted((m, statistics.median(q)) for m, q in self._samples.items())
        if not pts:
            return None
        if len(pts) == 1:
            m, t = pts[0]
            return t * n / m
        below = [pt for pt in pts if pt[0] < n]
        above = [pt for pt in pts if pt[0] > n]
        if below and above:
            (n0, t0), (n1, t1) = below[-1], above[0]
            return t0 + (t1 - t0) * (n - n0) / (n1 - n0)
        if above:  # coarser than every measured count
            (n0, t0), (n1, t1) = above[0], above[1]
            slope = max(0.0, (t1 - t0) / (n1 - n0))
            return max(t0 * n / n0, t0 - slope * (n0 - n))
        (n0, t0), (n1, t1) = below[-2], below[-1]
        return t1 + max(0.0, (t1 - t0) / (n1 - n0)) * (n - n1)


class PreviewLOD:
    """The preview levels of one :class:`~vislight.rendering.scene_view.SceneView`, and the swap.

    A level of the scene is one index into every object's ladder: object ``i`` draws
    ``ladders[i][min(level, last)]`` (an analytic shape has one level, a small object none
    and is drawn in full).

    Parameters
    ----------
    view : SceneView
        The view whose objects get previews.
    budget : int
        Scenes with more triangles than this get previews built.
    times : FrameTimes, optional
        The frame times measured in this view (the owner records every frame:
        :meth:`record`); kept across scenes by the owner.
    target_s : float
        The frame interval a drag aims at (:data:`FRAME_TARGET_S`): the render may take
        what the measured overhead leaves of it (:attr:`budget_ms`).
    """

    def __init__(self, view, budget: int = TRIANGLE_BUDGET, times: FrameTimes | None = None,
                 target_s: float = FRAME_TARGET_S):
        self.view = view
        self.budget = int(budget)
        self.times = times if times is not None else FrameTimes()
        self.frame_ms = 1e3 * float(target_s)
        #: object index -> its levels built so far (vtkPolyData), coarsest first
        self.ladders: dict[int, list] = {}
        #: object index -> how many levels it will have
        self.planned: dict[int, int] = {}
        #: object index -> seconds each level took to build (clustering and normals)
        self.build_s: dict[int, list[float]] = {}
        self.level: int | None = None  # the level drawn now (None: the full meshes)
        self._mappers: dict[int, object] = {}  # object index -> its preview mapper
        self._threads: list[threading.Thread] = []
        self._cancel = threading.Event()
        self.active = False

    @property
    def needed(self) -> bool:
        """Whether the view draws more triangles than the budget (previews are built)."""
        return self.view.triangles > self.budget

    @property
    def previews(self) -> dict[int, object]:
        """Object index -> the level drawn now (or the coarsest built, when none is)."""
        k = self.level if self.level is not None else 0
        return {i: lad[min(k, len(lad) - 1)] for i, lad in self.ladders.items() if lad}

    def prepare(self, background: bool = True) -> None:
        """Plan the ladders and build them: analytic ones now, mesh files in a thread."""
        from vislight.rendering.scene_view import object_mesh, to_polydata

        view, scene = self.view, self.view.scene
        if view.triangles <= self.budget:
            return
        jobs = []
        for oa in view.objects:
            obj = scene.objects[oa.index]
            if oa.index in self.planned:
                continue
            if obj.shape != "mesh":
                if oa.mesh.n_faces <= COARSEST_TRIANGLES * LEVEL_STEP:
                    continue  # small: drawn in full
                res = preview_resolution(scene, oa.index)
                if res < (oa.resolution or res + 1):
                    mesh = object_mesh(obj, view.base_dir, res)
                    self.ladders[oa.index] = [to_polydata(mesh)]
                    self.planned[oa.index] = 1
                continue
            targets = level_targets(oa.mesh.n_faces)
            if targets:
                self.ladders[oa.index] = []
                self.planned[oa.index] = len(targets)
                self.build_s[oa.index] = []
                jobs.append((oa.index, oa.mesh, targets, obj.normals, obj.feature_angle))
        if not jobs:
            return

        def work(jobs=jobs, cancel=self._cancel):
            cells = {i: level_cells(mesh, targets[0]) for i, mesh, targets, _n, _a in jobs}
            # coarsest first over the whole scene: level 0 of every object, then level 1...
            for k in range(max(len(j[2]) for j in jobs)):
                for i, mesh, targets, normals, angle in jobs:
                    if k >= len(targets) or cancel.is_set():
                        continue
                    t0 = time.perf_counter()
                    cell = cells[i] * math.sqrt(targets[0] / targets[k])
                    try:
                        level = mesh_level(mesh, cell, normals, angle)
                    except (ValueError, IndexError, MemoryError) as exc:
                        # a level that cannot be made: the ones built so far are all
                        LOG.warning("object %d: preview level %d not built (%s)", i, k, exc)
                        self.planned[i] = len(self.ladders[i])
                        targets[k:] = []
                        continue
                    self.build_s[i].append(time.perf_counter() - t0)
                    self.ladders[i].append(to_polydata(level))

        if background:
            t = threading.Thread(target=work, daemon=True, name="lod-ladders")
            t.start()
            self._threads.append(t)
        else:
            work()

    def cancel(self) -> None:
        """Stop building (the scene changed: these levels show a stale shape)."""
        self._cancel.set()

    def wait(self, timeout: float | None = None) -> None:
        """Wait for the background builds."""
        for t in self._threads:
            t.join(timeout)

    # -- choosing a level -----------------------------------------------------------------
    def _drawn(self, oa, level: int | None) -> int:
        lad = self.ladders.get(oa.index)
        if level is None or not lad:
            return oa.mesh.n_faces
        return lad[min(level, len(lad) - 1)].GetNumberOfCells()

    def ready_levels(self) -> int:
        """How many levels of the scene can be drawn now (every object's is built)."""
        ready = [len(lad) if len(lad) < self.planned[i] else math.inf
                 for i, lad in self.ladders.items()]
        if not ready:
            return 0
        count = max(self.planned.values()) if min(ready) == math.inf else min(ready)
        return int(count)

    def level_triangles(self, level: int | None) -> int:
        """Triangles drawn at ``level`` (None: the full meshes), over the visible objects."""
        return sum(self._drawn(oa, level) for oa, o in zip(self.view.objects,
                                                            self.view.scene.objects) if o.visible)

    @property
    def budget_ms(self) -> float:
        """The render time a drag frame may take (ms).

        :data:`HEADROOM` of the frame target less the overhead; before a drag measured it,
        ``1 -`` :data:`RENDER_SHARE` of the target.
        """
        overhead = self.times.overhead()
        if overhead is None:
            overhead = (1.0 - RENDER_SHARE) * self.frame_ms
        return max(0.0, HEADROOM * self.frame_ms - overhead)

    def choose(self) -> int | None:
        """The level a drag should draw now; None where the full meshes meet the budget.

        The finest ready level whose measured or predicted frame time
        (:meth:`FrameTimes.predict`) is within :attr:`budget_ms`, else the coarsest; None
        also when no level is ready.
        """
        count = self.ready_levels()
        if count == 0:
            return None
        budget = self.budget_ms
        full = self.times.predict(self.level_triangles(None))
        if full is not None and full <= budget:
            return None
        best = 0
        for k in range(count):
            t = self.times.predict(self.level_triangles(k))
            if t is not None and t <= budget:
                best = k
        return best

    def record(self, triangles: int, ms: float, interval_ms: float | None = None) -> None:
        """A frame of ``triangles`` took ``ms`` to render (the owner calls this every frame).

        ``interval_ms``: during a drag, the time since the previous frame of the drag ended
        (its render included); what is not render is the overhead, kept where it is less
        than a frame's target (longer: the user held the mouse still).
        """
        self.times.add(triangles, ms)
        if interval_ms is not None and 0.0 <= interval_ms - ms < self.frame_ms:
            self.times.add_overhead(interval_ms - ms)

    # -- the swap ---------------------------------------------------------------------------
    def _show(self, level: int) -> None:
        for oa in self.view.objects:
            lad = self.ladders.get(oa.index)
            if not lad:
                continue
            mapper = self._mappers.get(oa.index)
            if mapper is None:
                mapper = self._mappers[oa.index] = vtk.vtkPolyDataMapper()
                mapper.ScalarVisibilityOff()
                self.view.builds.watch(mapper)  # a program it built would be counted
            poly = lad[min(level, len(lad) - 1)]
            if mapper.GetInput() is not poly:
                mapper.SetInputData(poly)
            if oa.actor.GetMapper() is not mapper:
                oa.actor.SetMapper(mapper)
            self.active = True
        self.level = level

    def start(self) -> bool:
        """Draw the level :meth:`choose` picks; True if a preview is drawn now."""
        level = self.choose()
        if level is None:
            return self.active
        self._show(level)
        return self.active

    def adapt(self) -> bool:
        """During a drag, after a frame: move to the level chosen now; True if it changed.

        The full meshes are not brought back during a drag (their frame is the slow one).
        """
        if not self.active:
            return False
        level = self.choose()
        if level is None or level == self.level:
            return False
        self._show(level)
        return True

    def stop(self) -> None:
        """Draw the full meshes again (each actor gets its own mapper back)."""
        for oa in self.view.objects:
            if oa.actor.GetMapper() is not oa.mapper:
                oa.actor.SetMapper(oa.mapper)
        self.level = None
        self.active = False

    @property
    def preview_triangles(self) -> int:
        """Triangles drawn at the level drawn now (or the one :meth:`choose` picks)."""
        level = self.level if self.level is not None else self.choose()
        return self.level_triangles(0 if level is None else level)

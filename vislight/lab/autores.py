"""``resolution = "auto"``: the coarsest tessellation that meets the scene's tolerance.

For one object, with its shape, shading, material and view, the error against the exact
reference is *measured*, not modelled: the object is drawn alone through our shaders at a
reduced window size (the longer side at most :data:`PROBE_SIZE` pixels, the silhouette
band scaled with it; the mean and p99 of a per-pixel error are area statistics, so they
barely depend on the pixel count) and compared with the reference ray-cast once at that
size. The error counts the object's outline (``[quality] silhouettes = "counted"``, the
default: pixels the exact surface covers and the mesh does not, and the reverse, with the
band only either side of the exact outline); ``"banded"`` measures the lighting alone, on
the pixels both cover. The resolution ladder (:data:`LADDER`) is scanned from the
coarsest step up until one meets
``tolerance * margin``; then the segments between that step and the one below are
bisected down to neighbours, and the :data:`LOOK_BELOW` resolutions below the answer are
probed too (the error is not monotone in the resolution). Last, the choice is checked at
the window's own size and stepped up while it misses there (``confirm``). When no step
meets it (flat shading of a highlight never converges), the finest step is chosen and
``met`` is false.

Choices are cached by everything they depend on, so a scene view can call
:func:`choose_resolution` on every rebuild.
"""

from __future__ import annotations

import json
import time
from collections import OrderedDict
from dataclasses import dataclass, field

from vislight.core.errors import VislightError
from vislight.core.geometry import RESOLUTION_LADDER as LADDER

#: the longer side of the probe window, pixels
PROBE_SIZE = 400
#: the silhouette band of the metrics at the window's size, pixels
BAND = 2
#: aim this far below the tolerance on the probe (the full-size check corrects the rest)
MARGIN = 1.0
#: how many resolutions below the bisection's answer are probed too
LOOK_BELOW = 3

_CACHE: OrderedDict[str, Choice] = OrderedDict()
_CACHE_SIZE = 64


@dataclass(frozen=True)
class Choice:
    """What ``"auto"`` chose for one object, and why."""

    resolution: int
    error: float
    """The error reached on the probe, in 1/255 (the metric the scene asks for)."""
    metric: str
    tolerance: float
    met: bool
    """False when even the finest ladder step misses the tolerance."""
    triangles: int
    probe_size: tuple[int, int]
    tried: tuple[tuple[int, float], ...] = field(default_factory=tuple)
    """Every (resolution, error) measured, in order."""
    ms: float = 0.0
    silhouettes: str = "counted"
    """How the outline entered the error (``[quality] silhouettes``)."""

    def summary(self) -> str:
        """One line: what was chosen and the error reached."""
        verdict = "meets" if self.met else "MISSES"
        how = "" if self.silhouettes == "counted" else f" ({self.silhouettes})"
        return (f"resolution {self.resolution} ({self.triangles:,} triangles): {self.metric}"
                f"{how} error {self.error:.2f}/255 {verdict} the tolerance {self.tolerance:g} "
                f"({len(self.tried)} probes at {self.probe_size[0]}x{self.probe_size[1]}, "
                f"{self.ms:.0f} ms)")


def probe_size(scene, longest: int = PROBE_SIZE) -> tuple[int, int]:
    """The window size of the probe: the scene's, scaled down to ``longest`` pixels."""
    w, h = scene.window.size
    s = min(1.0, longest / max(w, h))
    return max(16, int(round(w * s))), max(16, int(round(h * s)))


def single_object_scene(scene, index: int, resolution=None, size=None):
    """The scene with only object ``index`` (visible), optionally re-sized / re-resolved."""
    from vislight.scene import parse_scene, scene_to_dict

    data = scene_to_dict(scene)
    obj = data["objects"][index]
    obj["visible"] = True
    if resolution is not None:
        obj["resolution"] = resolution
    data["objects"] = [obj]
    if size is not None:
        data.setdefault("window", {})["size"] = list(size)
    return parse_scene(data)


class ObjectProbe:
    """Measures one object's error at any resolution, against one reference.

    Parameters
    ----------
    scene : Scene
        The whole scene.
    index : int
        The object.
    size : (width, height), optional
        The probe window (default :func:`probe_size`; pass the window size for full size).
    """

    def __init__(self, scene, index: int, size=None, band: int | None = None):
        from vislight.core.reference import render_reference

        self.size = tuple(size or probe_size(scene))
        # the silhouette band scales with the probe, so that it leaves out the same part of
        # the object as the 2-pixel band does at the window's size
        scale = self.size[0] / scene.window.size[0]
        self.band = band if band is not None else max(1, int(round(BAND * scale)))
        self.metric = scene.quality.metric
        self.silhouettes = scene.quality.silhouettes
        first = LADDER[0]
        self.scene = single_object_scene(scene, index, first, self.size)
        self.reference = render_reference(self.scene)
        self._view = None

    def _ensure_view(self):
        if self._view is None:
            from vislight.rendering.scene_view import SceneView

            self._view = SceneView(self.scene)
        return self._view

    def error(self, resolution: int):
        """The :class:`~vislight.core.metrics.ErrorStats` and triangles at ``resolution``."""
        from vislight.core.metrics import error_stats, pixels_for
        from vislight.rendering.readback import read_frame
        from vislight.scene import apply_override

        view = self._ensure_view()
        view.set_scene(apply_override(self.scene, "objects.0.resolution", int(resolution)),
                       "objects.0.resolution")
        view.render()
        img, mask = read_frame(view.plotter.ren_win)
        where = pixels_for(mask, self.reference.mask, self.band, self.silhouettes)
        return error_stats(img, self.reference.image, where), view.triangles

    def close(self) -> None:
        """Release the probe's window."""
        if self._view is not None:
            self._view.close()
            self._view = None


def _cache_key(scene, index: int, size, margin: float) -> str:
    from vislight.scene import scene_to_dict

    single = scene_to_dict(single_object_scene(scene, index, "auto", size))
    return json.dumps([single, margin], sort_keys=True, default=str)


def _measure(probe, res: int, tried: list, tris: dict) -> float:
    """The probe's error at ``res`` (0 where it covers no pixel), noted in ``tried``/``tris``."""
    stats, n = probe.error(res)
    e = stats.metric(probe.metric) if stats.pixels else 0.0
    tried.append((res, e))
    tris[res] = n
    return e


def _confirm(scene, index: int, chosen: int, tol: float, tried: list, tris: dict):
    """Check ``chosen`` at the window's own size; step up until it meets ``tol`` there.

    The probe predicts the full-size error closely but not exactly (within about 2 % here;
    more where the outline counts, as its pixels fall differently at another size), and
    the search stops at the last resolution that meets the goal, so a full-size miss is a
    few resolutions away at most. The :data:`LOOK_BELOW` resolutions below the one that
    meets are checked at full size too (and again below any that meets): the probe may
    have missed where the full size meets. Returns (resolution, full-size error, met).
    """
    full = ObjectProbe(scene, index, tuple(scene.window.size))

    def err(r: int) -> float:
        return _measure(full, r, tried, tris)

    try:
        res = chosen
        while True:
            e = err(res)
            if e <= tol or res >= LADDER[-1]:
                break
            res += max(1, res // 32)
        if e > tol:
            return res, e, False
        r = res - 1
        while r >= max(LADDER[0], res - LOOK_BELOW):
            er = err(r)
            if er <= tol:
                res, e = r, er
            r -= 1
        return res, e, True
    finally:
        full.close()


def choose_resolution(scene, index: int, size=None, margin: float = MARGIN,
                      confirm: bool = True) -> Choice:
    """Choose the coarsest resolution of object ``index`` that meets ``[quality]``.

    Parameters
    ----------
    scene : Scene
        The scene (its ``[quality] tolerance`` and ``metric`` are the target).
    index : int
        The object; an analytic shape.
    size : (width, height), optional
        Probe window size (default: the window scaled to :data:`PROBE_SIZE`).
    margin : float
        Aim for ``tolerance * margin`` on the probe.
    confirm : bool
        Check the choice at the window's own size and step up while it misses there (one
        reference ray-cast at full size; the error is then the full-size one).

    Returns
    -------
    Choice
    """
    obj = scene.objects[index]
    if obj.shape == "mesh":
        raise VislightError('resolution = "auto" needs an analytic shape, not a mesh',
                            None, f"[[objects]][{index}].resolution")
    size = tuple(size or probe_size(scene))
    key = _cache_key(scene, index, size, margin) + str(confirm)
    if key in _CACHE:
        _CACHE.move_to_end(key)
        return _CACHE[key]
    t0 = time.perf_counter()
    tol = float(scene.quality.tolerance)
    goal = tol * margin
    probe = ObjectProbe(scene, index, size)
    tried: list[tuple[int, float]] = []
    tris: dict[int, int] = {}

    def err(res: int) -> float:
        return _measure(probe, res, tried, tris)

    try:
        if not probe.reference.mask.any():  # nothing of it in view: the coarsest will do
            chosen, chosen_err, met = LADDER[0], 0.0, True
            err(chosen)
        else:
            chosen, chosen_err, met = LADDER[-1], float("inf"), False
            below = None
            for res in LADDER:
                e = err(res)
                if e <= goal:
                    chosen, chosen_err, met = res, e, True
                    break
                below = res
                chosen_err = e
            if met and below is not None:
                lo, hi = below, chosen  # lo fails, hi meets: bisect to neighbours
                while hi - lo > 1:
                    mid = (lo + hi) // 2
                    e = err(mid)
                    if e <= goal:
                        hi, chosen, chosen_err = mid, mid, e
                    else:
                        lo = mid
            if met:
                # the error is not monotone in the resolution (the parity of the rings, where
                # the vertices fall under the highlight): look a few steps below the choice,
                # and again below any that meets
                known = dict(tried)
                res = chosen - 1
                while res >= max(LADDER[0], chosen - LOOK_BELOW):
                    e = known[res] if res in known else err(res)
                    if e <= goal:
                        chosen, chosen_err = res, e
                    res -= 1
            if met and confirm and tuple(size) != tuple(scene.window.size):
                chosen, chosen_err, met = _confirm(scene, index, chosen, tol, tried, tris)
    finally:
        probe.close()
    choice = Choice(
        resolution=int(chosen), error=float(chosen_err), metric=probe.metric, tolerance=tol,
        met=met, triangles=int(tris.get(chosen, 0)), probe_size=size, tried=tuple(tried),
        ms=(time.perf_counter() - t0) * 1e3, silhouettes=scene.quality.silhouettes,
    )
    _CACHE[key] = choice
    while len(_CACHE) > _CACHE_SIZE:
        _CACHE.popitem(last=False)
    return choice


def auto_choices(scene) -> list[dict]:
    """What ``resolution = "auto"`` chose for each such object (cached by the render)."""
    out = []
    for i, obj in enumerate(scene.objects):
        if obj.resolution == "auto" and obj.shape != "mesh":
            ch = choose_resolution(scene, i)
            out.append({"object": i, "resolution": ch.resolution, "error": round(ch.error, 3),
                        "metric": ch.metric, "silhouettes": ch.silhouettes,
                        "tolerance": ch.tolerance, "met": ch.met,
                        "triangles": ch.triangles, "summary": ch.summary()})
    return out


def auto_resolutions(scene, indices=None) -> dict[int, int]:
    """Choose every ``resolution = "auto"`` of the scene (or of the objects ``indices``).

    Returns
    -------
    dict
        Object index -> the chosen whole-number resolution, for :class:`SceneView`'s
        ``resolutions`` and :meth:`SceneView.set_resolution`. Indices the scene no longer
        has (an object deleted since it was marked stale) are skipped.
    """
    n = len(scene.objects)
    wanted = range(n) if indices is None else [i for i in indices if 0 <= i < n]
    return {
        i: choose_resolution(scene, i).resolution
        for i in wanted
        if scene.objects[i].resolution == "auto" and scene.objects[i].shape != "mesh"
    }


def resolve_scene(scene):
    """The scene with every ``resolution = "auto"`` replaced by its chosen whole number.

    The renderer draws whole-number resolutions only; the CLI and the GUI call this (or
    :func:`auto_resolutions`) before drawing.
    """
    chosen = auto_resolutions(scene)
    if not chosen:
        return scene
    objects = list(scene.objects)
    for i, res in chosen.items():
        objects[i] = objects[i].model_copy(update={"resolution": res})
    return scene.model_copy(update={"objects": objects})

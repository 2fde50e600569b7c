"""Normals arrows on a 1M-vertex mesh: frame time, build time and memory, side by side.

Measured in one run on this machine:

1. Frame time of the scene without arrows and with the default-density arrows
   (``[arrows] show = true``), the camera turning one degree every frame so the arrows
   are chosen again each frame, in three interleaved rounds (target: at most 1.5x).
2. Build time and memory of our arrows (candidates, priority order, first choice and the
   line polydata) against pyvista's ``mesh.glyph()`` over all points (target: at least
   10x lower). Each build runs in a fresh process; memory is the peak resident size
   sampled every millisecond, minus the size just before the build.

    .venv/bin/python benchmarks/bench_arrows.py [--resolution 1414] [--frames 4]

Resolution 1414 gives a UV sphere of 1,001,820 vertices and 1,996,568 triangles.
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import os
import statistics
import threading
import time

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

PAGE = os.sysconf("SC_PAGE_SIZE")


def rss() -> int:
    """Resident set size of this process in bytes."""
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * PAGE


class PeakRSS:
    """Samples the resident size every millisecond in a thread; ``peak - start`` on exit."""

    def __enter__(self):
        self.start = rss()
        self.peak = self.start
        self._stop = threading.Event()
        self._t = threading.Thread(target=self._run, daemon=True)
        self._t.start()
        return self

    def _run(self):
        while not self._stop.is_set():
            self.peak = max(self.peak, rss())
            time.sleep(0.001)

    def __exit__(self, *exc):
        self._stop.set()
        self._t.join()
        self.peak = max(self.peak, rss())
        self.delta = self.peak - self.start


def scene(resolution: int, show: bool):
    from vislight.scene import parse_scene

    return parse_scene({
        "window": {"size": [800, 600], "multisamples": 0},
        "arrows": {"show": show},
        "objects": [{"shape": "sphere", "radius": 0.5, "resolution": resolution}],
    })


def frames(resolution: int, n: int, rounds: int = 3) -> dict:
    """Median frame times without and with arrows (same process, same mesh, interleaved).

    The rounds alternate without/with so that a load change on a shared machine hits both.
    """
    from vislight.rendering.arrows import NormalArrows
    from vislight.rendering.scene_view import SceneView

    off, on = scene(resolution, False), scene(resolution, True)
    view = SceneView(off)
    cam = view.renderer.GetActiveCamera()
    out = {"n_points": view.objects[0].mesh.n_points, "n_faces": view.objects[0].mesh.n_faces}
    view.set_scene(on, "arrows.show")
    view.render()  # candidates are built on the first frame with arrows, then kept
    times = {"without": [], "with": []}
    counts, choice = [], []
    for _ in range(rounds):
        for label, sc in (("without", off), ("with", on)):
            view.set_scene(sc, "arrows.show")
            view.render()
            for _ in range(n):
                cam.Azimuth(1.0)
                times[label].append(view.render())
                if label == "with":
                    ov = NormalArrows.of(view)
                    counts.append(ov.count)
                    choice.append(ov.select_ms)
    out["without"] = statistics.median(times["without"])
    out["with"] = statistics.median(times["with"])
    out["arrows"] = int(statistics.median(counts))
    out["select_ms"] = statistics.median(choice)
    view.close()
    return out


def build_ours(resolution: int, q) -> None:
    from vislight.rendering.arrows import NormalArrows
    from vislight.rendering.scene_view import SceneView

    view = SceneView(scene(resolution, False))
    view.render()
    ov = NormalArrows.of(view)
    with PeakRSS() as mem:
        t0 = time.perf_counter()
        view.set_scene(scene(resolution, True), "arrows.show")
        ov.refresh()  # candidates + order + the first choice + the arrows polydata
        ms = (time.perf_counter() - t0) * 1e3
    q.put({"build_ms": ms, "mem_mb": mem.delta / 2**20, "arrows": ov.count})
    view.close()


def build_glyph(resolution: int, q) -> None:
    import pyvista as pv

    from vislight.core.geometry import sphere
    from vislight.rendering.scene_view import to_polydata

    poly = to_polydata(sphere(0.5, resolution))
    with PeakRSS() as mem:
        t0 = time.perf_counter()
        g = poly.glyph(orient="Normals", scale=False, factor=0.075, geom=pv.Arrow())
        ms = (time.perf_counter() - t0) * 1e3
    q.put({"build_ms": ms, "mem_mb": mem.delta / 2**20, "arrows": poly.n_points,
           "glyph_triangles": g.n_cells})


def in_process(fn, resolution: int) -> dict:
    ctx = mp.get_context("spawn")
    q = ctx.Queue()
    p = ctx.Process(target=fn, args=(resolution, q))
    p.start()
    out = q.get()
    p.join()
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--resolution", type=int, default=1414)
    ap.add_argument("--frames", type=int, default=4, help="frames per round (3 rounds)")
    args = ap.parse_args()
    f = frames(args.resolution, args.frames)
    print(f"mesh: {f['n_points']:,} vertices, {f['n_faces']:,} triangles; 800x600, MSAA 0")
    print(f"frame without arrows  {f['without']:8.1f} ms (median, camera turning 1 deg a frame)")
    print(f"frame with arrows     {f['with']:8.1f} ms  ({f['arrows']:,} arrows, choice "
          f"{f['select_ms']:.1f} ms per camera move)")
    print(f"frame ratio with/without: {f['with'] / f['without']:.2f}x  (target <= 1.5x)")
    ours = in_process(build_ours, args.resolution)
    glyph = in_process(build_glyph, args.resolution)
    print(f"build ours            {ours['build_ms']:8.1f} ms, {ours['mem_mb']:8.1f} MB "
          f"({ours['arrows']:,} arrows)")
    print(f"build mesh.glyph()    {glyph['build_ms']:8.1f} ms, {glyph['mem_mb']:8.1f} MB "
          f"({glyph['arrows']:,} arrows, {glyph['glyph_triangles']:,} triangles)")
    print(f"glyph/ours: build time {glyph['build_ms'] / ours['build_ms']:.1f}x, memory "
          f"{glyph['mem_mb'] / max(ours['mem_mb'], 1e-3):.1f}x  (target >= 10x)")


if __name__ == "__main__":
    main()

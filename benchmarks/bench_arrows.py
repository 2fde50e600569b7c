"""Normals arrows on a 1M-vertex mesh: frame time, build time and memory, side by side.

Measured in one run on this machine:

1. Frame time of the scene without arrows and with the default-density arrows
   (``[arrows] show = true``), the camera turning one degree every frame so the arrows
   are chosen again each frame (target: at most 1.5x).
2. Build time and memory of our arrows (candidates, priority order, first choice and the
   line polydata) against pyvista's ``mesh.glyph()`` over all points (target: at least
   10x lower). Each build runs in a fresh process; memory is the peak resident size
   sampled every millisecond, minus the size just before the build.

    .venv/bin/python benchmarks/bench_arrows.py [--resolution 1414] [--frames 8]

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


def frames(resolution: int, n: int) -> dict:
    """Median frame times without and with arrows (same process, same mesh)."""
    from vislight.render.arrows import NormalArrows
    from vislight.render.scene_view import SceneView

    view = SceneView(scene(resolution, False))
    cam = view.renderer.GetActiveCamera()
    out = {"n_points": view.objects[0].mesh.n_points, "n_faces": view.objects[0].mesh.n_faces}
    view.render()
    for label in ("without", "with", "without_again"):
        if label == "with":
            view.set_scene(scene(resolution, True), "arrows.show")
            view.render()  # candidates are built on the first frame with arrows
        if label == "without_again":
            view.set_scene(scene(resolution, False), "arrows.show")
            view.render()
        times = []
        for _ in range(n):
            cam.Azimuth(1.0)
            times.append(view.render())
        out[label] = statistics.median(times)
        if label == "with":
            ov = NormalArrows.of(view)
            out["arrows"] = ov.count
            out["select_ms"] = ov.select_ms
    view.close()
    return out


def build_ours(resolution: int, q) -> None:
    from vislight.render.arrows import NormalArrows
    from vislight.render.scene_view import SceneView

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

    from vislight.geometry import sphere
    from vislight.render.scene_view import to_polydata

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
    ap.add_argument("--frames", type=int, default=8)
    args = ap.parse_args()
    f = frames(args.resolution, args.frames)
    print(f"mesh: {f['n_points']:,} vertices, {f['n_faces']:,} triangles; 800x600, MSAA 0")
    base = 0.5 * (f["without"] + f["without_again"])
    print(f"frame without arrows  {f['without']:8.1f} ms (again after: {f['without_again']:.1f} ms)")
    print(f"frame with arrows     {f['with']:8.1f} ms  ({f['arrows']:,} arrows, choice "
          f"{f['select_ms']:.1f} ms per camera move)")
    print(f"frame ratio with/without: {f['with'] / base:.2f}x  (target <= 1.5x)")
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

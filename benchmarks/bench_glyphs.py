"""Glyph techniques for the normals arrows, measured side by side on this machine.

For N arrows on a sphere (800x600, MSAA 0): the build time (new arrows + first frame) and
the median frame time of ``vtkGlyph3D`` geometry, ``vtkGlyph3DMapper`` instancing and line
segments (``vislight.rendering.arrows.ArrowSet``). Prints one row per (N, technique) and the
ratios to the fastest.

    .venv/bin/python benchmarks/bench_glyphs.py [--counts 3000 30000 300000] [--frames 5]
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import numpy as np  # noqa: E402
import pyvista as pv  # noqa: E402

from vislight.rendering.arrows import TECHNIQUES, ArrowSet  # noqa: E402


def measure(technique: str, n: int, frames: int, size=(800, 600)) -> dict:
    rng = np.random.default_rng(1)
    d = rng.normal(size=(n, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    base = 0.5 * d
    pl = pv.Plotter(off_screen=True, window_size=list(size))
    pl.ren_win.SetMultiSamples(0)
    pl.camera_position = [(0.3, 0.4, 2.5), (0, 0, 0), (0, 1, 0)]
    aset = ArrowSet(technique)
    pl.renderer.AddActor(aset.actor)
    err = rng.uniform(0, 20, n)
    t0 = time.perf_counter()
    aset.set_arrows(base, d, np.array([[0.0, 0.0, -1.0]]), 0.08, err)
    aset.set_color(None, None, 20.0)
    pl.ren_win.Render()
    pl.ren_win.WaitForCompletion()
    build = (time.perf_counter() - t0) * 1e3
    times = []
    cam = pl.renderer.GetActiveCamera()
    for _ in range(frames):
        cam.Azimuth(1.0)
        t0 = time.perf_counter()
        pl.ren_win.Render()
        pl.ren_win.WaitForCompletion()
        times.append((time.perf_counter() - t0) * 1e3)
    pl.close()
    return {"technique": technique, "n": n, "build_ms": build, "frame_ms": statistics.median(times)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--counts", type=int, nargs="+", default=[3000, 30000, 300000])
    ap.add_argument("--frames", type=int, default=5)
    args = ap.parse_args()
    import vtk

    print(f"vtk {vtk.vtkVersion.GetVTKVersion()}; frames {args.frames}; 800x600 MSAA 0")
    print(f"{'arrows':>8} {'technique':>10} {'build ms':>9} {'frame ms':>9} {'build x':>8} {'frame x':>8}")
    for n in args.counts:
        rows = [measure(t, n, args.frames) for t in TECHNIQUES]
        bmin = min(r["build_ms"] for r in rows)
        fmin = min(r["frame_ms"] for r in rows)
        for r in rows:
            print(f"{n:>8} {r['technique']:>10} {r['build_ms']:>9.1f} {r['frame_ms']:>9.1f} "
                  f"{r['build_ms'] / bmin:>8.2f} {r['frame_ms'] / fmin:>8.2f}")


if __name__ == "__main__":
    main()

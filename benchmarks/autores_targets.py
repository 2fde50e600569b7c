"""resolution = "auto" against a full integer search, at the scenes' own window sizes.

Cases: every analytic object of every shipped scene, and every shape (sphere, cylinder,
cone, torus, plane) x every interpolation (flat, vertex, fragment) in the default scene.
For each: what "auto" chose (probed at the default reduced size) and how long it took; the
error of the full-size render at that resolution; and the true minimum: the resolution
with the fewest triangles that meets the tolerance at full size, by a full integer search.

The integer search covers every resolution from ``--below`` (default 0.55) times the
choice up to the choice, plus every ladder step below that (a ladder step that meets
the tolerance there would make the ratio > 3; it is flagged). The error is not monotone in
the resolution, so the search is exhaustive in that range, not a bisection.

Target: ratio (triangles of the choice / triangles of the true minimum) <= 1.10 for every
case, and every choice meets the tolerance at full size.

Run: .venv/bin/python benchmarks/autores_targets.py [--only shipped|matrix] [--below 0.55]
"""

from __future__ import annotations

import argparse
import math
import os
import time

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

from vislight.core.resources import SCENES_DIR  # noqa: E402
from vislight.lab.autores import LADDER, ObjectProbe, choose_resolution  # noqa: E402
from vislight.scene import apply_override, load_scene  # noqa: E402

SHAPES = ("sphere", "cylinder", "cone", "torus", "plane")
INTERPOLATIONS = ("flat", "vertex", "fragment")


def cases(only: str | None):
    """(name, scene, object index) for every case."""
    if only in (None, "shipped"):
        for path in sorted(SCENES_DIR.glob("*.toml")):
            scene = load_scene(path)
            for i, obj in enumerate(scene.objects):
                if obj.shape != "mesh":
                    yield f"{path.stem}[{i}]", scene, i
    if only in (None, "matrix"):
        base = load_scene(SCENES_DIR / "default.toml")
        for shape in SHAPES:
            for interp in INTERPOLATIONS:
                s = apply_override(base, "objects.0.shape", shape)
                s = apply_override(s, "shading.interpolation", interp)
                yield f"{shape}/{interp}", s, 0


def true_minimum(probe: ObjectProbe, metric: str, tol: float, chosen: int, below: float):
    """The (resolution, triangles, renders) of fewest triangles meeting ``tol`` at full size."""
    lo = max(3, int(math.floor(chosen * below)))
    candidates = sorted({r for r in LADDER if r < lo} | set(range(lo, chosen + 1)))
    best = None
    for res in candidates:
        stats, tris = probe.error(res)
        if stats.metric(metric) <= tol and (best is None or tris < best[1]):
            best = (res, tris)
    return best, len(candidates), lo


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", choices=("shipped", "matrix"))
    ap.add_argument("--below", type=float, default=0.55,
                    help="the exhaustive search starts at this fraction of the choice")
    args = ap.parse_args()
    print(f"{'case':24s} {'auto':>5s} {'tris':>7s} {'err(full)':>9s}      "
          f"{'min':>5s} {'tris':>7s} {'ratio':>6s} {'choose ms':>9s} {'probes':>6s}")
    worst, misses, t_start, choose_ms = 0.0, 0, time.perf_counter(), []
    for name, scene, i in cases(args.only):
        tol, metric = scene.quality.tolerance, scene.quality.metric
        choice = choose_resolution(scene, i)
        choose_ms.append(choice.ms)
        probe = ObjectProbe(scene, i, tuple(scene.window.size))
        try:
            stats, tris = probe.error(choice.resolution)
            best, _, lo = true_minimum(probe, metric, tol, choice.resolution, args.below)
        finally:
            probe.close()
        err = stats.metric(metric)
        ok = "ok" if err <= tol else "MISS"
        misses += err > tol
        if best is None:
            print(f"{name:24s} {choice.resolution:5d} {tris:7d} {err:9.3f} {ok:4s}  "
                  f"{'-':>5s} (nothing in the range meets it)")
            continue
        ratio = tris / best[1]
        worst = max(worst, ratio)
        flag = "  << below the searched range" if best[0] < lo else ""
        print(f"{name:24s} {choice.resolution:5d} {tris:7d} {err:9.3f} {ok:4s}  "
              f"{best[0]:5d} {best[1]:7d} {ratio:6.3f} {choice.ms:9.0f} "
              f"{len(choice.tried):6d}{flag}")
    ms = sorted(choose_ms[1:] or choose_ms)  # the first includes the EGL context and compiles
    print(f"worst ratio {worst:.3f} (target <= 1.10); {misses} full-size misses; "
          f"choose_resolution median {ms[len(ms) // 2]:.0f} ms, max {ms[-1]:.0f} ms "
          f"(first call excluded); total {time.perf_counter() - t_start:.0f} s")


if __name__ == "__main__":
    main()

"""resolution = "auto" on every shipped scene, at the scenes' own window sizes.

For each analytic object: what "auto" chose (probe at the default reduced size), the error
of the full-size render at that resolution, and the smallest ladder step that meets the
tolerance at full size (exhaustive from the coarsest), with the triangle ratio.

Run: .venv/bin/python benchmarks/autores_targets.py
"""

from __future__ import annotations

import os

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

from vislight.core.resources import SCENES_DIR  # noqa: E402
from vislight.lab.autores import LADDER, ObjectProbe, choose_resolution  # noqa: E402
from vislight.scene import load_scene  # noqa: E402


def main() -> None:
    print(f"{'scene':24s} obj  auto  tris    err(full)  ladder-min tris   ratio  choice ms")
    for path in sorted(SCENES_DIR.glob("*.toml")):
        scene = load_scene(path)
        tol, metric = scene.quality.tolerance, scene.quality.metric
        for i, obj in enumerate(scene.objects):
            if obj.shape == "mesh":
                continue
            choice = choose_resolution(scene, i)
            probe = ObjectProbe(scene, i, tuple(scene.window.size))
            try:
                stats, tris = probe.error(choice.resolution)
                best = None
                for res in LADDER:
                    s, n = probe.error(res)
                    if s.metric(metric) <= tol:
                        best = (res, n)
                        break
            finally:
                probe.close()
            ratio = f"{tris / best[1]:.2f}" if best else "n/a"
            ok = "ok" if stats.metric(metric) <= tol else "MISS"
            print(f"{path.stem:24s} {i:3d} {choice.resolution:5d} {tris:7d}  "
                  f"{stats.metric(metric):6.3f} {ok:4s}  {str(best[0] if best else '-'):>5s} "
                  f"{best[1] if best else 0:7d}  {ratio:>5s}  {choice.ms:8.0f}")


if __name__ == "__main__":
    main()

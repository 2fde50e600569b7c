"""Time the exact reference renderer: the 800x600 default (single-sphere) scene, and others.

Run: .venv/bin/python benchmarks/reference_speed.py
"""

from __future__ import annotations

import statistics
import time

from vislight.core.reference import render_reference
from vislight.core.resources import SCENES_DIR
from vislight.scene import load_scene, parse_scene


def median_ms(scene, runs: int = 5) -> float:
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        render_reference(scene)
        times.append((time.perf_counter() - t0) * 1e3)
    return statistics.median(times)


def main() -> None:
    cases = {f"{p.stem} {tuple(load_scene(p).window.size)}": load_scene(p)
             for p in sorted(SCENES_DIR.glob("*.toml"))}
    cases["torus (800, 600)"] = parse_scene(
        {"objects": [{"shape": "torus", "radius": 0.5, "tube_radius": 0.2}],
         "camera": {"position": [0.3, 1.5, 2.0]}})
    for name, scene in cases.items():
        try:
            ms = median_ms(scene)
        except Exception as exc:  # a mesh scene has no reference
            print(f"{name:40s} skipped: {exc}")
            continue
        print(f"{name:40s} {ms:8.1f} ms (median of 5)")


if __name__ == "__main__":
    main()

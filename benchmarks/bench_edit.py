"""Per-edit time: from a panel's ``doc.set`` to the uniforms uploaded, by change kind.

The main window (1400x900, the default scene, normals arrows on) takes ``--edits`` edits of
each kind, alternating two values as a slider drag does; each edit is timed from the
document's ``set`` until it returns (validation, commit, every listener: the view's
uniforms, the arrows, the panels, the labels). The render that follows is not counted (it is
coalesced into the next turn of the event loop, and its cost is the shader's, measured by
``bench_shader.py``). Printed per kind: median and 90th percentile in milliseconds, and the
part of it that is validating the new scene alone (``apply_override``).

    xvfb-run -a -s "-noreset -screen 0 1600x1000x24" .venv/bin/python benchmarks/bench_edit.py \
        [--edits 60]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

#: kind -> (key, value a, value b)
EDITS = {
    "material": ("objects.0.material.shininess", 30.0, 60.0),
    "lights": ("lights.0.position", [3.0, 3.0, 4.0], [2.0, 3.0, 4.0]),
    "shading": ("shading.model", "blinn-phong", "phong"),
    "transform": ("objects.0.transform.scale", [1.0, 1.5, 1.0], [1.0, 1.0, 1.0]),
    "geometry": ("objects.0.radius", 1.1, 1.0),
}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--edits", type=int, default=60)
    args = ap.parse_args()

    from PySide6 import QtCore

    from ui.app import application, make_window
    from vislight.scene.load import apply_override

    app = application()
    settings = QtCore.QSettings(str(Path("/tmp") / "bench_edit.ini"),
                                QtCore.QSettings.Format.IniFormat)
    settings.clear()
    win = make_window(None, (1400, 900), settings)
    win.show()
    app.processEvents()
    win.viewport.render_now()
    doc = win.doc
    doc.set("arrows.show", True)
    app.processEvents()
    win.viewport.render_now()
    print(f"{'kind':10s} {'key':32s} {'median ms':>10s} {'p90 ms':>8s} {'validate ms':>12s}")
    for kind, (key, a, b) in EDITS.items():
        times, valid = [], []
        for n in range(args.edits):
            value = a if n % 2 == 0 else b
            scene = doc.scene
            t0 = time.perf_counter()
            apply_override(scene, key, value, file="bench")
            valid.append((time.perf_counter() - t0) * 1e3)
            t0 = time.perf_counter()
            doc.set(key, value)
            times.append((time.perf_counter() - t0) * 1e3)
            app.processEvents()  # the coalesced render, not timed
        times.sort()
        print(f"{kind:10s} {key:32s} {statistics.median(times):10.2f} "
              f"{times[int(0.9 * (len(times) - 1))]:8.2f} {statistics.median(valid):12.2f}")
    win.doc.mark_clean()
    win.close()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

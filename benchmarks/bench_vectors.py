"""The Vectors dock's redraw: how long the figure of a probed point takes.

The window at 1400x900 on the default scene, a point probed; then ``--rounds`` times each:

1. the diagram's own work: ``redraw()`` (the figure from the probe's result, the caption)
   and the canvas painted into a pixmap (``grab``), at the dock's size and floating at
   700x520;
2. a light edit to its figure: ``doc.set("lights.0.position", ...)``, the probe lighting
   the point again, the figure and caption redrawn, until the event loop is idle (the 3D
   frame included), and its parts: the probe's re-evaluation with and without its arrows,
   the same edit with nothing probed;
3. one turn of the event loop after ``update()`` of the canvas, beside the same for the
   status bar's frame label: what showing any widget's change costs in this window (Qt
   composites the window with the 3D view's GL surface).

Target: the diagram's own redraw under 20 ms.

    xvfb-run -a -s "-noreset -screen 0 1600x1000x24" .venv/bin/python benchmarks/bench_vectors.py
"""

from __future__ import annotations

import argparse
import statistics
import time

from PySide6 import QtCore, QtWidgets
from vislight_ui.app import application, make_window

from vislight.core.resources import SCENES_DIR


def _ms(fn, rounds: int) -> tuple[float, float]:
    out = []
    for k in range(rounds):
        t = time.perf_counter()
        fn(k)
        out.append((time.perf_counter() - t) * 1e3)
    return statistics.median(out), max(out)


def main() -> int:
    """Print the medians and maxima (ms)."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=40)
    args = ap.parse_args()
    app = application()
    settings = QtCore.QSettings(QtCore.QSettings.Format.IniFormat,
                                QtCore.QSettings.Scope.UserScope, "vislight", "bench-vectors")
    settings.clear()
    win = make_window(str(SCENES_DIR / "default.toml"), (1400, 900), settings)
    win.show()
    app.processEvents()
    win.render_all()
    w, h = win.viewport.interactor.ren_win.GetSize()
    win.probe.pick(int(w * 0.56), int(h * 0.6))
    win.docks["Vectors"].raise_()
    for _ in range(5):
        app.processEvents()
    vec, canvas = win.vectors, win.vectors.canvas
    idle = QtCore.QEventLoop.ProcessEventsFlag.AllEvents

    def own(_k):
        vec.redraw()
        canvas.grab()

    def light(k):
        win.doc.set("lights.0.position", [2.0 + 0.01 * k, 2.0, 3.0])
        app.processEvents(idle)

    def shown(widget_update):
        def f(_k):
            widget_update()
            app.processEvents(idle)
        return f

    rows = [(f"redraw + paint, docked {canvas.width()}x{canvas.height()}", _ms(own, args.rounds))]
    paints = []
    for _ in range(args.rounds):
        canvas.grab()
        paints.append(canvas.paint_ms)
    rows.append(("  of which the paint", (statistics.median(paints), max(paints))))
    rows.append(("a light edit to its figure (probe, figure, caption, idle)",
                 _ms(light, args.rounds)))
    rows.append(("  the probe lighting the point again, its arrows redrawn",
                 _ms(lambda _k: win.probe._evaluate(arrows=True), args.rounds)))
    rows.append(("  the same without arrows",
                 _ms(lambda _k: win.probe._evaluate(arrows=False), args.rounds)))
    picked, win.probe.result = win.probe.result, None  # nothing probed: nothing relit
    rows.append(("the light edit with no point probed (the rest of the window)",
                 _ms(light, args.rounds)))
    win.probe.result = picked
    rows.append(("event-loop turn after canvas.update()", _ms(shown(canvas.update), args.rounds)))
    rows.append(("event-loop turn after the status label's setText",
                 _ms(shown(lambda: win.frame_label.setText(f"{time.time():.6f}")), args.rounds)))
    dock = win.docks["Vectors"]
    dock.setFloating(True)
    dock.resize(700, 520)
    for _ in range(10):
        app.processEvents()
    rows.append((f"redraw + paint, floating {canvas.width()}x{canvas.height()}",
                 _ms(own, args.rounds)))
    print(f"{'':58} median ms   max ms")
    for name, (med, mx) in rows:
        print(f"{name:58} {med:9.2f} {mx:8.2f}")
    win.doc.mark_clean()
    win.close()
    QtWidgets.QApplication.processEvents()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

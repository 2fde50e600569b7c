"""GUI speed: slider-drag frame rate, and cold start against the import time.

1. Slider drag: the default window (1400x900) on a 100k-triangle sphere; the shininess
   slider is moved as a user's drag would (one value per mouse event, ``--events`` of them,
   each followed by one turn of the event loop, where the coalesced render runs). Printed:
   frames per second of wall time, edits per frame, and the time an edit takes before the
   render (validation, uniforms, panel refreshes). Target: >= 10 fps.
2. Drag with the coarser level of detail (issue 17): a camera drag in the view (real Qt
   mouse events: press, ``--moves`` moves, release) on a sphere of about 1M and 5M
   triangles (``--lod-triangles``), with the preview on (``lab.lod.TRIANGLE_BUDGET``) and
   off (budget above the scene), side by side; printed: fps while dragging, triangles drawn,
   the ratio, the status bar's text, and how long after the release the full mesh is back.
   Target: >= 15 fps with the preview. ``--screenshot PNG`` grabs the window mid-drag.
3. Cold start: a fresh Python process to the first rendered frame of the main window,
   against a fresh process that only imports pyvista, PySide6 (QtWidgets) and pyvistaqt;
   alternating runs, medians. Target: ratio <= 2.

    xvfb-run -a -s "-noreset -screen 0 1600x1000x24" .venv/bin/python benchmarks/bench_gui.py \
        [--events 120] [--resolution 318] [--starts 3] [--only drag|lod|start]
        [--lod-triangles 1000000,5000000] [--moves 40] [--screenshot PNG]
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]

IMPORT_ONLY = "import pyvista, pyvistaqt; from PySide6 import QtWidgets; import os; os._exit(0)"
FIRST_FRAME = (
    "import os, sys\n"
    "from ui.app import application, make_window\n"
    "from PySide6 import QtCore\n"
    "app = application()\n"
    "s = QtCore.QSettings(sys.argv[1], QtCore.QSettings.Format.IniFormat)\n"
    "win = make_window(None, (1400, 900), s)\n"
    "win.show()\n"
    "app.processEvents()\n"
    "win.viewport.render_now()\n"
    "assert win.viewport.render_count > 0\n"
    "os._exit(0)\n"
)


def timed_process(code: str, *args: str) -> float:
    """Wall time of a fresh Python process running ``code``, in seconds."""
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-c", code, *args], check=True, cwd=ROOT,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def cold_start(starts: int, settings: str) -> tuple[float, float]:
    """Median seconds: (import only, start to first frame), alternating runs."""
    imp, gui = [], []
    timed_process(IMPORT_ONLY)  # warm the disk cache for both
    for _ in range(starts):
        imp.append(timed_process(IMPORT_ONLY))
        gui.append(timed_process(FIRST_FRAME, settings))
    return statistics.median(imp), statistics.median(gui)


def bare_render(size: tuple[int, int], resolution: int, frames: int = 10) -> float:
    """Median ms of a bare offscreen SceneView frame (no Qt) after a uniform change."""
    from vislight.rendering.scene_view import SceneView
    from vislight.scene import parse_scene
    from vislight.scene.load import apply_override

    view = SceneView(parse_scene({"window": {"size": list(size)},
                                  "objects": [{"shape": "sphere", "resolution": resolution}]}))
    view.render()
    times = []
    for i in range(frames):
        view.set_scene(apply_override(view.scene, "objects.0.material.shininess", 10.0 + i),
                       "objects.0.material")
        times.append(view.render())
    view.close()
    return statistics.median(times)


def slider_drag(events: int, resolution: int, size=(1400, 900)) -> dict:
    """Drag the shininess slider over ``events`` values; frames, wall time, edit cost."""
    from PySide6 import QtCore
    from vislight_ui.app import application
    from vislight_ui.main_window import QtMainWindow

    from vislight.scene import SceneDocument, parse_scene

    app = application()
    scene = parse_scene({"objects": [{"shape": "sphere", "resolution": resolution}]})
    settings = QtCore.QSettings(str(ROOT / ".bench_gui_settings.ini"),
                                QtCore.QSettings.Format.IniFormat)
    settings.clear()
    win = QtMainWindow(SceneDocument(scene), settings=settings)
    win.resize(*size)
    win.show()
    for _ in range(10):
        app.processEvents()
    win.render_all()
    vp = win.viewport
    slider = win.material_panel.shininess
    w, h = vp.interactor.ren_win.GetSize()
    values = [10.0 * (1.02 ** i) for i in range(events)]
    slider.drag_started.emit()
    frames0 = vp.render_count
    edit_s = 0.0
    t0 = time.perf_counter()
    for v in values:
        te = time.perf_counter()
        slider.box.setValue(v)  # what a drag tick does: spin box + slider + doc.set
        edit_s += time.perf_counter() - te
        app.processEvents()  # the event loop turn: the coalesced render runs here
    wall = time.perf_counter() - t0
    slider.drag_finished.emit()
    frames = vp.render_count - frames0
    out = {
        "size": size, "view_size": (w, h),
        "triangles": vp.view.triangles, "view": f"{w}x{h}", "events": events,
        "frames": frames, "wall_s": wall, "fps": frames / wall,
        "edit_ms": 1e3 * edit_s / events, "frame_ms": statistics.median(list(
            win.metrics_panel.frames)), "builds": vp.view.builds.builds,
        "undo_steps": len(win.doc._undo),
    }
    win.close()
    (ROOT / ".bench_gui_settings.ini").unlink(missing_ok=True)
    return out


def big_scene(triangles: int) -> dict:
    """Spheres with about ``triangles`` triangles in all (n segments: n(n-1) triangles).

    A scene's resolution stops at 2048 segments (4.19M triangles): above, two or more
    spheres side by side share the count.
    """
    k = 1
    while triangles / k > 2048 * 2047:
        k += 1
    res = int(round(0.5 + (0.25 + triangles / k) ** 0.5))
    xs = [0.0] if k == 1 else list(np.linspace(-0.6, 0.6, k))
    return {"objects": [{"shape": "sphere", "resolution": res, "radius": 0.5 if k == 1 else 0.4,
                         "center": [float(x), 0.0, 0.0]} for x in xs]}


def camera_drag(scene_dict: dict, moves: int, preview: bool, size=(1400, 900),
                screenshot: str | None = None) -> dict:
    """A left-button camera drag with real mouse events; fps, triangles, release delay."""
    from PySide6 import QtCore, QtGui, QtWidgets
    from PySide6.QtTest import QTest
    from vislight_ui.app import application
    from vislight_ui.main_window import QtMainWindow

    from vislight.scene import SceneDocument, parse_scene

    app = application()
    scene = parse_scene(scene_dict)
    ini = ROOT / ".bench_gui_lod.ini"
    settings = QtCore.QSettings(str(ini), QtCore.QSettings.Format.IniFormat)
    settings.clear()
    win = QtMainWindow(SceneDocument(scene), settings=settings)
    win.resize(*size)
    win.show()
    for _ in range(10):
        app.processEvents()
    vp = win.viewport
    t0 = time.perf_counter()
    vp.lod.wait()  # the previews (built at the first event-loop turn)
    if not preview:
        vp.lod.budget = 10 ** 15  # the scene is "below" it: no preview
    win.render_all()
    full_ms = vp.last_ms
    prep_s = time.perf_counter() - t0
    widget = vp.interactor
    c = widget.rect().center()
    left, none = QtCore.Qt.MouseButton.LeftButton, QtCore.Qt.KeyboardModifier.NoModifier
    QTest.mousePress(widget, left, none, c)
    app.processEvents()
    frames0, t0 = vp.render_count, time.perf_counter()
    drawn, label = vp.drawn_triangles, ""
    for k in range(1, moves + 1):
        pos = QtCore.QPointF(c.x() + 4 * k, c.y() + (k % 7))
        QtWidgets.QApplication.sendEvent(widget, QtGui.QMouseEvent(
            QtCore.QEvent.Type.MouseMove, pos, widget.mapToGlobal(pos),
            QtCore.Qt.MouseButton.NoButton, left, none))
        app.processEvents()
        if k == moves // 2:
            drawn, label = vp.drawn_triangles, win.frame_label.text()
            if screenshot:
                win.grab().save(screenshot)
    wall = time.perf_counter() - t0
    frames = vp.render_count - frames0
    QTest.mouseRelease(widget, left, none, QtCore.QPoint(c.x() + 4 * moves, c.y()))
    t_rel = time.perf_counter()
    full = vp.view.triangles
    while vp.previewing and time.perf_counter() - t_rel < 5.0:
        app.processEvents()
    back_s = (vp.preview_stopped_at - t_rel) if preview else 0.0
    shown_s = time.perf_counter() - t_rel
    out = {"triangles": full, "drawn": drawn, "frames": frames, "wall_s": wall,
           "fps": frames / wall, "label": " ".join(label.split()), "back_s": back_s,
           "shown_s": shown_s, "full_ms": full_ms, "prep_s": prep_s,
           "back_full": vp.drawn_triangles == full}
    win.doc.mark_clean()
    win.close()
    ini.unlink(missing_ok=True)
    return out


def lod_report(sizes: list[int], moves: int, screenshot: str | None) -> None:
    """Preview on against off, side by side, per size."""
    for n in sizes:
        scene = big_scene(n)
        on = camera_drag(scene, moves, True, screenshot=screenshot if n == sizes[0] else None)
        off = camera_drag(scene, moves, False)
        print(f"camera drag, {len(scene['objects'])} sphere(s), {on['triangles']:,} triangles, "
              f"window 1400x900, {moves} moves: preview on {on['fps']:.1f} fps "
              f"({on['drawn']:,} triangles drawn, "
              f"status bar '{on['label']}'), off {off['fps']:.1f} fps "
              f"({off['drawn']:,} drawn): ratio {on['fps'] / off['fps']:.2f} (target >= 15 fps "
              f"with the preview); full mesh back {1e3 * on['back_s']:.0f} ms after the release "
              f"({'yes' if on['back_full'] else 'NO'}), its frame drawn by "
              f"{1e3 * on['shown_s']:.0f} ms; a full frame {on['full_ms']:.0f} ms; previews "
              f"ready {on['prep_s']:.1f} s after the window")


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--events", type=int, default=120)
    p.add_argument("--resolution", type=int, default=318, help="sphere segments (318: 100k)")
    p.add_argument("--starts", type=int, default=3)
    p.add_argument("--sizes", default="1400x900,1000x600",
                   help="main window sizes to drag in (the first is the default window)")
    p.add_argument("--only", choices=("drag", "lod", "start"), help="one part only")
    p.add_argument("--lod-triangles", default="1000000,5000000",
                   help="sphere sizes for the preview drag (comma-separated)")
    p.add_argument("--moves", type=int, default=40, help="mouse moves of the camera drag")
    p.add_argument("--screenshot", help="PNG of the window mid-drag (preview, first size)")
    a = p.parse_args()
    if not os.environ.get("DISPLAY"):
        print("needs an X display: run under xvfb-run", file=sys.stderr)
        return 2
    if a.only in (None, "lod"):
        lod_report([int(v) for v in a.lod_triangles.split(",")], a.moves, a.screenshot)
    for text in a.sizes.split(",") if a.only in (None, "drag") else []:
        size = tuple(int(v) for v in text.split("x"))
        d = slider_drag(a.events, a.resolution, size)
        bare = bare_render(d["view_size"], a.resolution)
        print(f"slider drag, window {text}: {d['triangles']:,} triangles, view {d['view']}, "
              f"{d['events']} events -> {d['frames']} frames in {d['wall_s']:.2f} s = "
              f"{d['fps']:.1f} fps (target >= 10); per frame {1e3 / d['fps']:.0f} ms, of it "
              f"render {d['frame_ms']:.0f} ms and edit {d['edit_ms']:.1f} ms; the same frame "
              f"offscreen without Qt {bare:.0f} ms (= {1e3 / bare:.1f} fps at best); "
              f"shader builds {d['builds']}; undo steps after the drag {d['undo_steps']}")
    if a.only not in (None, "start"):
        return 0
    imp, gui = cold_start(a.starts, str(ROOT / ".bench_gui_start.ini"))
    (ROOT / ".bench_gui_start.ini").unlink(missing_ok=True)
    print(f"cold start: import pyvista+PySide6+pyvistaqt {imp:.2f} s, start to first frame "
          f"{gui:.2f} s, ratio {gui / imp:.2f} (target <= 2.00; medians of {a.starts})")
    return 0


if __name__ == "__main__":
    sys.exit(main())

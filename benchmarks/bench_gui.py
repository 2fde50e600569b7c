"""GUI speed: slider-drag frame rate, and cold start against the import time.

1. Slider drag: the default window (1400x900) on a 100k-triangle sphere; the shininess
   slider is moved as a user's drag would (one value per mouse event, ``--events`` of them,
   each followed by one turn of the event loop, where the coalesced render runs). Printed:
   frames per second of wall time, edits per frame, and the time an edit takes before the
   render (validation, uniforms, panel refreshes). Target: >= 10 fps.
2. Drag a loaded mesh with the coarser level of detail (issues 17, 26): binary PLY files of
   about 1M and 5M triangles (``--lod-triangles``; a noisy sphere written with numpy into
   ``--mesh-dir``, default /tmp) are opened in the main window and the camera is dragged
   with real Qt mouse events (press, a move per event-loop turn for ``--drag-s`` seconds,
   release). Two policies, same run, alternating: *before*, the fixed budget of issue 17
   (one ``vtkQuadricDecimation`` copy of 200,000 triangles, full mesh 100 ms after the
   release) and *after*, the levels sized by the measured frame time
   (``lab.lod.PreviewLOD``), then the same view dragged with the mesh hidden (the ceiling:
   the rest of a frame, Qt composing the window). Printed per run: fps while dragging, the
   triangles drawn (the levels the drag used), the median render time, the time from the
   release to the end of the first full frame (and whether that frame was the first after
   the release), how long each preview level took to build and the event loop's longest wait
   while it was built (a 10 ms timer: a build that holds the GIL shows here), and the load
   average; before them, each level's clustering against ``vtkQuadricClustering`` (time, and
   the longest wait of a thread beside it). Target: >= 15 fps. ``--screenshot PNG`` grabs
   the window mid-drag (after, first size).
3. Cold start: a fresh Python process to the first rendered frame of the main window,
   against a fresh process that only imports pyvista, PySide6 (QtWidgets) and pyvistaqt;
   alternating runs, medians. Target: ratio <= 2.

    xvfb-run -a -s "-noreset -screen 0 1600x1000x24" .venv/bin/python benchmarks/bench_gui.py \
        [--events 120] [--resolution 318] [--starts 3] [--only drag|lod|start]
        [--lod-triangles 1000000,5000000] [--drag-s 3] [--policies before,after]
        [--mesh-dir /tmp] [--screenshot PNG]
"""

from __future__ import annotations

import argparse
import math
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
    win.doc.mark_clean()  # the drag's edits are not work to save: no question on close
    win.close()
    (ROOT / ".bench_gui_settings.ini").unlink(missing_ok=True)
    return out


def sphere_ply(path: Path, triangles: int, seed: int = 0) -> int:
    """Write a closed noisy sphere of about ``triangles`` triangles as a binary PLY.

    Rings of columns (``2 C (R - 1)`` triangles, a vertex at each pole), radius 0.5 with
    bumps (4 %) and noise (0.2 %), float32 points, int32 indices. Returns the triangles.
    """
    rings = max(3, int(round((triangles / 4) ** 0.5)) + 1)
    cols = max(3, int(round(triangles / (2 * (rings - 1)))))
    th = np.linspace(0.0, np.pi, rings + 1)[1:-1]
    ph = np.linspace(0.0, 2.0 * np.pi, cols, endpoint=False)
    t, p = np.meshgrid(th, ph, indexing="ij")
    rng = np.random.default_rng(seed)
    r = 0.5 * (1 + 0.04 * np.sin(7 * t) * np.cos(5 * p) + 0.002 * rng.standard_normal(t.shape))
    pts = np.stack([r * np.sin(t) * np.cos(p), r * np.sin(t) * np.sin(p), r * np.cos(t)], -1)
    pts = np.vstack([pts.reshape(-1, 3), [[0.0, 0.0, 0.5], [0.0, 0.0, -0.5]]]).astype("<f4")
    n_ring = rings - 1
    top, bottom = n_ring * cols, n_ring * cols + 1
    i = np.arange(n_ring - 1)[:, None]
    j = np.arange(cols)[None, :]
    a, b = i * cols + j, i * cols + (j + 1) % cols
    c, d = a + cols, b + cols
    jj = np.arange(cols)
    last = (n_ring - 1) * cols
    faces = np.concatenate([
        np.stack([np.full(cols, top), jj, (jj + 1) % cols], -1),
        np.stack([a, c, b], -1).reshape(-1, 3), np.stack([b, c, d], -1).reshape(-1, 3),
        np.stack([np.full(cols, bottom), last + (jj + 1) % cols, last + jj], -1)])
    rec = np.empty(len(faces), dtype=[("n", "u1"), ("v", "<i4", 3)])
    rec["n"], rec["v"] = 3, faces
    header = (f"ply\nformat binary_little_endian 1.0\nelement vertex {len(pts)}\n"
              "property float x\nproperty float y\nproperty float z\n"
              f"element face {len(faces)}\nproperty list uchar int vertex_indices\n"
              "end_header\n").encode()
    with open(path, "wb") as f:
        f.write(header)
        f.write(pts.tobytes())
        f.write(rec.tobytes())
    return len(faces)


#: issue 17's preview: one decimated copy of this many triangles, whatever the frame time
FIXED_BUDGET = 200_000


def fixed_budget_lod():
    """The issue-17 policy as a :class:`PreviewLOD`: one ``vtkQuadricDecimation`` level."""
    import threading

    from vislight.lab.lod import PreviewLOD, decimate
    from vislight.rendering.scene_view import to_polydata

    class FixedBudgetLOD(PreviewLOD):
        def prepare(self, background: bool = True) -> None:
            view = self.view
            if view.triangles <= FIXED_BUDGET or self.planned:
                return
            jobs = []
            for oa in view.objects:
                share = max(1000, int(FIXED_BUDGET * oa.mesh.n_faces / view.triangles))
                if oa.mesh.n_faces > share:
                    self.ladders[oa.index], self.planned[oa.index] = [], 1
                    self.build_s[oa.index] = []
                    obj = view.scene.objects[oa.index]
                    jobs.append((oa.index, oa.mesh, share, obj.feature_angle))

            def work():
                for i, mesh, share, angle in jobs:
                    t0 = time.perf_counter()
                    poly = to_polydata(decimate(mesh, share, angle))
                    self.build_s[i].append(time.perf_counter() - t0)
                    self.ladders[i].append(poly)

            t = threading.Thread(target=work, daemon=True)
            t.start()
            self._threads.append(t)

        def choose(self):
            return 0 if self.ready_levels() else None

    return FixedBudgetLOD


def _old_end_drag(vp):
    """Issue 17's release: the full meshes come back PREVIEW_RELEASE_MS after it."""
    def end_drag(what: str = "slider", wait: bool = False) -> None:
        vp._drags.discard(what)
        if not vp._drags and vp.lod.active:
            vp._lod_timer.start()
    return end_drag


def wait_for_levels(app, vp, timeout_s: float = 900.0) -> dict:
    """Build ``vp``'s preview levels now, turning the event loop; its longest waits meanwhile.

    A 10 ms timer runs: the gaps between its ticks are how long the event loop could not
    answer (a build that holds the GIL makes them long).
    """
    from PySide6 import QtCore

    ticks = [time.perf_counter()]
    timer = QtCore.QTimer(interval=10)
    timer.timeout.connect(lambda: ticks.append(time.perf_counter()))
    timer.start()
    t0 = time.perf_counter()
    vp._lod_ready = False
    vp._prepare_preview()
    while any(t.is_alive() for t in vp.lod._threads) and time.perf_counter() - t0 < timeout_s:
        app.processEvents(QtCore.QEventLoop.ProcessEventsFlag.AllEvents, 5)
        time.sleep(0.001)
    wall = time.perf_counter() - t0
    timer.stop()
    gaps = np.diff(ticks) * 1e3 if len(ticks) > 1 else np.array([wall * 1e3])
    return {"wall_s": wall, "gap_max_ms": float(gaps.max()),
            "gap_p99_ms": float(np.percentile(gaps, 99))}


def _drag(app, vp, drag_s: float, screenshot=None) -> tuple[list, float, list, float]:
    """Press, move once per event-loop turn for ``drag_s`` s, release; what was drawn.

    Returns the drag's frames (triangles drawn, ms), its wall time, the frames after the
    release until the first full one, and the seconds from the release to its end.
    """
    from PySide6 import QtCore, QtGui, QtWidgets
    from PySide6.QtTest import QTest

    frames: list[tuple[int, float]] = []

    def on_frame(ms):
        frames.append((vp.drawn_triangles, ms))

    vp.rendered.connect(on_frame)
    widget = vp.interactor
    c = widget.rect().center()
    left, none = QtCore.Qt.MouseButton.LeftButton, QtCore.Qt.KeyboardModifier.NoModifier
    QTest.mousePress(widget, left, none, c)
    app.processEvents()
    del frames[:]
    t0, k, shot = time.perf_counter(), 0, screenshot is None
    pos = QtCore.QPointF(c)
    while time.perf_counter() - t0 < drag_s:
        k += 1
        pos = QtCore.QPointF(c.x() + 120 * math.sin(k / 15), c.y() + 40 * math.sin(k / 23))
        QtWidgets.QApplication.sendEvent(widget, QtGui.QMouseEvent(
            QtCore.QEvent.Type.MouseMove, pos, widget.mapToGlobal(pos),
            QtCore.Qt.MouseButton.NoButton, left, none))
        app.processEvents()
        if not shot and time.perf_counter() - t0 > drag_s / 2:
            widget.window().grab().save(screenshot)
            shot = True
    wall = time.perf_counter() - t0
    drag_frames = list(frames)
    del frames[:]
    full = vp.view.triangles
    t_rel = time.perf_counter()
    QTest.mouseRelease(widget, left, none, pos.toPoint())  # where the drag ended
    while not any(n == full for n, _ in frames) and time.perf_counter() - t_rel < 30.0:
        app.processEvents()
        time.sleep(0.001)
    back_s = time.perf_counter() - t_rel
    vp.rendered.disconnect(on_frame)
    return drag_frames, wall, list(frames), back_s


def mesh_drag(path: Path, policy: str, drag_s: float, size=(1400, 900),
              screenshot: str | None = None) -> dict:
    """Open ``path`` in the main window, drag the camera with real mouse events.

    ``policy``: ``"before"`` (issue 17's fixed budget) or ``"after"``; after the latter the
    mesh is hidden and the view dragged again: the frame rate without the mesh, the ceiling
    a preview can approach (the rest of the frame: the event, Qt composing the window).
    """
    from PySide6 import QtCore
    from vislight_ui.app import application
    from vislight_ui.main_window import QtMainWindow

    from vislight.scene import SceneDocument, parse_scene

    app = application()
    scene = parse_scene({"objects": [{"shape": "mesh", "path": str(path)}]})
    ini = ROOT / ".bench_gui_lod.ini"
    settings = QtCore.QSettings(str(ini), QtCore.QSettings.Format.IniFormat)
    settings.clear()
    t_open = time.perf_counter()
    win = QtMainWindow(SceneDocument(scene), settings=settings)
    vp = win.viewport
    if policy == "before":
        vp.preview_budget = FIXED_BUDGET
        vp.lod = fixed_budget_lod()(vp.view, FIXED_BUDGET, vp.frame_times)
        vp.end_drag = _old_end_drag(vp)
    vp._lod_ready = True  # the levels wait until the window has settled (measured below)
    win.resize(*size)
    win.show()
    for _ in range(10):
        app.processEvents()
    open_s = time.perf_counter() - t_open
    build = wait_for_levels(app, vp)
    for _ in range(3):
        win.render_all()  # full frames: what the first drag's level is sized from
    full_ms = vp.frame_times.measured(vp.view.triangles) or vp.last_ms
    lod = vp.lod
    levels = [lod.level_triangles(k) for k in range(lod.ready_levels())]
    build_s = [round(v, 2) for v in sum(lod.build_s.values(), [])]
    frames, wall, after, back_s = _drag(app, vp, drag_s, screenshot)
    full = vp.view.triangles
    drawn = [n for n, _ in frames]
    out = {"policy": policy, "triangles": full, "levels": levels, "build_s": build_s,
           "build": build, "open_s": open_s, "full_ms": full_ms,
           "frames": len(frames), "wall_s": wall, "fps": len(frames) / wall,
           "drawn": sorted(set(drawn)), "drawn_last": drawn[-1] if drawn else 0,
           "render_ms": statistics.median([ms for _, ms in frames]) if frames else 0.0,
           "back_s": back_s,
           "frames_to_full": next((i + 1 for i, (n, _) in enumerate(after) if n == full), -1),
           "release_ms": next((ms for n, ms in after if n == full), 0.0),
           "load": os.getloadavg(), "ceiling_fps": None}
    if policy == "after":
        vp.view.objects[0].actor.VisibilityOff()
        empty, empty_wall, _, _ = _drag(app, vp, drag_s)
        out["ceiling_fps"] = len(empty) / empty_wall
        out["ceiling_render_ms"] = statistics.median([ms for _, ms in empty])
    win.doc.mark_clean()
    win.close()
    app.processEvents()
    ini.unlink(missing_ok=True)
    return out


def in_thread(fn) -> tuple[float, float, object]:
    """Run ``fn`` in a thread; (its seconds, the main thread's longest wait in ms, result).

    The main thread sleeps 2 ms at a time meanwhile: a wait much longer is the GIL held.
    """
    import threading

    got: dict = {}

    def work():
        t0 = time.perf_counter()
        got["out"] = fn()
        got["s"] = time.perf_counter() - t0

    t = threading.Thread(target=work)
    last, longest = time.perf_counter(), 0.0
    t.start()
    while t.is_alive():
        time.sleep(0.002)
        now = time.perf_counter()
        longest, last = max(longest, now - last), now
    t.join()
    return got["s"], 1e3 * longest, got["out"]


def clustering_report(path: Path) -> None:
    """Each level's vertex clustering: ours (numpy) against ``vtkQuadricClustering``."""
    from vtkmodules.vtkFiltersCore import vtkQuadricClustering

    from vislight.lab.lod import cluster_vertices, level_cells, level_targets
    from vislight.mesh.read import read_mesh
    from vislight.rendering.scene_view import to_polydata

    mesh = read_mesh(path)
    poly = to_polydata(mesh)
    targets = level_targets(mesh.n_faces)
    cell0 = level_cells(mesh, targets[0])
    size = float((mesh.points.max(0) - mesh.points.min(0)).max())
    for t in targets:
        cell = cell0 * (targets[0] / t) ** 0.5
        s_ours, gap_ours, out = in_thread(lambda c=cell: cluster_vertices(mesh.points,
                                                                           mesh.faces, c))
        div = max(2, int(round(size / cell)))

        def vtk_clustering(div=div):
            q = vtkQuadricClustering()
            q.SetInputData(poly)
            q.SetNumberOfDivisions(div, div, div)
            q.Update()
            return q.GetOutput().GetNumberOfCells()

        s_vtk, gap_vtk, n_vtk = in_thread(vtk_clustering)
        print(f"    level ~{t:,}: cluster_vertices {len(out[1]):,} triangles {s_ours:.2f} s "
              f"(main thread's longest wait {gap_ours:.0f} ms); vtkQuadricClustering "
              f"{div}^3: {n_vtk:,} triangles {s_vtk:.2f} s (longest wait {gap_vtk:.0f} ms)",
              flush=True)


def lod_report(sizes: list[int], drag_s: float, policies: list[str], mesh_dir: Path,
               screenshot: str | None) -> None:
    """Each mesh size, each policy (before, after), one drag each, printed as it goes."""
    for n in sizes:
        path = mesh_dir / f"vislight_bench_{n}.ply"
        t0 = time.perf_counter()
        written = sphere_ply(path, n)
        print(f"mesh {path}: {written:,} triangles, written in {time.perf_counter() - t0:.1f} s",
              flush=True)
        clustering_report(path)
        for policy in policies:
            r = mesh_drag(path, policy, drag_s,
                          screenshot=screenshot if policy == "after" and n == sizes[0] else None)
            b = r["build"]
            print(f"  {policy:6s} {r['triangles']:,} triangles, window 1400x900: "
                  f"{r['fps']:.1f} fps over {r['wall_s']:.1f} s ({r['frames']} frames, "
                  f"render median {r['render_ms']:.0f} ms; target >= 15 fps); drawn "
                  f"{', '.join(f'{v:,}' for v in r['drawn'])} (last {r['drawn_last']:,}); "
                  f"full frame {r['full_ms']:.0f} ms; full mesh drawn "
                  f"{1e3 * r['back_s']:.0f} ms after the release, in frame "
                  f"{r['frames_to_full']} after it (that frame {r['release_ms']:.0f} ms); "
                  f"levels {r['levels']} built in "
                  f"{r['build_s']} s (event loop's longest wait meanwhile "
                  f"{b['gap_max_ms']:.0f} ms, p99 {b['gap_p99_ms']:.0f} ms, over "
                  f"{b['wall_s']:.1f} s); window open {r['open_s']:.1f} s; load average "
                  f"{' '.join(f'{v:.2f}' for v in r['load'])}", flush=True)
            if r["ceiling_fps"] is not None:
                print(f"         the same view with the mesh hidden: {r['ceiling_fps']:.1f} fps "
                      f"(render median {r['ceiling_render_ms']:.0f} ms): the ceiling",
                      flush=True)
        path.unlink(missing_ok=True)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--events", type=int, default=120)
    p.add_argument("--resolution", type=int, default=318, help="sphere segments (318: 100k)")
    p.add_argument("--starts", type=int, default=3)
    p.add_argument("--sizes", default="1400x900,1000x600",
                   help="main window sizes to drag in (the first is the default window)")
    p.add_argument("--only", choices=("drag", "lod", "start"), help="one part only")
    p.add_argument("--lod-triangles", default="1000000,5000000",
                   help="mesh sizes for the preview drag (comma-separated)")
    p.add_argument("--drag-s", type=float, default=3.0, help="seconds of each camera drag")
    p.add_argument("--policies", default="before,after",
                   help="preview policies to drag with: before (issue 17's), after; "
                        "'' for the clustering figures alone")
    p.add_argument("--mesh-dir", default="/tmp", help="where the PLY meshes are written")
    p.add_argument("--screenshot", help="PNG of the window mid-drag (preview, first size)")
    a = p.parse_args()
    if not os.environ.get("DISPLAY"):
        print("needs an X display: run under xvfb-run", file=sys.stderr)
        return 2
    if a.only in (None, "lod"):
        lod_report([int(v) for v in a.lod_triangles.split(",")], a.drag_s,
                   [v for v in a.policies.split(",") if v], Path(a.mesh_dir), a.screenshot)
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

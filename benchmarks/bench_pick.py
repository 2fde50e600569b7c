"""The probe's pick (vislight.rendering.pick) against VTK's vtkCellPicker, side by side.

For spheres of growing resolution, offscreen: CPU milliseconds per pick at three pixels
on the sphere, for both pickers in the same run: the first round of three (ours prepares
the object's world-space triangles in its first pick) and the median of ``--repeat``
later rounds, alternated; the ratio is ours over VTK's, later rounds. Also how many rays
exactly through the vertices and edge midpoints of the shipped three_spheres scene each
picker gets wrong (not the point the ray runs through).

Run: .venv/bin/python benchmarks/bench_pick.py [--repeat 5]
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import numpy as np  # noqa: E402
from vtkmodules.vtkRenderingCore import vtkCellPicker  # noqa: E402

from vislight.core.resources import SCENES_DIR  # noqa: E402
from vislight.core.transforms import transform_points  # noqa: E402
from vislight.rendering.pick import pick_ray, pick_surface  # noqa: E402
from vislight.rendering.scene_view import SceneView  # noqa: E402
from vislight.scene import apply_override, load_scene, parse_scene  # noqa: E402

PIXELS = ((210, 230), (150, 260), (200, 200))


def vtk_pick(view, picker, x, y):
    """The old probe's pick: vtkCellPicker (tolerance 1e-4) over the scene's actors."""
    picker.InitializePickList()
    for oa in view.objects:
        picker.AddPickList(oa.actor)
    picker.PickFromListOn()
    if not picker.Pick(x, y, 0, view.renderer):
        return None
    return np.asarray(picker.GetPickPosition(), float)


def cpu_ms(f) -> float:
    t = time.process_time()
    for x, y in PIXELS:
        f(x, y)
    return (time.process_time() - t) / len(PIXELS) * 1e3


def speed(repeat: int) -> None:
    print(f"{'triangles':>10} {'VTK first':>10} {'ours first':>11} {'VTK':>8} {'ours':>8} "
          f"{'ratio':>6}   (CPU ms per pick)")
    for res in (64, 256, 512, 1024):
        view = SceneView(parse_scene({
            "window": {"size": [400, 400]}, "camera": {"position": [0, 0, 2.6]},
            "objects": [{"shape": "sphere", "resolution": res}]}))
        view.render()
        picker = vtkCellPicker()
        picker.SetTolerance(1e-4)
        old = lambda x, y, v=view, p=picker: vtk_pick(v, p, x, y)  # noqa: E731
        new = lambda x, y, v=view: pick_surface(v, x, y)  # noqa: E731
        first_old, first_new = cpu_ms(old), cpu_ms(new)
        t_old, t_new = [], []
        for _ in range(repeat):  # alternated: the same load for both
            t_old.append(cpu_ms(old))
            t_new.append(cpu_ms(new))
        o, n = statistics.median(t_old), statistics.median(t_new)
        print(f"{len(view.objects[0].mesh.faces):>10} {first_old:>10.1f} {first_new:>11.1f} "
              f"{o:>8.1f} {n:>8.1f} {n / o:>6.2f}")
        view.close()


def exact_rays() -> None:
    scene = apply_override(load_scene(SCENES_DIR / "three_spheres.toml"), "window.size",
                           [698, 579])
    view = SceneView(scene)
    view.render()
    ren = view.renderer
    cam = ren.GetActiveCamera()
    home = np.array(cam.GetPosition()), np.array(cam.GetFocalPoint())
    picker = vtkCellPicker()
    picker.SetTolerance(1e-4)
    rays = wrong_vtk = wrong_ours = 0
    for oa in view.objects:
        c = np.asarray(scene.objects[oa.index].center, float)
        pts = transform_points(oa.world, np.asarray(oa.mesh.points, float))
        f = oa.mesh.faces
        mids = np.concatenate([(pts[f[:, i]] + pts[f[:, (i + 1) % 3]]) / 2 for i in range(3)])
        for v in np.concatenate([pts, mids]):
            if (v - c) @ (home[0] - v) <= 0.05:
                continue
            cam.SetPosition(*home[0])
            cam.SetFocalPoint(*home[1])
            ren.SetWorldPoint(*v, 1.0)
            ren.WorldToDisplay()
            x, y = (int(round(q)) for q in ren.GetDisplayPoint()[:2])
            near, far = pick_ray(ren, x, y)
            d = (far - near) / np.linalg.norm(far - near)
            delta = v - (near + ((v - near) @ d) * d)
            cam.SetPosition(*(home[0] + delta))
            cam.SetFocalPoint(*(home[1] + delta))
            view.render()
            rays += 1
            p_vtk = vtk_pick(view, picker, x, y)
            hit = pick_surface(view, x, y)
            wrong_vtk += p_vtk is None or np.linalg.norm(p_vtk - v) > 1e-6
            wrong_ours += hit is None or np.linalg.norm(hit.point - v) > 1e-6
    print(f"three_spheres, rays exactly through a visible vertex or edge midpoint: {rays}; "
          f"wrong: vtkCellPicker {wrong_vtk}, ours {wrong_ours}")
    view.close()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    print(f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    speed(args.repeat)
    exact_rays()
    print(f"load average {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()

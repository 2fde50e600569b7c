"""Frame time of our fragment Phong shader against VTK's built-in Phong lighting.

A sweep of sphere sizes, 10k to 4M triangles; at each, the same mesh drawn by our actor
and by a plain VTK actor (VTK's own Phong, one point light), same window, MSAA off, in
alternating blocks in one run (this machine is shared and noisy), and the ratio of the
medians is printed: of the wall time of a frame, and of the CPU time this process (llvmpipe's
threads included) spent on it, which other jobs on the machine disturb less. Target: at
most 1.05 at every size.

    .venv/bin/python benchmarks/bench_shader.py [--blocks 6] [--per 2] [--size 800x600]
        [--resolution N ...]
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import pyvista as pv  # noqa: E402
import vtk  # noqa: E402

from vislight.rendering.scene_view import SceneView, to_polydata, vtk_matrix  # noqa: E402
from vislight.scene import parse_scene  # noqa: E402


def builtin_actor(view: SceneView) -> vtk.vtkActor:
    """A plain VTK actor of the same mesh, lit by VTK's own Phong with one point light."""
    oa = view.objects[0]
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputData(to_polydata(oa.mesh))
    mapper.ScalarVisibilityOff()
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.SetUserMatrix(vtk_matrix(oa.world))
    prop = actor.GetProperty()
    prop.SetInterpolationToPhong()
    m = view.scene.objects[0].material
    prop.SetAmbient(1.0)
    prop.SetAmbientColor(*m.ka)
    prop.SetDiffuse(1.0)
    prop.SetDiffuseColor(*m.kd)
    prop.SetSpecular(1.0)
    prop.SetSpecularColor(*m.ks)
    prop.SetSpecularPower(m.shininess)
    return actor


def measure(resolution: int, w: int, h: int, blocks: int, per: int,
            floor: bool = False) -> dict:
    """Median frame times of ours and VTK's Phong on one sphere, alternating blocks.

    With ``floor``, a third actor too: the same mesh unlit (no normals, one colour), the
    cost of the frame without any lighting.
    """
    scene = parse_scene({
        "window": {"size": [w, h], "multisamples": 0},
        "objects": [{"shape": "sphere", "resolution": resolution}],
    })
    view = SceneView(scene)
    ours = view.objects[0].actor
    builtin = builtin_actor(view)
    light = vtk.vtkLight()
    light.SetPositional(True)
    light.SetPosition(*scene.light.position)
    light.SetConeAngle(180)
    light.SetAttenuationValues(1, 0, 0)
    light.SetLightTypeToSceneLight()

    unlit = builtin_actor(view)
    unlit.GetProperty().LightingOff()
    unlit.GetMapper().GetInput().GetPointData().SetNormals(None)
    actors = {"ours": ours, "vtk": builtin, "unlit": unlit}

    def use(which: str) -> None:
        view.renderer.RemoveAllLights()
        for actor in actors.values():
            view.renderer.RemoveActor(actor)
        view.renderer.AddActor(actors[which])
        if which == "ours":
            view._setup_light()
        else:
            view.renderer.AddLight(light)

    times = {"ours": [], "vtk": [], **({"unlit": []} if floor else {})}
    cpu = {k: [] for k in times}

    def frame(which: str) -> None:
        c0 = time.process_time()  # all threads of this process (llvmpipe's included)
        times[which].append(view.render())
        cpu[which].append((time.process_time() - c0) * 1e3)

    for which in times:  # warm up: compile both programs, upload both meshes
        use(which)
        for _ in range(2):
            view.render()
    t0 = time.perf_counter()
    for b in range(blocks):
        order = tuple(times) if b % 2 == 0 else tuple(reversed(tuple(times)))
        for which in order:
            use(which)
            view.render()  # the first frame after a switch is not counted
            for _ in range(per):
                frame(which)
    out = {"triangles": view.triangles, "seconds": time.perf_counter() - t0,
           "frames": len(times["ours"]),
           **{k: statistics.median(v) for k, v in times.items()},
           **{f"{k}_cpu": statistics.median(v) for k, v in cpu.items()}}
    view.close()
    pv.close_all()
    return out


#: sphere segments around for about 10k, 40k, 100k, 250k, 1M, 2M and 4M triangles
SWEEP = (100, 200, 317, 500, 1000, 1415, 2000)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--blocks", type=int, default=6, help="alternating blocks per size")
    ap.add_argument("--per", type=int, default=2, help="frames per block")
    ap.add_argument("--size", default="800x600")
    ap.add_argument("--floor", action="store_true",
                    help="also time the mesh unlit: the frame without lighting (profile)")
    ap.add_argument("--resolution", type=int, action="append",
                    help="sphere segments around (repeatable; default: the 10k..4M sweep)")
    args = ap.parse_args()
    w, h = (int(x) for x in args.size.split("x"))
    print(f"window {w}x{h}, MSAA 0; per size {args.blocks} alternating blocks of "
          f"{args.per} frames each (medians)")
    print(f"{'triangles':>10s} {'ours ms':>9s} {'VTK ms':>9s} {'ours/VTK':>9s}   "
          f"{'ours cpu':>9s} {'VTK cpu':>9s} {'cpu ratio':>9s}")
    worst = worst_cpu = 0.0
    for res in args.resolution or SWEEP:
        r = measure(res, w, h, args.blocks, args.per, args.floor)
        ratio = r["ours"] / r["vtk"]
        cpu_ratio = r["ours_cpu"] / r["vtk_cpu"]
        worst, worst_cpu = max(worst, ratio), max(worst_cpu, cpu_ratio)
        print(f"{r['triangles']:10,d} {r['ours']:9.2f} {r['vtk']:9.2f} {ratio:9.3f}   "
              f"{r['ours_cpu']:9.1f} {r['vtk_cpu']:9.1f} {cpu_ratio:9.3f}"
              + (f"   unlit {r['unlit']:.2f} ms, cpu {r['unlit_cpu']:.1f} ms" if args.floor else ""),
              flush=True)
    print(f"worst ratio: wall {worst:.3f}, CPU {worst_cpu:.3f} (target <= 1.05)")


if __name__ == "__main__":
    main()

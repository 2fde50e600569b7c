"""Frame time of our fragment Phong shader against VTK's built-in Phong lighting.

A sweep of sphere sizes, 10k to 4M triangles; at each, the same mesh drawn by our actor
and by a plain VTK actor (VTK's own Phong, one point light), MSAA off. This machine is
shared and noisy, so the two are timed side by side in one process:

* ``--method pairs`` (the default): two plotters (two render windows, one for ours, one
  for VTK's, the same camera), frames alternating ours, VTK's, VTK's, ours, ... (the order
  flips every pair, so neither always goes first); each pair's ratio is taken, and the
  median of those ratios is printed with its interquartile range (the spread), for the
  wall time of a frame and for the CPU time this process (llvmpipe's threads included)
  spent on it, which other jobs on the machine disturb less;
* ``--method blocks``: one plotter, the actors swapped in, alternating blocks of frames,
  the ratio of the medians (the earlier method).

Target: at most 1.05 at every size.

    .venv/bin/python benchmarks/bench_shader.py [--pairs 60] [--size 800x600]
        [--resolution N ...] [--source scene|api] [--lights one|kit] [--before DIR]
        [--method pairs|blocks [--blocks 6] [--per 2]]
"""

from __future__ import annotations

import argparse
import contextlib
import itertools
import os
import statistics
import time
from pathlib import Path

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import pyvista as pv  # noqa: E402
import vtk  # noqa: E402

from vislight.rendering.builtin import set_vtk_material  # noqa: E402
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
    set_vtk_material(prop, m.ka, m.kd, m.ks, m.shininess)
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


def quartiles(values: list[float]) -> tuple[float, float, float]:
    """The first quartile, the median and the third quartile of ``values``."""
    q1, q2, q3 = statistics.quantiles(values, n=4, method="inclusive")
    return q1, q2, q3


def _timed(plotter) -> callable:
    """A function that renders one frame of ``plotter`` and returns its wall time in ms."""
    rw = plotter.ren_win

    def frame() -> float:
        plotter.renderer.ResetCameraClippingRange()
        t0 = time.perf_counter()
        rw.Render()
        rw.WaitForCompletion()
        return (time.perf_counter() - t0) * 1e3

    return frame


def _plotter(w: int, h: int, background) -> pv.Plotter:
    """An offscreen plotter with MSAA off and no lights."""
    plotter = pv.Plotter(off_screen=True, window_size=[w, h])
    plotter.ren_win.SetMultiSamples(0)
    plotter.renderer.SetBackground(*background)
    plotter.remove_all_lights()
    plotter.renderer.AutomaticLightCreationOff()
    return plotter


def _point_light(position) -> vtk.vtkLight:
    """VTK's scene light at ``position``: positional, no cone, no attenuation."""
    light = vtk.vtkLight()
    light.SetPositional(True)
    light.SetPosition(*position)
    light.SetConeAngle(180)
    light.SetAttenuationValues(1, 0, 0)
    light.SetLightTypeToSceneLight()
    return light


@contextlib.contextmanager
def glsl_from(folder: str | None):
    """Our replacements read ``folder``'s GLSL files (where it has one) while inside.

    The shader's source is set on the actor when the lighting is installed and compiled in
    the first frame, so what is built inside keeps that GLSL afterwards.
    """
    if folder is None:
        yield
        return
    import vislight.rendering.shader as shader

    shipped = shader.glsl

    def read(name: str) -> str:
        mine = Path(folder) / name
        return mine.read_text(encoding="utf-8") if mine.is_file() else shipped(name)

    shader.glsl = read
    try:
        yield
    finally:
        shader.glsl = shipped


def _pair_scene(resolution: int, w: int, h: int, before: str | None = None,
                lights: str = "one") -> tuple:
    """Ours as the GUI draws it (a :class:`SceneView` of our sphere); VTK's in a second plotter.

    With ``before`` (a folder of GLSL files), a third: ours with those files.
    """
    if lights != "one":
        raise SystemExit("bench_shader.py: --lights kit needs --source api")
    scene = parse_scene({
        "window": {"size": [w, h], "multisamples": 0},
        "objects": [{"shape": "sphere", "resolution": resolution}],
    })
    view = SceneView(scene)
    other = _plotter(w, h, scene.window.background)
    other.renderer.AddLight(_point_light(scene.light.position))
    other.renderer.AddActor(builtin_actor(view))
    other.renderer.GetActiveCamera().DeepCopy(view.renderer.GetActiveCamera())
    frames = {"ours": view.render, "vtk": _timed(other)}
    owners = [view, other]
    if before is not None:
        with glsl_from(before):
            old = SceneView(scene)
            old.render()  # compiled with the old GLSL
        frames["before"] = old.render
        owners.append(old)
    return frames, view.triangles, owners


def _pair_api(resolution: int, w: int, h: int, before: str | None = None,
              lights: str = "one") -> tuple:
    """Ours through the Python API (``vl.add_lit_mesh``) on ``pv.Sphere``; VTK's in a second plotter.

    ``pv.Sphere(theta_resolution=N, phi_resolution=N)`` (``2N(N-2)`` triangles), pyvista's
    default camera, one point light at the same place for both; ``lights="kit"``: pyvista's
    default light kit instead (five lights; ours reads them with ``light="plotter"``). With
    ``before`` (a folder of GLSL files), a third: ours with those files.
    """
    import vislight as vl

    mesh = pv.Sphere(theta_resolution=resolution, phi_resolution=resolution)
    where = (2.0, 2.0, 3.0)
    material = {"ka": [0.1] * 3, "kd": [0.8, 0.3, 0.2], "ks": [1.0] * 3, "shininess": 20.0}

    def setup(plotter: pv.Plotter) -> pv.Plotter:
        if lights == "kit":
            plotter.enable_lightkit()
        else:  # VTK's light; ours needs one on too, and reads its own
            plotter.renderer.AddLight(_point_light(where))
        return plotter

    def lit() -> pv.Plotter:
        plotter = setup(_plotter(w, h, (0.0, 0.0, 0.0)))
        light = "plotter" if lights == "kit" else {"type": "point", "position": list(where)}
        vl.add_lit_mesh(plotter, mesh, light=light, smooth_shading=True, **material)
        plotter.reset_camera()
        return plotter

    ours = lit()
    other = setup(_plotter(w, h, (0.0, 0.0, 0.0)))
    actor = other.add_mesh(mesh, smooth_shading=True)
    prop = actor.GetProperty()
    prop.SetInterpolationToPhong()
    set_vtk_material(prop, material["ka"], material["kd"], material["ks"], material["shininess"])
    other.renderer.GetActiveCamera().DeepCopy(ours.renderer.GetActiveCamera())
    frames = {"ours": _timed(ours), "vtk": _timed(other)}
    owners = [ours, other]
    if before is not None:
        with glsl_from(before):
            old = lit()
            frames["before"] = _timed(old)
            frames["before"]()  # compiled with the old GLSL
        owners.append(old)
    return frames, mesh.n_cells, owners


#: what ``--source`` draws: our sphere in a SceneView (the GUI's path), or pv.Sphere via the API
SOURCES = {"scene": _pair_scene, "api": _pair_api}


def measure_pairs(resolution: int, w: int, h: int, pairs: int, source: str = "scene",
                  keep: list | None = None, before: str | None = None,
                  lights: str = "one") -> dict:
    """Per-pair ratios of ours to VTK's Phong on one sphere, two plotters, frames alternating.

    Ours and VTK's each have their own offscreen plotter (render window), the same mesh
    and camera, and one point light at the same place (:data:`SOURCES`). Each pair is one
    frame of each, back to back (the order flips every pair), so a burst of load on the
    shared machine falls on both frames of a pair alike. With ``before`` (a folder of GLSL
    files: an older version of ours), a third plotter draws ours with them, and each round
    is three frames, in each of the six orders in turn. ``keep``: a list that receives the
    plotters' last pictures (ours, VTK's[, before]), to look at.

    Returns
    -------
    dict
        ``triangles``; the median wall and CPU milliseconds of each (``ours``, ``vtk``,
        ``ours_cpu`` ...); ``ratio`` and ``cpu_ratio``: quartiles of the per-pair ratio
        ours / VTK's; with ``before`` also ``before_ratio`` (before / VTK's) and
        ``gain`` (ours / before), wall and ``_cpu``.
    """
    frames, triangles, owners = SOURCES[source](resolution, w, h, before, lights)
    for _ in range(3):  # warm up: compile the programs, upload the meshes
        for f in frames.values():
            f()
    orders = list(itertools.permutations(frames))
    wall = {k: [] for k in frames}
    cpu = {k: [] for k in frames}
    t0 = time.perf_counter()
    for p in range(pairs):
        for which in orders[p % len(orders)]:
            c0 = time.process_time()  # all threads of this process (llvmpipe's included)
            wall[which].append(frames[which]())
            cpu[which].append((time.process_time() - c0) * 1e3)

    def ratios(a: str, b: str) -> dict:
        return {"": quartiles([x / y for x, y in zip(wall[a], wall[b])]),
                "_cpu": quartiles([x / y for x, y in zip(cpu[a], cpu[b]) if y > 0])}

    out = {"triangles": triangles, "seconds": time.perf_counter() - t0, "pairs": pairs,
           **{k: statistics.median(v) for k, v in wall.items()},
           **{f"{k}_cpu": statistics.median(v) for k, v in cpu.items()}}
    for key, (a, b) in {"ratio": ("ours", "vtk"), "before_ratio": ("before", "vtk"),
                        "gain": ("ours", "before")}.items():
        if b in frames and a in frames:
            out.update({f"{key}{kind}": q for kind, q in ratios(a, b).items()})
    for owner in owners:
        if keep is not None:
            from vislight.rendering.readback import read_pixels

            rw = owner.plotter.ren_win if isinstance(owner, SceneView) else owner.ren_win
            keep.append(read_pixels(rw))
        owner.close()
    pv.close_all()
    return out


#: sphere segments around for about 10k, 40k, 100k, 250k, 1M, 2M and 4M triangles
SWEEP = (100, 200, 317, 500, 1000, 1415, 2000)
#: the target sizes (about 10k, 100k, 1M and 4M triangles) per ``--source``, for ``pairs``
TARGETS = {"scene": (100, 317, 1000, 2000), "api": (72, 224, 700, 1415)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--method", choices=("pairs", "blocks"), default="pairs",
                    help="pairs: two plotters, frames alternating (default); blocks: one "
                         "plotter, actors swapped, alternating blocks")
    ap.add_argument("--source", choices=tuple(SOURCES), default="scene",
                    help="pairs: scene = our sphere in a SceneView (the GUI's path, default); "
                         "api = pv.Sphere(N, N) through vl.add_lit_mesh")
    ap.add_argument("--lights", choices=("one", "kit"), default="one",
                    help="pairs: one point light (default), or pyvista's light kit (five "
                         "lights; --source api only)")
    ap.add_argument("--pairs", type=int, default=60, help="frame pairs per size (pairs)")
    ap.add_argument("--before", metavar="DIR",
                    help="pairs: a third plotter, ours drawn with the GLSL files in DIR (an "
                         "older version: git show REV:vislight/shaders/F > DIR/F); prints "
                         "before/VTK and ours/before from the same rounds")
    ap.add_argument("--blocks", type=int, default=6, help="alternating blocks per size (blocks)")
    ap.add_argument("--per", type=int, default=2, help="frames per block (blocks)")
    ap.add_argument("--size", default="800x600")
    ap.add_argument("--floor", action="store_true",
                    help="also time the mesh unlit: the frame without lighting (profile)")
    ap.add_argument("--resolution", type=int, action="append",
                    help="sphere segments around (repeatable; default: 10k, 100k, 1M and 4M "
                         "triangles; blocks: 10k..4M in 7 steps)")
    args = ap.parse_args()
    w, h = (int(x) for x in args.size.split("x"))
    if args.method == "pairs":
        main_pairs(args, w, h)
        return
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


def _q(q: tuple) -> str:
    return f"{q[1]:.3f} [{q[0]:.3f}-{q[2]:.3f}]"


def main_pairs(args, w: int, h: int) -> None:
    """The sweep by :func:`measure_pairs`: per size, the median per-pair ratio and its IQR."""
    plotters = "three plotters (ours, VTK's, ours before)" if args.before else "two plotters"
    print(f"source {args.source}, lights {args.lights}; window {w}x{h}, MSAA 0; {plotters}, {args.pairs} "
          f"alternating rounds per size; ratio = median of the per-round ratios "
          f"[interquartile range]; load average {os.getloadavg()[0]:.2f}")
    head = (f"{'triangles':>10s} {'ours ms':>8s} {'VTK ms':>8s} {'ours/VTK wall':>21s} "
            f"{'ours/VTK CPU':>21s}")
    if args.before:
        head += f" {'before/VTK CPU':>21s} {'ours/before CPU':>21s}"
    print(head + f" {'load':>5s}")
    worst = worst_cpu = 0.0
    for res in args.resolution or TARGETS[args.source]:
        r = measure_pairs(res, w, h, args.pairs, args.source, before=args.before,
                          lights=args.lights)
        worst, worst_cpu = max(worst, r["ratio"][1]), max(worst_cpu, r["ratio_cpu"][1])
        line = (f"{r['triangles']:10,d} {r['ours']:8.2f} {r['vtk']:8.2f} {_q(r['ratio']):>21s} "
                f"{_q(r['ratio_cpu']):>21s}")
        if args.before:
            line += f" {_q(r['before_ratio_cpu']):>21s} {_q(r['gain_cpu']):>21s}"
        print(line + f" {os.getloadavg()[0]:5.2f}", flush=True)
    print(f"worst median ratio: wall {worst:.3f}, CPU {worst_cpu:.3f} (target <= 1.05)")


if __name__ == "__main__":
    main()

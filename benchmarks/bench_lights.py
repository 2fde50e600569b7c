"""Frame time with several lights: our Phong program with 1 and 8 lights, and VTK's
built-in Phong, side by side in one run.

Same ~1M-triangle sphere, same window, MSAA off. The variants are rendered in alternating
blocks (this machine is shared and noisy) and the ratios of the medians are printed.
Target: 8 lights at most 2x one light. Each light count draws with the program written
for it (built in the warm-up). The one-light program of 6e8a6ca this used to compare with
is gone from here: it read uniforms that no longer exist (it drew nothing).

    .venv/bin/python benchmarks/bench_lights.py [--frames 48] [--size 800x600] [--resolution 1000]
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import numpy as np  # noqa: E402
import pyvista as pv  # noqa: E402
import vtk  # noqa: E402

from vislight.rendering.builtin import set_vtk_material  # noqa: E402
from vislight.rendering.scene_view import SceneView, to_polydata, vtk_matrix  # noqa: E402
from vislight.scene import parse_scene  # noqa: E402

#: eight lights around the sphere, each dim enough that the sum stays below 1
EIGHT = [
    {"type": "point", "position": [1.5 * np.cos(a), 1.2 * np.sin(a), 2.0],
     "ambient": [0.02] * 3, "diffuse": [0.15] * 3, "specular": [0.15] * 3}
    for a in np.linspace(0, 2 * np.pi, 8, endpoint=False)
]
EIGHT[1] |= {"type": "spot", "direction": [-1.0, -0.5, -1.5], "spot_cutoff": 40.0,
             "spot_exponent": 8.0, "attenuation": [1.0, 0.1, 0.02]}
EIGHT[2] |= {"type": "directional", "direction": [0.3, -0.2, -1.0]}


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


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=48, help="frames per variant")
    ap.add_argument("--size", default="800x600")
    ap.add_argument("--resolution", type=int, default=1000, help="sphere segments around")
    args = ap.parse_args()
    w, h = (int(x) for x in args.size.split("x"))
    scene = parse_scene({
        "window": {"size": [w, h], "multisamples": 0},
        "objects": [{"shape": "sphere", "resolution": args.resolution}],
    })
    eight = parse_scene({**scene.model_dump(), "lights": EIGHT})
    view = SceneView(scene)
    oa = view.objects[0]
    ours = oa.actor
    builtin = builtin_actor(view)
    light = vtk.vtkLight()
    light.SetPositional(True)
    light.SetPosition(*scene.light.position)
    light.SetConeAngle(180)
    light.SetAttenuationValues(1, 0, 0)
    light.SetLightTypeToSceneLight()
    actors = {"new-1": ours, "new-8": ours, "vtk": builtin}

    def use(which: str) -> None:
        for a in {id(a): a for a in actors.values()}.values():
            view.renderer.RemoveActor(a)
        view.renderer.AddActor(actors[which])
        view.renderer.RemoveAllLights()
        if which == "vtk":
            view.renderer.AddLight(light)
        else:
            view._setup_light()
        if which.startswith("new"):
            view.set_scene(eight if which == "new-8" else scene, "lights")

    times: dict[str, list[float]] = {k: [] for k in actors}
    for which in times:  # warm up: compile every program
        use(which)
        for _ in range(3):
            view.render()
    programs_before = view.builds.programs
    blocks = 8
    per = max(1, args.frames // blocks)
    t0 = time.perf_counter()
    for b in range(blocks):
        order = list(times) if b % 2 == 0 else list(reversed(times))
        for which in order:
            use(which)
            view.render()  # the first frame after a switch: not counted
            times[which] += [view.render() for _ in range(per)]
    total = time.perf_counter() - t0
    med = {k: statistics.median(v) for k, v in times.items()}
    print(f"mesh: sphere, {view.triangles:,} triangles; window {w}x{h}; MSAA 0; "
          f"{per * blocks} frames each in {blocks} alternating blocks ({total:.1f} s)")
    print(f"programs built while switching 1 <-> 8 lights (each has its own, built in the "
          f"warm-up): "
          f"{view.builds.programs - programs_before}")
    for k, label in (("new-1", "vislight, 1 light"), ("new-8", "vislight, 8 lights"),
                     ("vtk", "VTK built-in phong, 1 light")):
        print(f"{label:38s}: median {med[k]:8.2f} ms")
    print(f"ratio 8 lights / 1 light             : {med['new-8'] / med['new-1']:.3f}"
          "   (target <= 2)")
    print(f"ratio 1 light / VTK built-in         : {med['new-1'] / med['vtk']:.3f}")
    view.close()
    pv.close_all()


if __name__ == "__main__":
    main()

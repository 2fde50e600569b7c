"""Frame time of our fragment Phong shader against VTK's built-in Phong lighting.

Same 1M-triangle sphere, same window, MSAA off; the two actors are rendered in
alternating blocks in one run (this machine is shared and noisy), and the ratio of the
medians is printed. Target: at most 1.10.

    .venv/bin/python benchmarks/bench_shader.py [--frames 40] [--size 800x600] [--resolution 1000]
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import pyvista as pv  # noqa: E402
import vtk  # noqa: E402

from vislight.render.scene_view import SceneView, to_polydata, vtk_matrix  # noqa: E402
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


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=40)
    ap.add_argument("--size", default="800x600")
    ap.add_argument("--resolution", type=int, default=1000, help="sphere segments around")
    args = ap.parse_args()
    w, h = (int(x) for x in args.size.split("x"))
    scene = parse_scene({
        "window": {"size": [w, h], "multisamples": 0},
        "objects": [{"shape": "sphere", "resolution": args.resolution}],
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

    def use(which: str) -> None:
        view.renderer.RemoveAllLights()
        if which == "ours":
            view.renderer.RemoveActor(builtin)
            view.renderer.AddActor(ours)
            view._setup_light()
        else:
            view.renderer.RemoveActor(ours)
            view.renderer.AddActor(builtin)
            view.renderer.AddLight(light)

    times = {"ours": [], "vtk": []}
    for which in times:  # warm up: compile both programs
        use(which)
        for _ in range(3):
            view.render()
    blocks = 8
    per = max(1, args.frames // blocks)
    t0 = time.perf_counter()
    for _ in range(blocks):
        for which in ("ours", "vtk"):
            use(which)
            view.render()  # the first frame after a switch re-uploads nothing, but skip it
            times[which] += [view.render() for _ in range(per)]
    total = time.perf_counter() - t0
    tri = view.triangles
    med = {k: statistics.median(v) for k, v in times.items()}
    print(f"renderer: {view.plotter.ren_win.ReportCapabilities().splitlines()[0:1]}")
    print(f"mesh: sphere, {tri:,} triangles; window {w}x{h}; MSAA 0; "
          f"{len(times['ours'])} frames each in {blocks} alternating blocks ({total:.1f} s)")
    print(f"vislight fragment phong : median {med['ours']:.2f} ms")
    print(f"VTK built-in phong      : median {med['vtk']:.2f} ms")
    print(f"ratio ours / VTK        : {med['ours'] / med['vtk']:.3f}   (target <= 1.10)")
    view.close()
    pv.close_all()


if __name__ == "__main__":
    main()

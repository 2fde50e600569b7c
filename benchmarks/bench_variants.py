"""What each part of our lighting costs: our actor drawn with variants of ``lighting.glsl``.

One process, several offscreen plotters of the same ``pv.Sphere`` (800x600, MSAA 0): VTK's
own Phong, ours as shipped, and ours with each variant of ``vislight/shaders/lighting.glsl``
(a folder holding one, as ``bench_shader.py --before`` reads it). Each round renders every
plotter once, in an order reversed every other round, so load from other jobs falls on all
of them alike; printed per plotter: the median CPU time of a frame (this process, llvmpipe's
threads included) and its ratio to VTK's from the same rounds.

``--knockouts`` writes the variants that take one thing out (or put one thing back) into a
temporary folder each and times them all: what the written programs' parts buy with
pyvista's five-light kit (docs/bench.md, "Several lights"). Each variant is a text
replacement in the shipped file; one whose text is no longer there stops the run.

    .venv/bin/python benchmarks/bench_variants.py --knockouts [--lights kit|one]
        [--resolution 72] [--rounds 40] [DIR ...]
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

import pyvista as pv  # noqa: E402
import vtk  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_shader import glsl_from  # noqa: E402

import vislight as vl  # noqa: E402
from vislight.core.resources import SHADER_DIR  # noqa: E402
from vislight.rendering.builtin import set_vtk_material  # noqa: E402

MATERIAL = {"ka": [0.1] * 3, "kd": [0.8, 0.3, 0.2], "ks": [1.0] * 3, "shininess": 20.0}
WHERE = (2.0, 2.0, 3.0)

#: name -> (what it does, [(text in lighting.glsl, its replacement), ...])
KNOCKOUTS = {
    "loop": ("the loop over any lights (the programs before): no plan, the model a uniform",
             [("#ifdef VL_LIGHT_PLAN\n// A program written",
               "#undef VL_LIGHT_PLAN\n#undef VL_MODEL\n#ifdef VL_LIGHT_PLAN\n// A program written")]),
    "model-uniform": ("the written lights, but the model a uniform (both highlight bases)",
                      [("#ifdef VL_LIGHT_PLAN\n// A program written",
                        "#undef VL_MODEL\n#ifdef VL_LIGHT_PLAN\n// A program written")]),
    "ambient-read": ("each light's A_i read and added per fragment (as before the fold)",
                     [("ad += f * (ambient ? k[0].xyz + dn * k[1].xyz : dn * k[1].xyz);",
                       "ad += f * (k[0].xyz + dn * k[1].xyz);")]),
    "no-pow": ("the highlight's pow taken out (its base used as is)",
               [("pow(c, blinn ? 0.5 * vlShininess : vlShininess)", "c")]),
    "no-lights": ("no light lit at all (the frame without the lighting's sum)",
                  [("#ifdef VL_LIGHT_PLAN\n  VL_LIGHT_PLAN\n#else", "#if 1  // no light\n#else")]),
}


def write_knockouts(root: Path) -> list[str]:
    """Write each of :data:`KNOCKOUTS` into ``root/NAME/lighting.glsl``; return the folders."""
    shipped = (SHADER_DIR / "lighting.glsl").read_text(encoding="utf-8")
    folders = []
    for name, (_what, edits) in KNOCKOUTS.items():
        text = shipped
        for old, new in edits:
            if old not in text:
                raise SystemExit(f"bench_variants.py: knockout {name!r}: {old[:40]!r}... is no "
                                 "longer in lighting.glsl; update KNOCKOUTS")
            text = text.replace(old, new, 1)
        folder = root / name
        folder.mkdir()
        (folder / "lighting.glsl").write_text(text, encoding="utf-8")
        folders.append(str(folder))
    return folders


def _plotter(kit: bool) -> pv.Plotter:
    pl = pv.Plotter(off_screen=True, window_size=[800, 600])
    pl.ren_win.SetMultiSamples(0)
    pl.remove_all_lights()
    pl.renderer.AutomaticLightCreationOff()
    if kit:
        pl.enable_lightkit()
    else:
        light = vtk.vtkLight()
        light.SetPositional(True)
        light.SetPosition(*WHERE)
        light.SetConeAngle(180.0)
        pl.renderer.AddLight(light)
    return pl


def ours(mesh, kit: bool, folder: str | None) -> pv.Plotter:
    """Our lighting (``vl.add_lit_mesh``), with ``folder``'s GLSL where it has a file."""
    pl = _plotter(kit)
    with glsl_from(folder):
        vl.add_lit_mesh(pl, mesh, light="plotter" if kit else {"type": "point",
                                                               "position": list(WHERE)},
                        smooth_shading=True, **MATERIAL)
        pl.reset_camera()
        pl.ren_win.Render()  # compiled with that GLSL
    return pl


def theirs(mesh, kit: bool) -> pv.Plotter:
    """VTK's own Phong with the same material."""
    pl = _plotter(kit)
    prop = pl.add_mesh(mesh, smooth_shading=True).GetProperty()
    prop.SetInterpolationToPhong()
    set_vtk_material(prop, MATERIAL["ka"], MATERIAL["kd"], MATERIAL["ks"], MATERIAL["shininess"])
    pl.reset_camera()
    pl.ren_win.Render()
    return pl


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("folders", nargs="*", metavar="DIR", help="folders of GLSL variants")
    ap.add_argument("--knockouts", action="store_true", help="time the KNOCKOUTS too")
    ap.add_argument("--lights", choices=("kit", "one"), default="kit")
    ap.add_argument("--resolution", type=int, default=72,
                    help="pv.Sphere's theta and phi resolution (72: 10,080 triangles)")
    ap.add_argument("--rounds", type=int, default=40)
    args = ap.parse_args(argv)
    kit = args.lights == "kit"
    mesh = pv.Sphere(theta_resolution=args.resolution, phi_resolution=args.resolution)
    with tempfile.TemporaryDirectory() as tmp:
        folders = list(args.folders) + (write_knockouts(Path(tmp)) if args.knockouts else [])
        plotters = {"VTK's": theirs(mesh, kit), "ours": ours(mesh, kit, None)}
        for folder in folders:
            plotters[Path(folder).name] = ours(mesh, kit, folder)
        times: dict[str, list[float]] = {name: [] for name in plotters}
        order = list(plotters.items())
        for r in range(args.rounds):
            for name, pl in (order if r % 2 else order[::-1]):
                t = time.process_time()
                pl.ren_win.Render()
                times[name].append(time.process_time() - t)
        for pl in plotters.values():
            pl.close()
    vtk_ms = statistics.median(times["VTK's"]) * 1e3
    print(f"{mesh.n_cells:,} triangles, lights {args.lights}, 800x600, {args.rounds} rounds, "
          f"load average {os.getloadavg()[0]:.2f}; CPU ms per frame (median), / VTK's")
    for name, t in times.items():
        ms = statistics.median(t) * 1e3
        what = KNOCKOUTS.get(name, ("",))[0]
        print(f"  {name:14s} {ms:7.2f}  {ms / vtk_ms:6.3f}  {what}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

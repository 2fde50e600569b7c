"""``vislight normals``: what is wrong with each object's normals, and a render with arrows.

For every object: the angle between its normals, sent through each normal matrix
(``inverse-transpose`` and the lecture's ``model``), and the exact normals of the
transformed surface; the mesh checks of :func:`vislight.normals.diagnostics.diagnose`
(NaN/zero, inward, seams, degenerate faces); for analytic shapes, how far normals computed
from the faces (area- and angle-weighted, and VTK's ``vtkPolyDataNormals``) are from the
exact ones. With ``-o`` it renders the scene with the normals drawn as arrows.
"""

from __future__ import annotations

import argparse
import json

from vislight.cli.common import add_scene_arguments, scene_from_args
from vislight.core.outputs import save_image
from vislight.rendering.preflight import scene_inputs


def add_arguments(p: argparse.ArgumentParser) -> None:
    """Arguments of ``vislight normals``."""
    add_scene_arguments(p)
    p.add_argument("-o", "--output", metavar="OUT.png", help="render with the arrows to this PNG")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--no-computed", action="store_true",
                   help="skip the computed-normal comparison (faster on big meshes)")


def computed_errors(mesh, surface, feature_angle: float) -> dict:
    """Exact-normal error of normals computed from the faces: ours (area, angle) and VTK's."""
    from vislight.normals.computed import compute_normals
    from vislight.normals.diagnostics import angle_stats, diagnose
    from vislight.rendering.vtk_normals import vtk_normals

    out = {}
    for name, m in (("area", compute_normals(mesh, "area", feature_angle)),
                    ("angle", compute_normals(mesh, "angle", feature_angle)),
                    ("vtk", vtk_normals(mesh, feature_angle))):
        out[name] = {"angle_error_deg": angle_stats(diagnose(m, surface).error_deg),
                     "n_points": m.n_points}
    out["feature_angle"] = feature_angle
    return out


def object_entry(scene, i: int, base_dir, with_computed: bool = True) -> dict:
    """The JSON entry of object ``i``."""
    from vislight.core.transforms import object_matrix
    from vislight.normals.computed import Surface
    from vislight.normals.diagnostics import object_report
    from vislight.rendering.scene_view import fixed_resolution, object_mesh

    obj = scene.objects[i]
    res = fixed_resolution(obj) if obj.shape != "mesh" else None
    mesh = object_mesh(obj, base_dir, res)
    surface = Surface.of(obj)
    entry = {"index": i, "shape": obj.shape, "normals": obj.normals}
    if obj.shape == "mesh":
        entry["path"] = obj.path
    else:
        entry["resolution"] = res
    if obj.shape == "cone":
        entry["apex"] = obj.apex
    entry.update(object_report(mesh, surface, object_matrix(obj)))
    if with_computed and surface is not None:
        entry["computed"] = computed_errors(mesh, surface, obj.feature_angle)
    return entry


def _fmt(stats: dict) -> str:
    if stats.get("mean") is None:
        return "n/a"
    return f"mean {stats['mean']:.3g}, max {stats['max']:.3g} deg"


def run(args: argparse.Namespace) -> int:
    """Diagnose every object; print text or JSON; render with the arrows if asked."""
    from vislight.core.outputs import check_output_file

    check_output_file(args.output, "-o", inputs=[args.scene])
    scene, path = scene_from_args(args)
    inputs = scene_inputs(scene, path)
    check_output_file(args.output, "-o", inputs=inputs)
    if args.output:
        from vislight.cli.limits import check_memory

        check_memory(scene.window.size, "--size" if args.size else f"{path}: [window].size",
                     multisamples=scene.window.multisamples)
    from vislight.lab.autores import resolve_scene

    scene = resolve_scene(scene)
    base = path.parent
    result = {"scene": str(path),
              "objects": [object_entry(scene, i, base, not args.no_computed)
                          for i in range(len(scene.objects))]}
    if args.output:
        from vislight.rendering.arrows import NormalArrows
        from vislight.rendering.scene_view import SceneView, read_pixels
        from vislight.scene import apply_override

        shown = apply_override(scene, "arrows.show", True, file="vislight normals")
        view = SceneView(shown, base_dir=base)
        try:
            view.render()
            image = read_pixels(view.plotter.ren_win)
            ov = NormalArrows.of(view)
            a = shown.arrows
            result["arrows"] = {"count": ov.count, "which": a.which, "at": a.at,
                                "density": a.density, "length": a.length,
                                "color_by_error": a.color_by_error,
                                "color_range_deg": [0.0, ov.vmax], "select_ms": ov.select_ms}
        finally:
            view.close()
        save_image(args.output, image, inputs=inputs, option="-o")
        result["output"] = str(args.output)
    if args.json:
        print(json.dumps(result, allow_nan=False))
        return 0
    for e in result["objects"]:
        name = e["shape"] + (f" {e['path']}" if "path" in e else f" (resolution {e.get('resolution')})")
        print(f"object {e['index']}: {name}, {e['normals']} normals, reference: {e['reference']}")
        for mode, v in e["normal_matrix"].items():
            print(f"  {mode:>17}: {_fmt(v['angle_error_deg'])}")
        for kind in ("area", "angle", "vtk"):
            if "computed" in e:
                c = e["computed"][kind]
                print(f"  computed {kind:>6}: {_fmt(c['angle_error_deg'])} ({c['n_points']} vertices)")
        problems = e["diagnostics"]["problems"]
        print("  " + ("; ".join(problems) if problems else "no problems found"))
    if "arrows" in result:
        a = result["arrows"]
        print(f"{a['count']} arrows ({a['which']}, at {a['at']}, density {a['density']}) "
              f"-> {result['output']}")
    return 0

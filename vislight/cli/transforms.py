"""``vislight transforms``: the transform lab's charts, and a report of a scene's matrices.

Prints, for every object of the scene, what its model matrix does (det, condition number,
orthogonal / mirrors / flattens) and the angle error of each normal matrix on it; then
sweeps anisotropy (scale 1..10 on z) and shear (0..3) on the scene's first object and
writes, to ``DIR``:

- ``angle_error_anisotropy.png``, ``angle_error_shear.png``: max and mean angle error of
  each normal matrix, and the length error of the unnormalised inverse transpose;
- ``image_error.png``: the image error against the exact reference on both axes;
- ``renders.png``: the reference and each mode at the end of both sweeps;
- ``transforms.json``: every number in the charts.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

from vislight.core.resources import SCENES_DIR

SHORT = {"model": "model", "inverse-transpose": "inv-T",
         "inverse-transpose-unnormalized": "inv-T unnorm."}


def add_arguments(p: argparse.ArgumentParser) -> None:
    """Arguments of ``vislight transforms``."""
    p.add_argument("scene", nargs="?", default=str(SCENES_DIR / "ellipsoid.toml"),
                   help="scene (a file, or a shipped scene's name; a file of that name in "
                        "the working folder wins) whose matrices are reported and whose first "
                        "object is swept (default: data/scenes/ellipsoid.toml)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override a scene key, e.g. objects.0.transform.shear=[0,1,0]")
    p.add_argument("-o", "--output", metavar="DIR", default="out/transforms",
                   help="folder for the charts and transforms.json (default out/transforms)")
    p.add_argument("--quick", action="store_true",
                   help="5 steps per sweep and 200x200 renders instead of 19/13 and 320x320")
    p.add_argument("--no-images", action="store_true",
                   help="angle errors only (numpy, no renders, no image-error chart)")
    p.add_argument("--json", action="store_true", help="print transforms.json to stdout")


def object_reports(scene, file: str) -> list[dict]:
    """Matrix report and per-mode angle errors for every object of ``scene``."""
    from vislight.core.transforms import NORMAL_MATRIX_MODES, analyze, object_matrix
    from vislight.normals.matrix_error import normal_error
    from vislight.rendering.scene_view import fixed_resolution, object_mesh

    out = []
    for i, obj in enumerate(scene.objects):
        m = object_matrix(obj)
        rep = analyze(m)
        res = fixed_resolution(obj) if obj.shape != "mesh" else None
        mesh = object_mesh(obj, Path(file).parent, res)
        errors = {}
        for mode in NORMAL_MATRIX_MODES:
            e = normal_error(obj, mesh, mode, resolution=res)
            errors[mode] = {"mean_deg": e.mean, "max_deg": e.max,
                            "max_intensity_error": e.max_intensity}
        out.append({"object": i, "shape": obj.shape, "det": rep.det,
                    "condition": rep.condition, "rank": rep.rank,
                    "orthogonal": rep.orthogonal, "mirrors": rep.mirrors,
                    "flattens": rep.flattens, "summary": rep.summary(), "errors": errors})
    return out


def _print_reports(reports: list[dict], file: str) -> None:
    for r in reports:
        print(f"{file}: object {r['object']} ({r['shape']}): {r['summary']}")
        for mode, e in r["errors"].items():
            extra = (f", n.l off by up to {e['max_intensity_error']:.1%} from the length"
                     if mode.endswith("unnormalized") else "")
            print(f"  {SHORT[mode]:13s} angle error mean {e['mean_deg']:7.3f} deg, "
                  f"max {e['max_deg']:7.3f} deg{extra}")


def _print_sweep(name: str, steps) -> None:
    from vislight.core.transforms import NORMAL_MATRIX_MODES

    head = f"  {name:>10s} {'cond':>6s} " + " ".join(
        f"{SHORT[m] + ' max/mean':>22s}" for m in NORMAL_MATRIX_MODES)
    if steps and steps[0].image:
        head += "  image mean 1/255 (" + ", ".join(SHORT[m] for m in NORMAL_MATRIX_MODES) + ")"
    print(head)
    for s in steps:
        line = f"  {s.value:10.2f} {s.condition:6.2f} " + " ".join(
            f"{s.angle_max[m]:10.3f} /{s.angle_mean[m]:9.3f}" for m in NORMAL_MATRIX_MODES)
        if s.image:
            line += "  " + " ".join(f"{s.image[m]['mean']:7.2f}" for m in NORMAL_MATRIX_MODES)
        print(line)


def run(args: argparse.Namespace) -> int:
    """Report the scene's matrices, run both sweeps, write charts and numbers."""
    from vislight.cli.common import scene_from_args
    from vislight.core.outputs import check_output_dir

    check_output_dir(args.output, "-o")
    args.size = getattr(args, "size", None)
    scene, path = scene_from_args(args)  # validated and checked like every other command
    from vislight.lab.autores import resolve_scene

    scene = resolve_scene(scene)
    from vislight.core.errors import VislightError

    if not scene.objects:
        raise VislightError("the sweeps run on the scene's first object, and it has none",
                            str(path), "objects")
    if scene.objects[0].shape == "mesh":
        raise VislightError("the sweeps need an analytic shape as the first object, not a mesh",
                            str(path), "[[objects]][0].shape")
    from vislight.core.outputs import OutputPlan
    from vislight.rendering.preflight import scene_inputs

    out_dir = Path(args.output)
    # every chart and transforms.json checked before the sweeps: none may be the scene or
    # a mesh it reads (also through a symlink), a folder, a FIFO, or another of them
    plan = OutputPlan(output_files(out_dir, images=not args.no_images),
                      inputs=scene_inputs(scene, path), option="-o")
    with plan.writing():  # a full disk, a signal: the files and folders this run made go
        return _sweep_and_write(args, scene, path, out_dir)


def output_files(out_dir, images: bool = True) -> list[Path]:
    """Every file :func:`run` writes into ``out_dir`` (``images``: the render charts too)."""
    from vislight.lab.transform_lab import SWEEPS

    out_dir = Path(out_dir)
    files = [out_dir / f"angle_error_{name}.png" for name in SWEEPS]
    if images:
        files += [out_dir / "image_error.png", out_dir / "renders.png"]
    return [*files, out_dir / "transforms.json"]


def _sweep_and_write(args, scene, path, out_dir: Path) -> int:
    """Both sweeps, their charts and ``transforms.json`` into ``out_dir``."""
    from vislight.cli.common import atomic_output
    from vislight.lab.transform_charts import angle_chart, gallery, image_chart
    from vislight.lab.transform_lab import SWEEPS, run_sweep

    t0 = time.perf_counter()
    reports = object_reports(scene, str(path))
    text = not args.json  # with --json, stdout holds the JSON object only
    if text:
        _print_reports(reports, str(path))
    size = (200, 200) if args.quick else (320, 320)
    images = not args.no_images
    sweeps = {}
    for name in SWEEPS:
        sweeps[name] = run_sweep(scene, name, quick=args.quick, images=images, size=size,
                                 keep_last=images)
        if text:
            print(f"sweep {name} ({SWEEPS[name][0]}), angle error in degrees:")
            _print_sweep(name, sweeps[name])
    labels = {name: SWEEPS[name][0] for name in SWEEPS}
    written = []
    for name, steps in sweeps.items():
        p = out_dir / f"angle_error_{name}.png"
        angle_chart(steps, labels[name], f"{path.name}, first object ({scene.objects[0].shape}): "
                    f"normal matrix angle error against {name}", p)
        written.append(p)
    if images:
        p = out_dir / "image_error.png"
        image_chart(sweeps, labels, f"{path.name}: VTK render with each normal matrix against "
                    f"the exact reference ({size[0]}x{size[1]}, silhouette band 2 px left out)",
                    p)
        written.append(p)
        rows = []
        for name, steps in sweeps.items():
            last = steps[-1]
            imgs = [("exact reference", last.renders["reference"])]
            imgs += [(f"{SHORT[m]}: {last.image[m]['mean']:.1f}/255", last.renders[m])
                     for m in ("inverse-transpose", "inverse-transpose-unnormalized", "model")]
            rows.append((f"{name} = {last.value:g}", imgs))
        p = out_dir / "renders.png"
        gallery(rows, p)
        written.append(p)
    result = {"scene": str(path), "objects": reports, "size": list(size),
              "sweeps": {name: [s.to_dict() for s in steps] for name, steps in sweeps.items()},
              "seconds": round(time.perf_counter() - t0, 2)}
    p = out_dir / "transforms.json"
    with atomic_output(p) as tmp:
        tmp.write_text(json.dumps(result, indent=1), encoding="utf-8")
    written.append(p)
    if args.json:
        print(json.dumps(result))
        return 0
    print(f"wrote {', '.join(str(w) for w in written)} in {result['seconds']:.1f} s")
    return 0

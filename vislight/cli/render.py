"""``vislight render``: a scene rendered offscreen through VTK with our shaders."""

from __future__ import annotations

import argparse
import json
import logging
import statistics

from vislight.cli.common import add_scene_arguments, scene_from_args
from vislight.core.outputs import save_image
from vislight.rendering.preflight import scene_inputs

LOG = logging.getLogger(__name__)


def add_arguments(p: argparse.ArgumentParser) -> None:
    """Arguments of ``vislight render``."""
    add_scene_arguments(p)
    p.add_argument("-o", "--output", metavar="OUT.png", help="write the image here")
    p.add_argument("--frames", type=int, default=1, help="render N frames (timing)")
    p.add_argument("--json", action="store_true", help="print one JSON object of figures")


def render_stats(view, frames: int) -> dict:
    """Render ``frames`` frames; return first and median frame times and the counts."""
    times = [view.render() for _ in range(max(1, frames))]
    rest = times[1:] or times
    return {
        "first_frame_ms": round(times[0], 3),
        "median_frame_ms": round(statistics.median(rest), 3),
        "frames": len(times),
        "triangles": view.triangles,
        "size": list(view.scene.window.size),
        "shader_builds": view.builds.builds,
        "resolutions": [oa.resolution for oa in view.objects],
    }


def run(args: argparse.Namespace) -> int:
    """Render; write the PNG (atomically) and print figures."""
    if args.frames < 1:
        from vislight.core.errors import VislightError

        raise VislightError(f"expected at least 1 frame, got {args.frames}", "--frames")
    from vislight.cli.limits import RENDER_FRAMES, check_at_most, check_memory

    check_at_most(args.frames, "--frames", RENDER_FRAMES, "frames")
    from vislight.core.outputs import check_output_file

    check_output_file(args.output, "-o", inputs=[args.scene])
    scene, path = scene_from_args(args)
    inputs = scene_inputs(scene, path)
    check_output_file(args.output, "-o", inputs=inputs)
    check_memory(scene.window.size, "--size" if args.size else f"{path}: [window].size",
                 multisamples=scene.window.multisamples)
    from vislight.core.regimes import regime_warnings
    from vislight.rendering.scene_view import SceneView, read_pixels

    for w in regime_warnings(scene):
        LOG.warning(f"{path}: {w}")
    from vislight.lab.autores import resolve_scene

    view = SceneView(resolve_scene(scene), base_dir=path.parent)
    try:
        stats = render_stats(view, args.frames)
        image = read_pixels(view.plotter.ren_win)
    finally:
        view.close()
    if args.output:
        save_image(args.output, image, inputs=inputs, option="-o")
        stats["output"] = str(args.output)
    if any(o.resolution == "auto" for o in scene.objects):
        from vislight.lab.autores import auto_choices  # cached: the render chose them already

        stats["auto"] = auto_choices(scene)
    if args.json:
        print(json.dumps(stats))
    else:
        where = f" -> {args.output}" if args.output else ""
        print(
            f"{path}: {stats['triangles']:,} triangles, {scene.window.size[0]}x"
            f"{scene.window.size[1]}, first frame {stats['first_frame_ms']:.1f} ms, "
            f"median {stats['median_frame_ms']:.1f} ms{where}"
        )
        for choice in stats.get("auto", []):
            print(f"  object {choice['object']}: {choice['summary']}")
    return 0

"""``vislight run``: the main job without a display: every shipped scene rendered to ``out/``."""

from __future__ import annotations

import argparse
import logging
from pathlib import Path

from vislight.core.outputs import save_image
from vislight.core.resources import DEFAULT_SCENE, SCENES_DIR, find_scene
from vislight.rendering.preflight import scene_inputs

LOG = logging.getLogger(__name__)


def add_arguments(p: argparse.ArgumentParser) -> None:
    """Arguments of ``vislight run``."""
    p.add_argument("scene", nargs="?", help="a scene file, or a shipped scene's name (a file "
                   "of that name in the working folder wins); default: every shipped scene")
    p.add_argument("--headless", action="store_true",
                   help="render to files even with a display (where run opens the GUI)")
    p.add_argument("-o", "--out", "--output", dest="out", default="out",
                   help="output folder (default: out/)")


def run(args: argparse.Namespace) -> int:
    """Render the default scene (and the other shipped scenes) headless into ``out/``."""
    from vislight.cli.limits import check_memory
    from vislight.core.outputs import OutputPlan, check_output_dir
    from vislight.rendering.preflight import load_checked

    check_output_dir(args.out, "-o")
    if args.scene:
        scenes = [find_scene(args.scene)]
    else:
        scenes = [DEFAULT_SCENE] + sorted(p for p in SCENES_DIR.glob("*.toml") if p != DEFAULT_SCENE)
    out = Path(args.out)
    loaded = []
    for path in scenes:  # every scene loaded and checked (memory too) before any is drawn
        scene, warnings = load_checked(path)
        for warning in warnings:
            LOG.warning(f"{path}: {warning}")
        check_memory(scene.window.size, f"{path}: [window].size",
                     multisamples=scene.window.multisamples)
        loaded.append((path, scene))
    # every picture checked against every scene's files (and each other) before the first
    # render: out/a.png may not be a link to b.toml or to a mesh b.toml reads
    inputs = [f for path, scene in loaded for f in scene_inputs(scene, path)]
    plan = OutputPlan([out / f"{path.stem}.png" for path, _ in loaded], inputs=inputs,
                      option="-o", image=True)
    from vislight.core.display import headless_note

    prefix, warning = headless_note()  # a DISPLAY that does not answer: said, not silent
    if warning:
        LOG.warning(f"run: {warning}")
    print(f"{prefix}rendering {len(scenes)} scene(s) headless into {out.resolve()}/")
    with plan.writing():
        _render_all(loaded, out, inputs)
    print(f"done: open {out / (scenes[0].stem + '.png')} to see the default scene")
    return 0


def _render_all(loaded, out: Path, inputs) -> None:
    """Render each loaded ``(path, scene)`` into ``out/<stem>.png``."""
    from vislight.lab.autores import resolve_scene
    from vislight.rendering.scene_view import SceneView

    for path, scene in loaded:
        view = SceneView(resolve_scene(scene), base_dir=path.parent)
        try:
            image = view.image()
            tris = view.triangles
        finally:
            view.close()
        target = out / f"{path.stem}.png"
        save_image(target, image, inputs=inputs, option="-o")
        print(f"  {path.name:28s} {tris:>9,} triangles -> {target}")

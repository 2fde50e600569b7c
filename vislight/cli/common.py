"""Pieces the subcommands share: loading a scene with overrides, writing files safely."""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from vislight.core.atomic_write import atomic_output
from vislight.scene import Scene
from vislight.scene.overrides import apply_overrides, parse_size

__all__ = ["add_scene_arguments", "apply_overrides", "parse_size", "scene_from_args", "save_png",
           "atomic_output"]


def add_scene_arguments(p: argparse.ArgumentParser) -> None:
    """SCENE, --size and --set, as every command that renders takes them."""
    p.add_argument("scene", help="scene file (TOML); see docs/scene-format.md")
    p.add_argument("--size", metavar="WxH", help="window size, overriding [window].size")
    p.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a scene key, e.g. shading.interpolation=vertex or objects.0.resolution=16",
    )


def scene_from_args(args: argparse.Namespace) -> tuple[Scene, Path]:
    """Load ``args.scene``, apply ``--size`` and ``--set`` (validated like the file), check it.

    Through :func:`vislight.render.preflight.load_checked`, the one load path of every
    command and the GUI. Warnings (an empty file, repaired mesh files) go to stderr; every
    error is a ``VislightError``.
    """
    from vislight.render.preflight import load_checked

    path = Path(args.scene)
    scene, warnings = load_checked(path, args.overrides, getattr(args, "size", None))
    for warning in warnings:
        print(f"warning: {path}: {warning}", file=sys.stderr)
    return scene, path


def scene_inputs(scene: Scene, path: str | os.PathLike) -> list[Path]:
    """The files a command on ``scene`` (read from ``path``) reads: the scene and its meshes.

    An output may be none of them (:func:`vislight.core.atomic_write.resolve_output`).
    """
    from vislight.mesh.read import resolve_path

    base = Path(path).parent
    files = [Path(path)]
    files += [resolve_path(o.path, base) for o in scene.objects
              if getattr(o, "shape", None) == "mesh" and getattr(o, "path", None)]
    return files


def save_image(path: str | os.PathLike, image, *, inputs=(), option: str | None = None) -> None:
    """Write an RGB uint8 array atomically, in the format the name's extension says.

    ``.png``, ``.jpg``/``.jpeg`` and ``.tif``/``.tiff``; another extension is refused with
    one line listing these (:func:`vislight.cli.outputs.image_format`).
    """
    from PIL import Image

    from vislight.cli.outputs import image_format
    from vislight.core.atomic_write import resolve_output

    resolve_output(path, inputs=inputs, option=option)  # a device or an input: say so first
    fmt = image_format(path, option)
    extra = {"quality": 95} if fmt == "JPEG" else {}
    with atomic_output(path, inputs=inputs, option=option) as tmp:
        Image.fromarray(image).save(tmp, format=fmt, **extra)


def save_png(path: str | os.PathLike, image, **kwargs) -> None:
    """Write an RGB uint8 array (PNG, or what the extension names), atomically."""
    save_image(path, image, **kwargs)

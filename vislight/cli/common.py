"""Pieces the subcommands share: loading a scene with overrides, writing files safely."""

from __future__ import annotations

import argparse
import logging
from pathlib import Path

from vislight.core.atomic_write import atomic_output
from vislight.scene import Scene
from vislight.scene.overrides import apply_overrides, parse_size

LOG = logging.getLogger(__name__)

__all__ = ["add_scene_arguments", "apply_overrides", "parse_size", "scene_from_args",
           "atomic_output"]


def add_scene_arguments(p: argparse.ArgumentParser) -> None:
    """SCENE, --size and --set, as every command that renders takes them."""
    p.add_argument("scene", help="scene file (TOML; see docs/scene-format.md) or a shipped "
                   "scene's name (three_spheres, ...); a file of that name in the working "
                   "folder wins")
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

    Through :func:`vislight.rendering.preflight.load_checked`, the one load path of every
    command and the GUI. ``args.scene`` may name a shipped scene
    (:func:`vislight.core.resources.find_scene`: a file at that path wins); the path
    returned is the file read. Warnings (an empty file, repaired mesh files) go to stderr;
    every error is a ``VislightError``.
    """
    from vislight.core.resources import find_scene
    from vislight.rendering.preflight import load_checked

    path = find_scene(args.scene)
    scene, warnings = load_checked(path, args.overrides, getattr(args, "size", None))
    for warning in warnings:
        LOG.warning(f"{path}: {warning}")
    return scene, path

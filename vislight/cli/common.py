"""Pieces the subcommands share: loading a scene with overrides, writing files safely."""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from vislight.core.atomic_write import atomic_output
from vislight.core.errors import VislightError
from vislight.scene import Scene, apply_override, load_scene, parse_override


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


def apply_overrides(scene: Scene, overrides: list[tuple[str, object]]) -> Scene:
    """Apply ``--set`` overrides in order, each validated like the file.

    One that is invalid on its own but valid once a later one is in (``shape=mesh`` before
    ``path=...``) is retried after the others, unless a later one set the same key; the
    first error that remains is raised.
    """
    pending = list(enumerate(overrides))
    while pending:
        failed: list[tuple[int, tuple[str, object]]] = []
        error: VislightError | None = None
        for i, (key, value) in pending:
            try:
                scene = apply_override(scene, key, value, file=f"--set {key}")
            except VislightError as exc:
                failed.append((i, (key, value)))
                error = error or exc
        if len(failed) == len(pending):
            raise error
        failed_at = {i for i, _ in failed}
        went_in = [(j, key) for j, (key, _) in pending if j not in failed_at]
        # a later override of the same key that went in wins over a failed earlier one
        pending = [(i, (key, value)) for i, (key, value) in failed
                   if not any(k == key and j > i for j, k in went_in)]
    return scene


def parse_size(text: str) -> tuple[int, int]:
    """Parse ``--size WIDTHxHEIGHT`` (``640x480``).

    Raises
    ------
    VislightError
        When ``text`` is not two integers joined by ``x``.
    """
    import re

    from vislight.core.atomic_write import shown

    m = re.fullmatch(r"\s*([-+]?\d+)\s*[xX]\s*([-+]?\d+)\s*", text)
    if not m:
        raise VislightError(f"expected WIDTHxHEIGHT, got {shown(text, 60)!r}", "--size")
    if len(m.group(1)) > 9 or len(m.group(2)) > 9:
        raise VislightError(f"expected WIDTHxHEIGHT in pixels, got {shown(text, 60)!r}: "
                            "far too large", "--size")
    w, h = int(m.group(1)), int(m.group(2))
    if w < 0 or h < 0:
        raise VislightError(f"expected WIDTHxHEIGHT in pixels, got {text.strip()!r}: a size "
                            "cannot be negative", "--size")
    return w, h


def scene_from_args(args: argparse.Namespace) -> tuple[Scene, Path]:
    """Load ``args.scene``, apply ``--size`` and ``--set`` (validated like the file), check it.

    Warnings about repaired mesh files go to stderr; every error is a ``VislightError``.
    """
    path = Path(args.scene)
    scene = load_scene(path)
    scene = apply_overrides(scene, [parse_override(text) for text in args.overrides])
    if args.size:
        scene = apply_override(scene, "window.size", list(parse_size(args.size)), file="--size")
    # files the scene names, transforms, the light: all checked before VTK opens a window
    from vislight.render.preflight import check_scene

    for warning in check_scene(scene, str(path), path.parent):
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

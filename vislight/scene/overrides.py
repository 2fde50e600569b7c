"""``--set`` overrides applied in order, and ``--size WxH``: validated like the file."""

from __future__ import annotations

from vislight.core.errors import VislightError, show
from vislight.scene.load import apply_override
from vislight.scene.schema import Scene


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

    m = re.fullmatch(r"\s*([-+]?\d+)\s*[xX]\s*([-+]?\d+)\s*", text)
    if not m:
        raise VislightError(f"expected WIDTHxHEIGHT, got {show(repr(text), 60)}", "--size")
    if len(m.group(1)) > 9 or len(m.group(2)) > 9:
        raise VislightError(f"expected WIDTHxHEIGHT in pixels, got {show(repr(text), 60)}: "
                            "far too large", "--size")
    w, h = int(m.group(1)), int(m.group(2))
    if w < 0 or h < 0:
        raise VislightError(f"expected WIDTHxHEIGHT in pixels, got {text.strip()!r}: a size "
                            "cannot be negative", "--size")
    return w, h

"""Upper bounds of the command line's counts, and memory checked before allocating.

Every count an option takes has a documented range (docs/reliability.md, "Limits"); past
it the command refuses with one line before any work. The memory a render needs grows
with its pixels; it is estimated from figures measured on this renderer and compared with
the memory available, so an 8192x8192 sweep is refused with one line instead of aborting
inside VTK.
"""

from __future__ import annotations

import os

from vislight.core.errors import VislightError

#: ``vislight render --frames``
RENDER_FRAMES = (1, 10_000)
#: ``vislight bench --frames`` (per point: the first frame plus the median of the rest)
BENCH_FRAMES = (2, 1_000)
#: ``vislight compare --band`` in pixels: half the largest window side (8192); past
#: half the window's short side the band leaves nothing to compare anyway
BAND_PIXELS = (0, 4_096)
#: ``vislight paraview --pieces``: pieces per object (one per MPI rank)
PARAVIEW_PIECES = (1, 1_024)
#: ``vislight bench --tolerance`` in 1/255 (an error cannot exceed 255)
TOLERANCE = (0.0, 255.0)

#: resident memory of a command before its pixels (Python, VTK, numpy, EGL), bytes;
#: measured 300-330 MB at 400x300 (``/usr/bin/time -f %M vislight render|compare``)
BASE_BYTES = 350 * 2**20
#: bytes a pixel for a render read back (measured 42: 3.06 GB at 8192x8192)
RENDER_BYTES_PER_PIXEL = 48
#: bytes a pixel for a render measured against the exact float64 reference, per-term
#: renders and the heatmap included (measured 307-330 at 1600x1200)
MEASURE_BYTES_PER_PIXEL = 340
#: bytes a pixel for each multisample (colour and depth)
SAMPLE_BYTES = 8

#: ``VISLIGHT_MEMORY_AVAILABLE``: bytes to take as available instead of the system's figure
MEMORY_ENV = "VISLIGHT_MEMORY_AVAILABLE"


def check_at_most(value: int | float, option: str, bounds: tuple, unit: str = "") -> None:
    """Refuse ``value`` above ``bounds[1]`` with one line naming ``option`` and the limit.

    (The lower bound is each command's own check, with its own message.)
    """
    hi = bounds[1]
    if value > hi:
        text = str(value)
        shown = text if len(text) <= 40 else f"a number of {len(text)} digits"
        unit = f" {unit}" if unit else ""
        raise VislightError(f"expected at most {hi:,g}{unit} (the limit; "
                            f"docs/reliability.md), got {shown}", option)


def available_memory() -> int | None:
    """Bytes of memory this process may still use: MemAvailable, or the cgroup's room.

    ``VISLIGHT_MEMORY_AVAILABLE`` (bytes) overrides it. ``None`` when it cannot be told.
    """
    env = os.environ.get(MEMORY_ENV, "").strip()
    if env.isascii() and env.isdigit():  # ASCII digits only: "³".isdigit() is true
        return int(env)
    figures = []
    try:
        with open("/proc/meminfo", encoding="ascii") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    figures.append(int(line.split()[1]) * 1024)
    except (OSError, ValueError, IndexError):
        pass
    try:
        with open("/sys/fs/cgroup/memory.max", encoding="ascii") as f:
            top = f.read().strip()
        if top.isascii() and top.isdigit():
            with open("/sys/fs/cgroup/memory.current", encoding="ascii") as f:
                figures.append(int(top) - int(f.read().strip()))
    except (OSError, ValueError):
        pass
    return min(figures) if figures else None


def _gb(n: float) -> str:
    return f"{n / 2**30:.1f} GB" if n >= 2**30 else f"{n / 2**20:.0f} MB"


def estimate_bytes(size: tuple[int, int], *, reference: bool, multisamples: int = 0) -> int:
    """Memory a command needs for a ``size`` render (and the reference when ``reference``)."""
    per_pixel = MEASURE_BYTES_PER_PIXEL if reference else RENDER_BYTES_PER_PIXEL
    per_pixel += SAMPLE_BYTES * max(0, int(multisamples))
    return BASE_BYTES + per_pixel * int(size[0]) * int(size[1])


def check_memory(size: tuple[int, int], option: str, *, reference: bool = False,
                 multisamples: int = 0) -> None:
    """Refuse a window size whose render would not fit in the memory available.

    Parameters
    ----------
    size : (int, int)
        Width and height in pixels.
    option : str
        What set the size (``--size``, ``SCENE: [window].size``), for the message.
    reference : bool
        The command also ray-casts the exact reference at that size (compare, bench).
    multisamples : int
        MSAA samples per pixel.
    """
    need = estimate_bytes(size, reference=reference, multisamples=multisamples)
    have = available_memory()
    if have is not None and need > have:
        what = "the render and the exact reference" if reference else "the render"
        raise VislightError(
            f"{size[0]}x{size[1]} needs about {_gb(need)} of memory for {what}, but "
            f"{_gb(have)} is available; use a smaller size", option)

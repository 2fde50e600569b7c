"""The bench charts (matplotlib, Agg): error against time, against triangles, the failure map."""

from __future__ import annotations

from pathlib import Path

COLORS = {"flat": "#d62728", "vertex": "#ff7f0e", "fragment": "#1f77b4"}
MARKERS = {"sphere": "o", "cylinder": "s", "cone": "^", "ellipsoid": "D"}
FLOOR = 0.01  # errors below this (1/255) are drawn at it on the log axes
#: the charts :func:`write_charts` draws into the output folder, by kind
CHART_FILES = {"error_vs_time": "error_vs_time.png",
               "error_vs_triangles": "error_vs_triangles.png",
               "failure_map": "failure_map.png"}


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def pareto_front(points: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """The points no other point beats in both coordinates (lower is better), by x.

    Examples
    --------
    >>> pareto_front([(1, 5), (2, 3), (3, 4), (4, 1)])
    [(1, 5), (2, 3), (4, 1)]
    """
    front = []
    best = float("inf")
    for x, y in sorted(points):
        if y < best:
            front.append((x, y))
            best = y
    return front


def _save(fig, path: Path) -> str:
    from vislight.core.atomic_write import atomic_output

    with atomic_output(path) as tmp:
        fig.savefig(tmp, format="png", dpi=110)
    return str(path)


def _subtitle(meta: dict) -> str:
    v = meta.get("versions", {})
    return (f"{meta.get('size', '')}, MSAA off, VTK {v.get('vtk', '?')}, "
            f"{v.get('renderer', 'unknown renderer')[:60]}")


def error_vs_time(rows: list[dict], path: Path, meta: dict, metric: str = "mean") -> str:
    """Error against median frame time, log-log, one colour per interpolation, Pareto front."""
    plt = _plt()
    main = [r for r in rows if r["sweep"] == "main"]
    fig, ax = plt.subplots(figsize=(7.5, 5.2))
    for interp, color in COLORS.items():
        sel = [r for r in main if r["interpolation"] == interp]
        if not sel:
            continue
        ax.scatter([r["median_frame_ms"] for r in sel],
                   [max(FLOOR, r[f"error_{metric}"]) for r in sel],
                   s=14, alpha=0.55, color=color, label=interp, edgecolors="none")
    front = pareto_front([(r["median_frame_ms"], max(FLOOR, r[f"error_{metric}"]))
                          for r in main])
    if front:
        xs, ys = zip(*front)
        ax.step(xs, ys, where="post", color="black", lw=1.3, label="Pareto front")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("median frame time (ms)")
    ax.set_ylabel(f"{metric} error against the exact reference (1/255)")
    ax.set_title(f"Error against frame time\n{_subtitle(meta)}", fontsize=9)
    ax.grid(True, which="both", alpha=0.25)
    ax.legend(fontsize=8)
    fig.tight_layout()
    out = _save(fig, path)
    plt.close(fig)
    return out


def error_vs_triangles(rows: list[dict], path: Path, meta: dict, metric: str = "mean") -> str:
    """Error against triangle count, log-log; colour per interpolation, marker per shape."""
    plt = _plt()
    main = [r for r in rows if r["sweep"] == "main"]
    fig, ax = plt.subplots(figsize=(7.5, 5.2))
    for interp, color in COLORS.items():
        for shape, marker in MARKERS.items():
            sel = [r for r in main if r["interpolation"] == interp and r["shape"] == shape]
            if not sel:
                continue
            ax.scatter([r["triangles"] for r in sel],
                       [max(FLOOR, r[f"error_{metric}"]) for r in sel], s=16, alpha=0.55,
                       color=color, marker=marker, edgecolors="none")
    from matplotlib.lines import Line2D

    handles = [Line2D([], [], color=c, marker="o", ls="", label=i) for i, c in COLORS.items()]
    handles += [Line2D([], [], color="grey", marker=m, ls="", label=s)
                for s, m in MARKERS.items() if any(r["shape"] == s for r in main)]
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("triangles")
    ax.set_ylabel(f"{metric} error against the exact reference (1/255)")
    ax.set_title(f"Error against triangles\n{_subtitle(meta)}", fontsize=9)
    ax.grid(True, which="both", alpha=0.25)
    ax.legend(handles=handles, fontsize=8, ncol=2)
    fig.tight_layout()
    out = _save(fig, path)
    plt.close(fig)
    return out


def failure_map(table: dict[str, dict[float, int | None]], ladder_max: int, path: Path,
                meta: dict, tolerance: float, metric: str = "mean") -> str:
    """For each interpolation, the coarsest resolution meeting the tolerance vs shininess."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7.5, 5.0))
    never_y = ladder_max * 1.6
    for interp, color in COLORS.items():
        d = table.get(interp)
        if not d:
            continue
        xs = sorted(d)
        ys = [d[x] if d[x] is not None else never_y for x in xs]
        ax.plot(xs, ys, "-", color=color, lw=1.5, label=interp)
        for x, y, raw in zip(xs, ys, (d[x] for x in xs)):
            ax.plot([x], [y], "x" if raw is None else "o", color=color, ms=7 if raw is None
                    else 5)
    ax.axhline(ladder_max, color="grey", lw=0.8, ls="--")
    firsts = [min(d) for d in table.values() if d]
    if firsts:
        ax.text(min(firsts), never_y * 1.08, "x = never meets it on the ladder", fontsize=8,
                color="grey")
    ax.set_xscale("log")
    ax.set_yscale("log", base=2)
    ax.set_ylim(2, never_y * 1.5)
    ax.set_xlabel("shininess")
    ax.set_ylabel("coarsest resolution (segments) that meets it")
    ax.set_title(f"Failure map: sphere, Phong model, {metric} error <= {tolerance:g}/255\n"
                 f"{_subtitle(meta)}", fontsize=9)
    ax.grid(True, which="both", alpha=0.25)
    ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    out = _save(fig, path)
    plt.close(fig)
    return out


def write_charts(result, out_dir) -> dict[str, str]:
    """Draw all three charts of a :class:`~vislight.lab.bench.BenchResult` into ``out_dir``.

    Their names are :data:`CHART_FILES`.
    """
    from vislight.lab.bench import coarsest_meeting

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    cfg = result.config
    meta = {"versions": result.versions, "size": f"{cfg.size[0]}x{cfg.size[1]}"}
    table = coarsest_meeting(result.rows, cfg.tolerance, cfg.metric)
    return {
        "error_vs_time": error_vs_time(result.rows, out / CHART_FILES["error_vs_time"], meta),
        "error_vs_triangles": error_vs_triangles(
            result.rows, out / CHART_FILES["error_vs_triangles"], meta),
        "failure_map": failure_map(table, max(cfg.failure_resolutions),
                                   out / CHART_FILES["failure_map"], meta, cfg.tolerance,
                                   cfg.metric),
    }

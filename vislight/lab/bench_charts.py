"""The bench charts (matplotlib, Agg): error against time, against triangles, the failure map.

The error-against-time charts are for choosing: a panel per shape, a line per
interpolation through its resolutions, the tolerance, auto resolution's choice and the
Pareto front labelled with its settings; once for a broad highlight (the mean error
against ``[quality]``'s default tolerance) and once for a failure regime, a narrow
highlight, against the failure map's criterion (the max error), where Gouraud never
converges.
"""

from __future__ import annotations

from pathlib import Path

COLORS = {"flat": "#d62728", "vertex": "#ff7f0e", "fragment": "#1f77b4"}
MARKERS = {"sphere": "o", "cylinder": "s", "cone": "^", "ellipsoid": "D"}
FLOOR = 0.01  # errors below this (1/255) are drawn at it on the log axes
#: the charts :func:`write_charts` draws into the output folder, by kind
CHART_FILES = {"error_vs_time": "error_vs_time.png",
               "error_vs_time_narrow": "error_vs_time_narrow.png",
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


def _label_without_overlap(ax, placed: list, x: float, y: float, text: str, **kw) -> bool:
    """Write ``text`` next to data point (x, y) unless it would cover a label already there.

    ``placed`` holds the display-space boxes of the labels written so far (this axes'); call
    once the axes' scales, limits and layout are final.
    """
    offset = kw.pop("offset", (4, 3))
    t = ax.annotate(text, (x, y), xytext=offset, textcoords="offset points", **kw)
    box = t.get_window_extent(renderer=ax.figure.canvas.get_renderer()).expanded(1.04, 1.08)
    if any(box.overlaps(b) for b in placed):
        t.remove()
        return False
    placed.append(box)
    return True


def _panel_rows(rows: list[dict], sweep: str, shape: str, shininess: float) -> list[dict]:
    return [r for r in rows if r["sweep"] == sweep and r["shape"] == shape
            and r["model"] == _chart_model(rows) and r["shininess"] == shininess]


def _chart_model(rows: list[dict]) -> str:
    """The Phong model when the sweep has it, else the first model of the main sweep."""
    from vislight.lab.bench import CHART_MODEL

    models = [r["model"] for r in rows if r["sweep"] == "main"]
    return CHART_MODEL if CHART_MODEL in models else (models[0] if models else CHART_MODEL)


def error_vs_time(rows: list[dict], path: Path, meta: dict, metric: str = "mean",
                  shininess: float = 10.0, tolerance: float = 1.0,
                  regime: str = "") -> str:
    """Error against frame time, a panel per shape, a line per interpolation.

    Each line runs through the sweep's resolutions (the markers are labelled with it, where
    a label fits); the dashed line is the tolerance; a star marks what
    ``resolution = "auto"`` chose (hollow where it misses); circled points are the panel's
    Pareto front (nothing both faster and more accurate), labelled with their settings.
    """
    plt = _plt()
    model = _chart_model(rows)
    shapes = [s for s in MARKERS if any(r["sweep"] == "main" and r["shape"] == s
                                        for r in rows)]
    ncols = 2 if len(shapes) > 1 else 1
    nrows = max(1, -(-len(shapes) // ncols))
    fig, axes = plt.subplots(nrows, ncols, figsize=(6.2 * ncols, 4.6 * nrows), squeeze=False,
                             sharey=True)
    err = f"error_{metric}"
    for ax in axes.flat[len(shapes):]:
        ax.set_visible(False)
    labels: dict = {}  # per axes: (priority, x, y, text, style) to write once laid out
    for ax, shape in zip(axes.flat, shapes):
        todo = labels.setdefault(ax, [])
        sel = _panel_rows(rows, "main", shape, shininess)
        front = set(pareto_front([(r["median_frame_ms"], max(FLOOR, r[err])) for r in sel]))
        ax.axhline(tolerance, color="0.35", lw=1.0, ls="--", zorder=1)
        for interp, color in COLORS.items():
            line = sorted((r for r in sel if r["interpolation"] == interp),
                          key=lambda r: r["resolution"])
            if not line:
                continue
            xs = [r["median_frame_ms"] for r in line]
            ys = [max(FLOOR, r[err]) for r in line]
            ax.plot(xs, ys, "-o", color=color, ms=4, lw=1.4, label=interp, zorder=3)
            for r, x, y in zip(line, xs, ys):
                if (x, y) in front:
                    ax.plot([x], [y], "o", ms=10, mfc="none", mec="black", mew=1.1, zorder=4)
                    todo.append((1, x, y, f"{interp} {r['resolution']} ({r['triangles']:,} tris)",
                                 {"fontsize": 7, "color": "black", "offset": (6, -10)}))
                else:
                    todo.append((2, x, y, str(r["resolution"]),
                                 {"fontsize": 7, "color": color}))
            for a in _panel_rows(rows, "auto", shape, shininess):
                if a["interpolation"] != interp:
                    continue
                x, y = a["median_frame_ms"], max(FLOOR, a[err])
                met = a.get("auto_met") in (True, "True", "true", 1)
                ax.plot([x], [y], "*", ms=15, color=color if met else "white", mec="black",
                        mew=0.9, zorder=7)
                todo.append((0, x, y, f"auto {a['resolution']}",
                             {"fontsize": 7, "color": "black", "weight": "bold",
                              "offset": (7, 5)}))
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(shape, fontsize=10)
        ax.grid(True, which="both", alpha=0.2)
        if ax in axes[-1]:
            ax.set_xlabel("median frame time (ms)")
        if ax in axes[:, 0]:
            ax.set_ylabel(f"{metric} error, outline counted (1/255)")
    from matplotlib.lines import Line2D

    handles = [Line2D([], [], color=c, marker="o", ms=4, label=f"{i} (labels: segments)")
               for i, c in COLORS.items() if any(r["interpolation"] == i for r in rows)]
    handles += [
        Line2D([], [], color="0.35", ls="--", label=f"tolerance {tolerance:g}/255"),
        Line2D([], [], color="grey", marker="*", ms=12, ls="", mec="black",
               label='resolution = "auto" (mean <= 1/255; hollow: misses)'),
        Line2D([], [], marker="o", ms=10, mfc="none", mec="black", ls="",
               label="Pareto front (nothing faster and more accurate)"),
    ]
    fig.legend(handles=handles, loc="lower center", ncol=3, fontsize=8, frameon=False)
    head = f"{regime}: " if regime else ""
    fig.suptitle(f"{head}error against frame time, {model} model, shininess {shininess:g}\n"
                 f"{_subtitle(meta)}", fontsize=9)
    from matplotlib.ticker import FuncFormatter, NullFormatter

    for ax in labels:
        lo, hi = ax.get_xlim()
        ax.set_xlim(lo, hi * (hi / lo) ** 0.28)  # room on the right for the labels
        ax.set_ylim(ax.get_ylim())  # labels must not move the limits they were placed by
        ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    for ax, todo in labels.items():
        placed: list = []
        for _, x, y, text, style in sorted(todo, key=lambda t: t[0]):
            _label_without_overlap(ax, placed, x, y, text, zorder=8, **style)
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
    """Draw every chart of a :class:`~vislight.lab.bench.BenchResult` into ``out_dir``.

    Their names are :data:`CHART_FILES`.
    """
    from vislight.lab.bench import coarsest_meeting

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    cfg = result.config
    meta = {"versions": result.versions, "size": f"{cfg.size[0]}x{cfg.size[1]}"}
    table = coarsest_meeting(result.rows, cfg.tolerance, cfg.metric)
    return {
        "error_vs_time": error_vs_time(result.rows, out / CHART_FILES["error_vs_time"], meta,
                                       "mean", min(cfg.shininess), 1.0,
                                       "Broad highlight"),
        "error_vs_time_narrow": error_vs_time(
            result.rows, out / CHART_FILES["error_vs_time_narrow"], meta, cfg.metric,
            max(cfg.shininess), cfg.tolerance, "Failure regime, narrow highlight"),
        "error_vs_triangles": error_vs_triangles(
            result.rows, out / CHART_FILES["error_vs_triangles"], meta),
        "failure_map": failure_map(table, max(cfg.failure_resolutions),
                                   out / CHART_FILES["failure_map"], meta, cfg.tolerance,
                                   cfg.metric),
    }

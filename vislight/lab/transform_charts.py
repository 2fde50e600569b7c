"""Charts of the transform lab (matplotlib, Agg): angle and image error against the sweeps."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from vislight.core.transforms import NORMAL_MATRIX_MODES

#: line style per normal matrix mode
STYLE = {
    "model": {"color": "#d62728", "marker": "o", "label": "model: mat3(M) (naive)"},
    "inverse-transpose": {"color": "#1f77b4", "marker": "s",
                          "label": "inverse transpose, re-normalised"},
    "inverse-transpose-unnormalized": {"color": "#2ca02c", "marker": "^", "linestyle": "--",
                                       "label": "inverse transpose, not re-normalised"},
}


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(fig, path: Path) -> None:
    from vislight.core.atomic_write import atomic_output

    with atomic_output(path) as tmp:
        fig.savefig(tmp, format="png", dpi=110)


def angle_chart(steps, xlabel: str, title: str, path: Path) -> None:
    """Max and mean angle error, and the length error of the unnormalised mode."""
    plt = _plt()
    x = np.array([s.value for s in steps])
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    for mode in NORMAL_MATRIX_MODES:
        st = STYLE[mode]
        axes[0].plot(x, [s.angle_max[mode] for s in steps], **st, markersize=4)
        axes[1].plot(x, [s.angle_mean[mode] for s in steps], **st, markersize=4)
    axes[0].plot(x, [s.bound_deg for s in steps], color="grey", linestyle=":",
                 label="bound arctan((c - 1/c)/2), c = condition")
    axes[0].set_title("max angle error over the vertices")
    axes[1].set_title("mean angle error over the vertices")
    for ax in axes[:2]:
        ax.set_ylabel("degrees")
        ax.set_ylim(bottom=-2)
    worst = max(max(s.angle_max[m] for s in steps)
                for m in ("inverse-transpose", "inverse-transpose-unnormalized"))
    axes[0].text(0.98, 0.45, "both inverse-transpose lines lie at 0\n"
                 f"(same direction; largest measured {worst:.1e} deg)",
                 transform=axes[0].transAxes, ha="right", va="bottom", fontsize=8,
                 color="#1f77b4")
    un = "inverse-transpose-unnormalized"
    axes[2].plot(x, [s.intensity_max[un] for s in steps], **STYLE[un], markersize=4)
    axes[2].set_title("not re-normalised: max |1 - |inv(M)^T n||")
    axes[2].set_ylabel("relative error of n . l")
    for ax in axes:
        ax.set_xlabel(xlabel)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8, loc="lower right", bbox_to_anchor=(1.0, 0.08))
    fig.suptitle(title, fontsize=11, parse_math=False)  # it names the file: text, not TeX
    fig.tight_layout()
    _save(fig, path)
    plt.close(fig)


def image_chart(sweeps: dict, labels: dict, title: str, path: Path) -> None:
    """Image error (mean and p99, 1/255) of each mode against each sweep's axis."""
    plt = _plt()
    fig, axes = plt.subplots(1, len(sweeps), figsize=(6.5 * len(sweeps), 4.4), squeeze=False)
    for ax, (name, steps) in zip(axes[0], sweeps.items()):
        x = np.array([s.value for s in steps])
        for mode in NORMAL_MATRIX_MODES:
            st = dict(STYLE[mode])
            ax.plot(x, [s.image[mode]["mean"] for s in steps], **{**st, "linestyle": "-"},
                    markersize=4)
            ax.plot(x, [s.image[mode]["p99"] for s in steps], color=st["color"],
                    linestyle=":", alpha=0.8)
        ax.axhline(1.0, color="black", linewidth=0.8, alpha=0.6)
        ax.text(x[-1], 1.05, "1/255", ha="right", va="bottom", fontsize=8)
        ax.set_yscale("log")
        ax.set_xlabel(labels[name])
        ax.set_ylabel("error against the exact reference, 1/255")
        ax.set_title(f"{name}: mean (solid) and 99th percentile (dotted)")
        ax.grid(alpha=0.3, which="both")
    axes[0][0].legend(fontsize=8, loc="center right")
    fig.suptitle(title, fontsize=11, parse_math=False)  # it names the file: text, not TeX
    fig.tight_layout()
    _save(fig, path)
    plt.close(fig)


def gallery(rows: list[tuple[str, list[tuple[str, np.ndarray]]]], path: Path) -> None:
    """Rows of labelled images (uint8), e.g. reference and each mode at a sweep's end."""
    plt = _plt()
    ncol = max(len(r[1]) for r in rows)
    fig, axes = plt.subplots(len(rows), ncol, figsize=(2.6 * ncol, 2.8 * len(rows)),
                             squeeze=False)
    for r, (row_title, images) in enumerate(rows):
        for c in range(ncol):
            ax = axes[r][c]
            ax.set_xticks([])
            ax.set_yticks([])
            if c < len(images):
                label, img = images[c]
                ax.imshow(img)
                ax.set_title(label, fontsize=8)
            else:
                ax.axis("off")
        axes[r][0].set_ylabel(row_title, fontsize=9)
    fig.tight_layout()
    _save(fig, path)
    plt.close(fig)

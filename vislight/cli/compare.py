"""``vislight compare``: a scene through VTK and through the exact reference; the error."""

from __future__ import annotations

import argparse
import json
import logging

from vislight.cli.common import add_scene_arguments, atomic_output, scene_from_args
from vislight.rendering.preflight import scene_inputs

LOG = logging.getLogger(__name__)


def add_arguments(p: argparse.ArgumentParser) -> None:
    """Arguments of ``vislight compare``."""
    add_scene_arguments(p)
    p.add_argument("--json", action="store_true", help="print one JSON object of figures")
    p.add_argument("--heatmap", metavar="OUT.png",
                   help="write render | reference | error heatmap (1/255 colour bar)")
    p.add_argument("--band", type=int, default=2,
                   help="silhouette band left out, in pixels (default 2)")
    p.add_argument("--silhouettes", choices=("counted", "banded"), default="counted",
                   help="counted (default): every pixel either image covers, the band only "
                        "either side of the exact outline, so a faceted outline counts; "
                        "banded: the pixels both cover, a band along both outlines left out "
                        "(the lighting alone)")
    p.add_argument("--no-terms", action="store_true",
                   help="skip the per-term renders (faster; no per-term figures)")


def save_heatmap(path, render, reference, error, title: str = "", *, inputs=()) -> None:
    """Write render | reference | error (1/255, with a colour bar) as one PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    h, w = render.shape[:2]
    fig_w = 3 * w / 100 + 1.6
    fig, axes = plt.subplots(1, 3, figsize=(fig_w, h / 100 + 0.9), dpi=100,
                             gridspec_kw={"width_ratios": [1, 1, 1.18]})
    axes[0].imshow(render)
    axes[0].set_title("render (VTK)", fontsize=9)
    axes[1].imshow(reference)
    axes[1].set_title("exact reference", fontsize=9)
    vmax = max(1.0, float(np.nanpercentile(error, 99.5)) if np.isfinite(error).any() else 1.0)
    cmap = matplotlib.colormaps["magma"].with_extremes(bad="#404040")
    im = axes[2].imshow(error, cmap=cmap, vmin=0.0, vmax=vmax)
    axes[2].set_title("error, 1/255 (grey: not compared)", fontsize=9)
    cb = fig.colorbar(im, ax=axes[2], fraction=0.046, pad=0.03)
    cb.set_label("1/255", fontsize=8)
    for ax in axes:
        ax.set_xticks([])
        ax.set_yticks([])
    if title:
        fig.suptitle(title, fontsize=9, parse_math=False)  # the title names the file: text
    fig.tight_layout()
    from vislight.core.outputs import image_format

    fmt = image_format(path, "--heatmap").lower()
    try:
        with atomic_output(path, inputs=inputs, option="--heatmap") as tmp:
            fig.savefig(tmp, format=fmt)
    finally:
        plt.close(fig)


def run(args: argparse.Namespace) -> int:
    """Render, ray-cast, compare; print figures and write the picture."""
    if args.band < 0:
        from vislight.core.errors import VislightError

        raise VislightError(f"expected a band of 0 or more pixels, got {args.band}", "--band")
    from vislight.cli.limits import BAND_PIXELS, check_at_most, check_memory

    check_at_most(args.band, "--band", BAND_PIXELS, "pixels")
    from vislight.core.outputs import check_output_file

    check_output_file(args.heatmap, "--heatmap", inputs=[args.scene])
    scene, path = scene_from_args(args)
    inputs = scene_inputs(scene, path)
    check_output_file(args.heatmap, "--heatmap", inputs=inputs)
    check_memory(scene.window.size, "--size" if args.size else f"{path}: [window].size",
                 reference=True, multisamples=scene.window.multisamples)
    import numpy as np

    from vislight.core.metrics import error_map, pixels_for
    from vislight.core.reference import check_reference_object
    from vislight.core.regimes import regime_warnings
    from vislight.lab.autores import auto_choices, resolve_scene
    from vislight.rendering.measure import measure

    for i, obj in enumerate(scene.objects):
        check_reference_object(obj, i, str(path))
    for w in regime_warnings(scene):
        LOG.warning(f"{path}: {w}")
    m = measure(resolve_scene(scene), base_dir=path.parent, terms=not args.no_terms, band=args.band,
                file=str(path), silhouettes=args.silhouettes)
    c = m.comparison
    if c.error.pixels == 0:
        which = "render or reference" if c.silhouettes == "counted" else "both render and reference"
        LOG.warning(f"{path}: no pixel is covered by {which} outside the "
                    f"{c.band} px silhouette band: the figures below say nothing")
    out = {"scene": str(path), "size": list(scene.window.size), **c.to_dict(),
           "reference_ms": round(m.reference.ms, 1), "auto": auto_choices(scene)}
    if args.heatmap:
        where = pixels_for(m.mask, m.reference.mask, args.band, args.silhouettes)
        err = np.where(where, error_map(m.render, m.reference.image), np.nan)
        save_heatmap(args.heatmap, m.render, m.reference.as_uint8(), err,
                     f"{path.name}: mean {c.error.mean:.2f}, p99 {c.error.p99:.2f}, "
                     f"max {c.error.max:.1f} (1/255)", inputs=inputs)
        out["heatmap"] = str(args.heatmap)
    if args.json:
        print(json.dumps(out))
        return 0
    e = c.error
    if c.silhouettes == "counted":
        how = (f"outline counted: {c.missed:,} pixels the exact surface covers and the render "
               f"does not, {c.extra:,} the reverse; {c.band} px either side of the exact "
               "outline left out")
    else:
        how = f"pixels both cover; silhouette band {c.band} px left out"
    print(f"{path}: error against the exact reference, in 1/255, on {e.pixels:,} pixels "
          f"({how})")
    print(f"  total     mean {e.mean:6.2f}  rmse {e.rmse:6.2f}  p99 {e.p99:6.2f}  max {e.max:6.1f}")
    for name, t in c.terms.items():
        print(f"  {name:9s} mean {t.mean:6.2f}  rmse {t.rmse:6.2f}  p99 {t.p99:6.2f}  "
              f"max {t.max:6.1f}")
    for j, t in c.lights.items():
        li = scene.lights[j]
        print(f"  light {j} ({li.type:11s}) alone: mean {t.mean:6.2f}  rmse {t.rmse:6.2f}  "
              f"p99 {t.p99:6.2f}  max {t.max:6.1f}")
    for a in out["auto"]:
        print(f"  auto, object {a['object']}: {a['summary']}")
    for hl in c.highlights:
        print(f"  highlight of object {hl.object}: reference {hl.reference_value:.0f}/255 at "
              f"(row {hl.reference_peak[0]}, col {hl.reference_peak[1]}), render "
              f"{hl.render_value:.0f}/255, {hl.distance_px:.1f} px away "
              f"(x{hl.ratio:.2f} brightness)")
    if args.heatmap:
        print(f"  picture -> {args.heatmap}")
    return 0

"""How far a render is from the exact reference, in units of 1/255 (numpy only).

The error is taken per channel on the pixels that a viewer sees differ from the exact
image: by default (``silhouettes="counted"``) every pixel that the render or the reference
covers, minus a band of ``band`` pixels either side of the *exact* outline only (where a
pixel centre may fall on either side of the true silhouette). Coverage errors count: a
pixel the reference covers and the render leaves as background (a coarse sphere's polygonal
outline inside the circle) is off by the exact colour against the background, and the
reverse. ``silhouettes="banded"`` is the older figure: the pixels that both images cover,
minus a band along both silhouettes (both coverage masks eroded), which measures the
lighting alone and hides a faceted outline. Statistics:
mean, RMSE, 99th percentile and max over those pixel channels, for the total and for each
lighting term, and where the specular highlight of each object peaks and how bright it is
in the render against the reference (Gouraud's classic failure is a missed or smeared
highlight).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np

TERMS = ("ambient", "diffuse", "specular")
#: how silhouettes enter the error: ``counted`` (coverage errors in, the default) or
#: ``banded`` (pixels both cover, a band along both outlines left out: lighting only)
SILHOUETTES = ("counted", "banded")


def erode(mask: np.ndarray, pixels: int) -> np.ndarray:
    """Shrink a boolean mask by ``pixels`` (8-neighbourhood, image borders count as outside).

    Examples
    --------
    >>> m = np.zeros((7, 7), bool); m[1:6, 1:6] = True
    >>> int(erode(m, 1).sum()), int(erode(m, 2).sum())
    (9, 1)
    """
    out = np.asarray(mask, bool).copy()
    # after ceil(short side / 2) steps nothing is left: more steps change nothing
    for _ in range(min(max(0, int(pixels)), (min(out.shape, default=0) + 1) // 2)):
        p = np.pad(out, 1, constant_values=False)
        acc = p[1:-1, 1:-1].copy()
        for dr in (0, 1, 2):
            for dc in (0, 1, 2):
                acc &= p[dr : dr + out.shape[0], dc : dc + out.shape[1]]
        out = acc
    return out


def dilate(mask: np.ndarray, pixels: int) -> np.ndarray:
    """Grow a boolean mask by ``pixels`` (8-neighbourhood; nothing grows in from the border).

    Examples
    --------
    >>> m = np.zeros((7, 7), bool); m[3, 3] = True
    >>> int(dilate(m, 1).sum()), int(dilate(m, 2).sum()), int(dilate(m, 9).sum())
    (9, 25, 49)
    """
    out = np.asarray(mask, bool).copy()
    for _ in range(min(max(0, int(pixels)), max(out.shape, default=0))):
        p = np.pad(out, 1, constant_values=False)
        acc = p[1:-1, 1:-1].copy()
        for dr in (0, 1, 2):
            for dc in (0, 1, 2):
                acc |= p[dr : dr + out.shape[0], dc : dc + out.shape[1]]
        out = acc
    return out


def compared_pixels(render_mask: np.ndarray, reference_mask: np.ndarray,
                    band: int = 2) -> np.ndarray:
    """Pixels both images cover, away from either silhouette by more than ``band`` pixels.

    The ``silhouettes="banded"`` pixels: lighting alone, coverage errors left out.
    """
    return erode(render_mask, band) & erode(reference_mask, band)


def silhouette_band(reference_mask: np.ndarray, band: int = 2) -> np.ndarray:
    """Pixels within ``band`` pixels of the exact outline, on either side of it."""
    ref = np.asarray(reference_mask, bool)
    return dilate(ref, band) & ~erode(ref, band)


def counted_pixels(render_mask: np.ndarray, reference_mask: np.ndarray,
                   band: int = 2) -> np.ndarray:
    """Pixels either image covers, minus ``band`` pixels either side of the exact outline.

    The ``silhouettes="counted"`` pixels: where the render leaves background that the
    exact surface covers (or covers background), the error is the colour a viewer sees
    wrong, as large as the surface's contrast with the background.

    Examples
    --------
    A 12 x 12 square drawn as a coarser polygon that cuts two 4-pixel corners off (band 0):

    >>> ref = np.zeros((16, 16), bool); ref[2:14, 2:14] = True
    >>> ren = ref.copy(); ren[2:6, 2:6] = False; ren[10:14, 10:14] = False
    >>> int(counted_pixels(ren, ref, 0).sum()), int(compared_pixels(ren, ref, 0).sum())
    (144, 112)
    """
    render = np.asarray(render_mask, bool)
    ref = np.asarray(reference_mask, bool)
    return (render | ref) & ~silhouette_band(ref, band)


def pixels_for(render_mask: np.ndarray, reference_mask: np.ndarray, band: int = 2,
               silhouettes: str = "counted") -> np.ndarray:
    """The pixels the error is taken over: :func:`counted_pixels` or :func:`compared_pixels`."""
    if silhouettes == "counted":
        return counted_pixels(render_mask, reference_mask, band)
    if silhouettes == "banded":
        return compared_pixels(render_mask, reference_mask, band)
    raise ValueError(f"silhouettes: expected one of {', '.join(SILHOUETTES)}, "
                     f"got {silhouettes!r}")


@dataclass(frozen=True)
class ErrorStats:
    """Error statistics in 1/255 units over the compared pixel channels."""

    mean: float
    rmse: float
    p99: float
    max: float
    pixels: int

    def metric(self, name: str) -> float:
        """The figure a ``[quality] metric`` names (``mean`` or ``p99``)."""
        return float(getattr(self, name))


def to_255(image: np.ndarray) -> np.ndarray:
    """An image in 0..255 floats: uint8 as is, floats (0..1) scaled after clamping."""
    a = np.asarray(image)
    if a.dtype == np.uint8:
        return a.astype(float)
    return np.clip(a.astype(float), 0.0, 1.0) * 255.0


def error_map(render: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """Per-pixel error (the worst channel) in 1/255 units, shape ``(H, W)``."""
    return np.abs(to_255(render) - to_255(reference)).max(axis=-1)


def error_stats(render: np.ndarray, reference: np.ndarray, where: np.ndarray) -> ErrorStats:
    """Statistics of ``|render - reference|`` (1/255) over the channels of pixels ``where``.

    With no pixels to compare every figure is 0 and ``pixels`` says so.
    """
    diff = np.abs(to_255(render) - to_255(reference))[where]
    if diff.size == 0:
        return ErrorStats(0.0, 0.0, 0.0, 0.0, 0)
    flat = diff.ravel()
    return ErrorStats(
        mean=float(flat.mean()),
        rmse=float(np.sqrt(np.mean(flat * flat))),
        p99=float(np.percentile(flat, 99)),
        max=float(flat.max()),
        pixels=int(diff.shape[0]),
    )


@dataclass(frozen=True)
class Highlight:
    """Where one object's specular highlight peaks, in the render and the reference."""

    object: int
    reference_peak: tuple[int, int]
    """(row, col) of the brightest specular pixel of the reference."""
    reference_value: float
    """Its brightness, 1/255 (mean of the channels)."""
    render_peak: tuple[int, int]
    render_value: float
    distance_px: float
    """How far the render's peak is from the reference's, in pixels."""
    ratio: float
    """Render peak brightness over the reference's (1 = exact, < 1 = missed or smeared)."""


def highlights(render_specular: np.ndarray, reference_specular: np.ndarray,
               object_id: np.ndarray, where: np.ndarray, min_value: float = 2.0,
               search: float = 0.25) -> list[Highlight]:
    """The specular peak of each object, in the render against the reference.

    Parameters
    ----------
    render_specular, reference_specular : ndarray (H, W, 3)
        The specular term alone (uint8 render, float reference).
    object_id : ndarray (H, W)
        The reference's object per pixel.
    where : ndarray (H, W) bool
        Pixels to search (the compared pixels).
    min_value : float
        Objects whose reference highlight is dimmer than this (1/255) are left out.
    search : float
        The render's peak is looked for within ``search * sqrt(object pixels)`` pixels of
        the reference's (at least 4).
    """
    ren = to_255(render_specular).mean(axis=-1)
    ref = to_255(reference_specular).mean(axis=-1)
    out = []
    for i in np.unique(object_id[where]):
        sel = where & (object_id == i)
        if not sel.any():
            continue
        ref_i = np.where(sel, ref, -1.0)
        ren_i = np.where(sel, ren, -1.0)
        rp = np.unravel_index(int(np.argmax(ref_i)), ref.shape)
        if ref_i[rp] < min_value:
            continue
        # the render's peak near the reference's (an object may hold several highlights of
        # about the same brightness: compare the same one)
        rows, cols = np.indices(ref.shape)
        radius = max(4.0, search * np.sqrt(sel.sum()))
        near = (rows - rp[0]) ** 2 + (cols - rp[1]) ** 2 <= radius * radius
        ren_i = np.where(near, ren_i, -1.0)
        qp = np.unravel_index(int(np.argmax(ren_i)), ren.shape)
        out.append(Highlight(
            object=int(i),
            reference_peak=(int(rp[0]), int(rp[1])),
            reference_value=float(ref_i[rp]),
            render_peak=(int(qp[0]), int(qp[1])),
            render_value=float(ren_i[qp]),
            distance_px=float(np.hypot(rp[0] - qp[0], rp[1] - qp[1])),
            ratio=float(ren_i[qp] / ref_i[rp]),
        ))
    return out


@dataclass
class Comparison:
    """A render measured against the reference."""

    error: ErrorStats
    terms: dict[str, ErrorStats] = field(default_factory=dict)
    lights: dict[int, ErrorStats] = field(default_factory=dict)
    """Each light alone (index into the scene's lights) against its share of the reference."""
    highlights: list[Highlight] = field(default_factory=list)
    band: int = 2
    covered_render: int = 0
    covered_reference: int = 0
    silhouettes: str = "counted"
    """``counted`` (coverage errors in the figures) or ``banded`` (:data:`SILHOUETTES`)."""
    missed: int = 0
    """Pixels the reference covers and the render does not, outside the band."""
    extra: int = 0
    """Pixels the render covers and the reference does not, outside the band."""

    def to_dict(self) -> dict:
        """Plain numbers, for JSON."""
        return {
            "error_mean": self.error.mean,
            "error_rmse": self.error.rmse,
            "error_p99": self.error.p99,
            "error_max": self.error.max,
            "pixels": self.error.pixels,
            "band": self.band,
            "silhouettes": self.silhouettes,
            "covered_render": self.covered_render,
            "covered_reference": self.covered_reference,
            "missed": self.missed,
            "extra": self.extra,
            "terms": {k: asdict(v) for k, v in self.terms.items()},
            "lights": {str(k): asdict(v) for k, v in self.lights.items()},
            "highlights": [asdict(h) for h in self.highlights],
        }


def _surface_only(image: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """A term (or one light's) render with 0 where it covers nothing, as the reference's."""
    out = np.asarray(image).copy()
    out[~np.asarray(mask, bool)] = 0
    return out


def compare(render: np.ndarray, render_mask: np.ndarray, reference, band: int = 2,
            term_renders: dict[str, np.ndarray] | None = None,
            silhouettes: str = "counted") -> Comparison:
    """Measure a render (uint8) against a :class:`~vislight.core.reference.ReferenceImage`.

    Parameters
    ----------
    render : ndarray (H, W, 3) uint8
        The render.
    render_mask : ndarray (H, W) bool
        Pixels the render covers (from its depth buffer).
    reference : ReferenceImage
        The exact image at the same size.
    band : int
        Silhouette band left out, in pixels (either side of the exact outline when
        ``counted``, inside both outlines when ``banded``).
    term_renders : dict, optional
        ``{"ambient": img, ...}``: renders with one term on each; gives per-term figures and
        the highlight peaks (without it the peaks come from the total images). Off the
        render's surface a term counts as 0, as the reference's does.
    silhouettes : {"counted", "banded"}
        ``counted``: every pixel either image covers, so a coarse mesh's faceted outline
        is counted (what a viewer sees); ``banded``: the lighting on the pixels both cover.
    """
    if render.shape[:2] != reference.mask.shape:
        raise ValueError(f"render {render.shape[:2]} and reference {reference.mask.shape} "
                         "differ in size")
    where = pixels_for(render_mask, reference.mask, band, silhouettes)
    rmask = np.asarray(render_mask, bool)
    out = Comparison(
        error=error_stats(render, reference.image, where),
        band=band,
        covered_render=int(np.sum(rmask)),
        covered_reference=int(np.sum(reference.mask)),
        silhouettes=silhouettes,
        missed=int(np.sum(where & reference.mask & ~rmask)),
        extra=int(np.sum(where & rmask & ~reference.mask)),
    )
    term_renders = term_renders or {}
    for name, img in term_renders.items():
        out.terms[name] = error_stats(_surface_only(img, rmask),
                                      np.clip(reference.term(name), 0.0, 1.0), where)
    spec_render = term_renders.get("specular", render)
    spec_ref = reference.specular if "specular" in term_renders else reference.image
    # the peaks are looked for where both show the surface
    out.highlights = highlights(spec_render, spec_ref, reference.object_id,
                                where & rmask & reference.mask)
    return out


def compare_lights(light_renders: dict[int, np.ndarray], render_mask: np.ndarray, reference,
                   band: int = 2, silhouettes: str = "counted") -> dict[int, ErrorStats]:
    """Each light alone against its share of the reference (``reference.lights[j]``).

    ``light_renders[j]``: a render with only light ``j`` on, no emission or global ambient
    (0 off the render's surface, as the reference's share is).
    """
    where = pixels_for(render_mask, reference.mask, band, silhouettes)
    return {j: error_stats(_surface_only(img, render_mask),
                           np.clip(reference.lights[j], 0.0, 1.0), where)
            for j, img in light_renders.items()}

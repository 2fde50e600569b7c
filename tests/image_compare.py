"""The image-baseline comparison (used by conftest's ``image_baseline`` fixture)."""

from __future__ import annotations

import numpy as np

#: the baseline comparison, over the pixels covered in either image: at most
#: BAD_FRACTION of them may differ by more than PIXEL_TOL/255 (any channel), and the mean
#: difference must stay under MEAN_TOL/255. Measured noise (the 7 shipped scenes at 300 px):
#: the same render twice, and EGL against a GLX window
#: under Xvfb (both llvmpipe): max 0/255, identical coverage. A 3% change of any one term
#: of the default material fails it (tests/test_baselines.py::test_a_3_percent_change_of_any_term_fails).
PIXEL_TOL, BAD_FRACTION, MEAN_TOL = 1, 0.001, 0.3


def compare_images(img: np.ndarray, ref: np.ndarray, covered: np.ndarray | None = None
                   ) -> tuple[bool, str]:
    """Compare a render with its baseline over the covered pixels; return (ok, summary).

    ``covered`` (H, W) bool defaults to the pixels that are not the (black) background in
    either image."""
    if ref.shape != img.shape:
        return False, f"size {img.shape} differs from the baseline's {ref.shape}"
    if covered is None:
        covered = img.any(-1) | ref.any(-1)
    n = int(covered.sum())
    if n == 0:
        return False, "nothing covered in the render or the baseline"
    diff = np.abs(img.astype(int) - ref.astype(int))[covered]
    bad = float(np.mean(diff.max(axis=1) > PIXEL_TOL))
    mean = float(diff.mean())
    ok = bad <= BAD_FRACTION and mean <= MEAN_TOL
    return ok, (f"{bad:.3%} of {n} covered pixels differ by more than {PIXEL_TOL}/255 "
                f"(allowed {BAD_FRACTION:.1%}), mean difference {mean:.3f}/255 "
                f"(allowed {MEAN_TOL})")

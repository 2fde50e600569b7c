"""A render against the exact reference: ``vl.render``, ``vl.render_reference``, ``vl.compare``.

The shipped three-spheres scene (flat, Gouraud, Phong shading of one coarse sphere): our
shaders through VTK, the float64 ray cast of the true spheres, and the error per pixel in
1/255. ``vl.compare`` gives the figures ``vislight compare --json`` prints.
"""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from _output import output_dir, saved  # noqa: E402

import vislight as vl  # noqa: E402

out = output_dir() / "api_error.png"

scene = vl.examples.scene("three_spheres")
size = (300, 110)
ours = vl.render(scene, size=size)
exact = vl.render_reference(scene, size=size)
figures = vl.compare(scene, size=size, terms=False)
error = np.abs(ours.astype(float) - exact.astype(float)).max(axis=2)

fig, axes = plt.subplots(3, 1, figsize=(4.0, 4.2), dpi=100)
for ax, img, title in [(axes[0], ours, "vl.render (VTK, our shaders)"),
                       (axes[1], exact, "vl.render_reference (exact)")]:
    ax.imshow(img)
    ax.set_title(title, fontsize=8)
im = axes[2].imshow(error, cmap="magma", vmin=0, vmax=max(1.0, float(np.percentile(error, 99.5))))
axes[2].set_title(f"error, 1/255: mean {figures['error_mean']:.2f}, "
                  f"p99 {figures['error_p99']:.1f} (vl.compare)", fontsize=8)
fig.colorbar(im, ax=axes[2], fraction=0.03, pad=0.02)
for ax in axes:
    ax.set_xticks([])
    ax.set_yticks([])
fig.tight_layout()
fig.savefig(out)
saved(out)
print(f"mean error {figures['error_mean']:.2f}/255 on {figures['pixels']} pixels")

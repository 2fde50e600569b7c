"""A scaled mesh lit through the naive normal matrix, and through the inverse transpose.

``normal_matrix="model"`` (M itself) against ``"inverse-transpose"``, on a sphere stretched
2.5x along x by its actor's scale. Normals taken through M lean towards the stretched
axis, so the light falls wrongly (left); the inverse transpose keeps them perpendicular to
the surface (right).
"""

import pyvista as pv
from _output import output_dir, saved

import vislight as vl
from vislight.scene.schema import NormalMatrixName

out = output_dir() / "api_normal_matrix.png"

pl = pv.Plotter(off_screen=True, shape=(1, 2), window_size=[400, 170], border=False)
labels: dict[NormalMatrixName, str] = {"model": "M itself (naive)",
                                       "inverse-transpose": "inverse transpose"}
for col, normal_matrix in enumerate(labels):
    pl.subplot(0, col)
    actor = pl.add_mesh(pv.Sphere(radius=0.5, theta_resolution=64, phi_resolution=64))
    actor.scale = (2.5, 1.0, 1.0)
    vl.apply_lighting(actor, pl, normal_matrix=normal_matrix, preset="gold",
                      light={"type": "directional", "direction": [-1.0, -0.6, -1.0]})
    pl.add_text(labels[normal_matrix], position=(0.03, 0.86), viewport=True, font_size=7)
    pl.camera_position = "xy"
    pl.camera.zoom(1.4)
pl.show(screenshot=out)
saved(out)

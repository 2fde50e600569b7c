"""Flat, Gouraud and Phong shading of one coarse sphere: the handle's ``interpolation``.

``vl.apply_lighting`` lights what ``add_mesh`` returned; the handle's attributes change
uniforms only. Gouraud lights the vertices and interpolates colours, so a highlight
narrower than a triangle is smeared or lost; Phong interpolates the normal and lights
every fragment.
"""

import pyvista as pv
from _output import output_dir, saved

import vislight as vl

out = output_dir() / "api_gouraud_vs_phong.png"

pl = pv.Plotter(off_screen=True, shape=(1, 3), window_size=[400, 150], border=False)
for col, interpolation in enumerate(["flat", "vertex", "fragment"]):
    pl.subplot(0, col)
    actor = pl.add_mesh(pv.Sphere(theta_resolution=12, phi_resolution=12))
    lit = vl.apply_lighting(actor, pl, preset="red_plastic", shininess=60)
    lit.interpolation = interpolation  # a program per interpolation, compiled on its first frame
    pl.add_text(interpolation, position=(0.04, 0.86), viewport=True, font_size=9)
pl.link_views()
pl.camera.zoom(1.3)
pl.show(screenshot=out)
saved(out)

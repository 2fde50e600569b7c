"""A material sweep: the shipped presets (``vl.examples.materials()``), one sphere each."""

import pyvista as pv
from _output import output_dir, saved

import vislight as vl

out = output_dir() / "api_materials.png"

names = vl.examples.materials()[:8]
pl = pv.Plotter(off_screen=True, shape=(2, 4), window_size=[400, 210], border=False)
for i, name in enumerate(names):
    pl.subplot(i // 4, i % 4)
    vl.add_lit_mesh(pl, pv.Sphere(theta_resolution=48, phi_resolution=48), preset=name,
                    model="blinn-phong", light={"type": "point", "position": [1.5, 1.2, 2.0]})
    pl.add_text(name, position=(0.04, 0.84), viewport=True, font_size=7)
    pl.camera_position = "xy"
pl.show(screenshot=out)
saved(out)

"""Colour by data, lit by vislight: VTK's own lighting of the scalars, then ours.

``vl.add_lit_mesh`` takes ``add_mesh``'s ``scalars``, ``cmap``, ``clim``, ``rgb`` and
``scalar_bar_args``: the colour VTK maps at each point (or cell) stands in for the colour
of ``ka`` and ``kd`` (VTK's ``ambient``/``diffuse`` x colour) in our shader. With the
plotter's lights (``light="plotter"``) and VTK's keywords our Phong model is VTK's picture
(left and middle: within 1/255); on the right, Gouraud: each vertex lit with its own
colour.
"""

from typing import Any

import pyvista as pv
from _output import output_dir, saved
from pyvista import examples

import vislight as vl

out = output_dir() / "api_scalars.png"

hills = examples.load_random_hills()  # point scalars "Elevation"
look: dict[str, Any] = {"scalars": "Elevation", "cmap": "viridis", "ambient": 0.2,
                        "diffuse": 0.7, "specular": 0.4, "specular_power": 30, "smooth_shading": True}
pl = pv.Plotter(off_screen=True, shape=(1, 3), window_size=[400, 190], border=False)
pl.subplot(0, 0)
pl.add_mesh(hills, show_scalar_bar=False, **look)  # VTK's own lighting
pl.add_text("VTK", position=(0.04, 0.86), viewport=True, font_size=8)
pl.subplot(0, 1)
vl.add_lit_mesh(pl, hills, light="plotter", show_scalar_bar=False, **look)
pl.add_text("vislight", position=(0.04, 0.86), viewport=True, font_size=8)
pl.subplot(0, 2)
vl.add_lit_mesh(pl, hills, light="plotter", interpolation="vertex",
                scalar_bar_args={"title": "elevation", "width": 0.8, "position_x": 0.1,
                                 "n_labels": 3, "fmt": "%.0f", "label_font_size": 9,
                                 "title_font_size": 10}, **look)
pl.add_text("vislight, Gouraud", position=(0.04, 0.86), viewport=True, font_size=8)
pl.link_views()
pl.camera.zoom(1.05)
pl.show(screenshot=out)
saved(out)

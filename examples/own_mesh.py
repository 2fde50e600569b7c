"""Your own mesh with vislight's Blinn-Phong, in three lines on top of pyvista.

``vl.add_lit_mesh`` is ``plotter.add_mesh`` plus our shaders; the nut (a mesh pyvista
ships, without normals) gets normals computed, its sharp edges kept.
"""

import pyvista as pv
from _output import output_dir, saved
from pyvista import examples

import vislight as vl

out = output_dir() / "api_own_mesh.png"

pl = pv.Plotter(off_screen=True, window_size=[400, 300])
vl.add_lit_mesh(pl, examples.load_nut(), model="blinn-phong", preset="brass")
pl.show(screenshot=out)
saved(out)

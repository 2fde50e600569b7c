"""A shipped scene in a pyvista Plotter: ``vl.plot`` (``pyvista.plot`` for scene files).

The lecture's shaders, faithfully (left), beside the corrected Phong model (right). Without
``off_screen`` it opens a window; in Jupyter it goes through pyvista's notebook backends.
"""

from _output import output_dir, saved

import vislight as vl

out = output_dir() / "api_plot.png"

vl.plot(vl.examples.scene("lecture_vs_corrected"), off_screen=True, window_size=(400, 200),
        screenshot=out)
saved(out)

"""VTK adapters: our GLSL lighting in VTK, scenes drawn offscreen or in a window.

(Named ``rendering``, not ``render``, so that ``vl.render`` is only the API's function:
:func:`vislight.api.render`.)
"""

"""VTK adapters: our GLSL lighting in VTK, scenes drawn offscreen or in a window."""

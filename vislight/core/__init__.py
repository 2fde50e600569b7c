"""The math, numpy only: lighting equations, geometry, transforms, camera, reference, metrics.

Nothing here imports VTK, pyvista or OpenGL (an import-linter contract checks it), so all of
it is testable without a display or a GPU.
"""

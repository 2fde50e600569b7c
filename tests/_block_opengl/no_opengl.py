"""Make every VTK render window fail to be created (``VISLIGHT_BLOCK_OPENGL=1``)."""

from __future__ import annotations

MESSAGE = ("OpenGL is blocked (VISLIGHT_BLOCK_OPENGL=1): this test opens a VTK render "
           "window but is not marked render or gui")


def _blocked(base):
    class Blocked(base):
        def __init__(self, *args, **kwargs):
            raise RuntimeError(MESSAGE)

    Blocked.__name__ = Blocked.__qualname__ = base.__name__
    return Blocked


def block() -> None:
    """Replace VTK's render window classes (before anything imports them) by failures."""
    import vtkmodules.vtkRenderingCore as core
    import vtkmodules.vtkRenderingOpenGL2 as gl2

    for mod, names in ((core, ["vtkRenderWindow"]),
                       (gl2, ["vtkOpenGLRenderWindow", "vtkEGLRenderWindow",
                              "vtkXOpenGLRenderWindow", "vtkOSOpenGLRenderWindow"])):
        for name in names:
            if hasattr(mod, name):
                setattr(mod, name, _blocked(getattr(mod, name)))

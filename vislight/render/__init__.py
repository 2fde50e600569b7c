"""VTK adapters: our GLSL lighting in VTK, scenes drawn offscreen or in a window.

Called, the package is the Python API's :func:`vislight.api.render`: ``vislight.render``
names both this package and ``vl.render(scene)`` (see :class:`vislight.CallablePackage`).
"""

import sys

from vislight import CallablePackage

sys.modules[__name__].__class__ = CallablePackage

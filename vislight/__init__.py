"""vislight: a lab for the Phong illumination model.

Layers, from the bottom:

* :mod:`vislight.core`: the math in numpy (lighting equations, geometry, transforms,
  camera, the exact reference renderer, metrics);
* :mod:`vislight.normals`, :mod:`vislight.scene` and :mod:`vislight.mesh`: normals, the
  scene model, users' mesh files;
* :mod:`vislight.render`: the VTK adapters (our GLSL as shader replacements);
* :mod:`vislight.lab`: the bench, the transform lab, the automatic resolution;
* :mod:`vislight.cli`: the command line.

Nothing in ``vislight`` imports Qt; the GUI is the ``vislight_ui`` package.
"""

__version__ = "0.1.0"

"""vislight: a lab for the Phong illumination model.

The core is split in two layers:

* numpy-only math that needs no OpenGL: :mod:`vislight.scene` (the scene model),
  :mod:`vislight.lighting` (the equations), :mod:`vislight.geometry` (tessellations with
  analytic normals), :mod:`vislight.transforms` (model and normal matrices),
  :mod:`vislight.camera` (the pinhole camera shared with VTK);
* VTK adapters in :mod:`vislight.render`, built on the math.

Nothing in ``vislight`` imports Qt; the GUI lives in the ``ui`` package.
"""

__version__ = "0.1.0"

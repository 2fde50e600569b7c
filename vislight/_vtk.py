"""The VTK classes vislight uses, imported module by module.

``import vtk`` loads every VTK module (about 0.4 s here, a third of the GUI's cold start);
this module loads only the ones we need. Use it as ``from vislight.rendering import _vtk as
vtk`` so the code still reads ``vtk.vtkActor``.
"""

# ruff: noqa: F401
# the OpenGL implementations of the classes above, and text rendering
import vtkmodules.vtkRenderingFreeType  # noqa: E402, I001
import vtkmodules.vtkRenderingOpenGL2  # noqa: E402
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy
from vtkmodules.vtkCommonCore import (
    VTK_OBJECT,
    VTK_STRING,
    vtkCommand,
    vtkLogger,
    vtkLookupTable,
    vtkObject,
    vtkOutputWindow,
    vtkPoints,
    vtkStringOutputWindow,
    vtkVersion,
    reference,
)
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkDataSet, vtkPolyData
from vtkmodules.vtkCommonMath import vtkMatrix4x4
from vtkmodules.vtkFiltersCore import (
    vtkGlyph3D,
    vtkPolyDataNormals,
    vtkQuadricDecimation,
    vtkTriangleFilter,
)
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkFiltersSources import vtkArrowSource
from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkSTLReader
from vtkmodules.vtkIOLegacy import vtkGenericDataObjectReader
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter
from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
from vtkmodules.vtkRenderingCore import (
    vtkActor,
    vtkCamera,
    vtkGlyph3DMapper,
    vtkLight,
    vtkMapper,
    vtkPolyDataMapper,
    vtkRenderer,
    vtkRenderWindow,
    vtkTextActor,
    vtkWindowToImageFilter,
)

"""VTK's ``vtkPolyDataNormals`` as a third opinion on computed normals.

The numpy modules compute normals themselves (:func:`vislight.normals.computed.compute_normals`);
this adapter asks VTK for its own, so the diagnostics can put the two side by side. VTK
code lives here, under ``vislight.rendering``, never in the numpy modules.
"""

from __future__ import annotations

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

from vislight import _vtk as vtk
from vislight.core.geometry import TriMesh
from vislight.normals.computed import weld


def vtk_normals(mesh: TriMesh, feature_angle: float | None = 30.0, consistency: bool = True,
                weld_vertices: bool = True) -> TriMesh:
    """Normals by ``vtkPolyDataNormals`` (splitting at ``feature_angle``; None: no splitting).

    Parameters
    ----------
    mesh : TriMesh
        Points and faces; its normals are ignored.
    feature_angle : float or None
        Edges sharper than this (degrees) split their vertices, as ``SplittingOn``.
    consistency : bool
        Let VTK reorder inconsistent windings (``ConsistencyOn``; it never flips a whole
        mesh outward here: ``AutoOrientNormals`` stays off, as in VTK's default).
    weld_vertices : bool
        Merge coincident vertices first (VTK does not: a UV seam would stay a seam).

    Returns
    -------
    TriMesh
        VTK's output mesh (split vertices added) with its point normals.
    """
    points = np.asarray(mesh.points, float)
    faces = np.asarray(mesh.faces, np.int64)
    info = {k: v for k, v in mesh.info.items() if k not in ("part", "uv")}
    if weld_vertices:
        first, inverse = weld(points)
        points, faces = points[first], inverse[faces]
    poly = vtk.vtkPolyData()
    vpts = vtk.vtkPoints()
    vpts.SetDataTypeToDouble()
    from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray

    vpts.SetData(numpy_to_vtk(np.ascontiguousarray(points), deep=True))
    poly.SetPoints(vpts)
    cells = vtk.vtkCellArray()
    offsets = numpy_to_vtkIdTypeArray(np.arange(0, 3 * len(faces) + 1, 3, dtype=np.int64), deep=True)
    conn = numpy_to_vtkIdTypeArray(np.ascontiguousarray(faces.ravel()), deep=True)
    cells.SetData(offsets, conn)
    poly.SetPolys(cells)
    f = vtk.vtkPolyDataNormals()
    f.SetInputData(poly)
    f.ComputePointNormalsOn()
    f.ComputeCellNormalsOff()
    f.SetConsistency(bool(consistency))
    f.AutoOrientNormalsOff()
    f.NonManifoldTraversalOn()
    if feature_angle is None:
        f.SplittingOff()
    else:
        f.SplittingOn()
        f.SetFeatureAngle(float(feature_angle))
    f.Update()
    out = f.GetOutput()
    pts = vtk_to_numpy(out.GetPoints().GetData()).astype(float)
    conn = vtk_to_numpy(out.GetPolys().GetConnectivityArray()).astype(np.int64)
    normals = vtk_to_numpy(out.GetPointData().GetNormals()).astype(float)
    info.update({"normals": "vtk", "feature_angle": feature_angle})
    return TriMesh(pts, conn.reshape(-1, 3), normals, info)

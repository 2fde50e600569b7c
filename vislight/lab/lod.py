"""A coarser level of detail to draw while the user drags: the previews, and the swap.

For a scene above a triangle budget, each big object gets a preview mesh:

* an analytic shape: the coarsest tessellation that meets a looser tolerance (the scene's
  ``[quality] tolerance`` times :data:`PREVIEW_FACTOR`), chosen by the auto-resolution
  machinery (:func:`vislight.lab.autores.choose_resolution`, probe only);
* a mesh file: a ``vtkQuadricDecimation`` copy down to the budget's share, built once, in
  a background thread (the full mesh is drawn until it is ready).

:class:`PreviewLOD` swaps the previews into the view's mappers (:meth:`PreviewLOD.start`)
and the full meshes back (:meth:`PreviewLOD.stop`); uniforms, camera and everything else
stay as they are, so the swap costs no shader build.
"""

from __future__ import annotations

import threading

import numpy as np

from vislight import _vtk as vtk
from vislight.core.geometry import TriMesh
from vislight.normals.computed import compute_normals

#: draw previews when the scene has more triangles than this
TRIANGLE_BUDGET = 200_000
#: the preview's tolerance, as a multiple of the scene's
PREVIEW_FACTOR = 4.0
#: never coarser than this (the mean error leaves the silhouette out: at 24 segments a
#: sphere's outline is visibly polygonal in the window's view, about 1.6 px off for a
#: 190-px radius; at 64 it is 0.2 px, for 4,032 triangles)
MIN_PREVIEW_RESOLUTION = 64


def preview_resolution(scene, index: int, factor: float = PREVIEW_FACTOR) -> int:
    """The coarsest resolution of analytic object ``index`` meeting ``factor`` x tolerance."""
    from vislight.lab.autores import choose_resolution
    from vislight.scene import apply_override

    loose = min(255.0, float(scene.quality.tolerance) * factor)
    loose_scene = apply_override(scene, "quality.tolerance", loose)
    return max(MIN_PREVIEW_RESOLUTION,
               choose_resolution(loose_scene, index, confirm=False).resolution)


def decimate(mesh: TriMesh, triangles: int, feature_angle: float = 30.0) -> TriMesh:
    """A ``vtkQuadricDecimation`` copy of ``mesh`` with about ``triangles`` triangles.

    The normals are computed again on the decimated faces (angle-weighted, split at
    ``feature_angle``), as vislight computes a mesh file's.
    """
    from vislight.rendering.scene_view import to_polydata

    n = mesh.n_faces
    if triangles >= n:
        return mesh
    dec = vtk.vtkQuadricDecimation()
    dec.SetInputData(to_polydata(TriMesh(mesh.points, mesh.faces)))
    dec.SetTargetReduction(1.0 - triangles / n)
    dec.VolumePreservationOn()
    dec.Update()
    out = dec.GetOutput()
    points = vtk.vtk_to_numpy(out.GetPoints().GetData()).astype(float)
    faces = vtk.vtk_to_numpy(out.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    return compute_normals(TriMesh(points, faces.astype(np.int64)), "angle", feature_angle)


class PreviewLOD:
    """The previews of one :class:`~vislight.rendering.scene_view.SceneView`, and the swap.

    Parameters
    ----------
    view : SceneView
        The view whose objects get previews.
    budget : int
        Triangles the preview frame may draw in all.
    """

    def __init__(self, view, budget: int = TRIANGLE_BUDGET):
        self.view = view
        self.budget = int(budget)
        self.previews: dict[int, object] = {}  # object index -> vtkPolyData
        self._full: dict[int, object] = {}
        self._threads: list[threading.Thread] = []
        self.active = False

    @property
    def needed(self) -> bool:
        """Whether the view draws more triangles than the budget."""
        return self.view.triangles > self.budget

    def prepare(self, background: bool = True) -> None:
        """Build the previews: analytic ones now, decimated meshes in a thread."""
        from vislight.rendering.scene_view import object_mesh, to_polydata

        view, scene = self.view, self.view.scene
        total = max(1, view.triangles)
        if total <= self.budget:
            return
        for oa in view.objects:
            obj = scene.objects[oa.index]
            share = max(1000, int(self.budget * oa.mesh.n_faces / total))
            if oa.mesh.n_faces <= share or oa.index in self.previews:
                continue  # within its share of the budget: drawn in full
            if obj.shape != "mesh":
                res = preview_resolution(scene, oa.index)
                if res < (oa.resolution or res + 1):
                    mesh = object_mesh(obj, view.base_dir, res)
                    self.previews[oa.index] = to_polydata(mesh)
                continue

            def work(i=oa.index, mesh=oa.mesh, share=share, angle=obj.feature_angle):
                self.previews[i] = to_polydata(decimate(mesh, share, angle))

            if background:
                t = threading.Thread(target=work, daemon=True, name=f"lod-{oa.index}")
                t.start()
                self._threads.append(t)
            else:
                work()

    def wait(self, timeout: float | None = None) -> None:
        """Wait for the background decimations."""
        for t in self._threads:
            t.join(timeout)

    def start(self) -> bool:
        """Draw the previews that are ready; return True if any is drawn ("preview")."""
        swapped = False
        for oa in self.view.objects:
            poly = self.previews.get(oa.index)
            if poly is None or oa.index in self._full:
                continue
            self._full[oa.index] = oa.mapper.GetInput()
            oa.mapper.SetInputData(poly)
            swapped = True
        self.active = bool(self._full)
        return swapped

    def stop(self) -> None:
        """Draw the full meshes again."""
        for oa in self.view.objects:
            full = self._full.pop(oa.index, None)
            if full is not None:
                oa.mapper.SetInputData(full)
        self.active = False

    @property
    def preview_triangles(self) -> int:
        """Triangles drawn while the previews are on."""
        return sum(
            (self.previews[oa.index].GetNumberOfCells() if oa.index in self.previews
             else oa.mesh.n_faces)
            for oa, o in zip(self.view.objects, self.view.scene.objects) if o.visible)

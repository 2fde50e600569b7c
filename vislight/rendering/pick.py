"""Which surface point a pixel of a :class:`~vislight.rendering.scene_view.SceneView` shows.

The pixel's ray runs from the near clipping plane to the far one (as ``vtkPicker``'s);
each visible object's triangles, taken to world space by the actor's matrix, are
intersected with it and the hit nearest to the eye wins, within an object and across
objects (:func:`vislight.core.raycast.nearest_hit`). That is the point the depth buffer
keeps, the visible one. (``vtkCellPicker`` was used before: it prefers the hit "most
inside" its cell to the nearest one, and a ray through the coarse sphere's front pole gave
the back of the sphere.)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vislight.core.raycast import Triangles
from vislight.core.transforms import transform_points


@dataclass(frozen=True)
class SurfacePick:
    """The surface point under a pixel."""

    index: int
    """The object (``view.objects[i].index``)."""
    cell: int
    """The triangle, an index into the object's ``mesh.faces``."""
    weights: np.ndarray
    """Barycentric weights of the point in the triangle's vertices."""
    point: np.ndarray
    """The world point."""
    t: float
    """Where on the pick ray: 0 at the near clipping plane, 1 at the far one."""


def display_to_world(renderer, x: float, y: float, z: float) -> np.ndarray:
    """The world point at display position ``(x, y)`` and depth ``z`` (0 near, 1 far)."""
    renderer.SetDisplayPoint(float(x), float(y), float(z))
    renderer.DisplayToWorld()
    w = np.asarray(renderer.GetWorldPoint(), float)
    return w[:3] / w[3]


def pick_ray(renderer, x: float, y: float) -> tuple[np.ndarray, np.ndarray]:
    """The pick ray of display position ``(x, y)`` (VTK's: origin bottom left).

    Its points on the near and on the far clipping plane, world space (perspective or
    parallel projection).
    """
    return display_to_world(renderer, x, y, 0.0), display_to_world(renderer, x, y, 1.0)


def _matrix(actor) -> np.ndarray:
    m = actor.GetMatrix()
    return np.array([[m.GetElement(i, j) for j in range(4)] for i in range(4)])


def world_triangles(oa) -> Triangles:
    """An object's triangles in world space (the matrix VTK draws with), ready for rays.

    Kept on the object (``oa.pick_cache``) while its mesh and matrix stay: a probe
    re-picks after every edit, and for a big mesh the preparation costs more than a ray.
    """
    m = _matrix(oa.actor)
    got = oa.pick_cache
    if got is not None and got[0] is oa.mesh and np.array_equal(got[1], m):
        return got[2]
    tris = Triangles(transform_points(m, np.asarray(oa.mesh.points, float)), oa.mesh.faces)
    oa.pick_cache = (oa.mesh, m, tris)
    return tris


def pick_surface(view, x: float, y: float) -> SurfacePick | None:
    """The surface point nearest to the eye under display position ``(x, y)``.

    Parameters
    ----------
    view : SceneView
        Its renderer gives the ray; its objects (the visible ones) are intersected.
    x, y : float
        Display position, VTK's (pixels, origin bottom left).

    Returns
    -------
    SurfacePick or None
        None where the ray meets no object between the clipping planes.
    """
    near, far = pick_ray(view.renderer, x, y)
    best: SurfacePick | None = None
    for oa in view.objects:
        if not oa.actor.GetVisibility():
            continue
        # world space, through the matrix VTK draws with (the user matrix and the
        # actor's own): a flattened object (rank 2) has no inverse to take the ray back
        hit = world_triangles(oa).nearest_hit(near, far - near, 0.0, 1.0)
        if hit is not None and (best is None or hit.t < best.t):
            best = SurfacePick(oa.index, hit.face, hit.weights, hit.point, hit.t)
    return best

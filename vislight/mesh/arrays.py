"""A mesh file's data arrays (``TriMesh.info["point_data"]``, ``["cell_data"]``), numpy only.

What a scene object's ``scalars`` may name, and the values a colour map reads from it; the
colours themselves are VTK's (:mod:`vislight.rendering.data_color`).
"""

from __future__ import annotations

import numpy as np

from vislight.core.errors import show


def scalar_values(values: np.ndarray) -> np.ndarray:
    """The values a colour map reads: the array itself, or each row's magnitude.

    A multi-component array (vectors, RGB) is coloured by its magnitude, as pyvista's
    ``add_mesh`` colours it.

    >>> scalar_values(np.array([[3.0, 4.0], [0.0, 1.0]]))
    array([5., 1.])
    """
    values = np.asarray(values, float)
    if values.ndim == 1:
        return values
    return np.sqrt(np.einsum("ij,ij->i", values.reshape(len(values), -1),
                             values.reshape(len(values), -1)))


def data_range(values: np.ndarray) -> tuple[float, float] | None:
    """The finite range of :func:`scalar_values` (``clim``'s default); None if none is finite."""
    v = scalar_values(values)
    v = v[np.isfinite(v)]
    if not len(v):
        return None
    return float(v.min()), float(v.max())


def find_array(mesh, name: str) -> tuple[np.ndarray, bool] | None:
    """A mesh file's array ``name`` and whether it is cell data; None if it has none.

    A name both in the point and the cell data is the point array (pyvista's
    ``preference="point"``).
    """
    point = mesh.info.get("point_data", {})
    if name in point:
        return point[name], False
    cell = mesh.info.get("cell_data", {})
    if name in cell:
        return cell[name], True
    return None


def array_names(mesh) -> list[str]:
    """The names a mesh's ``scalars`` may take: its point arrays, then its cell arrays."""
    point = list(mesh.info.get("point_data", {}))
    return point + [n for n in mesh.info.get("cell_data", {}) if n not in point]


def missing_array_message(name: str, mesh, path: str) -> str | None:
    """Why ``scalars = name`` cannot colour ``mesh`` (read from ``path``); None if it can."""
    found = find_array(mesh, name)
    if found is not None:
        if data_range(found[0]) is None:
            return f'the array "{show(name, 60)}" holds no finite value to colour by'
        return None
    point = list(mesh.info.get("point_data", {}))
    cell = list(mesh.info.get("cell_data", {}))
    if point or cell:
        has = "; ".join(part for part in (
            f"point arrays: {', '.join(show(n, 40) for n in point)}" if point else "",
            f"cell arrays: {', '.join(show(n, 40) for n in cell)}" if cell else "") if part)
        text = f'{show(path, 120)} has no array "{show(name, 60)}" ({has})'
    else:
        text = f'{show(path, 120)} has no data arrays to colour by'
    if str(path).lower().endswith(".ply"):
        text += ("; VTK's PLY reader keeps only colours (red, green, blue: \"RGB\"), "
                 "texture coordinates and a face's intensity, no other property: write "
                 "named arrays to a .vtk or .vtp file")
    return text

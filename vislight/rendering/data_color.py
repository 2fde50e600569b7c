"""Colour by data: a data array mapped to colours by VTK, lit by our GLSL.

VTK maps the data to a colour ``c`` (its lookup table, at each point or cell) and brings it
to the fragment shader its own way; our lighting then uses ``c`` in place of the colour of
``ka`` and ``kd`` (``vlWithColor`` in ``vislight/shaders/lighting.glsl``)::

    I = e + c * (Ga*ka + sum_i f_i (Ia_i*ka + Id_i*kd*max(n.l_i, 0))) + sum_i f_i Is_i*ks*S_i

as VTK's own lighting does (ColorMaterial: ambient colour ``Ambient * c``, diffuse colour
``Diffuse * c``). How VTK brings the colour decides a ``#define`` of our programs
(:data:`DATA_DEFINES`, from :func:`data_color_path`). Both the Python API (a user's actor,
:mod:`vislight.api.lighting`) and the scene view (a mesh file's array, ``scalars`` of a
scene object: :func:`apply_data_color`) use this module.
"""

from __future__ import annotations

import numpy as np

from vislight import _vtk as vtk
from vislight.core.errors import VislightError
from vislight.mesh.arrays import data_range, find_array, missing_array_message, scalar_values
from vislight.rendering.shader import set_actor_defines
from vislight.scene.schema import DEFAULT_CMAP

#: ka and kd of an actor coloured by data when no material colour is given (the Python
#: API): grey, so the colours show as mapped (a face lit head-on shows the colour)
DATA_KA = (0.2, 0.2, 0.2)
DATA_KD = (0.8, 0.8, 0.8)

#: how VTK brings the data colour to the shader -> our defines (vislight/shaders/lighting.glsl)
DATA_DEFINES = {
    None: "",
    "vertex": "#define VL_DATA_COLOR\n",  # colours per point (scalarColor)
    "texture": "#define VL_DATA_COLOR\n#define VL_DATA_COLOR_TEXTURE\n",  # colortexture
    "cell": "#define VL_DATA_COLOR\n#define VL_DATA_COLOR_CELL\n",  # per cell (textureC)
}

#: the colours VTK's lookup table holds (pyvista's ``n_colors`` default)
N_COLORS = 256
#: the colour of a NaN value (pyvista's default theme's ``nan_color``, "darkgray")
NAN_COLOR = (169 / 255, 169 / 255, 169 / 255)
#: the name of the array put on a scene view's polydata (never a file's name: no clash)
ARRAY_NAME = "vislight data"


def data_color_path(actor) -> str | None:
    """How VTK colours ``actor`` by its data now, as its mapper decides it (None: it does not).

    ``"texture"``: point scalars through the lookup table's colour texture (pyvista's
    default, ``interpolate_before_map=True``); ``"vertex"``: colours per point (direct RGB,
    ``rgb=True``, or ``interpolate_before_map=False``); ``"cell"``: colours per cell.
    """
    mapper = actor.GetMapper()
    if mapper is None or not mapper.GetScalarVisibility():
        return None
    mapper.Update()
    data = mapper.GetInput()
    if data is None:
        return None
    cell = vtk.reference(0)
    scalars = vtk.vtkMapper.GetScalars(data, mapper.GetScalarMode(), mapper.GetArrayAccessMode(),
                                       mapper.GetArrayId(), mapper.GetArrayName(), cell)
    if scalars is None:
        return None
    if int(cell):
        return "cell"
    return "texture" if mapper.CanUseTextureMapForColoring(data) else "vertex"


def follow_data_color(actor) -> str | None:
    """Give ``actor``'s programs the defines of how VTK colours it now; return that path."""
    path = data_color_path(actor)
    set_actor_defines(actor, DATA_DEFINES[path])
    return path


# -- a mesh file's array ----------------------------------------------------------------------
def color_range(values: np.ndarray, clim) -> tuple[float, float]:
    """The range the colour map spans: ``clim``, else the data's (widened when constant)."""
    if clim is not None:
        return float(clim[0]), float(clim[1])
    lo, hi = data_range(values) or (0.0, 1.0)
    if hi <= lo:  # one value: the middle of the map
        lo, hi = lo - 0.5, hi + 0.5
    return lo, hi


def lookup_table(cmap: str, clim: tuple[float, float]) -> vtk.vtkLookupTable:
    """VTK's lookup table of a matplotlib colormap over ``clim`` (as pyvista builds it)."""
    import pyvista as pv

    lut = pv.LookupTable(cmap=cmap, n_values=N_COLORS, scalar_range=tuple(clim))
    lut.SetNanColor(*NAN_COLOR, 1.0)
    return lut


def apply_data_color(actor, mesh, obj, field: str = "scalars") -> str | None:
    """Colour ``actor`` (drawing ``mesh`` of scene object ``obj``) by ``obj.scalars``, or not.

    The array goes onto the mapper's polydata (its magnitude for several components), with
    a lookup table of ``obj.cmap`` over ``obj.clim`` (default: the array's finite range),
    mapped by VTK as pyvista's ``add_mesh`` maps it (point data through the colour texture,
    cell data per cell); then our programs get the defines of that path. Without
    ``scalars`` the mapper's colouring is switched off. Returns the path
    (:func:`data_color_path`).

    Raises
    ------
    VislightError
        When the mesh has no such array (``field`` names the scene key).
    """
    mapper = actor.GetMapper()
    poly = mapper.GetInput()
    for attrs in (poly.GetPointData(), poly.GetCellData()):
        attrs.RemoveArray(ARRAY_NAME)
    name = getattr(obj, "scalars", None)
    if name is None:
        mapper.ScalarVisibilityOff()
        return follow_data_color(actor)
    found = find_array(mesh, name)
    if found is None:
        raise VislightError(missing_array_message(name, mesh, str(obj.path)), None, field)
    values, cell = found
    from vtkmodules.util.numpy_support import numpy_to_vtk

    scalars = np.ascontiguousarray(scalar_values(values), np.float64)
    array = numpy_to_vtk(scalars, deep=True)
    array.SetName(ARRAY_NAME)
    (poly.GetCellData() if cell else poly.GetPointData()).AddArray(array)
    clim = color_range(values, obj.clim)
    mapper.SetLookupTable(lookup_table(obj.cmap or DEFAULT_CMAP, clim))
    mapper.UseLookupTableScalarRangeOff()
    mapper.SetScalarRange(*clim)
    mapper.SetColorModeToMapScalars()
    if cell:
        mapper.SetScalarModeToUseCellFieldData()
    else:
        mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectColorArray(ARRAY_NAME)
    mapper.InterpolateScalarsBeforeMappingOn()  # the colour texture: pyvista's default
    mapper.ScalarVisibilityOn()
    return follow_data_color(actor)


class ColorBar:
    """A colour bar for the first visible object coloured by data: an overlay of a view.

    Shown in a view that a person looks at (the GUI's, ``vl.plot``'s), not in rendered
    files (:class:`~vislight.rendering.scene_view.SceneView`'s ``color_bar``). Follows every
    change (:meth:`apply`), as the view's other overlays do.
    """

    def __init__(self):
        bar = self.bar = vtk.vtkScalarBarActor()
        bar.SetLabelFormat("%.3g")
        bar.SetNumberOfLabels(3)
        bar.UnconstrainedFontSizeOn()
        bar.GetTitleTextProperty().SetFontSize(12)
        bar.GetLabelTextProperty().SetFontSize(11)
        bar.SetMaximumWidthInPixels(60)
        bar.SetPosition(0.02, 0.1)
        bar.SetWidth(0.12)
        bar.SetHeight(0.6)
        bar.VisibilityOff()
        self.renderer = None
        #: the object whose colours the bar shows (None: hidden)
        self.index: int | None = None

    def apply(self, view, _key="") -> None:
        """Show the bar of the first visible object coloured by data, or hide it."""
        if self.renderer is not view.renderer:
            self.renderer = view.renderer
            view.renderer.AddViewProp(self.bar)
        self.index = None
        for oa in view.objects:
            obj = view.scene.objects[oa.index]
            if obj.visible and getattr(obj, "scalars", None) and oa.mapper.GetScalarVisibility():
                self.index = oa.index
                self.bar.SetLookupTable(oa.mapper.GetLookupTable())
                self.bar.SetTitle(obj.scalars)
                break
        self.bar.SetVisibility(self.index is not None)

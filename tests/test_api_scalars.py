"""Colour by data, lit by vislight; live data and lifetimes (issue 24, sections 1 and 4).

The oracle is VTK's own lighting of the same scalars: plain ``plotter.add_mesh`` with the
same keywords against ``vl.add_lit_mesh(..., light="plotter")`` (pyvista's light kit,
converted; our Phong model is VTK's there), on interior pixels. Measured here (200x200,
llvmpipe): max 1/255, mean at most 0.003/255 for every case below, in fragment and flat
interpolation. VTK has no per-vertex lighting, so Gouraud is checked on a plane, where the
lighting is the same at every vertex (directional lights, no highlight): there it is VTK's
picture with per-vertex colours (``interpolate_before_map=False``), whichever way VTK
brings the colours (measured: max 1/255).
"""

from __future__ import annotations

import gc
import weakref

import numpy as np
import pytest
from test_api_keywords import _interior, _plotter, _shot

import vislight as vl
from vislight.api.lighting import DATA_KA, DATA_KD

pytestmark = pytest.mark.render

KW = {"ambient": 0.2, "diffuse": 0.7, "specular": 0.3, "specular_power": 20}


def _hills():
    from pyvista import examples

    return examples.load_random_hills()  # point scalars "Elevation", 20 units across


def _uniform():
    from pyvista import examples

    return examples.load_uniform()  # ImageData: "Spatial Point Data", "Spatial Cell Data"


def _plane():
    import pyvista as pv

    plane = pv.Plane(i_resolution=8, j_resolution=8)
    x, y = plane.points[:, 0], plane.points[:, 1]
    plane["elev"] = np.sin(3 * x) + y
    plane["rgb"] = (np.abs(np.c_[x, y, 0.3 + 0 * x]) * 255).astype(np.uint8)
    plane.cell_data["cells"] = np.arange(plane.n_cells, dtype=float)
    return plane


def _compare(mesh, lit_kw=None, camera=None, **kw):
    """(max, mean, pixels) of |ours - VTK's| on interior pixels, and the handle."""
    plain = _plotter()
    plain.add_mesh(mesh, **kw)
    if camera is not None:
        plain.camera_position = camera
    theirs = _shot(plain)
    pl = _plotter()
    lit = vl.add_lit_mesh(pl, mesh, light="plotter", **(lit_kw or {}), **kw)
    pl.camera_position = plain.camera_position
    ours = _shot(pl)
    plain.close()
    pl.close()
    inside = _interior(ours, theirs)
    diff = np.abs(ours - theirs).max(-1)[inside]
    return diff.max(), diff.mean(), inside.sum(), lit


CASES = {
    "point scalars, viridis": (_hills, {"scalars": "Elevation", "cmap": "viridis"}, "texture"),
    "point scalars, colours per point": (_hills, {"scalars": "Elevation", "cmap": "viridis",
                                                  "interpolate_before_map": False}, "vertex"),
    "point scalars, clim": (_uniform, {"scalars": "Spatial Point Data", "clim": [100, 600]},
                            "texture"),
    "cell scalars, plasma": (_uniform, {"scalars": "Spatial Cell Data", "cmap": "plasma"},
                             "cell"),
    "rgb point colours": (_plane, {"scalars": "rgb", "rgb": True}, "vertex"),
    "cell scalars of a plane, coolwarm": (_plane, {"scalars": "cells", "cmap": "coolwarm"},
                                          "cell"),
}


@pytest.mark.parametrize("smooth", [True, False], ids=["fragment", "flat"])
@pytest.mark.parametrize("case", CASES)
def test_scalars_are_lit_as_vtk_lights_them(case, smooth):
    """add_lit_mesh(scalars=...) drew one uniform colour beside the scalar bar."""
    make, kw, path = CASES[case]
    top, mean, pixels, lit = _compare(make(), smooth_shading=smooth, **kw, **KW)
    assert pixels > 1500
    assert top <= 1 and mean < 0.05, (top, mean)
    assert lit._data == path
    assert lit.interpolation == ("fragment" if smooth else "flat")
    # the data colour stands in for the colour of ka and kd (VTK's ambient, diffuse x c)
    assert lit.ka == (0.2, 0.2, 0.2) and lit.kd == (0.7, 0.7, 0.7)


PLANE_VIEW = [(0.3, -0.4, 2.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0)]


@pytest.mark.parametrize("kw", [
    {"scalars": "elev"},  # VTK's colour texture: we look the vertex's colour up there
    {"scalars": "elev", "interpolate_before_map": False},
    {"scalars": "rgb", "rgb": True},
    {"scalars": "cells", "cmap": "coolwarm"},
], ids=["texture", "per point", "rgb", "cells"])
def test_gouraud_lights_each_vertex_with_its_own_colour(kw):
    flat_light = {"ambient": 0.2, "diffuse": 0.7, "specular": 0.0}
    reference = {**kw, "interpolate_before_map": False}  # VTK interpolates vertex colours
    plain = _plotter()
    plain.add_mesh(_plane(), **reference, **flat_light)
    plain.camera_position = PLANE_VIEW
    theirs = _shot(plain)
    pl = _plotter()
    lit = vl.add_lit_mesh(pl, _plane(), light="plotter", interpolation="vertex", **kw,
                          **flat_light)
    pl.camera_position = PLANE_VIEW
    ours = _shot(pl)
    inside = _interior(ours, theirs)
    diff = np.abs(ours - theirs).max(-1)[inside]
    assert inside.sum() > 20000 and diff.max() <= 1, (diff.max(), diff.mean())
    assert lit.interpolation == "vertex"
    plain.close()
    pl.close()


def test_gouraud_differs_from_phong_shading_on_a_curved_mesh():
    pl = _plotter()
    lit = vl.add_lit_mesh(pl, _hills(), scalars="Elevation", light="plotter", **KW)
    fragment = _shot(pl)
    lit.interpolation = "vertex"
    vertex = _shot(pl)
    assert np.abs(fragment - vertex).max() > 10
    pl.close()


def test_the_default_material_lets_the_colours_show_and_the_scalar_bar_is_shown():
    pl = _plotter()
    lit = vl.add_lit_mesh(pl, _hills(), scalars="Elevation", cmap="viridis",
                          scalar_bar_args={"title": "height"})
    assert "height" in pl.scalar_bars
    assert lit.ka == DATA_KA and lit.kd == DATA_KD
    pl.remove_scalar_bar("height")  # only the mesh in the picture
    img = _shot(pl)
    inside = _interior(img, img)  # the mesh, its edges left out
    hues = np.unique(img[inside] // 16, axis=0)
    assert len(hues) > 40, len(hues)  # a colour map, not one colour shaded
    # ka and kd given: they tint the data colour (kd x c); no highlight, to see it
    lit.terms = ("ambient", "diffuse")
    lit.kd = (1.0, 0.0, 0.0)
    lit.ka = (0.2, 0.0, 0.0)
    red = _shot(pl)
    assert red[inside][:, 1:].max() == 0 and red[inside][:, 0].max() > 150
    pl.close()


def test_apply_lighting_colours_an_actor_with_scalars_by_its_data():
    pl = _plotter()
    actor = pl.add_mesh(_uniform(), scalars="Spatial Cell Data", cmap="plasma", **KW)
    theirs = _shot(pl)
    ks = np.asarray(actor.GetProperty().GetSpecularColor()) * 0.3  # VTK's: x the colour
    lit = vl.apply_lighting(actor, pl, light="plotter", ks=ks, shininess=20)
    assert lit.ka == DATA_KA and lit.kd == DATA_KD  # grey: the data gives the colour
    lit.ka, lit.kd = (0.2,) * 3, (0.7,) * 3
    ours = _shot(pl)
    inside = _interior(ours, theirs)
    assert np.abs(ours - theirs).max(-1)[inside].max() <= 1
    pl.close()


def test_hiding_the_scalars_gives_the_material_colour_back():
    pl = _plotter()
    lit = vl.add_lit_mesh(pl, _hills(), scalars="Elevation", light="plotter", kd="red",
                          terms=["ambient", "diffuse"], show_scalar_bar=False)
    _shot(pl)
    lit.actor.mapper.scalar_visibility = False
    img = _shot(pl)
    assert lit._data is None
    inside = _interior(img, img)  # the mesh, its edges left out
    assert img[inside][:, 1:].max() < 120  # red kd, the grey ka: no colour map any more
    lit.actor.mapper.scalar_visibility = True
    assert lit._data is None  # followed at the next frame
    _shot(pl)
    assert lit._data == "texture"
    pl.close()


# == section 4: live data and lifetimes ==========================================================
@pytest.mark.parametrize("name", ["nut", "sphere"])
def test_an_edit_of_the_points_in_place_shows_with_new_normals(name):
    """A mesh without normals was drawn from a copy: the edit did not show (nut) or was
    lit with the normals of the old shape (sphere)."""
    import pyvista as pv
    from pyvista import examples

    mesh = examples.load_nut() if name == "nut" else pv.Sphere(theta_resolution=32,
                                                                 phi_resolution=32)
    mesh.point_data.pop("Normals", None)
    pl = _plotter()
    vl.add_lit_mesh(pl, mesh, light="plotter", smooth_shading=True)
    before = _shot(pl)
    mesh.points[:] = mesh.points * [1.0, 0.5, 1.0]
    after = _shot(pl)
    assert np.abs(before - after).max() > 100
    fresh = _plotter()
    vl.add_lit_mesh(fresh, mesh.copy(), light="plotter", smooth_shading=True)
    fresh.camera_position = pl.camera_position
    assert np.abs(_shot(fresh) - after).max() <= 1  # measured: 0
    fresh.close()
    pl.close()


def _alive(refs) -> int:
    gc.collect()
    return sum(r() is not None for r in refs)


def test_re_adding_by_name_keeps_one_handle_alive():
    """300 re-adds with name= left 301 live handles (+299 MB)."""
    import pyvista as pv

    pl = _plotter()
    handles, actors = [], []
    for _ in range(30):
        lit = vl.add_lit_mesh(pl, pv.Sphere(), name="same")
        handles.append(weakref.ref(lit))
        actors.append(weakref.ref(lit.actor))
        del lit
        if len(handles) % 10 == 0:
            _shot(pl)
    assert _alive(handles) == 1 and _alive(actors) == 1
    assert vl.lighting_of(actors[-1]()) is handles[-1]()  # the last one still lights
    pl.close()


@pytest.mark.parametrize("how", ["remove_actor", "clear"])
def test_a_handle_lives_no_longer_than_its_actor(how):
    import pyvista as pv

    pl = _plotter()
    lit = vl.add_lit_mesh(pl, pv.Sphere())
    _shot(pl)
    handle, actor = weakref.ref(lit), weakref.ref(lit.actor)
    del lit
    assert _alive([handle]) == 1  # the plotter draws it: its lighting lives
    if how == "remove_actor":
        pl.remove_actor(actor())
    else:
        pl.clear()
    assert _alive([handle, actor]) == 0
    _shot(pl)
    pl.close()


def test_a_handle_kept_by_the_user_follows_its_actor_back_into_the_plotter():
    import pyvista as pv

    pl = _plotter()
    lit = vl.add_lit_mesh(pl, pv.Sphere(), light="plotter", smooth_shading=True, **KW)
    first = _shot(pl)
    pl.remove_actor(lit.actor)
    pl.add_actor(lit.actor)
    pl.camera.azimuth = 40  # the camera moves: the lighting follows it again
    moved = _shot(pl)
    plain = _plotter()
    plain.add_mesh(pv.Sphere(), smooth_shading=True, **KW)
    plain.camera_position = pl.camera_position
    inside = _interior(moved, _shot(plain))
    assert np.abs(moved - _shot(plain)).max(-1)[inside].max() <= 2
    assert first.shape == moved.shape
    plain.close()
    pl.close()

"""The Python API (``import vislight as vl``): pyvista users' actors, scenes, examples."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

import vislight as vl
from vislight.rendering.shader import ShaderBuildCounter, installed

pytestmark = pytest.mark.render

PY = sys.executable


def _plotter(size=(200, 200)):
    import pyvista as pv

    return pv.Plotter(off_screen=True, window_size=list(size))


def _sphere(res=24):
    import pyvista as pv

    return pv.Sphere(radius=0.5, theta_resolution=res, phi_resolution=res)


def _shot(pl) -> np.ndarray:
    pl.render()  # pyvista's screenshot reuses the last frame when it saw no change
    return np.asarray(pl.screenshot(return_img=True))


def _inner_mapper(actor):
    """The vtkPolyDataMapper that draws (and fires UpdateShaderEvent) under a vtkDataSetMapper."""
    mapper = actor.GetMapper()
    return mapper.GetPolyDataMapper() if hasattr(mapper, "GetPolyDataMapper") else mapper


# -- import vislight stays cheap ---------------------------------------------------------------
def test_import_vislight_and_the_cli_parser_import_no_vtk_or_pyvista():
    code = ("import sys, vislight; from vislight.cli import build_parser; build_parser(); "
            "print(sorted(m for m in ('pyvista', 'vtkmodules', 'matplotlib') if m in sys.modules))")
    out = subprocess.run([PY, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def test_api_names_load_on_first_use():
    import vislight.api

    # the lazy list of vislight/__init__ and vislight.api's __all__ are kept by hand: same names
    assert sorted(vl.API_NAMES) == sorted(vislight.api.__all__)
    for name in vl.API_NAMES:
        assert getattr(vl, name) is not None
        assert name in dir(vl)
    assert vl.render is vislight.api.render  # the function; the VTK adapters: vislight.rendering
    with pytest.raises(AttributeError):
        vl.no_such_name  # noqa: B018


# -- the user's own actor -------------------------------------------------------------------------
def test_attributes_change_uniforms_only_the_program_count_stays():
    pl = _plotter()
    lit = vl.add_lit_mesh(pl, _sphere())
    _shot(pl)
    counter = ShaderBuildCounter()
    counter.watch(_inner_mapper(lit.actor))
    lit.interpolation = "vertex"  # the second program: compiled once, on its first draw
    _shot(pl)
    lit.interpolation = "fragment"
    _shot(pl)
    assert counter.programs == 2
    # each model and interpolation drawn for the first time: the program written for it
    # (and for the lights' kinds), once; going back to one is VTK's cache
    frames = []
    combos = [(m, i) for m in ("lambert", "blinn-phong", "lecture", "phong")
              for i in ("flat", "vertex", "fragment")]
    for model, interp in combos:
        lit.model, lit.interpolation = model, interp
        frames.append(_shot(pl))
    # flat and vertex share the Gouraud-and-flat program: 4 models x 2 programs
    assert counter.programs == 8
    for model, interp in combos:  # again: all built
        lit.model, lit.interpolation = model, interp
        _shot(pl)
    assert counter.programs == 8
    # the material, the terms, the normal matrix and where the lights are: uniforms only
    lit.shininess = 3.0
    lit.kd = [0.9, 0.1, 0.1]
    lit.terms = ["diffuse", "specular"]
    lit.normal_matrix = "model"
    lit.material = "gold"
    lit.light = {"type": "directional", "direction": [1.0, 0.0, -1.0]}
    frames.append(_shot(pl))
    assert counter.programs == 8
    # two lights of other kinds: one more program, for them
    lit.lights = [{"type": "point", "position": [1.0, 2.0, 3.0]},
                  {"type": "directional", "direction": [1.0, 0.0, -1.0], "diffuse": [0, 0, 1]}]
    frames.append(_shot(pl))
    assert len(lit.lights) == 2 and lit.light.position == (1.0, 2.0, 3.0)
    assert counter.programs == 9
    # and they did change the picture: every (model, interpolation) pair looks different
    assert len({f.tobytes() for f in frames}) == len(frames)
    pl.close()


def test_bad_values_raise_valueerror_and_change_nothing():
    pl = _plotter()
    lit = vl.add_lit_mesh(pl, _sphere(), shininess=30)
    with pytest.raises(ValueError, match="shininess"):
        lit.shininess = -1
    with pytest.raises(ValueError, match="interpolation"):
        lit.interpolation = "gouraud"
    with pytest.raises(ValueError, match='did you mean "gold"'):
        lit.material = "gol"
    with pytest.raises(ValueError, match="kd"):
        vl.add_lit_mesh(pl, _sphere(), kd=[1, 2])
    assert lit.shininess == 30 and lit.interpolation == "fragment"
    pl.close()


def test_remove_restores_vtks_own_lighting_pixel_for_pixel():
    import pyvista as pv

    plain = _plotter()
    plain.add_mesh(_sphere(), color="tan", smooth_shading=False)
    expected = _shot(plain)
    pl = _plotter()
    actor = pl.add_mesh(_sphere(), color="tan", smooth_shading=False)
    own_attrs = set(vars(actor))
    lit = vl.apply_lighting(actor, pl, preset="gold", interpolation="vertex")
    lit_image = _shot(pl)
    assert not np.array_equal(lit_image, expected)
    assert set(vars(actor)) == own_attrs  # nothing written onto the VTK object
    lit.remove()
    assert installed(actor) is None and vl.lighting_of(actor) is None
    assert np.array_equal(_shot(pl), expected)
    with pytest.raises(RuntimeError):
        lit.shininess = 5
    # and the mesh without normals (a cube): normals computed on a copy, the input restored
    cube = pv.Cube()
    actor = pl.add_mesh(cube)
    before = actor.GetMapper().GetInput()
    lit = vl.apply_lighting(actor, pl)
    assert actor.GetMapper().GetInput().GetPointData().GetNormals() is not None
    lit.remove()
    assert actor.GetMapper().GetInput() is before
    plain.close()
    pl.close()


def test_a_plain_vtk_actor_is_lit_like_a_pyvista_actor():
    from vislight import _vtk as vtk

    pl = _plotter()
    pv_lit = vl.add_lit_mesh(pl, _sphere(), preset="ruby")
    expected = _shot(pl)
    pl.remove_actor(pv_lit.actor)
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputData(_sphere())
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    pl.add_actor(actor)
    lit = vl.apply_lighting(actor, pl, preset="ruby")
    assert np.array_equal(_shot(pl), expected)
    lit.remove()
    assert actor.GetShaderProperty().GetNumberOfShaderReplacements() == 0
    pl.close()


def test_a_lit_user_sphere_matches_the_exact_reference():
    """The oracle: the float64 ray cast of the default scene, against our shaders on a
    pyvista sphere (not vislight's tessellation) under the same camera, light and material."""
    from vislight.core.metrics import compared_pixels, error_map

    scene = vl.examples.scene("default")
    w, h = 240, 180
    exact = vl.render_reference(scene, size=(w, h))
    pl = _plotter((w, h))
    pl.set_background(scene.window.background)
    obj = scene.objects[0]
    m = obj.material
    vl.add_lit_mesh(pl, _sphere(256).translate(obj.center), ka=m.ka, kd=m.kd, ks=m.ks,
                    shininess=m.shininess, light=scene.light, model=scene.shading.model)
    cam = scene.camera
    pl.camera_position = [cam.position, cam.focal_point, cam.view_up]
    pl.camera.view_angle = cam.view_angle
    ours = _shot(pl)
    from vislight.core.reference import render_reference

    ref = render_reference(scene, size=(w, h))
    assert np.array_equal(ref.as_uint8(), exact)
    mask = ours.astype(int).sum(axis=2) != int(round(255 * sum(scene.window.background)))
    where = compared_pixels(mask, ref.mask, 2)
    err = error_map(ours, exact)[where]
    assert where.sum() > 5000
    # measured: mean 0.005/255, max 1/255 on 13,120 pixels
    assert err.mean() < 0.1 and err.max() <= 2.0, (err.mean(), err.max())
    pl.close()


def test_our_lighting_coexists_with_pyvistas_camera_distortion():
    pl = _plotter()
    lit = vl.add_lit_mesh(pl, _sphere(), kd=[1.0, 0.0, 0.0], ka=[0, 0, 0], ks=[0, 0, 0])
    straight = _shot(pl)
    pl.enable_camera_distortion((0.6, 0.2, 0.0, 0.0))
    curved = _shot(pl)
    assert {"vislight", "camera_distortion"} <= set(lit.actor._shader_replacements)
    assert not np.array_equal(straight, curved)  # pyvista's feature is on ...
    covered = curved.astype(int).sum(axis=2) < 3 * 250
    assert covered.sum() > 1000
    # ... and the drawn pixels are our pure red (but the antialiased rim, blended with white)
    assert (curved[covered][:, 1:] == 0).all(axis=1).mean() > 0.9
    lit.interpolation = "flat"  # a program swap keeps pyvista's replacement
    _shot(pl)
    assert "camera_distortion" in lit.actor._shader_replacements
    lit.interpolation = "fragment"
    pl.disable_camera_distortion()
    assert np.array_equal(_shot(pl), straight)
    pl.close()


def test_apply_lighting_needs_a_light_and_replaces_itself():
    import pyvista as pv

    pl = pv.Plotter(off_screen=True, lighting="none")
    actor = pl.add_mesh(_sphere())
    with pytest.raises(ValueError, match="no light"):
        vl.apply_lighting(actor, pl)
    pl.close()
    pl = _plotter()
    actor = pl.add_mesh(_sphere())
    first = vl.apply_lighting(actor, pl)
    second = vl.apply_lighting(actor, pl, model="lambert")
    assert vl.lighting_of(actor) is second and repr(first).startswith("<LitActor removed")
    pl.close()


# -- scenes ---------------------------------------------------------------------------------------
def test_render_equals_the_cli_png(tmp_path):
    path = vl.examples.scene_path("three_spheres")
    out = tmp_path / "cli.png"
    subprocess.run([PY, "-m", "vislight", "render", str(path), "--size", "300x120", "-o", str(out)],
                   check=True, capture_output=True)
    with pytest.warns(UserWarning, match="flat shading never converges"):
        ours = vl.render(path, size=(300, 120))
    assert ours.shape == (120, 300, 3) and ours.dtype == np.uint8
    assert np.array_equal(ours, np.asarray(Image.open(out).convert("RGB")))
    assert np.array_equal(vl.api.render(vl.load_scene(path), (300, 120)), ours)


def test_compare_equals_the_cli_json():
    path = vl.examples.scene_path("cone")
    res = subprocess.run([PY, "-m", "vislight", "compare", str(path), "--json", "--size", "200x150"],
                         check=True, capture_output=True, text=True)
    cli = json.loads(res.stdout)
    ours = vl.compare(path, size=(200, 150))
    for d in (cli, ours):
        d.pop("reference_ms")
    assert ours == cli
    assert set(ours["terms"]) == {"ambient", "diffuse", "specular"}


def test_render_reference_of_a_mesh_scene_is_one_clear_error(tmp_path):
    from vislight.core.errors import VislightError

    p = tmp_path / "m.toml"
    p.write_text('[[objects]]\nshape = "mesh"\npath = "x.ply"\n')
    with pytest.raises(VislightError, match="no analytic reference"):
        vl.render_reference(p)


def test_plot_offscreen_and_the_static_notebook_backend():
    scene = vl.examples.scene("default")
    expected = vl.render(scene, size=(200, 150))
    img = vl.plot(scene, off_screen=True, window_size=(200, 150), return_img=True)
    assert np.array_equal(np.asarray(img), expected)
    # in Jupyter pyvista displays this picture (IPython); return_viewer hands it back instead
    pic = vl.plot(scene, notebook=True, jupyter_backend="static", window_size=(200, 150),
                  return_viewer=True)
    assert isinstance(pic, Image.Image)
    assert np.array_equal(np.asarray(pic.convert("RGB")), expected)


def test_examples_by_name():
    assert vl.examples.scenes() == sorted(p.stem for p in vl.examples.scene_path("default")
                                          .parent.glob("*.toml"))
    assert len(vl.examples.scenes()) >= 7
    assert vl.examples.scene("default").objects[0].shape == "sphere"
    assert "gold" in vl.examples.materials()
    assert vl.examples.material("gold").kd == [0.75164, 0.60648, 0.22648]
    with pytest.raises(ValueError, match='did you mean "three_spheres"'):
        vl.examples.scene("three_sphere")
    with pytest.raises(ValueError, match="no shipped material"):
        vl.examples.material("unobtainium")


def test_the_default_light_follows_the_camera_a_given_one_stays_put():
    """A sphere under the camera light looks the same from every side; under a world light
    it does not (a fine sphere, so the tessellation's own change stays far below)."""
    def views(**light):
        pl = _plotter((160, 160))
        vl.add_lit_mesh(pl, _sphere(128), **light)
        first = _shot(pl).astype(int)
        pl.camera.azimuth = 120.0
        second = _shot(pl).astype(int)
        pl.close()
        return np.abs(first - second).mean()

    follows = views()
    fixed = views(light={"type": "point", "position": [1.5, 1.2, 2.0]})
    assert follows < 0.5 and fixed > 10 * max(follows, 0.1), (follows, fixed)


@pytest.mark.parametrize("interpolation", ["fragment", "vertex", "flat"])
def test_show_edges_lights_the_surface_and_warns_that_the_edges_do_not_show(interpolation):
    """With show_edges VTK adds a geometry shader; our varyings pass through it."""
    plain = _plotter()
    vl.add_lit_mesh(plain, _sphere(), preset="gold", interpolation=interpolation)
    expected = _shot(plain)
    pl = _plotter()
    with pytest.warns(UserWarning, match="edges do not show"):
        vl.add_lit_mesh(pl, _sphere(), preset="gold", interpolation=interpolation, show_edges=True)
    # the same lit surface (measured: at most 4 pixels differ, by 1/255)
    assert np.abs(_shot(pl).astype(int) - expected).max() <= 1
    plain.close()
    pl.close()


def test_a_dropped_handle_keeps_lighting_and_a_closed_plotter_frees_everything():
    import gc
    import weakref

    pl = _plotter()
    actor = pl.add_mesh(_sphere())
    vl.apply_lighting(actor, pl, kd=[1.0, 0.0, 0.0], ka=[0, 0, 0], ks=[0, 0, 0])  # handle dropped
    gc.collect()
    img = _shot(pl)
    assert vl.lighting_of(actor) is not None
    assert img[100, 100, 0] > 100 and img[100, 100, 1] == 0  # still our red lighting
    handle = weakref.ref(vl.lighting_of(actor))
    pl.close()
    del pl, actor
    gc.collect()
    assert handle() is None

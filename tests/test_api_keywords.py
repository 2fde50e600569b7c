"""pyvista's own keywords, numbers, lights and objects through ``vl.add_lit_mesh`` and
``vl.apply_lighting`` (issue 24, sections 2 and 3).

The oracle where the models coincide is VTK's own lighting: a mesh lit by vislight with
``light="plotter"`` (pyvista's light kit, converted) and pyvista's material keywords must
match plain ``plotter.add_mesh`` with the same keywords, pixel for pixel within 2/255 on
interior pixels (mean below 0.1/255), the tolerance of ``tests/test_lights.py``'s
comparison with VTK's lighting; a mesh with sharp edges may have a pixel in a thousand
over it, where the two renders' multisamples fall on different faces.

The offline meshes of ``pyvista.examples`` are scaled to unit size here; at their own size
(VTK's automatic vertex-buffer shift-scale then stores the points shifted and scaled, and
our shader takes VTK's view-space position, which undoes it) see
``test_a_large_mesh_is_lit_like_a_unit_one``.
"""

from __future__ import annotations

import numpy as np
import pytest

import vislight as vl

pytestmark = pytest.mark.render

KW = {"color": "red", "ambient": 0.1, "diffuse": 0.7, "specular": 0.3, "specular_power": 20}


def _plotter(**kw):
    import pyvista as pv

    return pv.Plotter(off_screen=True, window_size=[200, 200], **kw)


def _shot(pl) -> np.ndarray:
    pl.render()
    return np.asarray(pl.screenshot(return_img=True)).astype(int)


def _unit(mesh):
    """The mesh centred on the origin, one unit across (see the module docstring)."""
    return mesh.translate(-np.asarray(mesh.center)).scale(1.0 / mesh.length)


def _meshes():
    import pyvista as pv
    from pyvista import examples

    return {
        "sphere": pv.Sphere(theta_resolution=64, phi_resolution=64),
        "nut": _unit(examples.load_nut()),  # no normals: computed by a filter
        "hexbeam": _unit(examples.load_hexbeam()),  # an UnstructuredGrid
        "uniform": _unit(examples.load_uniform()),  # ImageData
    }


def _interior(a, b, band=2):
    inside = (a.sum(-1) < 3 * 250) & (b.sum(-1) < 3 * 250)
    for _ in range(band):
        inside[1:-1, 1:-1] &= (inside[:-2, 1:-1] & inside[2:, 1:-1]
                               & inside[1:-1, :-2] & inside[1:-1, 2:])
    return inside


def _assert_like_vtk(ours, theirs, least=1500):
    inside = _interior(ours, theirs)
    assert inside.sum() > least, inside.sum()
    diff = np.abs(ours - theirs).max(-1)[inside]
    # a mesh's sharp edges inside the silhouette: a pixel or two where the two renders'
    # multisamples fall on different faces (measured: the nut, 2 pixels of 15,000)
    assert (diff > 2).sum() <= 0.001 * diff.size and diff.mean() < 0.1, \
        ((diff > 2).sum(), diff.max(), diff.mean())


def _vtk_and_ours(mesh, lit_kw=None, plotter_kw=None, **kw):
    plain = _plotter(**(plotter_kw or {}))
    plain.add_mesh(mesh, **kw)
    theirs = _shot(plain)
    pl = _plotter(**(plotter_kw or {}))
    lit = vl.add_lit_mesh(pl, mesh, **{"light": "plotter", **(lit_kw or {})}, **kw)
    ours = _shot(pl)
    plain.close()
    pl.close()
    return ours, theirs, lit


# == section 2: the keywords pyvista users type ==================================================
@pytest.mark.parametrize("smooth", [True, False])
@pytest.mark.parametrize("name", ["sphere", "nut", "hexbeam", "uniform"])
def test_pyvista_material_keywords_give_vtks_own_picture(name, smooth):
    """color, ambient, diffuse, specular, specular_power and smooth_shading were dropped:
    the mesh came out in vislight's default material."""
    ours, theirs, lit = _vtk_and_ours(_meshes()[name], smooth_shading=smooth, **KW)
    _assert_like_vtk(ours, theirs)
    assert lit.kd == (0.7, 0.0, 0.0) and lit.ka == (0.1, 0.0, 0.0) and lit.ks == (0.3, 0.0, 0.0)
    assert lit.shininess == 20 and lit.interpolation == ("fragment" if smooth else "flat")


def test_colours_as_pyvista_takes_them_and_the_theme_defaults():
    import pyvista as pv

    pl = _plotter()
    for color in ("red", "#ff0000", pv.Color("red"), np.array([1.0, 0, 0]), (255, 0, 0), "r"):
        lit = vl.add_lit_mesh(pl, pv.Sphere(), color=color)
        # pyvista's defaults: ambient 0, diffuse 1, specular 0, specular_power 100
        assert (lit.ka, lit.kd, lit.ks, lit.shininess) == ((0, 0, 0), (1, 0, 0), (0, 0, 0), 100)
    lit.kd = "#00ff00"
    assert lit.kd == (0.0, 1.0, 0.0)
    lit = vl.add_lit_mesh(pl, pv.Sphere(), specular=0.5)  # no colour: the one add_mesh takes
    assert np.allclose(lit.ks, 0.5 * np.array(pv.Color(lit.actor.prop.color).float_rgb))
    lit = vl.add_lit_mesh(pl, pv.Sphere(), color="red", ka=[0.2, 0.2, 0.2])  # ours win
    assert lit.ka == (0.2, 0.2, 0.2) and lit.kd == (1.0, 0.0, 0.0)
    with pytest.raises(ValueError, match=r"^add_lit_mesh: color: expected a colour"):
        vl.add_lit_mesh(pl, pv.Sphere(), color="redd")
    with pytest.raises(ValueError, match=r"^add_lit_mesh: ambient: expected a number in 0\.\.1"):
        vl.add_lit_mesh(pl, pv.Sphere(), ambient=2)
    with pytest.raises(ValueError, match=r"^add_lit_mesh: preset= and pyvista's color="):
        vl.add_lit_mesh(pl, pv.Sphere(), color="red", preset="gold")
    with pytest.raises(ValueError, match=r"^add_lit_mesh: shininess= and specular_power="):
        vl.add_lit_mesh(pl, pv.Sphere(), shininess=5, specular_power=20)
    pl.close()


def test_every_real_numpy_number_and_array_is_taken():
    """np.float32, np.int64 and numpy arrays were "expected a number"."""
    import pyvista as pv

    pl = _plotter()
    plain = vl.add_lit_mesh(pl, pv.Sphere(), kd=[1.0, 0.0, 0.0], shininess=80.0)
    expected = _shot(pl)
    pl.remove_actor(plain.actor)
    for shininess in (np.float32(80), np.int64(80), np.float16(80), np.uint8(80), np.array(80)):
        for kd in (np.array([1, 0, 0]), np.array([1, 0, 0], np.float32), (np.float32(1), 0, 0)):
            lit = vl.add_lit_mesh(pl, pv.Sphere(), kd=kd, shininess=shininess,
                                  ka=np.zeros(3, np.float32) + 0.2)
            assert lit.shininess == 80.0 and lit.kd == (1.0, 0.0, 0.0)
            pl.remove_actor(lit.actor)
    lit = vl.add_lit_mesh(pl, pv.Sphere(), kd=[1.0, 0.0, 0.0], shininess=80.0)
    lit.shininess = np.float32(80)
    lit.kd = np.array([1, 0, 0], np.int64)
    lit.light = {"type": "point", "position": np.array([1.0, 2.0, 3.0], np.float32)}
    lit.light = None
    assert np.array_equal(_shot(pl), expected)
    with pytest.raises(ValueError, match="shininess"):
        lit.shininess = np.float32("nan")
    pl.close()


def test_unknown_attributes_raise_and_returned_values_are_read_only():
    """lit.shinyness = 5 was accepted; lit.kd[0] = 0 and lit.light.position = ... changed
    copies."""
    import pyvista as pv

    pl = _plotter()
    lit = vl.add_lit_mesh(pl, pv.Sphere(), light={"type": "point", "position": [1, 2, 3]})
    with pytest.raises(AttributeError, match="did you mean 'shininess'"):
        lit.shinyness = 5
    with pytest.raises(AttributeError, match="read-only"):
        lit.actor = None
    with pytest.raises(TypeError):
        lit.kd[0] = 0  # a tuple
    with pytest.raises((TypeError, ValueError)):
        lit.light.position = (0, 0, 1)  # a frozen copy
    with pytest.raises(TypeError):
        lit.light.position[0] = 0
    with pytest.raises((TypeError, ValueError)):
        lit.material.shininess = 3
    assert isinstance(lit.terms, tuple) and isinstance(lit.lights, tuple)
    lit.light = lit.light  # a frozen copy goes back in
    lit.material = lit.material
    assert lit.light.position == (1.0, 2.0, 3.0)
    # a bad value for a setting: one ValueError naming the field, as the keyword gives
    with pytest.raises(ValueError, match=r"\[shading\]\.terms: expected a list of terms"):
        lit.terms = 5  # was a raw TypeError ("'int' object is not iterable")
    lit.terms = np.array(["diffuse", "specular"])  # numpy's strings are a list too
    assert lit.terms == ("diffuse", "specular")
    pl.close()


def test_a_pyvista_light_is_lit_as_vtk_lights_it():
    """light=pv.Light(...) was a TypeError; pl.add_light was ignored without a word."""
    import pyvista as pv

    sphere = pv.Sphere(theta_resolution=64, phi_resolution=64)
    lights = [pv.Light(position=(1.0, 1.5, 2.0), positional=True, cone_angle=90,
                       color=(1.0, 0.9, 0.8), intensity=0.8),
              pv.Light(position=(-2.0, 0.0, 1.0), light_type="scene light", intensity=0.5),
              pv.Light(position=(0.0, 0.0, 1.0), positional=True, cone_angle=25, exponent=2,
                       light_type="scene light")]
    plain = _plotter(lighting="none")
    for li in lights:
        plain.add_light(li)
    plain.add_mesh(sphere, smooth_shading=True, **KW)
    theirs = _shot(plain)
    for light in (lights, "plotter"):
        pl = _plotter(lighting="none")
        for li in lights:
            pl.add_light(li.copy())
        with _no_warning():  # the plotter's lights are the ones asked for
            vl.add_lit_mesh(pl, sphere, light=light, smooth_shading=True, **KW)
        _assert_like_vtk(_shot(pl), theirs)
        pl.close()
    # a light added after is used too, with light="plotter" (read every frame)
    pl = _plotter(lighting="none")
    pl.add_light(lights[1].copy())
    lit = vl.add_lit_mesh(pl, sphere, light="plotter", smooth_shading=True, **KW)
    _shot(pl)
    pl.add_light(lights[0].copy())
    pl.add_light(lights[2].copy())
    _assert_like_vtk(_shot(pl), theirs)
    assert len(lit.lights) == 3 and lit.lights[2].type == "spot"
    plain.close()
    pl.close()


class _no_warning:
    def __enter__(self):
        import warnings

        self._w = warnings.catch_warnings()
        self._w.__enter__()
        warnings.simplefilter("error")

    def __exit__(self, *exc):
        self._w.__exit__(*exc)


def test_the_default_light_kit_needs_no_light_argument_and_warns_of_nothing():
    import pyvista as pv

    pl = _plotter()
    with _no_warning():
        lit = vl.add_lit_mesh(pl, pv.Sphere())
    assert lit.light is None  # the camera light
    pl.add_light(pv.Light(position=(1, 1, 1)))
    with pytest.warns(UserWarning, match="light='plotter'"):
        vl.add_lit_mesh(pl, pv.Sphere())
    pl.close()


def test_lighting_false_and_unknown_keywords_are_refused_in_one_line():
    import pyvista as pv

    pl = _plotter()
    with pytest.raises(ValueError, match=r"^add_lit_mesh: lighting=False .*lighting=False\)"):
        vl.add_lit_mesh(pl, pv.Sphere(), lighting=False)
    with pytest.raises(TypeError, match=r"^add_lit_mesh: unknown keyword 'shinyness'.*"
                                        r"did you mean 'shininess'"):
        vl.add_lit_mesh(pl, pv.Sphere(), shinyness=5)
    assert not pl.renderer.actors
    vl.add_lit_mesh(pl, pv.Sphere(), lighting=True)
    pl.close()


def test_pass_through_keywords_keep_working():
    import pyvista as pv

    pl = _plotter()
    m = np.eye(4)
    m[:3, 3] = [0.5, 0, 0]
    lit = vl.add_lit_mesh(pl, pv.Sphere(), name="ball", pickable=False, reset_camera=True,
                          label="a ball", user_matrix=m, culling="back", render=False,
                          line_width=2, point_size=3, edge_color="blue", feature_angle=20)
    assert pl.actors["ball"] is lit.actor and not lit.actor.GetPickable()
    assert np.allclose(lit.actor.user_matrix, m) and lit.actor.prop.culling == "back"
    pl.add_legend()
    _shot(pl)
    again = vl.add_lit_mesh(pl, pv.Cube(), name="ball")  # name replaces, as in pyvista
    assert pl.actors["ball"] is again.actor and len(pl.renderer.actors) == 2  # + the legend
    pl.close()


# == section 3: everything a plotter can draw, or a clear refusal before drawing ===============
@pytest.mark.parametrize("style", ["surface", "wireframe", "points"])
def test_every_style_is_lit_like_vtk(style):
    import pyvista as pv

    ours, theirs, _ = _vtk_and_ours(pv.Sphere(theta_resolution=64, phi_resolution=64),
                                    style=style, smooth_shading=True, line_width=3,
                                    point_size=4, **KW)
    covered = (ours.sum(-1) < 3 * 250) | (theirs.sum(-1) < 3 * 250)
    assert covered.sum() > 1000
    # lines and points are thin: every drawn pixel compared
    diff = np.abs(ours - theirs).max(-1)[covered]
    assert diff.max() <= 2 and diff.mean() < 0.1, (diff.max(), diff.mean())


def test_opacity_is_vtks_and_a_translucent_closed_mesh_shows_its_lit_inside():
    import pyvista as pv

    sphere = pv.Sphere(theta_resolution=64, phi_resolution=64)
    for opacity in (0.5, 0.3, 1):
        ours, theirs, lit = _vtk_and_ours(sphere, opacity=opacity, smooth_shading=True, **KW)
        _assert_like_vtk(ours, theirs)
        assert lit.actor.prop.opacity == pytest.approx(opacity)
    pl = _plotter()
    lit = vl.add_lit_mesh(pl, sphere, opacity=np.float32(0.3), smooth_shading=True, **KW)
    assert lit.actor.prop.opacity == pytest.approx(0.3)  # a numpy number too
    pl.remove_actor(lit.actor)
    with pytest.raises(ValueError, match=r"^add_lit_mesh: opacity: expected one number"):
        vl.add_lit_mesh(pl, sphere, opacity="linear")
    with pytest.raises(ValueError, match=r"^add_lit_mesh: opacity: expected a number in 0\.\.1"):
        vl.add_lit_mesh(pl, sphere, opacity=1.5)
    assert not pl.renderer.actors
    pl.close()


@pytest.mark.parametrize(("kwargs", "words"), [
    ({"render_points_as_spheres": True}, "render_points_as_spheres=True: VTK draws points"),
    ({"render_lines_as_tubes": True}, "render_lines_as_tubes=True: VTK draws lines"),
    ({"style": "points_gaussian"}, "style='points_gaussian': point sprites"),
    ({"pbr": True}, "pbr=True: vislight's models"),
    ({"metallic": 0.5}, "metallic=0.5: a PBR parameter"),
    ({"texture": "any"}, "texture='any': vislight's material has no texture"),
    ({"shininess": -1}, "shininess: Input should be greater than 0"),
    ({"kd": [1, 2]}, "kd: expected 3 numbers, got 2"),
    ({"light": 5}, "light: expected a dict"),
    ({"light": "plotterr"}, "light: expected a light"),
    ({"model": "gouraud"}, "model: Input should be"),
    ({"interpolation": "gouraud"}, 'interpolation: Input should be \'flat\', \'vertex\' or '
                                   '\'fragment\', got \'gouraud\'; did you mean "vertex"?'),
    ({"normal_matrix": "naive"}, 'normal_matrix: Input should be \'inverse-transpose\' or '
                                 '\'model\', got \'naive\'; did you mean "model"?'),
    ({"terms": 5}, "[shading].terms: expected a list of terms"),  # was 'int' is not iterable
    ({"preset": "unobtanium"}, "presets (data/materials.toml): brass, bronze, chrome"),
    ({"style": "bogus"}, "plotter.add_mesh refused it"),
    ({"scalars": "nope"}, "plotter.add_mesh refused it: Data array (nope) not present"),  # KeyError
])
def test_a_bad_argument_is_one_line_and_leaves_nothing_behind(kwargs, words):
    """Errors were raised after add_mesh (the mesh stayed, lit by VTK); impostor styles
    printed hundreds of GLSL errors and drew nothing."""
    import pyvista as pv

    pl = _plotter()
    with pytest.raises((TypeError, ValueError)) as err:
        vl.add_lit_mesh(pl, pv.Sphere(), name="x", **kwargs)
    message = str(err.value)
    assert message.startswith("add_lit_mesh: ") and "\n" not in message, message
    assert words in message, message
    assert not pl.renderer.actors and not pl.scalar_bars
    pl.close()


def test_meshes_without_faces_and_multiblocks_are_refused_before_drawing():
    import pyvista as pv
    from pyvista import examples

    pl = _plotter()
    for mesh in (examples.load_spline(), pv.PolyData(np.random.default_rng(0).random((50, 3))),
                 pv.PointSet(np.random.default_rng(0).random((50, 3)))):
        with pytest.raises(ValueError, match=r"^add_lit_mesh: mesh: the mesh has no faces"):
            vl.add_lit_mesh(pl, mesh)
    with pytest.raises(TypeError, match=r"^add_lit_mesh: mesh: a pyvista\.MultiBlock"):
        vl.add_lit_mesh(pl, pv.MultiBlock([pv.Sphere()]))
    assert not pl.renderer.actors
    actor = pl.add_mesh(examples.load_spline())
    with pytest.raises(ValueError, match=r"^apply_lighting: actor: the mesh has no faces"):
        vl.apply_lighting(actor, pl)
    actor = pl.add_mesh(pv.Sphere(), style="points", render_points_as_spheres=True)
    with pytest.raises(ValueError, match=r"^apply_lighting: actor: drawn with render_points"):
        vl.apply_lighting(actor, pl)
    pl.close()


def test_an_actor_of_another_plotter_is_refused():
    """apply_lighting(actor of A, B) lit A's actor from B's camera."""
    import pyvista as pv

    a, b = _plotter(), _plotter()
    actor = a.add_mesh(pv.Sphere())
    with pytest.raises(ValueError, match=r"^apply_lighting: actor: not in this plotter"):
        vl.apply_lighting(actor, b)
    assert vl.lighting_of(actor) is None
    assert vl.apply_lighting(actor, a).renderer is a.renderer
    a.close()
    b.close()


def test_what_is_not_a_surface_actor_is_a_typeerror_naming_the_argument():
    import pyvista as pv
    from pyvista import examples
    from vtkmodules.vtkRenderingCore import vtkImageActor

    pl = _plotter()
    mesh = pv.Sphere()
    actor = pl.add_mesh(mesh)
    cases = [
        (pl.add_text("hello"), r"^apply_lighting: actor: .*\(text and 2D actors are not lit\)"),
        (pl.add_volume(examples.load_uniform(), scalars="Spatial Point Data"),
         r"^apply_lighting: actor: .*a volume is not a surface"),
        (vtkImageActor(), r"^apply_lighting: actor: .*an image is not a surface"),
        (mesh, r"^apply_lighting: actor: .*got a mesh \(pyvista\.PolyData\).*add_lit_mesh"),
        (pl, r"^apply_lighting: actor: .*pyvista\.Plotter \(the arguments are swapped\?\)"),
        ("actor", r"^apply_lighting: actor: expected a surface actor"),
    ]
    for what, pattern in cases:
        with pytest.raises(TypeError, match=pattern):
            vl.apply_lighting(what, pl)
    with pytest.raises(TypeError, match=r"^apply_lighting: plotter: expected a pyvista\.Plotter"):
        vl.apply_lighting(actor, mesh)
    with pytest.raises(TypeError, match=r"^apply_lighting: actor: got a LitActor"):
        vl.apply_lighting(vl.apply_lighting(actor, pl), pl)
    with pytest.raises(TypeError, match=r"^add_lit_mesh: mesh: .*swapped"):
        vl.add_lit_mesh(pl, pl)
    with pytest.raises(TypeError, match=r"^add_lit_mesh: plotter: expected a pyvista\.Plotter"):
        vl.add_lit_mesh(mesh, pl)
    with pytest.raises(TypeError, match=r"^add_lit_mesh: mesh: got an actor"):
        vl.add_lit_mesh(pl, actor)
    pl.close()


def test_a_large_mesh_is_lit_like_a_unit_one():
    from pyvista import examples

    ours, theirs, _ = _vtk_and_ours(examples.load_nut(), smooth_shading=True, **KW)
    _assert_like_vtk(ours, theirs)


def test_the_docs_table_lists_every_add_mesh_keyword():
    import inspect
    import re
    from pathlib import Path

    import pyvista as pv

    from vislight.api.lighting import ADD_MESH_EXTRA, REFUSED

    text = (Path(__file__).parents[1] / "docs" / "python-api.md").read_text(encoding="utf-8")
    table = text.split("### add_mesh's keywords", 1)[1].split("\n\n", 3)[2]
    listed = {name for row in table.splitlines()[2:]
              for name in re.findall(r"`(\w+)`", row.split("|")[1])}
    params = inspect.signature(pv.Plotter.add_mesh).parameters
    wanted = {n for n, p in params.items() if n not in ("self", "mesh")
              and p.kind is not p.VAR_KEYWORD} | set(ADD_MESH_EXTRA)
    assert listed == wanted, (sorted(wanted - listed), sorted(listed - wanted))
    for name in REFUSED:
        row = next(r for r in table.splitlines() if f"`{name}`" in r.split("|")[1])
        assert "refused" in row, row

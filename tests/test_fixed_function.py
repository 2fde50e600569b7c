"""Our per-vertex (Gouraud) lighting against Mesa's fixed-function OpenGL on the same mesh.

Fixed-function OpenGL (glLight / glMaterial / glLightModel in a legacy context, see
``tests/fixed_function.py``) is the model our GLSL claims to be: it lights the vertices and
interpolates the colours. Both run on Mesa's llvmpipe, draw the same triangles with the
same camera, so they must agree pixel for pixel up to float32 rounding: compared on the
pixels both cover, away from the silhouette.
"""

from __future__ import annotations

import numpy as np
import pytest
from fixed_function import available, render_fixed_function

from vislight.core.metrics import erode
from vislight.core.shading_point import surface_closed
from vislight.core.transforms import analyze
from vislight.scene import parse_scene

WHY = available()
pytestmark = [pytest.mark.render,
              pytest.mark.skipif(WHY is not None, reason=f"no fixed-function OpenGL: {WHY}")]


def both(render, scene):
    """Our Gouraud render and fixed-function OpenGL's, and the pixels to compare."""
    ours, view = render(scene)
    meshes = [(oa.index, oa.mesh, surface_closed(view.scene.objects[oa.index].shape,
                                                 analyze(oa.world).flattens, oa.closed))
              for oa in view.objects]
    theirs = render_fixed_function(view.scene, meshes)
    bg = np.asarray(scene.window.background) * 255
    cover = lambda img: np.abs(img.astype(int) - bg).max(-1) > 0  # noqa: E731
    where = erode(cover(ours) & cover(theirs), 2)
    diff = np.abs(ours.astype(int) - theirs.astype(int)).max(-1)
    return diff, where


def scene_of(**parts):
    base = {"window": {"size": [240, 180]}, "camera": {"position": [0.4, 0.3, 2.4]},
            "shading": {"model": "blinn-phong", "interpolation": "vertex"}}
    return parse_scene({**base, **parts})


def test_a_coarse_closed_sphere_is_lit_one_sided_as_opengl_does(render):
    # the case: a coarse UV sphere, one-sided ("auto" for a closed surface). The old
    # vertex stage flipped every vertex normal facing away from the eye, so the far vertex
    # of each triangle straddling the silhouette was lit as if it faced the eye: a bright
    # rim (the issue measured up to 86/255 from OpenGL's)
    scene = scene_of(lights=[{"position": [0.6, 0.5, 2.6]}],
                     objects=[{"shape": "sphere", "resolution": 12,
                               "material": {"ka": [0.1, 0.1, 0.1], "kd": [0.7, 0.5, 0.3],
                                            "ks": [0.6, 0.6, 0.6], "shininess": 30}}])
    diff, where = both(render, scene)
    assert where.sum() > 4000
    assert diff[where].max() <= 2, (diff[where].max(), diff[where].mean())
    # the oracle sees that bug: OpenGL drawing the old flipped normals is far from ours
    # (13/255 here, with the light near the eye; ours is within 2)
    from dataclasses import replace

    ours, view = render(scene)
    mesh = view.objects[0].mesh
    eye = np.asarray(scene.camera.position)
    away = np.einsum("ij,ij->i", mesh.normals, mesh.points - eye) > 0
    flipped = replace(mesh, normals=np.where(away[:, None], -mesh.normals, mesh.normals))
    old = render_fixed_function(scene, [(0, flipped, True)])
    assert np.abs(ours.astype(int) - old.astype(int)).max(-1)[where].max() > 8


def test_spot_attenuation_global_ambient_emission_and_the_infinite_viewer(render):
    scene = scene_of(
        camera={"position": [0.0, -1.2, 1.8]},
        lighting={"global_ambient": [0.15, 0.1, 0.05], "local_viewer": False},
        lights=[
            {"type": "spot", "position": [0.2, 0.1, 1.2], "direction": [-0.1, 0.0, -1.0],
             "spot_cutoff": 25.0, "spot_exponent": 8.0, "attenuation": [0.5, 0.4, 0.3],
             "ambient": [0.2, 0.2, 0.2], "diffuse": [1.0, 0.9, 0.7], "specular": [1, 1, 1]},
            {"type": "point", "position": [-0.8, 0.6, 0.7], "attenuation": [1.0, 0.0, 0.8],
             "ambient": [0.0, 0.05, 0.1], "diffuse": [0.2, 0.3, 0.8], "specular": [0.3, 0.3, 0.6]},
            {"type": "directional", "direction": [0.3, 0.5, -1.0], "ambient": [0, 0, 0],
             "diffuse": [0.2, 0.2, 0.2], "specular": [0.2, 0.2, 0.2]},
        ],
        objects=[{"shape": "plane", "size": [1.6, 1.6], "resolution": 24,
                  "material": {"ka": [0.5, 0.5, 0.5], "kd": [0.8, 0.8, 0.8],
                               "ks": [0.5, 0.5, 0.5], "shininess": 16,
                               "emission": [0.05, 0.0, 0.08]}}])
    diff, where = both(render, scene)
    assert where.sum() > 8000
    assert diff[where].max() <= 2, (diff[where].max(), diff[where].mean())


@pytest.mark.parametrize("two_sided", [True, False])
def test_the_back_of_an_open_surface_two_sided_or_not(render, two_sided):
    # seen from behind, the light behind too: GL_LIGHT_MODEL_TWO_SIDE lights the back
    # face with -n; without it, with +n (facing away from the light)
    scene = scene_of(camera={"position": [0.3, 0.2, -2.2]},
                     lighting={"two_sided": two_sided},
                     lights=[{"position": [0.5, 0.6, -1.5]}],
                     objects=[{"shape": "plane", "size": [1.4, 1.4], "resolution": 10,
                               "material": {"ks": [0.5, 0.5, 0.5], "shininess": 12}}])
    diff, where = both(render, scene)
    assert where.sum() > 8000
    assert diff[where].max() <= 2, (diff[where].max(), diff[where].mean())

"""The same scene drawn with VTK's own built-in Phong lighting (no shaders of ours).

An independent implementation to check ours against (and to time against): plain actors
with the scene's meshes and matrices, one positional ``vtkLight`` at the scene light
(cone angle 180, attenuation 1, 0, 0: a point light), and the material as VTK's property
colours. VTK's equation (see ``/work/shared/VTK-NOTES.md``)::

    ambientColor + df * diffuseColor * L + sign(df) * max(1e-5, r.v)^n * specularColor * L

with ``df = max(0, n.l)`` and ``L`` the light colour; the light's ambient colour is
ignored, so ``Ia * ka`` is folded into the property's ambient colour, and ``Is / Id`` into
the specular colour (VTK has one light colour for diffuse and specular).

Only the ``phong`` model with ``fragment`` or ``flat`` interpolation and the
inverse-transpose normal matrix exists there; anything else raises VislightError.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pyvista as pv

from vislight import _vtk as vtk
from vislight.core.errors import VislightError
from vislight.core.transforms import object_matrix
from vislight.render.scene_view import (
    fixed_resolution,
    mesh_actor,
    object_mesh,
    read_pixels,
    set_camera,
)


def _check(scene) -> None:
    for i, _obj in enumerate(scene.objects):
        sh = scene.shading_for(i)
        where = f"[[objects]][{i}].shading"
        if sh.model != "phong":
            raise VislightError(f"VTK's built-in lighting is Phong only, not {sh.model!r}",
                                None, where + ".model")
        if sh.interpolation == "vertex":
            raise VislightError("VTK's built-in 'Gouraud' lights per fragment; no per-vertex "
                                "lighting to compare", None, where + ".interpolation")
        if sh.normal_matrix != "inverse-transpose":
            raise VislightError("VTK always uses the inverse transpose for normals",
                                None, where + ".normal_matrix")


def material_colors(scene, index: int) -> dict[str, list[float]]:
    """VTK property colours (ambient, diffuse, specular) for object ``index``."""
    m, li = scene.objects[index].material, scene.light
    ia, idf, is_ = (np.asarray(v, float) for v in (li.ambient, li.diffuse, li.specular))
    terms = scene.shading_for(index).terms
    on = {t: float(t in terms) for t in ("ambient", "diffuse", "specular")}
    ratio = np.divide(is_, idf, out=np.zeros(3), where=idf > 0)
    return {
        "ambient": list(on["ambient"] * ia * np.asarray(m.ka, float)),
        "diffuse": list(on["diffuse"] * np.asarray(m.kd, float)),
        "specular": list(on["specular"] * ratio * np.asarray(m.ks, float)),
    }


class BuiltinView:
    """A scene drawn by VTK's fixed Phong lighting, offscreen.

    Parameters
    ----------
    scene : Scene
        Phong model, fragment or flat interpolation, inverse-transpose normals.
    base_dir : Path, optional
        Mesh paths are relative to it.
    resolution : int, optional
        Tessellate every analytic shape at this resolution instead of the scene's.
    """

    def __init__(self, scene, base_dir: Path | None = None, resolution: int | None = None):
        _check(scene)
        self.scene = scene
        self.plotter = pv.Plotter(off_screen=True, window_size=list(scene.window.size))
        self.plotter.ren_win.SetMultiSamples(int(scene.window.multisamples))
        ren = self.renderer = self.plotter.renderer
        ren.SetBackground(*scene.window.background)
        self.plotter.remove_all_lights()
        ren.AutomaticLightCreationOff()
        li = scene.light
        light = vtk.vtkLight()
        light.SetLightTypeToSceneLight()
        if li.type == "point":
            light.SetPositional(True)
            light.SetPosition(*li.position)
            light.SetConeAngle(180.0)
            light.SetAttenuationValues(1.0, 0.0, 0.0)
            light.SetFocalPoint(0.0, 0.0, 0.0)
        else:
            light.SetPositional(False)
            d = np.asarray(li.direction, float)
            light.SetPosition(*(-d))
            light.SetFocalPoint(0.0, 0.0, 0.0)
        light.SetDiffuseColor(*li.diffuse)
        light.SetSpecularColor(*li.specular)
        light.SetIntensity(1.0)
        ren.AddLight(light)
        self.triangles = 0
        for i, obj in enumerate(scene.objects):
            if not obj.visible:
                continue
            res = resolution if obj.shape != "mesh" else None
            if res is None and obj.shape != "mesh":
                res = fixed_resolution(obj)
            mesh = object_mesh(obj, base_dir, res)
            self.triangles += mesh.n_faces
            _mapper, actor = mesh_actor(mesh, object_matrix(obj))
            prop = actor.GetProperty()
            colors = material_colors(scene, i)
            prop.SetAmbient(1.0)
            prop.SetAmbientColor(*colors["ambient"])
            prop.SetDiffuse(1.0)
            prop.SetDiffuseColor(*colors["diffuse"])
            prop.SetSpecular(1.0)
            prop.SetSpecularColor(*colors["specular"])
            prop.SetSpecularPower(float(obj.material.shininess))
            if scene.shading_for(i).interpolation == "flat":
                prop.SetInterpolationToFlat()
            else:
                prop.SetInterpolationToPhong()
            ren.AddActor(actor)
        set_camera(ren, scene.camera)

    def image(self) -> np.ndarray:
        """Render; return ``(H, W, 3)`` uint8, row 0 at the top."""
        rw = self.plotter.ren_win
        self.renderer.ResetCameraClippingRange()
        rw.Render()
        rw.WaitForCompletion()
        return read_pixels(rw)

    def close(self) -> None:
        """Release the plotter."""
        self.plotter.close()

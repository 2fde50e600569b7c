"""The same scene drawn with VTK's own built-in Phong lighting (no shaders of ours).

An independent implementation to check ours against (and to time against): plain actors
with the scene's meshes and matrices, one ``vtkLight`` per enabled scene light (a
positional light with cone angle 180 for a point light; the spot's cutoff, exponent and
axis for a spot; the attenuation values), and the material as VTK's property colours.
VTK's equation (see ``/work/shared/VTK-NOTES.md``), summed over the lights::

    ambientColor + sum_i att_i * (df * diffuseColor * L_i + sign(df) * max(1e-5, r.v)^n
                                  * specularColor * L_i)

with ``df = max(0, n.l)``, ``L_i`` the light's colour and ``att_i`` its attenuation and
spot factor (the same as OpenGL's). The lights' ambient colours are ignored, so
``emission + (Ga + sum_i Ia_i) * ka`` is folded into the property's ambient colour (not
attenuated: so the scene's attenuated and spot lights must have no ambient term there),
and ``Is / Id`` into the specular colour (VTK has one colour per light for diffuse and
specular, so that ratio must be the same for every light).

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
from vislight.rendering.scene_view import (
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


def _shaped(li) -> bool:
    """A light VTK attenuates (its ambient term would be wrong there)."""
    return li.type != "directional" and (list(li.attenuation) != [1.0, 0.0, 0.0] or (
        li.type == "spot" and li.spot_cutoff != 180.0))


def material_colors(scene, index: int) -> dict[str, list[float]]:
    """VTK property colours (ambient, diffuse, specular) for object ``index``."""
    m = scene.objects[index].material
    lights = [li for li in scene.lights if li.enabled] or [scene.light]
    ka = np.asarray(m.ka, float)
    for li in lights:
        if _shaped(li) and np.any(np.asarray(li.ambient) * ka > 0):
            raise VislightError("VTK does not attenuate ambient light: give attenuated and spot "
                                "lights no ambient term (or the material ka = 0)", None,
                                "[[lights]].ambient")
    ia = sum(np.asarray(li.ambient, float) for li in lights if li.enabled)
    ia = ia + np.asarray(scene.lighting.global_ambient, float)
    ratios = {tuple(np.divide(np.asarray(li.specular, float), np.asarray(li.diffuse, float),
                              out=np.zeros(3), where=np.asarray(li.diffuse) > 0))
              for li in lights}
    if len(ratios) > 1:
        raise VislightError("VTK has one colour per light: specular / diffuse must be the "
                            "same for every light", None, "[[lights]].specular")
    ratio = np.asarray(ratios.pop())
    terms = scene.shading_for(index).terms
    on = {t: float(t in terms) for t in ("ambient", "diffuse", "specular")}
    return {
        "ambient": list(on["ambient"] * (ia * ka + np.asarray(m.emission, float))),
        "diffuse": list(on["diffuse"] * np.asarray(m.kd, float)),
        "specular": list(on["specular"] * ratio * np.asarray(m.ks, float)),
    }


def set_vtk_material(prop, ambient, diffuse, specular, shininess: float) -> None:
    """Give a ``vtkProperty`` these colours as VTK's own lighting reads them.

    Each coefficient is 1 and the colour carries the value (VTK multiplies the two), so
    ``ambient``, ``diffuse`` and ``specular`` are the material's ``ka``, ``kd``, ``ks``
    (times whatever the caller folded in).
    """
    prop.SetAmbient(1.0)
    prop.SetAmbientColor(*ambient)
    prop.SetDiffuse(1.0)
    prop.SetDiffuseColor(*diffuse)
    prop.SetSpecular(1.0)
    prop.SetSpecularColor(*specular)
    prop.SetSpecularPower(float(shininess))


def vtk_light(li) -> vtk.vtkLight:
    """A scene light as a VTK scene light (VTK's colour: the light's diffuse colour)."""
    light = vtk.vtkLight()
    light.SetLightTypeToSceneLight()
    d = np.asarray(li.direction, float)
    if li.type == "directional":
        light.SetPositional(False)
        light.SetPosition(*(-d))
        light.SetFocalPoint(0.0, 0.0, 0.0)
    else:
        light.SetPositional(True)
        light.SetPosition(*li.position)
        light.SetAttenuationValues(*li.attenuation)
        if li.type == "spot":
            light.SetFocalPoint(*(np.asarray(li.position, float) + d))
            light.SetConeAngle(float(li.spot_cutoff))
            light.SetExponent(float(li.spot_exponent))
        else:
            light.SetFocalPoint(0.0, 0.0, 0.0)
            light.SetConeAngle(180.0)
    light.SetDiffuseColor(*li.diffuse)
    light.SetSpecularColor(*li.specular)
    light.SetIntensity(1.0)
    return light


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
        for li in scene.lights:
            if li.enabled:
                ren.AddLight(vtk_light(li))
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
            set_vtk_material(prop, colors["ambient"], colors["diffuse"], colors["specular"],
                             obj.material.shininess)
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

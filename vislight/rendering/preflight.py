"""Checks of a validated scene that need more than its schema: run before drawing it.

The schema checks each value alone; these checks look at what the values mean together
and at the files they name, so every problem is reported before VTK opens a window, as
one :class:`~vislight.core.errors.SceneError` naming the scene file and the field:

- a transform that cannot be drawn (NaN/Inf after composing, rank < 2, projective);
- a shape with nothing to draw (zero radius, a plane of zero or negative size);
- a mesh file that cannot be read (see :mod:`vislight.mesh.read`), or ``normals = "file"``
  for a mesh without normals, or ``scalars`` naming an array the file does not have (the
  error lists the arrays it has);
- a point light lying on an object's surface (the light direction is undefined there);
- more triangles in the whole scene than the budget (``VISLIGHT_MAX_TRIANGLES``),
  estimated from shapes and resolutions before anything is built.

Repairs done to meshes come back as warnings. :func:`load_checked` is the one way every
command and the GUI load a scene file: read, overrides, these checks.
"""

from __future__ import annotations

import logging
import os
import time
from pathlib import Path

import numpy as np

from vislight.core.errors import SceneError, VislightError, show
from vislight.core.geometry import RESOLUTION_LADDER, estimate_triangles
from vislight.core.transforms import check_renderable, object_matrix
from vislight.scene.load import field_name

LOG = logging.getLogger(__name__)

#: relative distance below which a point light counts as lying on a surface
ON_SURFACE = 1e-6


def _over_budget(total: int, limit: int, i: int, file: str, key: str) -> None:
    if total > limit:
        raise SceneError(
            f"the scene would have {total:,} triangles up to object {i}, more than the limit "
            f"of {limit:,} (VISLIGHT_MAX_TRIANGLES); lower the resolutions",
            file, field_name(("objects", i, key)))


def check_scene(scene, file: str = "<scene>", base_dir: str | Path | None = None) -> list[str]:
    """Check a scene for problems its schema cannot see.

    Parameters
    ----------
    scene : Scene
        A validated scene.
    file : str
        The scene file's name, for errors.
    base_dir : path, optional
        The folder mesh paths are relative to (the scene file's).

    Returns
    -------
    list of str
        Warnings (``"FIELD: message"``) about repairs made to mesh files, and light
        fields the light's type ignores (:func:`light_warnings`).

    Raises
    ------
    SceneError
        For the first problem found.
    """
    from vislight.mesh.read import file_normals_problem, read_mesh, resolve_path, triangle_limit

    warnings: list[str] = []
    limit = triangle_limit()
    total = 0
    for i, obj in enumerate(scene.objects):  # shapes first: nothing is read or built yet
        _check_size(obj, i, file)
        if obj.shape != "mesh":
            res = RESOLUTION_LADDER[-1] if obj.resolution == "auto" else obj.resolution
            total += estimate_triangles(obj, res)
            _over_budget(total, limit, i, file, "resolution")
    for i, obj in enumerate(scene.objects):
        world = _check_transform(obj, i, file)
        if obj.shape == "mesh":
            field = field_name(("objects", i, "path"))
            try:
                mesh = read_mesh(resolve_path(obj.path, Path(base_dir) if base_dir else None))
            except VislightError as exc:
                raise SceneError(f"{show(obj.path, 120)}: {exc.message}", file, field) from None
            total += mesh.n_faces
            _over_budget(total, limit, i, file, "path")
            if obj.normals == "file" and mesh.normals is None:
                raise SceneError(f'{show(obj.path, 120)}: {file_normals_problem(mesh)}; use '
                                 'normals = "computed"', file, field_name(("objects", i, "normals")))
            if obj.scalars is not None:
                from vislight.mesh.arrays import missing_array_message

                why = missing_array_message(obj.scalars, mesh, obj.path)
                if why is not None:
                    raise SceneError(why, file, field_name(("objects", i, "scalars")))
            warnings += [f"{field}: {show(obj.path, 120)}: {w}"
                         for w in mesh.info.get("warnings", [])]
        else:
            _check_light_on_surface(scene, obj, i, world, file)
    return warnings + light_warnings(scene)


#: light type -> why it ignores those fields and what to do instead
_IGNORED_WHY = {
    "point": 'which shines every way; set type = "spot" to make it a spot (in OpenGL a '
             "cut-off would)",
    "directional": "which is at infinity (no distance to fade with, no cone); set "
                   'type = "point" or "spot"',
}


def light_warnings(scene) -> list[str]:
    """A warning for each light field that the light's type ignores, set to a non-default.

    ``type = "point"`` with ``spot_cutoff``, ``spot_exponent`` or ``direction``, a
    directional light with ``attenuation`` (or a cone): the picture does not show them
    (``tests/test_ignored_values.py``), so the file says something it does not do.

    Returns
    -------
    list of str
        One line a light: ``"[[lights]][1].spot_cutoff, .direction: ignored by a point
        light, which ...; set type = "spot" ..., or remove them"`` (``[light]...`` for a
        scene of one light).
    """
    from vislight.scene.schema import ignored_light_fields

    out = []
    for j, light in enumerate(scene.lights):
        names = ignored_light_fields(light)
        if names:
            where = "[light]" if len(scene.lights) == 1 else f"[[lights]][{j}]"
            fields = ", ".join([f"{where}.{names[0]}", *(f".{n}" for n in names[1:])])
            out.append(f"{fields}: ignored by a {light.type} light, {_IGNORED_WHY[light.type]}, "
                       f"or remove {'them' if len(names) > 1 else 'it'}")
    return out


def _check_size(obj, i: int, file: str) -> None:
    def fail(key: str, msg: str) -> None:
        raise SceneError(msg, file, field_name(("objects", i, key)))

    if obj.shape in ("sphere", "cylinder", "cone") and obj.radius == 0:
        fail("radius", f"a {obj.shape} of radius 0 has no surface to draw")
    if obj.shape == "cylinder" and obj.height == 0:
        fail("height", "a cylinder of height 0 has no side to draw")
    if obj.shape == "torus" and obj.tube_radius == 0:
        fail("tube_radius", "a torus with tube_radius 0 has no surface to draw")
    if obj.shape == "plane" and min(obj.size) <= 0:
        fail("size", f"expected two sizes > 0, got {obj.size}")


def _transform_field(obj, i: int) -> str:
    t = obj.transform
    if t.matrix is not None:
        key = "matrix"
    elif any(s == 0 for s in t.scale):
        key = "scale"
    else:
        return field_name(("objects", i, "transform"))
    return field_name(("objects", i, "transform", key))


def _check_transform(obj, i: int, file: str) -> np.ndarray:
    with np.errstate(all="ignore"):
        world = object_matrix(obj)
        try:
            check_renderable(world)
        except VislightError as exc:
            raise SceneError(exc.message, file, _transform_field(obj, i)) from None
    return world


def surface_distance(obj, q: np.ndarray) -> float:
    """Distance (in object space, approximate near the surface) from ``q`` to the shape."""
    x, y, z = (float(v) for v in q)
    rho = float(np.hypot(x, y))
    r, h = obj.radius, obj.height
    if obj.shape == "sphere":
        return abs(float(np.linalg.norm(q)) - r)
    if obj.shape == "cylinder":
        side = abs(rho - r) if abs(z) <= h / 2 else np.inf
        cap = abs(abs(z) - h / 2) if rho <= r else np.inf
        return float(min(side, cap))
    if obj.shape == "cone":
        side = abs(rho - r * (h / 2 - z) / h) if h > 0 and abs(z) <= h / 2 else np.inf
        base = abs(z + h / 2) if rho <= r else np.inf
        return float(min(side, base))
    if obj.shape == "torus":
        return abs(float(np.hypot(rho - r, z)) - obj.tube_radius)
    if obj.shape == "plane":
        inside = abs(x) <= obj.size[0] / 2 and abs(y) <= obj.size[1] / 2
        return abs(z) if inside else np.inf
    return np.inf


def _check_light_on_surface(scene, obj, i: int, world: np.ndarray, file: str) -> None:
    m = world[:3, :3]
    if abs(np.linalg.det(m)) < 1e-300:
        return  # a flat transform; the light cannot be mapped back into object space
    for j, light in enumerate(scene.lights):
        if light.type == "directional" or not light.enabled:
            continue
        q = np.linalg.solve(m, np.asarray(light.position, float) - world[:3, 3])
        size = max(obj.radius, obj.height, obj.tube_radius, *obj.size, 1e-300)
        if surface_distance(obj, q) <= ON_SURFACE * size:
            raise SceneError(
                f"the {light.type} light lies on the surface of object {i} ({obj.shape}), "
                "where the direction to the light is undefined; move it off the surface",
                file,
                "[light].position" if len(scene.lights) == 1 else f"[[lights]][{j}].position",
            )


def load_checked(path, overrides=(), size: str | tuple[int, int] | None = None,
                 *, check_reference: bool = False) -> tuple:
    """Load a scene file and check it: the one load path of every command and the GUI.

    Reads the file (:func:`~vislight.scene.load.read_scene`: regular files only, at most 1 MB,
    TOML, the schema), applies the ``--set`` overrides and the size (each validated like the
    file), then :func:`check_scene` (transforms, sizes, the light, the triangle budget, the
    mesh files). ``vislight render``, ``compare``, ``normals``, ``transforms``, ``run`` and
    ``vislight gui`` (File > Open too) all call it, so no entry point draws what another
    refuses.

    Parameters
    ----------
    path : path
        The scene file, or a shipped scene's name (a file at that path wins).
    overrides : sequence of str or (key, value)
        ``section.key=value`` texts (as ``--set`` takes them) or parsed pairs.
    size : str or (int, int), optional
        ``"WxH"`` (as ``--size`` takes it) or a pair, overriding ``[window].size``.
    check_reference : bool
        Also refuse objects the exact reference cannot ray-cast (``vislight compare``).

    Returns
    -------
    (Scene, list of str)
        The scene and the warnings (an empty file, repaired mesh files, light fields
        the light's type ignores), each
        ``"FIELD: message"`` or a sentence, without the file name.

    Raises
    ------
    VislightError
        For the first problem, as one line naming the file (or the option) and the field.
    """
    from vislight.core.resources import find_scene
    from vislight.scene.load import apply_override, parse_override, read_scene

    t0 = time.perf_counter()
    path = find_scene(path)  # a shipped scene's name too; mesh paths are relative to its file
    scene, warnings = read_scene(path)
    LOG.info("read %s: %d object(s), %d light(s)", path, len(scene.objects), len(scene.lights))
    pairs = [parse_override(o) if isinstance(o, str) else tuple(o) for o in overrides]
    if pairs:
        from vislight.scene.overrides import apply_overrides

        scene = apply_overrides(scene, pairs)
    if size is not None:
        from vislight.scene.overrides import parse_size

        wh = parse_size(size) if isinstance(size, str) else tuple(size)
        scene = apply_override(scene, "window.size", list(wh), file="--size")
    warnings = warnings + check_scene(scene, str(path), path.parent)
    if check_reference:
        from vislight.core.reference import check_reference_object

        for i, obj in enumerate(scene.objects):
            check_reference_object(obj, i, str(path))
    LOG.debug("checked %s in %.1f ms", path, 1e3 * (time.perf_counter() - t0))
    return scene, warnings


def scene_inputs(scene, path: str | os.PathLike) -> list[Path]:
    """The files a command on ``scene`` (read from ``path``) reads: the scene and its meshes.

    An output may be none of them (:func:`vislight.core.atomic_write.resolve_output`).
    """
    from vislight.mesh.read import resolve_path

    base = Path(path).parent
    files = [Path(path)]
    files += [resolve_path(o.path, base) for o in scene.objects
              if getattr(o, "shape", None) == "mesh" and getattr(o, "path", None)]
    return files

"""Checks of a validated scene that need more than its schema: run before drawing it.

The schema checks each value alone; these checks look at what the values mean together
and at the files they name, so every problem is reported before VTK opens a window, as
one :class:`~vislight.core.errors.SceneError` naming the scene file and the field:

- a transform that cannot be drawn (NaN/Inf after composing, rank < 2, projective);
- a shape with nothing to draw (zero radius, a plane of zero or negative size);
- a mesh file that cannot be read (see :mod:`vislight.mesh.read`), or ``normals = "file"``
  for a mesh without normals;
- a point light lying on an object's surface (the light direction is undefined there).

Repairs done to meshes come back as warnings.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from vislight.core.errors import SceneError, VislightError
from vislight.core.transforms import check_renderable, object_matrix
from vislight.scene.load import field_name

#: relative distance below which a point light counts as lying on a surface
ON_SURFACE = 1e-6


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
        Warnings (``"FIELD: message"``) about repairs made to mesh files.

    Raises
    ------
    SceneError
        For the first problem found.
    """
    from vislight.mesh.read import read_mesh, resolve_path

    warnings: list[str] = []
    for i, obj in enumerate(scene.objects):
        _check_size(obj, i, file)
        world = _check_transform(obj, i, file)
        if obj.shape == "mesh":
            field = field_name(("objects", i, "path"))
            try:
                mesh = read_mesh(resolve_path(obj.path, Path(base_dir) if base_dir else None))
            except VislightError as exc:
                raise SceneError(f"{obj.path}: {exc.message}", file, field) from None
            if obj.normals == "file" and mesh.normals is None:
                raise SceneError(
                    f'{obj.path} has no normals; use normals = "computed"',
                    file,
                    field_name(("objects", i, "normals")),
                )
            warnings += [f"{field}: {obj.path}: {w}" for w in mesh.info.get("warnings", [])]
        else:
            _check_light_on_surface(scene, obj, i, world, file)
    return warnings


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


def load_checked(path) -> tuple:
    """Load a scene file and run :func:`check_scene` on it: what the CLI accepts, and no more.

    For a GUI's File > Open, so it refuses what ``vislight render`` refuses.

    Returns
    -------
    (Scene, list of str)
        The scene and the warnings about repaired mesh files.

    Raises
    ------
    SceneError
        As :func:`~vislight.scene.load_scene` or :func:`check_scene`.
    """
    from vislight.scene import load_scene

    path = Path(path)
    scene = load_scene(path)
    return scene, check_scene(scene, str(path), path.parent)

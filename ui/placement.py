"""Where the GUI puts a new light or a new object: apart, dimmed, and in view.

Pure functions of the scene (numpy only, no Qt, no VTK), so each rule is tested on its
own:

* :func:`kit_light`: the next light of a key / fill / rim kit. The first light is the key;
  the second a fill on the other side of the view (65 degrees off the view axis, where
  the key lights least), at 0.4 of the key's colours; the third a rim behind the objects
  (0.5); further ones go where the lights already there leave the widest gap, away from
  the front (0.25). Only the key keeps an ambient part (Ia of every light adds up, and an
  ambient term has no side to be on). So a sphere lit by the kit does not saturate, where
  copies of the key did.
* :func:`place_in_view`: a centre for a copy of an object, beside it and inside the
  camera's view (the scene's ``[window]`` frame, which the GUI's view always shows); when
  no place beside it is in view, the camera steps back along its view direction until the
  new object is.
"""

from __future__ import annotations

import math

import numpy as np

from vislight.core.geometry import bounding_radius
from vislight.core.transforms import object_matrix

#: the kit's colour factors, of the key's diffuse and specular colours
FILL_FACTOR, RIM_FACTOR, EXTRA_FACTOR = 0.4, 0.5, 0.25
#: the fill comes from this far (degrees) off the view axis, on the key's other side
FILL_ANGLE_DEG = 65.0
#: a new light's direction is at least this far (degrees) from every other light's
MIN_APART_DEG = 35.0
#: a placed object keeps this share of its radius clear of the view's edge and the others
MARGIN = 0.15
#: the radius assumed for a mesh file's object (its size is known only once read)
MESH_RADIUS = 1.0


def local_radius(obj) -> float:
    """The radius of a sphere round the object's shape about its centre, before its matrix.

    >>> from vislight.scene.schema import SceneObject
    >>> local_radius(SceneObject(shape="cylinder", radius=0.3, height=0.8))
    0.5
    """
    # a mesh file's extent is not known without reading it: an assumed radius
    return MESH_RADIUS if obj.shape == "mesh" else bounding_radius(obj)


def bounding_sphere(obj) -> tuple[np.ndarray, float]:
    """``(centre, radius)`` of a sphere holding the object as drawn (its matrix applied).

    The radius is the local one times the matrix's largest stretch (its spectral norm).
    """
    m = object_matrix(obj)
    return m[:3, 3].astype(float), local_radius(obj) * float(np.linalg.norm(m[:3, :3], 2))


def scene_sphere(spheres) -> tuple[np.ndarray, float]:
    """A sphere round every ``(centre, radius)`` of ``spheres`` (not the smallest one).

    Centred on the middle of their bounding box; at least 1e-3 in radius.

    >>> c, r = scene_sphere([(np.array([-1.0, 0, 0]), 0.5), (np.array([1.0, 0, 0]), 0.5)])
    >>> c.tolist(), r
    ([0.0, 0.0, 0.0], 1.5)
    """
    spheres = [(np.asarray(c, float), float(r)) for c, r in spheres]
    if not spheres:
        return np.zeros(3), 1.0
    lo = np.min([c - r for c, r in spheres], axis=0)
    hi = np.max([c + r for c, r in spheres], axis=0)
    centre = (lo + hi) / 2.0
    radius = max(float(np.linalg.norm(c - centre)) + r for c, r in spheres)
    return centre, max(radius, 1e-3)


def camera_frame(camera) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """``(eye, forward, right, up)`` of a scene camera, the three axes unit and orthogonal."""
    eye = np.asarray(camera.position, float)
    forward = np.asarray(camera.focal_point, float) - eye
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, np.asarray(camera.view_up, float))
    right /= np.linalg.norm(right)
    return eye, forward, right, np.cross(right, forward)


def _unit(v) -> np.ndarray:
    v = np.asarray(v, float)
    n = float(np.linalg.norm(v))
    return v / n if n > 0 else v


def _light_dir(light, centre: np.ndarray) -> np.ndarray | None:
    """The unit vector from the scene's centre towards a light (None: at the centre)."""
    if light.type == "directional":
        return _unit(-np.asarray(light.direction, float))
    d = np.asarray(light.position, float) - centre
    return _unit(d) if np.linalg.norm(d) > 1e-9 else None


def _fibonacci(n: int = 96) -> np.ndarray:
    """``n`` directions spread evenly over the unit sphere."""
    k = np.arange(n) + 0.5
    z = 1.0 - 2.0 * k / n
    phi = k * math.pi * (3.0 - math.sqrt(5.0))
    s = np.sqrt(1.0 - z * z)
    return np.stack([s * np.cos(phi), s * np.sin(phi), z], axis=1)


def kit_light(scene) -> dict:
    """The next light of the kit for ``scene`` (see the module), as a ``[[lights]]`` table.

    A point light, placed round the objects' sphere as seen from the scene's camera, at
    the key light's distance from the centre (or 2.5 times the sphere's radius when the
    key is directional or too close); its colours a share of the key's (``lights[0]``).
    A scene without lights gets the default light, the key.
    """
    from vislight.scene.schema import Light

    lights = list(scene.lights)
    new = Light().model_dump()
    if not lights:
        return new
    key = lights[0]
    centre, radius = scene_sphere([bounding_sphere(o) for o in scene.objects])
    _eye, forward, right, up = camera_frame(scene.camera)
    back = -forward
    distance = 2.5 * radius
    if key.type != "directional":
        distance = max(distance, float(np.linalg.norm(np.asarray(key.position) - centre)))
    key_dir = _light_dir(key, centre)
    if key_dir is None:
        key_dir = _unit(right + up + back)
    kx = float(np.dot(key_dir, right))
    side = 1.0 if kx >= 0 else -1.0
    n = len(lights)
    taken = [d for d in (_light_dir(li, centre) for li in lights) if d is not None]
    apart = math.cos(math.radians(MIN_APART_DEG))
    wanted = None
    if n == 1:  # fill: the other side, from well aside (where the key is weak), a little low
        a = math.radians(FILL_ANGLE_DEG)
        wanted, factor = _unit(-side * math.sin(a) * right - 0.15 * up
                               + math.cos(a) * back), FILL_FACTOR
    elif n == 2:  # rim: behind the objects, above, on the key's side
        wanted, factor = _unit(0.45 * side * right + 0.6 * up - 0.75 * back), RIM_FACTOR
    else:
        factor = EXTRA_FACTOR
    if wanted is None or any(float(np.dot(wanted, d)) > apart for d in taken):
        # the widest gap left (in front of the objects, where the key is, avoided a little)
        cands = _fibonacci()
        if taken:
            gap = np.min(np.arccos(np.clip(cands @ np.asarray(taken).T, -1.0, 1.0)), axis=1)
        else:
            gap = np.full(len(cands), math.pi)
        score = gap - 0.2 * np.clip(cands @ back, 0.0, None)
        wanted = cands[int(np.argmax(score))]
    pos = centre + distance * wanted
    new["position"] = [round(float(x), 4) for x in pos]
    new["ambient"] = [0.0, 0.0, 0.0]
    new["diffuse"] = [round(factor * float(c), 4) for c in key.diffuse]
    new["specular"] = [round(factor * float(c), 4) for c in key.specular]
    return new


def fit_distance(camera, aspect: float, centre, radius: float) -> float:
    """How far the camera must step back (along its view direction) to see a whole sphere.

    0 when the sphere is inside the view already. ``aspect`` is the view's width over its
    height; ``camera.view_angle`` is vertical (VTK's). A sphere is inside a side plane
    through the eye at half-angle ``t`` from the view axis when its depth ``z`` and
    offset ``y`` across the axis have ``z sin t - |y| cos t >= radius``.

    >>> from vislight.scene.schema import Camera
    >>> cam = Camera(position=[0, 0, 4], focal_point=[0, 0, 0], view_angle=90.0)
    >>> round(fit_distance(cam, 1.0, [0, 0, 0], 1.0), 6)  # needs z >= sqrt(2)
    0.0
    >>> round(fit_distance(cam, 1.0, [3, 0, 0], 1.0), 6)  # z >= 1/sin45 + 3 = 4.414
    0.414214
    """
    eye, forward, right, up = camera_frame(camera)
    d = np.asarray(centre, float) - eye
    z = float(np.dot(d, forward))
    half_v = math.radians(float(camera.view_angle) / 2.0)
    half_h = math.atan(math.tan(half_v) * aspect)
    need = 0.0
    for half, offset in ((half_v, abs(float(np.dot(d, up)))),
                         (half_h, abs(float(np.dot(d, right))))):
        need = max(need, radius / math.sin(half) + offset / math.tan(half) - z)
    return max(0.0, need)


def place_in_view(scene, index: int) -> tuple[list[float], dict | None]:
    """Where a copy of object ``index`` goes: ``(centre, camera)``.

    The candidates are beside the object as the camera sees it: right, left, above,
    below and the four diagonals, one, two or three of its widths away; a candidate that
    would overlap an object is left out. The first one wholly in view (the scene's
    ``[window]`` frame, :data:`MARGIN` kept) wins; when none is, the one the camera need
    step back least for, and ``camera`` is that new camera (``position`` only: the focal
    point, the view direction and the up vector stay). ``camera`` is None when the view
    need not change.
    """
    spheres = [bounding_sphere(o) for o in scene.objects]
    centre, radius = spheres[index]
    r = radius * (1.0 + MARGIN)
    _eye, _forward, right, up = camera_frame(scene.camera)
    w, h = scene.window.size
    aspect = w / h
    dirs = [right, -right, up, -up, _unit(right + up), _unit(-right + up),
            _unit(right - up), _unit(-right - up)]
    best = None
    for k in (1, 2, 3):
        for order, d in enumerate(dirs):
            c = centre + d * (2.0 + 2.0 * MARGIN) * radius * k
            if any(float(np.linalg.norm(c - c2)) < radius + r2 + MARGIN * radius
                   for c2, r2 in spheres):
                continue
            back = fit_distance(scene.camera, aspect, c, r)
            if back <= 0.0:
                return [round(float(x), 4) for x in c], None
            key = (back, k, order)
            if best is None or key < best[0]:
                best = (key, c)
    if best is None:  # crowded all round: beyond everything, along the camera's right
        reach = max(float(np.dot(c2 - centre, right)) + r2 for c2, r2 in spheres)
        c = centre + right * (reach + r + MARGIN * radius)
        back = fit_distance(scene.camera, aspect, c, r)
    else:
        (back, _k, _o), c = best
    camera = None
    if back > 0.0:
        eye, forward, _r, _u = camera_frame(scene.camera)
        camera = {"position": [float(x) for x in eye - forward * back * (1.0 + 1e-6)]}
    return [round(float(x), 4) for x in c], camera

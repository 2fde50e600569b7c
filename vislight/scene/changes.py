"""What an edit changed, typed once: the one table from a dotted scene key to a change kind.

Every listener of a :class:`~vislight.scene.document.SceneDocument` (the views, the arrows,
the panels, the window) switches on :attr:`Change.kind` and :attr:`Change.index`; none
parses a key string. A new scene field gets its kind here, in one place.

>>> c = Change("lights.0.position")
>>> c.kind, c.index, c.field
(<Kind.LIGHTS: 'lights'>, None, 'lights.0.position')
>>> Change("objects.2.material.kd").kind, Change("objects.2.material.kd").index
(<Kind.MATERIAL: 'material'>, 2)
>>> Change("").kind, Change("objects").kind, Change("objects.1").kind
(<Kind.SCENE: 'scene'>, <Kind.OBJECTS: 'objects'>, <Kind.OBJECTS: 'objects'>)
"""

from __future__ import annotations

from enum import StrEnum


class Kind(StrEnum):
    """The kinds of change a listener tells apart."""

    SCENE = "scene"
    """A whole new scene (open, new, restore, a lesson's scene): everything changed."""
    OBJECTS = "objects"
    """Objects added, removed or replaced whole."""
    GEOMETRY = "geometry"
    """An object's triangles or normals (shape, size, resolution, normals, mesh file)."""
    TRANSFORM = "transform"
    """An object's model matrix (transform, centre)."""
    MATERIAL = "material"
    """An object's material, or its colour by data (``scalars``, ``cmap``, ``clim``)."""
    OBJECT_SHADING = "object-shading"
    """An object's own shading override."""
    VISIBILITY = "visibility"
    """An object shown or hidden."""
    LABEL = "label"
    """An object's label (its name in lists and marks)."""
    SHADING = "shading"
    """The scene's shading (model, interpolation, terms, normal matrix)."""
    LIGHTS = "lights"
    """A light or the list of lights."""
    LIGHTING = "lighting"
    """The light model: global ambient, local viewer, two-sided."""
    CAMERA = "camera"
    """The camera (a view moved: nothing lit changed)."""
    WINDOW = "window"
    """The window: size, background, multisamples."""
    ARROWS = "arrows"
    """The normals-as-arrows settings."""
    QUALITY = "quality"
    """``[quality]``: what auto resolution aims for."""
    OTHER = "other"
    """A key with no kind of its own (a section added later): listeners refresh."""


#: top-level sections -> kind
SECTIONS = {
    "camera": Kind.CAMERA, "window": Kind.WINDOW, "light": Kind.LIGHTS, "lights": Kind.LIGHTS,
    "lighting": Kind.LIGHTING, "shading": Kind.SHADING, "quality": Kind.QUALITY,
    "arrows": Kind.ARROWS,
}
#: an object's fields -> kind
OBJECT_FIELDS = {
    "material": Kind.MATERIAL, "transform": Kind.TRANSFORM, "center": Kind.TRANSFORM,
    "shading": Kind.OBJECT_SHADING, "visible": Kind.VISIBILITY, "label": Kind.LABEL,
    # colour by data: the colour that stands in for ka's and kd's (no vertex moves)
    "scalars": Kind.MATERIAL, "cmap": Kind.MATERIAL, "clim": Kind.MATERIAL,
    **{f: Kind.GEOMETRY for f in ("shape", "radius", "height", "tube_radius", "size", "path",
                                  "resolution", "normals", "apex", "feature_angle")},
}
#: the kinds that move or replace vertices (what arrows, picking and previews follow)
MOVES_VERTICES = frozenset({Kind.SCENE, Kind.OBJECTS, Kind.GEOMETRY, Kind.TRANSFORM})
#: the kinds of a single object (``Change.index`` names it)
OF_AN_OBJECT = frozenset({Kind.GEOMETRY, Kind.TRANSFORM, Kind.MATERIAL, Kind.OBJECT_SHADING,
                          Kind.VISIBILITY, Kind.LABEL})


def _is_index(text: str) -> bool:
    return text.isascii() and text.isdigit()


def classify(key: str) -> tuple[Kind, int | None]:
    """The kind of a change of ``key`` and the object it is about (None: not one object)."""
    if not key:
        return Kind.SCENE, None
    parts = key.split(".")
    if parts[0] != "objects":
        return SECTIONS.get(parts[0], Kind.OTHER), None
    if len(parts) < 3 or not _is_index(parts[1]):
        return Kind.OBJECTS, None
    return OBJECT_FIELDS.get(parts[2], Kind.OTHER), int(parts[1])


class Change(str):
    """A changed key, classified once: ``objects.2.material.kd`` -> MATERIAL of object 2.

    It *is* the dotted key (a ``str``), for messages and logs; listeners use :attr:`kind`.

    Attributes
    ----------
    kind : Kind
        What changed (:func:`classify`).
    index : int or None
        The object, for the kinds of :data:`OF_AN_OBJECT`.
    field : str
        The key itself (``""`` for a new scene).
    """

    kind: Kind
    index: int | None
    field: str

    def __new__(cls, key: str = "") -> Change:
        """Classify ``key`` (``""``: a whole new scene)."""
        if isinstance(key, Change):
            return key
        self = super().__new__(cls, key)
        self.kind, self.index = classify(key)
        self.field = str(key)
        return self

    @property
    def whole_scene(self) -> bool:
        """A new scene (open, new, restore): everything changed."""
        return self.kind is Kind.SCENE

    @property
    def camera(self) -> bool:
        """A change of the camera only (the view moved; nothing lit changed)."""
        return self.kind is Kind.CAMERA

    @property
    def moves_vertices(self) -> bool:
        """Whether vertices moved or were replaced (:data:`MOVES_VERTICES`)."""
        return self.kind in MOVES_VERTICES

    def is_of(self, index: int) -> bool:
        """Whether the change can concern object ``index`` (one of its own, or any scene-wide)."""
        return self.index is None or self.index == index

"""The scene model: schema, loading and validation, editing, saving."""

from vislight.scene.changes import Change, Kind
from vislight.scene.document import SceneDocument, get_value
from vislight.scene.load import (
    apply_override,
    field_name,
    load_scene,
    parse_override,
    parse_scene,
    save_scene,
    scene_to_dict,
)
from vislight.scene.schema import (
    Camera,
    Light,
    Material,
    Scene,
    SceneObject,
    Shading,
    Transform,
    Window,
)

__all__ = [
    "Camera",
    "Change",
    "Kind",
    "Light",
    "Material",
    "Scene",
    "SceneDocument",
    "SceneObject",
    "Shading",
    "Transform",
    "Window",
    "apply_override",
    "field_name",
    "get_value",
    "load_scene",
    "parse_override",
    "parse_scene",
    "save_scene",
    "scene_to_dict",
]

"""The Scene panel: the objects, each one's shape and parameters, resolution, normals."""

from __future__ import annotations

from PySide6 import QtWidgets
from vislight_ui.model_notes import TOOLTIPS, object_name
from vislight_ui.panels.base import QtPanel, form
from vislight_ui.panels.data_colors import DataColorRows
from vislight_ui.placement import place_in_view
from vislight_ui.translation import tr
from vislight_ui.widgets import QtVectorEdit, combo, plain_label, set_combo, set_silently, spin_box

from vislight.scene.changes import Kind
from vislight.scene.load import scene_to_dict
from vislight.scene.schema import APEX_MODES, NORMAL_SOURCES, SHAPES

MESH_FILTER = "Meshes (*.stl *.obj *.ply *.vtk *.vtp);;All files (*)"
#: an object's colour-by-data fields (a mesh file's array), dropped with the file
DATA_COLOR_KEYS = ("scalars", "cmap", "clim")


class QtScenePanel(QtPanel):
    """Objects list and the current object's shape parameters.

    ``resolution_of`` is a callable ``index -> int | None`` giving the resolution the view
    chose (for ``"auto"``); the panel shows it beside the setting.
    """

    title = "Scene"
    kinds = frozenset({Kind.GEOMETRY, Kind.VISIBILITY, Kind.LABEL,
                       Kind.MATERIAL})  # MATERIAL: the colour by data (scalars, cmap)

    def __init__(self, doc, selection, resolution_of=None, parent=None):
        super().__init__(doc, selection, parent)
        self.resolution_of = resolution_of or (lambda i: None)
        lay = QtWidgets.QVBoxLayout(self)
        lay.setContentsMargins(4, 4, 4, 4)
        self.objects = QtWidgets.QListWidget()
        self.objects.setMaximumHeight(90)
        self.objects.currentRowChanged.connect(self._on_current_change)
        lay.addWidget(self.objects)
        row = QtWidgets.QHBoxLayout()
        self.add_button = QtWidgets.QPushButton(tr("Add"))
        self.add_button.clicked.connect(self._on_add_click)
        self.remove_button = QtWidgets.QPushButton(tr("Remove"))
        self.remove_button.clicked.connect(self._on_remove_click)
        self.mesh_button = QtWidgets.QPushButton(tr("Load mesh..."))
        self.mesh_button.clicked.connect(self._on_mesh_click)
        for b in (self.add_button, self.remove_button, self.mesh_button):
            row.addWidget(b)
        lay.addLayout(row)

        box = QtWidgets.QWidget()
        f = form(box)
        self.shape = combo(SHAPES)
        self.shape.value_changed.connect(self._on_shape_change)
        f.addRow(tr("shape"), self.shape)
        self.label = QtWidgets.QLineEdit()
        self.label.setPlaceholderText(tr("(no label)"))
        self.label.setMaxLength(60)
        self.label.editingFinished.connect(self._on_label_change)
        f.addRow(tr("label"), self.label)
        self.visible = QtWidgets.QCheckBox(tr("visible"))
        self.visible.toggled.connect(self._on_visible_change)
        f.addRow("", self.visible)
        self.center = QtVectorEdit(3, -100, 100, 0.05)
        self.center.value_changed.connect(self._on_center_change)
        f.addRow(tr("center"), self.center)
        self.radius = spin_box(0.0, 1e6, 0.05)
        self.radius.valueChanged.connect(self._on_radius_change)
        f.addRow(tr("radius"), self.radius)
        self.height = spin_box(0.0, 1e6, 0.05)
        self.height.valueChanged.connect(self._on_height_change)
        f.addRow(tr("height"), self.height)
        self.tube_radius = spin_box(0.0, 1e6, 0.02)
        self.tube_radius.valueChanged.connect(self._on_tube_radius_change)
        f.addRow(tr("tube radius"), self.tube_radius)
        self.size = QtVectorEdit(2, 0.0, 1e6, 0.1, labels="wh")
        self.size.value_changed.connect(self._on_size_change)
        f.addRow(tr("size"), self.size)
        res_row = QtWidgets.QHBoxLayout()
        self.resolution = QtWidgets.QSpinBox()
        self.resolution.setRange(3, 2048)
        self.resolution.setKeyboardTracking(False)
        self.resolution.valueChanged.connect(self._on_resolution_change)
        self.auto = QtWidgets.QCheckBox(tr("auto"))
        self.auto.toggled.connect(self._on_auto_change)
        self.chosen = plain_label("")
        res_row.addWidget(self.resolution)
        res_row.addWidget(self.auto)
        res_row.addWidget(self.chosen, 1)
        f.addRow(tr("resolution"), res_row)
        self.normals = combo(NORMAL_SOURCES)
        self.normals.value_changed.connect(self._on_normals_change)
        f.addRow(tr("normals"), self.normals)
        self.apex = combo(APEX_MODES)
        self.apex.value_changed.connect(self._on_apex_change)
        f.addRow(tr("cone apex"), self.apex)
        self.path = plain_label("")
        self.path.setWordWrap(True)
        f.addRow(tr("mesh file"), self.path)
        self.data_colors = DataColorRows(self, f)  # "colour by", "colormap"
        lay.addWidget(box)
        lay.addStretch(1)
        for name in ("center", "radius", "resolution", "auto", "normals", "label"):
            getattr(self, name).setToolTip(TOOLTIPS[name])
        self.refresh()

    # -- model -> widgets -------------------------------------------------------------
    def refresh(self) -> None:
        """Show the object list and the current object."""
        scene = self.doc.scene
        hidden = " " + tr("(hidden)")
        names = [object_name(scene, i) + (f" ({o.shape})" if o.label and o.label != o.shape else "")
                 + ("" if o.visible else hidden) for i, o in enumerate(scene.objects)]
        if [self.objects.item(i).text() for i in range(self.objects.count())] != names:
            set_silently(self.objects, self.objects.clear)
            set_silently(self.objects, self.objects.addItems, names)
        set_silently(self.objects, self.objects.setCurrentRow, self.index)
        self.remove_button.setEnabled(len(scene.objects) > 1)
        o = scene.objects[self.index]
        set_combo(self.shape, o.shape)
        if not self.label.hasFocus():
            set_silently(self.label, self.label.setText, o.label or "")
        set_silently(self.visible, self.visible.setChecked, o.visible)
        self.center.set_value(o.center)
        for w, v in ((self.radius, o.radius), (self.height, o.height),
                     (self.tube_radius, o.tube_radius)):
            set_silently(w, w.setValue, v)
        self.size.set_value(o.size)
        auto = o.resolution == "auto"
        set_silently(self.auto, self.auto.setChecked, auto)
        self.resolution.setEnabled(not auto and o.shape != "mesh")
        chosen = self.resolution_of(self.index)
        if not auto:
            set_silently(self.resolution, self.resolution.setValue, int(o.resolution))
        elif chosen:
            set_silently(self.resolution, self.resolution.setValue, int(chosen))
        self.chosen.setText(tr("(chose {0})").format(chosen) if auto and chosen else "")
        set_combo(self.normals, o.normals)
        # a mesh has no analytic surface; only a mesh file can carry normals
        offered = {"analytic": o.shape != "mesh", "file": o.shape == "mesh"}
        for row in range(self.normals.count()):
            item = self.normals.model().item(row)
            item.setEnabled(offered.get(self.normals.itemData(row), True))
        set_combo(self.apex, o.apex)
        self.apex.setEnabled(o.shape == "cone")
        self.tube_radius.setEnabled(o.shape == "torus")
        self.height.setEnabled(o.shape in ("cylinder", "cone"))
        self.size.setEnabled(o.shape == "plane")
        self.path.setText(o.path or "")
        self.data_colors.refresh()

    # -- widgets -> model -------------------------------------------------------------
    def _on_current_change(self, row: int) -> None:
        if row >= 0:
            self.selection.set(row)

    def _on_add_click(self) -> None:
        """A copy of the current object beside it, in view (the camera steps back if need be).

        The copy is one undo step; a step back of the camera is no undo step (no camera
        move is, see ``SceneDocument.set_camera``).
        """
        objs = scene_to_dict(self.doc.scene)["objects"]
        new = dict(objs[self.index])
        new["center"], camera = place_in_view(self.doc.scene, self.index)
        new.pop("label", None)
        if self.edit("objects", [*objs, new]):
            if camera is not None:
                self.doc.set_camera(camera)
            self.selection.set(len(objs))

    def _on_remove_click(self) -> None:
        objs = scene_to_dict(self.doc.scene)["objects"]
        if len(objs) > 1:
            i = self.index
            del objs[i]
            self.selection.set(max(0, i - 1))
            self.edit("objects", objs)

    def _on_mesh_click(self) -> None:
        path, _ = QtWidgets.QFileDialog.getOpenFileName(self, tr("Load a mesh"), "", MESH_FILTER)
        if path:
            self.load_mesh(path)

    def load_mesh(self, path: str) -> bool:
        """Make the current object the mesh in ``path`` (computed normals unless it has some)."""
        obj = scene_to_dict(self.doc.scene)["objects"][self.index]
        obj.update(shape="mesh", path=str(path), normals="computed")
        for key in DATA_COLOR_KEYS:  # another file: its own arrays
            obj.pop(key, None)
        return self.edit(self.obj_key, obj)

    def _on_shape_change(self, shape: str) -> None:
        if shape == "mesh" and not self.doc.scene.objects[self.index].path:
            self._on_mesh_click()
            self.refresh()
            return
        obj = scene_to_dict(self.doc.scene)["objects"][self.index]
        obj["shape"] = shape
        if shape != "mesh" and obj.get("normals") == "file":
            obj["normals"] = "analytic"
        if shape != "mesh":
            for key in DATA_COLOR_KEYS:  # only a mesh file has data arrays
                obj.pop(key, None)
        self.edit(self.obj_key, obj)

    def _on_label_change(self) -> None:
        text = self.label.text().strip()
        self.edit(f"{self.obj_key}.label", text or None)

    def _on_visible_change(self, on: bool) -> None:
        self.edit(f"{self.obj_key}.visible", bool(on))

    def _on_center_change(self, v: list) -> None:
        self.edit(f"{self.obj_key}.center", v)

    def _on_radius_change(self, v: float) -> None:
        self.edit(f"{self.obj_key}.radius", v)

    def _on_height_change(self, v: float) -> None:
        self.edit(f"{self.obj_key}.height", v)

    def _on_tube_radius_change(self, v: float) -> None:
        self.edit(f"{self.obj_key}.tube_radius", v)

    def _on_size_change(self, v: list) -> None:
        self.edit(f"{self.obj_key}.size", v)

    def _on_resolution_change(self, v: int) -> None:
        self.edit(f"{self.obj_key}.resolution", int(v))

    def _on_auto_change(self, on: bool) -> None:
        self.edit(f"{self.obj_key}.resolution", "auto" if on else int(self.resolution.value()))

    def _on_normals_change(self, v: str) -> None:
        self.edit(f"{self.obj_key}.normals", v)

    def _on_apex_change(self, v: str) -> None:
        self.edit(f"{self.obj_key}.apex", v)


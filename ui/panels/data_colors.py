"""The Scene panel's colour-by-data rows: a mesh's data array and the colormap.

A mesh object may be coloured by a point or cell array of its file (``scalars``, through
``cmap``; docs/scene-format.md, "Colour by data"). The rows list the arrays the file has
(read as the view reads it, from the same cache), with "material colour" for none; each
choice is one undo step through the document, as every other field.
"""

from __future__ import annotations

from PySide6 import QtWidgets
from vislight_ui.translation import tr
from vislight_ui.widgets import set_silently

from vislight.core.errors import VislightError
from vislight.mesh.read import file_arrays, resolve_path
from vislight.scene.schema import DEFAULT_CMAP

#: the colormaps offered (matplotlib's names; a file's other one is added when shown)
CMAPS = ("viridis", "plasma", "inferno", "magma", "cividis", "turbo", "coolwarm", "RdBu_r",
         "Spectral_r", "jet", "gray", "bone")


class DataColorRows:
    """The "colour by" and "colormap" combo boxes of a panel's form.

    Parameters
    ----------
    panel : QtPanel
        The panel (its document, current object and ``edit``).
    form : QFormLayout
        Where the two rows go.
    """

    def __init__(self, panel, form: QtWidgets.QFormLayout):
        self.panel = panel
        self.scalars = QtWidgets.QComboBox()
        self.scalars.setSizeAdjustPolicy(
            QtWidgets.QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
        self.scalars.setMinimumContentsLength(10)
        self.scalars.setToolTip(tr(
            "Colour the mesh by a point or cell array of its file: the mapped colour stands "
            "in for the colour of ka and kd (a grey material shows the map's own colours)"))
        self.scalars.currentIndexChanged.connect(self._on_scalars_change)
        form.addRow(tr("colour by"), self.scalars)
        self.cmap = QtWidgets.QComboBox()
        self.cmap.setToolTip(tr("The colormap the array is mapped through (matplotlib's names)"))
        self.cmap.currentIndexChanged.connect(self._on_cmap_change)
        form.addRow(tr("colormap"), self.cmap)

    # -- model -> widgets -------------------------------------------------------------
    def refresh(self) -> None:
        """Show the current object's arrays, its choice and its colormap."""
        panel = self.panel
        o = panel.doc.scene.objects[panel.index]
        names: list[str] = []
        if o.shape == "mesh" and o.path:
            try:
                arrays = file_arrays(resolve_path(o.path, panel.doc.base_dir))
                names = arrays["point_data"] + [n for n in arrays["cell_data"]
                                                if n not in arrays["point_data"]]
            except VislightError:
                names = []  # the file cannot be read: the view says why
        if o.scalars is not None and o.scalars not in names:
            names.append(o.scalars)
        items = [(tr("material colour"), None), *((n, n) for n in names)]
        combo = self.scalars

        def fill():
            combo.clear()
            for text, value in items:
                combo.addItem(text, value)
            combo.setCurrentIndex(combo.findData(o.scalars) if o.scalars is not None else 0)

        set_silently(combo, fill)
        combo.setEnabled(o.shape == "mesh")
        cmap = o.cmap or DEFAULT_CMAP
        # the maps (proper names, not translated) only while an array is shown
        maps = [] if o.scalars is None else list(CMAPS) if cmap in CMAPS else [*CMAPS, cmap]

        def fill_maps():
            self.cmap.clear()
            self.cmap.addItems(maps)
            if maps:
                self.cmap.setCurrentIndex(maps.index(cmap))

        set_silently(self.cmap, fill_maps)
        self.cmap.setEnabled(o.scalars is not None)

    # -- widgets -> model -------------------------------------------------------------
    def _edit(self, values: dict) -> None:
        """Set fields of the current object, in this order, as one undo step."""
        panel = self.panel
        with panel.doc.record():
            for key, value in values.items():
                if not panel.edit(f"{panel.obj_key}.{key}", value):
                    return

    def _on_scalars_change(self, _row: int) -> None:
        name = self.scalars.currentData()
        # clim is the old array's range: the new one's own range by default
        if name is None:  # the material's colour: cmap and clim go with the array
            self._edit({"clim": None, "cmap": None, "scalars": None})
        else:
            self._edit({"clim": None, "scalars": name})

    def _on_cmap_change(self, _row: int) -> None:
        name = self.cmap.currentText()
        o = self.panel.doc.scene.objects[self.panel.index]
        if o.scalars is not None and name != (o.cmap or DEFAULT_CMAP):
            self._edit({"cmap": name})

"""The Transform panel: scale, shear, rotation, translation, and what M does to normals.

The readout shows the model matrix M, the normal matrix in use, det(M), and the largest
angle between each normal matrix's result and the exact normal of the transformed surface,
as ``vislight normals`` reports it.
"""

from __future__ import annotations

import numpy as np
from PySide6 import QtCore, QtWidgets
from vislight_ui.model_notes import TOOLTIPS
from vislight_ui.panels.base import QtPanel, form
from vislight_ui.translation import tr
from vislight_ui.value_names import value_name
from vislight_ui.widgets import QtSliderEdit, QtVectorEdit, mono_label

from vislight.core.transforms import analyze, normal_matrix, object_matrix
from vislight.scene.changes import Kind


def max_angle_errors(mesh, world: np.ndarray, obj=None) -> dict[str, float]:
    """Largest angle (degrees) of each normal matrix's normals from the exact ones.

    The numbers of ``vislight normals`` (:func:`vislight.normals.diagnostics.
    normal_matrix_errors`): the mesh's vertex normals through each normal matrix against
    the exact normals of the transformed surface (the analytic surface's, or the
    transformed triangles' for a mesh file).

    Parameters
    ----------
    mesh : TriMesh
        The object-space mesh with its normals.
    world : ndarray
        Its 4x4 model matrix.
    obj : SceneObject, optional
        The scene object (its analytic surface); None compares with the faces.

    Returns
    -------
    dict
        ``{"model": deg, "inverse-transpose": deg}`` (NaN where nothing is defined).
    """
    from vislight.normals.computed import Surface
    from vislight.normals.diagnostics import normal_matrix_errors

    surface = Surface.of(obj) if obj is not None else None
    errs = normal_matrix_errors(mesh, surface, world, ("model", "inverse-transpose"))
    return {m: float(np.nanmax(e)) if np.isfinite(e).any() else float("nan")
            for m, e in errs.items()}


def matrix_text(name: str, m: np.ndarray) -> str:
    """A matrix as aligned rows of numbers."""
    rows = [" ".join(f"{x:8.3f}" for x in r) for r in np.asarray(m)]
    pad = " " * (len(name) + 3)
    return "\n".join((f"{name} = " if i == 0 else pad) + r for i, r in enumerate(rows))


#: rotation sliders: degrees per pixel of a drag (the slider's width would be ~2.4 deg/px)
ROTATE_DEG_PER_PX = 0.5

class QtTransformPanel(QtPanel):
    """The current object's transform and the normal-matrix readout.

    ``mesh_of`` is a callable ``index -> TriMesh | None`` (the view's object-space mesh),
    used for the angle errors; these are computed on a short timer, not per slider tick.
    """

    title = "Transform"
    kinds = frozenset({Kind.TRANSFORM, Kind.GEOMETRY, Kind.SHADING, Kind.OBJECT_SHADING,
                       Kind.LABEL})

    def __init__(self, doc, selection, mesh_of=None, parent=None):
        super().__init__(doc, selection, parent)
        self.mesh_of = mesh_of or (lambda i: None)
        f = form(self)
        self.scale = QtVectorEdit(3, -20, 20, 0.1)
        self.scale.value_changed.connect(self._on_scale_change)
        f.addRow(tr("scale"), self.scale)
        self.shear = QtVectorEdit(3, -10, 10, 0.1, labels=("xy", "xz", "yz"))
        self.shear.value_changed.connect(self._on_shear_change)
        f.addRow(tr("shear"), self.shear)
        self.rotate = []
        for axis in range(3):
            s = QtSliderEdit(-180.0, 180.0, decimals=1, gain=ROTATE_DEG_PER_PX)
            self.bind_slider(s, lambda: f"{self.obj_key}.transform.rotate",
                             lambda v, a=axis: self._on_rotate_change(a, v))
            f.addRow(tr("rotate {0}").format("xyz"[axis]), s)
            self.rotate.append(s)
        self.translate = QtVectorEdit(3, -100, 100, 0.05)
        self.translate.value_changed.connect(self._on_translate_change)
        f.addRow(tr("translate"), self.translate)
        self.reset_button = QtWidgets.QPushButton(tr("Reset transform"))
        self.reset_button.clicked.connect(self._on_reset_click)
        f.addRow(self.reset_button)
        self.readout = mono_label()
        f.addRow(self.readout)
        self.errors = mono_label()
        f.addRow(self.errors)
        self._error_timer = QtCore.QTimer(self, singleShot=True, interval=300)
        self._error_timer.timeout.connect(self.update_errors)
        for name in ("scale", "shear", "translate"):
            getattr(self, name).setToolTip(TOOLTIPS[name])
        for s in self.rotate:
            s.setToolTip(TOOLTIPS["rotate"])
        self.refresh()

    def refresh(self) -> None:
        """Show the transform, M, the normal matrix and det."""
        obj = self.doc.scene.objects[self.index]
        t = obj.transform
        self.scale.set_value(t.scale)
        self.shear.set_value(t.shear)
        for s, v in zip(self.rotate, t.rotate):
            s.set_value(v)
        self.translate.set_value(t.translate)
        for w in (self.scale, self.shear, self.translate, *self.rotate):
            w.setEnabled(t.matrix is None)
        m = object_matrix(obj)
        mode = self.doc.scene.shading_for(self.index).normal_matrix
        rep = analyze(m)
        try:
            nm = normal_matrix(m, mode)
            nm_text = matrix_text("N", nm)
        except Exception as exc:  # noqa: BLE001 - a rank < 2 matrix has no normal matrix
            nm_text = f"N: {exc}"
        self.readout.setText(
            f"{matrix_text('M', m)}\n{nm_text}\n    {value_name(mode)}\ndet(M) = {rep.det:.4g}\n"
            f"{describe_matrix(rep)}"
        )
        self.readout.setWordWrap(True)
        self._error_timer.start()

    def update_errors(self) -> None:
        """Compute the max angle errors of both normal matrices (on the view's mesh)."""
        mesh = self.mesh_of(self.index)
        if mesh is None:
            self.errors.setText("")
            return
        try:
            obj = self.doc.scene.objects[self.index]
            err = max_angle_errors(mesh, object_matrix(obj), obj)
        except Exception as exc:  # noqa: BLE001
            self.errors.setText(tr("angle error: {0}").format(exc))
            return
        numbers = (f"{err['model']:9.4f}", f"{err['inverse-transpose']:9.4f}")
        if obj.shape == "mesh":
            # a mesh has no exact surface: the reference is its faces' area-weighted
            # normals, so even the identity shows how far the mesh's own normals are
            text = tr("max angle error of the normals\n(vs its faces' normals; no exact surface)\n"
                      "  model matrix M      {0} deg\n  inverse transpose   {1} deg")
        else:
            text = tr("max angle error of the normals\n(vs the exact surface; vislight normals)\n"
                      "  model matrix M      {0} deg\n  inverse transpose   {1} deg")
        self.errors.setText(text.format(*numbers))
        self.last_errors = err

    def _key(self, field: str) -> str:
        return f"{self.obj_key}.transform.{field}"

    def _on_scale_change(self, v: list) -> None:
        self.edit(self._key("scale"), v)

    def _on_shear_change(self, v: list) -> None:
        self.edit(self._key("shear"), v)

    def _on_rotate_change(self, axis: int, v: float) -> None:
        rot = list(self.doc.scene.objects[self.index].transform.rotate)
        rot[axis] = v
        self.edit(self._key("rotate"), rot)

    def _on_translate_change(self, v: list) -> None:
        self.edit(self._key("translate"), v)

    def _on_reset_click(self) -> None:
        self.edit(f"{self.obj_key}.transform",
                  {"scale": [1.0] * 3, "shear": [0.0] * 3, "rotate": [0.0] * 3,
                   "translate": [0.0] * 3})


def describe_matrix(rep) -> str:
    """A matrix report's summary line in the GUI's language.

    The same facts as :meth:`vislight.core.transforms.MatrixReport.summary`: the
    determinant, the condition number and what the matrix does to normals.
    """
    kind = []
    if rep.orthogonal:
        kind.append(tr("orthogonal (up to a uniform scale)"))
    if rep.mirrors:
        kind.append(tr("mirrors"))
    if rep.flattens:
        kind.append(tr("flattens (rank {0})").format(rep.rank))
    if not kind:
        kind.append(tr("non-orthogonal: normals need the inverse transpose"))
    return tr("det {0}, condition {1}, {2}").format(f"{rep.det:.4g}", f"{rep.condition:.3g}",
                                                    ", ".join(kind))

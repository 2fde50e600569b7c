"""The lecture's "powers of cosine" plot: cos^n against angle, for the current shininess.

Redrawn on a short timer, so dragging the shininess slider costs the 3D view nothing.
"""

from __future__ import annotations

import numpy as np
from matplotlib.backends.backend_qtagg import FigureCanvasQTAgg
from matplotlib.figure import Figure
from PySide6 import QtCore, QtWidgets

from ui.panels.base import QtPanel
from vislight.warnings import highlight_width_deg

#: exponents drawn in grey for comparison
REFERENCE_EXPONENTS = (1, 2, 8, 32, 128)


def lobe(angles_deg: np.ndarray, n: float) -> np.ndarray:
    """``max(cos(a), 0)^n``: the specular factor at angle ``a`` between r and v."""
    return np.maximum(np.cos(np.radians(angles_deg)), 0.0) ** n


class QtLobePlot(QtPanel):
    """cos^n for the current object's shininess beside a few others."""

    title = "Specular lobe"
    watches = ("objects",)

    def __init__(self, doc, selection, parent=None):
        super().__init__(doc, selection, parent)
        lay = QtWidgets.QVBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        self.figure = Figure(figsize=(3.2, 2.4), dpi=90, layout="constrained")
        self.canvas = FigureCanvasQTAgg(self.figure)
        self.canvas.setMinimumHeight(180)
        lay.addWidget(self.canvas)
        self.ax = self.figure.add_subplot(111)
        self.angles = np.linspace(-90.0, 90.0, 361)
        for j, n in enumerate(REFERENCE_EXPONENTS):
            self.ax.plot(self.angles, lobe(self.angles, n), color="0.7", lw=0.8)
            y = 0.9 - 0.17 * j  # labels at different heights, where each curve passes
            a = float(np.degrees(np.arccos(y ** (1.0 / n))))
            self.ax.annotate(f"{n}", (a + 1.5, y), fontsize=7, color="0.45")
        (self.line,) = self.ax.plot(self.angles, lobe(self.angles, 1), color="C3", lw=2.0)
        self.ax.set_xlim(-90, 90)
        self.ax.set_ylim(0, 1.05)
        self.ax.set_xlabel("angle between r and v (degrees)", fontsize=8)
        self.ax.set_ylabel("cos^n", fontsize=8)
        self.ax.tick_params(labelsize=7)
        self._timer = QtCore.QTimer(self, singleShot=True, interval=60)
        self._timer.timeout.connect(self.flush)
        self.shininess = None
        self.flush()

    def refresh(self) -> None:
        """Schedule a redraw (coalesced)."""
        self._timer.start()

    def flush(self) -> None:
        """Redraw now for the current object's shininess."""
        self._timer.stop()
        n = float(self.doc.scene.objects[self.index].material.shininess)
        if n == self.shininess:
            return
        self.shininess = n
        self.line.set_ydata(lobe(self.angles, n))
        w = highlight_width_deg(n, "phong") * 2.0  # full width in r-v angle
        self.ax.set_title(f"n = {n:g}   half-maximum width {w:.1f} deg", fontsize=8)
        self.canvas.draw_idle()

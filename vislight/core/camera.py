"""The pinhole camera, as VTK's perspective camera defines it (numpy only).

VTK's ``view_angle`` is the vertical field of view; the aspect ratio comes from the window.
Pixel ``(row, col)`` has its centre at ``col + 0.5, row + 0.5`` with row 0 at the top of
the image (as a PNG is stored).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vislight.core.transforms import unit


@dataclass(frozen=True)
class PinholeCamera:
    """A camera frame: eye position and orthonormal right/up/forward vectors."""

    position: np.ndarray
    forward: np.ndarray
    right: np.ndarray
    up: np.ndarray
    view_angle: float
    width: int
    height: int

    @classmethod
    def from_scene(cls, scene, size: tuple[int, int] | None = None) -> PinholeCamera:
        """Build the camera of a scene (``size`` = (width, height) overrides the window)."""
        c = scene.camera
        w, h = size or tuple(scene.window.size)
        pos = np.asarray(c.position, float)
        fwd = unit(np.asarray(c.focal_point, float) - pos)
        right = unit(np.cross(fwd, np.asarray(c.view_up, float)))
        up = np.cross(right, fwd)
        return cls(pos, fwd, right, up, float(c.view_angle), int(w), int(h))

    def rays(self) -> np.ndarray:
        """Unit ray directions, shape ``(height, width, 3)``, row 0 at the top."""
        t = np.tan(np.radians(self.view_angle) / 2.0)
        aspect = self.width / self.height
        x = (2.0 * (np.arange(self.width) + 0.5) / self.width - 1.0) * t * aspect
        y = (1.0 - 2.0 * (np.arange(self.height) + 0.5) / self.height) * t
        d = (self.forward[None, None, :] + x[None, :, None] * self.right[None, None, :]
             + y[:, None, None] * self.up[None, None, :])
        return unit(d)

    def project(self, points: np.ndarray) -> np.ndarray:
        """Project world points to pixel coordinates ``(col, row)`` (floats)."""
        rel = np.asarray(points, float) - self.position
        z = rel @ self.forward
        t = np.tan(np.radians(self.view_angle) / 2.0)
        aspect = self.width / self.height
        with np.errstate(divide="ignore", invalid="ignore"):
            x = (rel @ self.right) / (z * t * aspect)
            y = (rel @ self.up) / (z * t)
        col = (x + 1.0) * self.width / 2.0
        row = (1.0 - y) * self.height / 2.0
        return np.stack([col, row], -1)

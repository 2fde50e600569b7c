"""Pictures of widgets written through vislight's one atomic writer.

``QPixmap.save`` writes in place: on a full disk it destroys the old file and leaves a
truncated one, and it replaces a symlink, a FIFO or ``/dev/null``. Here the grab becomes an
RGB array and goes through :func:`vislight.core.outputs.save_image` (a temporary file, then
a rename; the format by the extension).
"""

from __future__ import annotations

import numpy as np


def widget_image(widget) -> np.ndarray:
    """A grab of ``widget`` as an ``(h, w, 3)`` uint8 RGB array."""
    from PySide6 import QtGui

    img = widget.grab().toImage().convertToFormat(QtGui.QImage.Format.Format_RGB888)
    h, w, stride = img.height(), img.width(), img.bytesPerLine()
    data = np.frombuffer(img.constBits(), np.uint8, count=img.sizeInBytes())
    return data.reshape(h, stride)[:, : w * 3].reshape(h, w, 3).copy()


def save_widget(widget, path, *, inputs=(), option: str | None = None) -> None:
    """Save a grab of ``widget`` to ``path`` (PNG, JPEG or TIFF by the extension), atomically."""
    from vislight.core.outputs import save_image

    save_image(path, widget_image(widget), inputs=inputs, option=option)

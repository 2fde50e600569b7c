"""Where the main window's docks go: one table, and the code that applies it.

A first start puts each dock in its column (:data:`PLACES`), tabs the groups of
:data:`TABS` together, raises :data:`RAISED`, and sizes the columns (:data:`SIZES`). A short
window (under :data:`COMPACT_BELOW` pixels) moves the docks of :data:`COMPACT_MOVES` so
every panel keeps the column's whole height (:data:`COMPACT_SIZES`). View > Reset layout
goes back to the same; the user's own layout is remembered in the settings and restored.
"""

from __future__ import annotations

from dataclasses import dataclass

from PySide6 import QtCore, QtWidgets
from PySide6.QtCore import QT_TR_NOOP
from vislight_ui.translation import tr
from vislight_ui.widgets import plain_label

Area = QtCore.Qt.DockWidgetArea
LEFT, RIGHT, BOTTOM = Area.LeftDockWidgetArea, Area.RightDockWidgetArea, Area.BottomDockWidgetArea

#: the docks' names (keys of ``DockLayout.docks``), shown through tr()
DOCK_NAMES = (QT_TR_NOOP("Scene"), QT_TR_NOOP("Shading"), QT_TR_NOOP("Material"),
              QT_TR_NOOP("Light"), QT_TR_NOOP("Transform"), QT_TR_NOOP("Normals"),
              QT_TR_NOOP("Metrics"), QT_TR_NOOP("Specular lobe"), QT_TR_NOOP("Vectors"),
              QT_TR_NOOP("Probe"), QT_TR_NOOP("Shader"), QT_TR_NOOP("Messages"))
#: the left column: what the scene is and how it is lit, one panel at a time (each gets
#: the column's whole height: nothing cut off at 1024x700); the right column: the transform
#: and the measures above, the lobe below (the probe's vector figure behind it); the
#: probe's table and the shader editor in a short strip under the view
PLACES = {"Scene": LEFT, "Shading": LEFT, "Material": LEFT, "Light": LEFT,
          "Transform": RIGHT, "Normals": RIGHT, "Metrics": RIGHT, "Specular lobe": RIGHT,
          "Vectors": RIGHT, "Probe": BOTTOM, "Shader": BOTTOM}
#: docks that share one place as tabs (the first is the group's anchor)
TABS = (("Scene", "Shading", "Material", "Light"), ("Transform", "Normals", "Metrics"),
        ("Specular lobe", "Vectors"), ("Probe", "Shader", "Messages"))
#: the tab in front of each group at a first start
RAISED = ("Scene", "Transform", "Specular lobe", "Shader")
#: the left column's width at a first start (the Light panel's rows need about 352 px)
LEFT_WIDTH = 360
#: a window shorter than this (px) gets the compact layout
COMPACT_BELOW = 820
#: the dock tabs' side padding (px)
TAB_PADDING = 5
#: the smallest 3D view (px) the layout keeps at 1024x700 (docs/gui.md promises it)
MIN_VIEW = (340, 450)
#: the Lessons dock's width: the most it takes, the least where the window is narrow
LESSON_WIDTH = (290, 440)


@dataclass(frozen=True)
class Sizes:
    """First-start sizes in pixels: heights of docks (``vertical``), widths (``horizontal``)."""

    vertical: tuple[tuple[str, int], ...]
    horizontal: tuple[tuple[str, int], ...]


SIZES = Sizes(vertical=(("Transform", 480), ("Specular lobe", 230), ("Shader", 270)),
              horizontal=(("Scene", LEFT_WIDTH), ("Transform", 330)))
#: a short window: the Transform panel and the lobe do not both fit the right column's
#: height (the lobe joins the right tabs), and the strip under the view is too short for
#: the probe's point and terms (about 20 lines in a column 360 px wide: it joins the left);
#: the vector figure, a fifth tab the right column has no width for, takes the probe's
#: place under the view (beside the shader editor)
COMPACT_MOVES = (("Specular lobe", RIGHT, "Metrics"), ("Probe", LEFT, "Light"),
                 ("Vectors", BOTTOM, "Shader"))
COMPACT_SIZES = Sizes(vertical=(("Shader", 190),),
                      horizontal=(("Scene", LEFT_WIDTH), ("Transform", 305)))


class DockLayout:
    """The main window's docks: built from the tables above, compacted, reset, remembered.

    Parameters
    ----------
    window : QMainWindow
        The window the docks belong to.
    settings : QSettings
        Where the user's own layout is kept (``geometry``, ``state``).
    """

    def __init__(self, window: QtWidgets.QMainWindow, settings: QtCore.QSettings):
        self.window = window
        self.settings = settings
        self.docks: dict[str, QtWidgets.QDockWidget] = {}
        self.headers: dict[str, QtWidgets.QLabel] = {}
        self.compact = False
        self._pending: Sizes | None = None  # sizes to apply once the window is shown
        self._default_state = None

    # -- building ----------------------------------------------------------------------
    def add(self, name: str, widget: QtWidgets.QWidget, *, scroll: bool = True,
            header: bool = True) -> QtWidgets.QDockWidget:
        """A dock holding ``widget`` (under a header line: which object it edits).

        The panel sits in a scroll area; ``scroll=False``: the widget scrolls its own
        parts, and its buttons stay in sight. ``name`` is one of :data:`DOCK_NAMES` (or
        "Messages"); its place is :data:`PLACES`' (the bottom strip when not listed).
        """
        win = self.window
        dock = QtWidgets.QDockWidget(tr(name), win)
        dock.setObjectName(f"dock-{name.lower().replace(' ', '-')}")
        if header:
            body = QtWidgets.QWidget()
            lay = QtWidgets.QVBoxLayout(body)
            lay.setContentsMargins(0, 0, 0, 0)
            lay.setSpacing(0)
            label = plain_label("")
            label.setObjectName("panel-header")
            label.setStyleSheet("QLabel { font-weight: bold; padding: 2px 6px; }")
            label.hide()
            lay.addWidget(label)
            self.headers[name] = label
            if scroll:
                area = QtWidgets.QScrollArea()
                area.setWidgetResizable(True)
                area.setFrameShape(QtWidgets.QFrame.Shape.NoFrame)
                area.setWidget(widget)
                lay.addWidget(area, 1)
            else:
                lay.addWidget(widget, 1)
            dock.setWidget(body)
        else:
            dock.setWidget(widget)
        win.addDockWidget(PLACES.get(name, BOTTOM), dock)
        self.docks[name] = dock
        return dock

    def arrange(self) -> None:
        """Tab the groups, raise the front tabs, keep the first start's state for Reset."""
        win = self.window
        # the dock tabs' side padding trimmed (the window's own tab bars only): four
        # Croatian names, "Transformacija" first, fit the 305 px right column at 1024x700
        win.setStyleSheet(f"QMainWindow > QTabBar::tab {{ padding: 5px {TAB_PADDING}px; }}")
        win.setCorner(QtCore.Qt.Corner.BottomLeftCorner, LEFT)  # the strip: under the view
        win.setCorner(QtCore.Qt.Corner.BottomRightCorner, RIGHT)
        for group in TABS:
            present = [self.docks[n] for n in group if n in self.docks]
            for a, b in zip(present, present[1:]):
                win.tabifyDockWidget(a, b)
        for name in RAISED:
            self.docks[name].raise_()
        if "Messages" in self.docks:
            self.docks["Messages"].hide()
        self._default_state = win.saveState()
        self._pending = SIZES

    def scroll_area(self, name: str) -> QtWidgets.QScrollArea | None:
        """The scroll area around a dock's panel (None for a dock without one)."""
        return self.docks[name].widget().findChild(QtWidgets.QScrollArea)

    # -- first start, short windows, reset ---------------------------------------------
    def fit_to_height(self) -> None:
        """In a short window (under :data:`COMPACT_BELOW`): the compact layout, once."""
        if self.window.height() >= COMPACT_BELOW or self.compact:
            return
        self.compact = True
        d = self.docks
        for name, area, beside in COMPACT_MOVES:
            hidden = d[name].isHidden()  # closed by the user (or a test): stays closed
            self.window.removeDockWidget(d[name])
            self.window.addDockWidget(area, d[name])
            self.window.tabifyDockWidget(d[beside], d[name])
            d[name].setHidden(hidden)
        for name in ("Transform", "Scene", "Shader"):
            d[name].raise_()
        d["Specular lobe"].setWindowTitle(tr("Lobe"))  # four tab names in a narrow column
        self._pending = COMPACT_SIZES

    def on_show(self) -> None:
        """The window is shown: a first start sizes its columns; stray tab bars go."""
        if self._pending is not None:  # a first start: no remembered layout
            self.fit_to_height()
            sizes, self._pending = self._pending, None
            self._apply(sizes)
        else:  # a remembered layout: made for another screen, perhaps
            if self.window.height() < COMPACT_BELOW:
                self.compact = True  # what fit_to_height would do is in the state already
            QtCore.QTimer.singleShot(0, self.keep_view_room)
        QtCore.QTimer.singleShot(0, self.hide_stray_tab_bars)

    def uncompact(self) -> None:
        """A window grown past :data:`COMPACT_BELOW`: the compact moves undone.

        The lobe goes back under the right column and the probe under the view; the
        user's other arrangements stay.
        """
        if not self.compact:
            return
        self.compact = False
        d = self.docks
        for name, _area, _beside in COMPACT_MOVES:
            hidden = d[name].isHidden()
            self.window.removeDockWidget(d[name])
            self.window.addDockWidget(PLACES[name], d[name])
            d[name].setHidden(hidden)
        self.window.tabifyDockWidget(d["Probe"], d["Shader"])
        self.window.tabifyDockWidget(d["Specular lobe"], d["Vectors"])
        d["Shader"].raise_()
        d["Specular lobe"].raise_()
        d["Specular lobe"].setWindowTitle(tr("Specular lobe"))

    def on_resize(self) -> None:
        """The window was resized: compact or not by its new height, the view kept.

        Crossing :data:`COMPACT_BELOW` either way lays the docks out as a first start at
        that size would, keeping the view at least :data:`MIN_VIEW`; a resize within one
        regime leaves the user's sizes alone.
        """
        if self._pending is not None:  # not shown yet: on_show lays it out
            return
        moved = self.compact != (self.window.height() < COMPACT_BELOW)
        if self.window.height() < COMPACT_BELOW:
            self.fit_to_height()
            sizes, self._pending = self._pending or COMPACT_SIZES, None
        else:
            self.uncompact()
            sizes = SIZES
        if not moved:  # within one regime the user's sizes stay as they made them
            return
        self.window.layout().activate()  # the moved docks laid out, or the sizes are undone
        self._apply(sizes)
        self.window.layout().activate()
        self.keep_view_room()
        QtCore.QTimer.singleShot(0, self.hide_stray_tab_bars)

    def keep_view_room(self) -> None:
        """Narrow the side columns until the 3D view is at least :data:`MIN_VIEW` wide.

        A column never gets narrower than its panels need.
        """
        view = self.window.centralWidget()
        if view is None:
            return
        short = MIN_VIEW[0] - view.width()
        if short <= 0:
            return
        for area in (RIGHT, LEFT):
            docks = [d for d in self.docks.values() if d.isVisible() and not d.isFloating()
                     and self.window.dockWidgetArea(d) == area]
            if not docks or short <= 0:
                continue
            widest = max(docks, key=lambda d: d.width())
            least = max(d.minimumSizeHint().width() for d in docks)
            give = min(short, widest.width() - least)
            if give > 0:
                self.window.resizeDocks([widest], [widest.width() - give],
                                        QtCore.Qt.Orientation.Horizontal)
                short -= give

    def reset(self) -> None:
        """View > Reset layout: every dock back where a first start puts it."""
        for dock in self.docks.values():
            dock.setFloating(False)
        self.window.restoreState(self._default_state)
        self.docks["Messages"].hide()
        self.docks["Specular lobe"].setWindowTitle(tr("Specular lobe"))
        self.compact = False
        self._pending = SIZES
        self.fit_to_height()
        sizes, self._pending = self._pending, None
        self._apply(sizes)
        QtCore.QTimer.singleShot(0, self.hide_stray_tab_bars)

    def _apply(self, sizes: Sizes) -> None:
        orient = QtCore.Qt.Orientation
        for pairs, o in ((sizes.vertical, orient.Vertical), (sizes.horizontal, orient.Horizontal)):
            self.window.resizeDocks([self.docks[n] for n, _ in pairs], [px for _, px in pairs], o)

    def hide_stray_tab_bars(self) -> None:
        """Hide dock tab bars Qt left over from layout passes (drawn over the status bar).

        Qt 6 can keep an unused QTabBar of a tabified dock group visible at a stale place;
        a used tab bar sits right under one of its group's docks.
        """
        docks = [d for d in self.docks.values() if d.isVisible() and not d.isFloating()]
        for tb in self.window.findChildren(
                QtWidgets.QTabBar, options=QtCore.Qt.FindChildOption.FindDirectChildrenOnly):
            r = tb.geometry()
            names = {tb.tabText(i) for i in range(tb.count())}
            used = any(d.windowTitle() in names and abs(d.geometry().bottom() + 1 - r.top()) <= 3
                       and d.geometry().left() <= r.center().x() <= d.geometry().right()
                       for d in docks)
            tb.setVisible(used)

    # -- remembered ---------------------------------------------------------------------
    def restore(self) -> None:
        """The user's last geometry and layout, when the settings hold one."""
        geom = self.settings.value("geometry")
        state = self.settings.value("state")
        if geom is not None:
            self.window.restoreGeometry(geom)
        if state is not None and self.window.restoreState(state):
            self._pending = None

    def save(self) -> None:
        """Remember the window geometry and dock layout."""
        self.settings.setValue("geometry", self.window.saveGeometry())
        self.settings.setValue("state", self.window.saveState())
        self.settings.sync()

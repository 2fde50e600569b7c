"""An open scene: the validated model, where it came from, and change events.

The GUI edits a :class:`SceneDocument`; renderers and panels listen to ``changed``.
Every edit goes through :meth:`SceneDocument.set`: validated exactly like a file, then
offered to the document's ``checks`` (a view that must be able to draw it), and only then
committed. So the document always holds a valid, drawable scene, and every undo step is
one the user can see. Undo/redo is a list of steps, each a list of (key, old, new);
:meth:`SceneDocument.record` makes a whole drag one step.

The document is the one owner of the camera too: a view writes its camera here once at the
end of each camera interaction (:meth:`SceneDocument.set_camera`), and everything that needs
the camera (saving, the recovery copy, the lights' cones, the probe, the reference error's
stale mark, the other views) reads it from here. Camera changes are kept out of the undo
history, as ParaView keeps camera moves out of its main undo stack: Undo takes back what
the scene is and how it is lit, never where the user looked from. They do mark the document
unsaved: the camera is part of the scene file.
"""

from __future__ import annotations

import contextlib
import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from psygnal import Signal

from vislight.scene.changes import Change, Kind  # noqa: F401 (re-exported)
from vislight.scene.load import apply_override, canonical_key, load_scene, scene_to_dict
from vislight.scene.schema import Scene

#: a step of the undo history: the edits it made, in order
Step = list[tuple[str, Any, Any]]


@dataclass(frozen=True)
class Origin:
    """What a whole-scene undo step brings back: the scene and where it came from.

    Attributes
    ----------
    scene : Scene
        The scene.
    path : Path or None
        Its file (None: untitled).
    saved : Scene or None
        The scene its file holds (what :attr:`SceneDocument.dirty` compares with).
    tag : object
        The caller's mark of where the scene came from (e.g. which lesson), or None.
    """

    scene: Scene
    path: Path | None
    saved: Scene | None
    tag: Any = None


def same_view(a: Any, b: Any, tol: float = 1e-9) -> bool:
    """Whether two ``[camera]`` tables (dicts) give the same picture.

    Positions and focal points equal within ``tol`` of the camera's distance, the view-up
    vectors the same once made unit and square to the view direction (as VTK keeps them:
    ``[0, 2, 0]`` and a ``[0, 1, 0]`` tilted towards the view direction draw the same
    picture), the same view angle.

    >>> a = {"position": [0, 0, 2], "focal_point": [0, 0, 0], "view_up": [0, 2, 0],
    ...      "view_angle": 30.0}
    >>> same_view(a, dict(a, view_up=[0.0, 1.0, 0.5])), same_view(a, dict(a, position=[0, 0, 3]))
    (True, False)
    """
    pa, pb = _vec(a["position"]), _vec(b["position"])
    fa, fb = _vec(a["focal_point"]), _vec(b["focal_point"])
    scale = max(math.dist(pa, fa), 1e-12)
    if math.dist(pa, pb) > tol * scale or math.dist(fa, fb) > tol * scale:
        return False
    d = [(f - p) / scale for f, p in zip(fa, pa)]
    return (math.dist(_square_up(a["view_up"], d), _square_up(b["view_up"], d)) <= 1e-7
            and abs(float(a["view_angle"]) - float(b["view_angle"])) <= tol)


def _vec(v: Any) -> list[float]:
    return [float(x) for x in v]


def _square_up(up: Any, d: list[float]) -> list[float]:
    """``up`` made square to the unit view direction ``d``, and unit."""
    u = _vec(up)
    k = sum(x * y for x, y in zip(u, d))
    u = [x - k * y for x, y in zip(u, d)]
    n = math.hypot(*u) or 1.0
    return [x / n for x in u]


def get_value(scene: Scene, key: str) -> Any:
    """Return the value at a dotted key (``objects.0.material.kd``) as plain data."""
    return _lookup(scene_to_dict(scene), key)


def _lookup(data: Any, key: str) -> Any:
    """The value at a dotted key in a scene's plain data (:func:`scene_to_dict`)."""
    node = data
    for part in canonical_key(key).split("."):
        node = node[int(part)] if part.isascii() and part.isdigit() else node.get(part)
    return node


class SceneDocument:
    """A scene being worked on.

    Parameters
    ----------
    scene : Scene, optional
        The scene (the default scene when omitted).
    path : path, optional
        The file it came from (None: untitled).

    Attributes
    ----------
    checks : list of callable
        ``check(scene, change)`` raising :class:`~vislight.core.errors.VislightError`
        when the new scene cannot be used (e.g. a view cannot draw it); run by :meth:`set`
        before an edit is committed.
    tag : object
        The caller's mark of where the scene came from (:meth:`replace`'s ``tag``; e.g.
        which lesson), brought back with the scene by undoing or redoing a replace.

    Signals
    -------
    changed(Change)
        After an edit, with the key that changed (``""`` for a whole new scene).
    saved(Path)
        After the scene was written to a file.
    history_changed()
        After the undo history changed (:attr:`can_undo` / :attr:`can_redo` may differ).
    """

    changed = Signal(str)
    saved = Signal(object)
    history_changed = Signal()

    def __init__(self, scene: Scene | None = None, path: str | Path | None = None):
        self.scene = scene if scene is not None else Scene()
        self.path = Path(path) if path else None
        #: the scene as its file holds it (None: nothing saved holds it, e.g. a recovery)
        self._saved: Scene | None = self.scene
        self.checks: list[Callable[[Scene, Change], None]] = []
        #: the caller's mark of where the scene came from (:meth:`replace`'s ``tag``)
        self.tag: Any = None
        self._undo: list[Step] = []
        self._redo: list[Step] = []
        self._recording: Step | None = None

    @classmethod
    def open(cls, path: str | Path) -> SceneDocument:
        """Load a scene file (raises :class:`~vislight.core.errors.SceneError`)."""
        return cls(load_scene(path), path)

    @property
    def base_dir(self) -> Path:
        """The folder relative mesh paths are resolved against.

        An untitled scene's is the working folder; when that folder was removed while the
        app runs, ``Path(".")``, which names nothing: a relative mesh path then fails with
        the usual one-line "working folder removed" error, not an exception in a slot.
        """
        if self.path:
            return self.path.parent
        try:
            return Path.cwd()
        except FileNotFoundError:
            return Path(".")

    @property
    def dirty(self) -> bool:
        """Whether the scene differs from its file (or the scene it was opened as).

        Derived, not set by hand: undoing back to the saved scene makes it clean again, and
        a camera moved away and back is no change. Only :meth:`save`, :meth:`replace` (and
        undoing or redoing one), and :meth:`mark_clean` change what it is compared with.

        >>> doc = SceneDocument()
        >>> doc.set("objects.0.material.shininess", 50.0); doc.dirty
        True
        >>> doc.undo(), doc.dirty
        (True, False)
        """
        return self._saved is None or self.scene != self._saved

    def mark_clean(self) -> None:
        """Treat the scene as kept (the user chose Discard: nothing of it is to be kept)."""
        self._saved = self.scene

    @property
    def can_undo(self) -> bool:
        """Whether there is an edit to undo."""
        return bool(self._undo)

    @property
    def can_redo(self) -> bool:
        """Whether there is an undone edit to redo."""
        return bool(self._redo)

    def get(self, key: str) -> Any:
        """Return the value at a dotted key."""
        return get_value(self.scene, key)

    def set(self, key: str, value: Any, *, record: bool = True) -> None:
        """Validate, check and apply one edit, then emit ``changed(key)``.

        A camera key (``camera``, ``camera.position``...) is never an undo step (see
        :meth:`set_camera`), whatever ``record`` says.

        Raises
        ------
        VislightError
            If the new value is not valid (:class:`~vislight.core.errors.SceneError`) or
            a check refuses it; the document and its history are left unchanged.
        """
        before = scene_to_dict(self.scene)  # one conversion for the value and its table
        old = _lookup(before, key)
        if old == value:
            return
        parent, _, leaf = canonical_key(key).rpartition(".")
        old_parent = _lookup(before, parent) if parent else None
        self._commit(key, value)
        if Change(key).camera:
            return  # out of the undo history (and out of a drag being recorded)
        if isinstance(old_parent, dict):
            # an edit that changes its neighbours too (a material preset fills ka, kd, ks
            # and shininess) is recorded as the whole table, so Undo brings all of it back
            new_parent = self.get(parent)
            if ({k: v for k, v in old_parent.items() if k != leaf}
                    != {k: v for k, v in new_parent.items() if k != leaf}):
                key, old, value = parent, old_parent, new_parent
        if self._recording is not None:
            self._recording.append((key, old, value))
        elif record:
            self._undo.append([(key, old, value)])
            self._redo.clear()
            self.history_changed.emit()

    def set_camera(self, camera: dict[str, Any]) -> bool:
        """Store the camera a view shows now (the end of a camera interaction).

        One ``changed("camera")`` when the view differs from the stored one (see
        :func:`same_view`: a camera equal up to VTK's rounding is no change, so a view that
        applies the stored camera and reports it back changes nothing); no undo step,
        even while a drag is recorded: camera moves stay out of the undo history, as in
        ParaView. The document becomes unsaved (the file's ``[camera]`` differs).

        Parameters
        ----------
        camera : dict
            ``position``, ``focal_point``, ``view_up`` and ``view_angle``; keys left out
            keep their stored values.

        Returns
        -------
        bool
            Whether the stored camera changed.

        Raises
        ------
        VislightError
            A camera the scene format refuses (the document is left unchanged).

        >>> doc = SceneDocument()
        >>> doc.set_camera({"position": [0.0, 0.0, 4.0]}), doc.can_undo, doc.dirty
        (True, False, True)
        >>> doc.set_camera({"position": [0.0, 0.0, 4.0]})
        False
        """
        old = self.get("camera")
        new = {**old, **{k: [float(x) for x in v] if isinstance(v, (list, tuple)) else v
                         for k, v in camera.items()}}
        if same_view(old, new):
            return False
        self._commit("camera", new)
        return True

    def _commit(self, key: str, value: Any) -> None:
        change = Change(key)
        scene = apply_override(self.scene, key, value, file="edit")
        for check in self.checks:
            check(scene, change)
        self.scene = scene
        self.changed.emit(change)

    @contextlib.contextmanager
    def record(self) -> Iterator[None]:
        """Make every edit inside the block one undo step (a drag, a multi-field edit).

        >>> doc = SceneDocument()
        >>> with doc.record():
        ...     for s in (30.0, 60.0, 90.0):
        ...         doc.set("objects.0.material.shininess", s)
        >>> len(doc._undo), doc.undo(), doc.get("objects.0.material.shininess")
        (1, True, 20.0)
        """
        outer = self.begin_record()
        try:
            yield
        finally:
            if outer:
                self.end_record()

    def begin_record(self) -> bool:
        """Start one undo step (a drag starts); False when one is already open."""
        if self._recording is not None:
            return False
        self._recording = []
        return True

    def end_record(self) -> None:
        """Close the step :meth:`begin_record` opened: its edits become one undo step."""
        steps, self._recording = self._recording or [], None
        first: dict[str, Any] = {}
        last: dict[str, Any] = {}
        for key, old, new in steps:
            first.setdefault(key, old)
            last[key] = new
        step = [(k, first[k], last[k]) for k in first if first[k] != last[k]]
        if step:
            self._undo.append(step)
            self._redo.clear()
            self.history_changed.emit()

    def replace(self, scene: Scene, path: str | Path | None = None, *,
                untitled: bool = False, unsaved: bool = False, undoable: bool = False,
                tag: Any = None) -> None:
        """Swap in a whole new scene (open a file).

        ``untitled=True`` forgets the path (a new or restored untitled scene);
        ``unsaved=True``: no file holds this scene (a recovery copy restored), so it stays
        :attr:`dirty` until saved. The undo history is cleared, unless ``undoable``: then
        the swap is one undo step, and undoing it brings back the scene before, its path
        and whether it was saved. ``tag`` is kept as :attr:`tag` (and brought back by undo).

        >>> doc = SceneDocument()
        >>> doc.set("objects.0.radius", 0.3)
        >>> doc.replace(Scene(), untitled=True, undoable=True, tag="lesson")
        >>> doc.dirty, doc.undo(), doc.get("objects.0.radius"), doc.dirty, doc.tag
        (False, True, 0.3, True, None)
        """
        before = self._origin()
        if untitled:
            new_path = None
        elif path is not None:
            new_path = Path(path)
        else:
            new_path = self.path
        self._restore(Origin(scene, new_path, None if unsaved else scene, tag))
        self._recording = None
        if undoable:
            self._undo.append([("", before, self._origin())])
        else:
            self._undo.clear()
        self._redo.clear()
        self.history_changed.emit()

    def _origin(self) -> Origin:
        return Origin(self.scene, self.path, self._saved, self.tag)

    def _restore(self, origin: Origin) -> None:
        """Check and put in a whole scene with its origin; emit ``changed("")``."""
        change = Change("")
        old_path = self.path
        self.path = origin.path
        try:  # the checks see the new base folder (relative mesh paths)
            for check in self.checks:
                check(origin.scene, change)
        except Exception:
            self.path = old_path
            raise
        self.scene = origin.scene
        self._saved = origin.saved
        self.tag = origin.tag
        self.changed.emit(change)

    def _apply_step(self, step: Step, forward: bool) -> None:
        done: Step = []
        try:
            for key, old, new in (step if forward else reversed(step)):
                self._put(key, new if forward else old)
                done.append((key, old, new))
        except Exception:
            for key, old, new in reversed(done):  # all of the step or none of it
                self._put(key, old if forward else new)
            raise

    def _put(self, key: str, value: Any) -> None:
        if isinstance(value, Origin):  # a whole-scene step (:meth:`replace`)
            self._restore(value)
        else:
            self._commit(key, value)

    def undo(self) -> bool:
        """Undo the last step; return False when there is nothing to undo."""
        if not self._undo:
            return False
        self._apply_step(self._undo[-1], forward=False)
        self._redo.append(self._undo.pop())
        self.history_changed.emit()
        return True

    def redo(self) -> bool:
        """Redo the last undone step; return False when there is nothing to redo."""
        if not self._redo:
            return False
        self._apply_step(self._redo[-1], forward=True)
        self._undo.append(self._redo.pop())
        self.history_changed.emit()
        return True

    def save(self, path: str | Path | None = None, *, inputs=()) -> Path:
        """Save atomically to ``path`` (or where the scene came from).

        An existing scene file is edited in place (comments, order, layout and mode kept:
        see :mod:`vislight.scene.roundtrip`); emits ``saved(path)``. ``inputs``: files the
        scene reads (its mesh files), which the save may not replace (an ``OutputError``).
        """
        from vislight.scene.roundtrip import save_round_trip

        target = Path(path) if path else self.path
        if target is None:
            raise ValueError("no path to save to")
        save_round_trip(self.scene, target, inputs=inputs)
        self.path = target
        self._saved = self.scene
        self.saved.emit(target)
        return target

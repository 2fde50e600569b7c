"""The file side of one window: open, new, save, the unsaved-work question, recovery copies.

Qt-free: the window gives :class:`FileSession` two callbacks, ``ask(question) -> answer``
(its Save / Discard / Cancel dialog) and ``save_as() -> path | None`` (its file chooser), and
shows what the session returns or raises. The document
(:class:`~vislight.scene.SceneDocument`) stays the one owner of the scene and of whether
it is saved (``doc.dirty``, derived from the scene and the last saved one); the session owns
the rules around it:

- nothing replaces unsaved work without the question (:meth:`FileSession.maybe_save`);
  "discard" forgets the session's recovery copies, unless the replacing action keeps one
  (a lesson's scene: ``keep=True``);
- opening a file and starting a new scene are one undo step each: Undo brings back the
  scene before, with its file and whether it was saved;
- unsaved work is kept in the recovery folder (:mod:`vislight.scene.autosave`) on exit and
  every minute, and offered back on the next start; saving forgets it.

>>> from vislight.scene import SceneDocument
>>> doc = SceneDocument()
>>> session = FileSession(doc, ask=lambda q: "cancel")
>>> doc.set("objects.0.radius", 0.3)
>>> session.maybe_save("A new scene"), doc.dirty    # cancelled: the edit stays
(False, True)
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

from vislight.core.errors import OutputError, VislightError
from vislight.core.resources import DATA_DIR, DEFAULT_SCENE
from vislight.mesh.read import resolve_path
from vislight.rendering.preflight import load_checked
from vislight.scene import SceneDocument, autosave
from vislight.scene.autosave import Recovery

Answer = Literal["save", "discard", "cancel"]
#: how many recent files are remembered
MAX_RECENT = 8


@dataclass(frozen=True)
class Question:
    """What the unsaved-work question is about.

    Attributes
    ----------
    action : str
        What replaces the work, as the window names it ("Opening scene.toml").
    source : Path or None
        The file holding the work (None: an untitled scene).
    keep : bool
        Discard keeps a recovery copy (the replacing action is one undo step).
    """

    action: str
    source: Path | None
    keep: bool = False


@dataclass(frozen=True)
class Opened:
    """A scene file opened: its path and the warnings its checks gave."""

    path: Path
    warnings: tuple[str, ...] = ()


@dataclass
class RecentFiles:
    """The recently opened or saved scenes, newest first, kept by two callbacks.

    ``load() -> list`` and ``store(list)``: e.g. a QSettings value; a broken stored value
    (a single string, None) reads as a list.

    >>> box = {}
    >>> recent = RecentFiles(lambda: box.get("r", []), lambda v: box.__setitem__("r", v))
    >>> recent.add("/tmp/a.toml"); recent.add("/tmp/b.toml"); recent.add("/tmp/a.toml")
    >>> recent.files()
    ['/tmp/a.toml', '/tmp/b.toml']
    """

    load: Callable[[], object]
    store: Callable[[list[str]], None]
    limit: int = MAX_RECENT

    def files(self) -> list[str]:
        """The remembered files, newest first."""
        value = self.load()
        if isinstance(value, (str, os.PathLike)):
            value = [value]
        return [str(v) for v in (value or [])]  # type: ignore[union-attr]

    def add(self, path: str | os.PathLike) -> None:
        """Put ``path`` (made absolute) first."""
        path = str(Path(path).resolve())
        self.store([path, *[p for p in self.files() if p != path]][: self.limit])


@dataclass
class FileSession:
    """Open, new, save and recovery for one document, with the window's dialogs as callbacks.

    Parameters
    ----------
    doc : SceneDocument
        The document; the session never keeps a scene of its own.
    ask : callable
        ``ask(Question) -> "save" | "discard" | "cancel"``: the unsaved-work question.
    save_as : callable, optional
        ``save_as() -> path or None``: where to save a scene that has no file yet (None:
        the user cancelled). Without it, saving an untitled scene is refused.
    extra_inputs : callable, optional
        ``extra_inputs() -> paths``: more files the document reads (a lesson's file),
        which nothing the window writes may replace.
    recent : RecentFiles, optional
        Where opened and saved files are remembered.
    """

    doc: SceneDocument
    ask: Callable[[Question], Answer]
    save_as: Callable[[], str | os.PathLike | None] | None = None
    extra_inputs: Callable[[], Iterable[Path]] = lambda: ()
    recent: RecentFiles | None = None
    #: recovery slots this session wrote (forgotten when the work is saved or discarded)
    kept_sources: set = field(default_factory=set)

    def __post_init__(self) -> None:
        self.doc.saved.connect(self._on_saved)

    def close(self) -> None:
        """Stop listening to the document."""
        self.doc.saved.disconnect(self._on_saved)

    # -- the question ------------------------------------------------------------------
    def maybe_save(self, action: str, *, keep: bool = False, leaving: bool = False) -> bool:
        """Before ``action`` replaces unsaved edits: ask Save / Discard / Cancel.

        Discard forgets the recovery copies this session kept of the work; the replacing
        action is an undo step, and Undo brings the work back, unsaved. ``keep=True`` (a
        lesson's scene): Discard keeps a recovery copy of its own (:meth:`keep_replaced`).
        ``leaving=True`` (quitting): Discard means the work is not kept on the way out.
        Returns True when the action may go on (saved, discarded, or nothing unsaved). A
        save that fails raises.
        """
        if not self.doc.dirty:
            return True
        answer = self.ask(Question(action, self.doc.path, keep))
        if answer == "save":
            return self.save() is not None
        if answer == "discard":
            if keep:
                self.keep_replaced()
                return True
            self.forget_recoveries()
            if leaving:
                self.doc.mark_clean()  # nothing is kept of it on the way out
            return True
        return False

    # -- files -------------------------------------------------------------------------
    def open(self, path: str | os.PathLike, *, ask: bool = True,
             action: str = "") -> Opened | None:
        """Open a scene file as one undo step; None when the user cancelled the question.

        The file is read and checked first (what the command line accepts, and no more), so
        a broken file raises before anything is asked or replaced; ``ask=False``: the
        caller asked already. Raises :class:`~vislight.core.errors.VislightError` or
        ``OSError``, and the current scene stays.
        """
        scene, warnings = load_checked(path)
        if ask and not self.maybe_save(action or f"Opening {path}"):
            return None
        self.doc.replace(scene, path, undoable=True)
        if self.recent is not None:
            self.recent.add(path)
        return Opened(Path(path), tuple(warnings))

    def new(self, *, ask: bool = True, action: str = "A new scene") -> bool:
        """Start an untitled default scene, one undo step (False: the user cancelled)."""
        from vislight.scene import load_scene

        if ask and not self.maybe_save(action):
            return False
        self.doc.replace(load_scene(DEFAULT_SCENE), untitled=True, undoable=True)
        return True

    def save(self, path: str | os.PathLike | None = None) -> Path | None:
        """Save to ``path`` or the scene's own file (``save_as`` asks where when it has none).

        Returns the file written, or None when the user cancelled Save As. The scene's mesh
        files and the lesson's file may not be the target (an ``OutputError``).
        """
        target = path or self.doc.path
        if target is None or (path is None and is_shipped(target)):
            # an untitled scene, or a shipped example opened (File > Open example): Save
            # asks where, as Save As does; the shipped file itself is never written
            target = self.save_as() if self.save_as is not None else None
            if not target:
                return None
        inputs = self.input_files(own_file=False)
        if is_shipped(target) and not any(_same_file(target, f) for f in inputs):
            # (a file the scene reads gets the save's own "an input of this command" line)
            raise OutputError("a scene shipped with vislight (the examples and lessons are "
                              "read-only): save your copy somewhere else", str(target))
        saved = self.doc.save(target, inputs=inputs)
        if self.recent is not None:
            self.recent.add(saved)
        return saved

    def input_files(self, *, own_file: bool = True) -> list[Path]:
        """The files the document reads: nothing the window writes may be one.

        Its scene file (with ``own_file``; Save writes it, of course), each mesh file of the
        scene, and ``extra_inputs()`` (the file of the lesson whose scene it holds).
        """
        doc = self.doc
        files = [doc.path] if own_file and doc.path is not None else []
        files += [resolve_path(o.path, doc.base_dir) for o in doc.scene.objects
                  if getattr(o, "shape", None) == "mesh" and getattr(o, "path", None)]
        return files + [Path(p) for p in self.extra_inputs()]

    # -- nothing lost ------------------------------------------------------------------
    def keep_unsaved(self) -> Path | None:
        """Keep unsaved edits in the recovery folder (on exit, and every minute).

        Returns the copy written, or None when nothing was unsaved (then the recovery of
        the document's file is forgotten).
        """
        if self.doc.dirty:
            self.kept_sources.add(self.doc.path)
        return autosave.keep_document(self.doc)

    def keep_replaced(self) -> Path:
        """Keep the unsaved scene in a slot of its own before a lesson's scene replaces it.

        Later copies of the lesson's scene do not overwrite it, nor does a save of another
        scene forget it; it is offered on the next start like any other.
        """
        return autosave.keep(self.doc.scene, self.doc.path, tag="replaced")

    def forget_recoveries(self) -> None:
        """Forget every recovery copy this session wrote (the work was saved or discarded)."""
        for source in self.kept_sources:
            autosave.discard(source)
        self.kept_sources.clear()

    def pending_recovery(self) -> Recovery | None:
        """The newest unsaved scene a previous session kept (None: nothing kept)."""
        kept = autosave.pending()
        return kept[0] if kept else None

    def restore(self, rec: Recovery) -> None:
        """Put a kept scene in the document (unsaved, with its own origin) and forget it.

        Raises :class:`~vislight.core.errors.VislightError` when it cannot be drawn now (a
        mesh file gone); then the copy is kept, for another day.
        """
        self.doc.replace(rec.scene, rec.source, untitled=rec.source is None, unsaved=True)
        autosave.discard(rec)

    def decline(self, rec: Recovery) -> None:
        """Forget a kept scene the user declined."""
        autosave.discard(rec)

    def _on_saved(self, path) -> None:
        # the work is in a file now: no recovery of it (under any name) is offered again
        self.forget_recoveries()
        autosave.discard(path)


def is_shipped(path: str | os.PathLike) -> bool:
    """Whether ``path`` is one of vislight's own data files (a shipped scene or lesson)."""
    try:
        p = Path(path).expanduser().resolve()
        return p.is_relative_to(DATA_DIR.resolve())
    except (OSError, RuntimeError, ValueError):
        return False


def _same_file(a: str | os.PathLike, b: str | os.PathLike) -> bool:
    try:
        return Path(a).resolve() == Path(b).resolve()
    except (OSError, RuntimeError):
        return False


def describe_error(exc: BaseException) -> str:
    """One line for an error the session raised (a scene error's own line, else str)."""
    return exc.one_line() if isinstance(exc, VislightError) else str(exc)

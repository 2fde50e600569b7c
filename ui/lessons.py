"""The Lessons dock: the lecture step by step, each step a scene to change and tasks to do.

A lesson (:mod:`vislight.lessons`) puts its scene into the window's document (edit it
freely; *Reset* brings the lesson's back), shows its text and formula, the formula with
the numbers of the probed point filled in (or of the object's middle when nothing is
probed), and its "try this" tasks, ticked while met: the checks are evaluated on the
document after every change. Tasks once done are remembered in QSettings, with the lesson
last open.

Nothing is lost on the way: every scene a lesson puts in (*Reset*, *Next*, *Previous*, the
chooser) is one undo step, after the window's Save / Discard / Cancel question when the
scene has unsaved edits (Discard keeps a recovery copy of them). The document's ``tag``
says which lesson's scene it holds, so undoing back to another lesson's scene shows that
lesson, and one undone to a file shows the lesson without its scene.

The window's hooks are small: Help > Lessons and ``vislight gui --lesson N`` call
:func:`attach` (the dock is built on first use).
"""

from __future__ import annotations

from PySide6 import QtCore, QtWidgets
from vislight_ui import translation
from vislight_ui.translation import tr
from vislight_ui.widgets import plain_label

from vislight.core.errors import VislightError
from vislight.lessons import Lesson, fill, formula_values, light_at_view_point, load_lessons
from vislight.scene.changes import Change

DONE_KEY = "lessons/done"
CURRENT_KEY = "lessons/current"


class QtLessonsPanel(QtWidgets.QWidget):
    """The lesson browser: text, live formula, tasks, next / previous / reset.

    Parameters
    ----------
    doc : SceneDocument
        The window's document; a lesson's scene replaces its scene.
    settings : QSettings
        Where the progress is kept.
    probe : QtProbePanel, optional
        Its ``result`` (the probed point) feeds the live formula.
    rendered : Signal, optional
        Emitted after each frame (the probe draws after a pick): the formula follows it.
    ask : callable, optional
        ``ask(action) -> bool`` before a lesson's scene replaces unsaved edits (the
        window's :meth:`~vislight_ui.main_window.QtMainWindow.maybe_save`); ``action``
        names what replaces them. False: the scene stays.

    Signals
    -------
    error(str)
        A one-line problem (shown in the status bar).
    """

    error = QtCore.Signal(str)

    def __init__(self, doc, settings: QtCore.QSettings, probe=None, rendered=None, ask=None,
                 lessons: list[Lesson] | None = None, parent=None):
        super().__init__(parent)
        self.doc = doc
        self.settings = settings
        self.probe = probe
        self.ask = ask
        self.lessons = lessons if lessons is not None else load_lessons()
        self.lesson: Lesson | None = None
        self.met: list[bool] = []
        self._probe_seen = None  # the probe result the formula shows
        self._build()
        self._timer = QtCore.QTimer(self, singleShot=True, interval=120)
        self._timer.timeout.connect(self.evaluate)
        doc.changed.connect(self._on_doc_change)
        self._rendered = rendered
        if rendered is not None:
            rendered.connect(self._on_frame)

    # -- building -----------------------------------------------------------------------
    def _build(self) -> None:
        lay = QtWidgets.QVBoxLayout(self)
        lay.setContentsMargins(6, 6, 6, 6)
        row = QtWidgets.QHBoxLayout()
        self.prev_button = QtWidgets.QPushButton(tr("◀ Previous"))
        self.prev_button.setToolTip(tr("The previous lesson"))
        self.prev_button.clicked.connect(self.previous)
        self.chooser = QtWidgets.QComboBox()
        self.chooser.setToolTip(tr("Choose a lesson"))
        self.chooser.setSizeAdjustPolicy(
            QtWidgets.QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
        self.chooser.setMinimumContentsLength(5)  # the number and a word: fits 300 px
        self.chooser.activated.connect(lambda i: self.show_lesson(i + 1))
        self.next_button = QtWidgets.QPushButton(tr("Next ▶"))
        self.next_button.setToolTip(tr("The next lesson"))
        self.next_button.clicked.connect(self.next)
        row.addWidget(self.prev_button)
        row.addWidget(self.chooser, 1)
        row.addWidget(self.next_button)
        lay.addLayout(row)
        self.text = QtWidgets.QTextBrowser()
        self.text.setOpenExternalLinks(False)
        # the text scrolls itself: the tasks and the solved / reset line below it stay in
        # sight in a short column (1024x700: about 560 px for the whole lesson)
        self.text.setMinimumHeight(90)
        policy = QtWidgets.QSizePolicy.Policy
        self.text.setSizePolicy(policy.Expanding, policy.Ignored)  # what is left, not its hint
        lay.addWidget(self.text, 3)
        self.live_title = plain_label()
        self.live_title.setWordWrap(True)
        lay.addWidget(self.live_title)
        self.live = QtWidgets.QLabel()
        self.live.setTextFormat(QtCore.Qt.TextFormat.RichText)
        self.live.setWordWrap(True)
        self.live.setTextInteractionFlags(QtCore.Qt.TextInteractionFlag.TextSelectableByMouse)
        lay.addWidget(self.live)
        self.tasks_box = QtWidgets.QGroupBox(tr("Try this"))
        self.tasks_layout = QtWidgets.QGridLayout(self.tasks_box)
        self.tasks_layout.setColumnStretch(1, 1)
        lay.addWidget(self.tasks_box)
        self.task_boxes: list[QtWidgets.QCheckBox] = []
        self.task_labels: list[QtWidgets.QLabel] = []
        self.show_buttons: list[QtWidgets.QToolButton] = []  # "show me": the task done
        bottom = QtWidgets.QHBoxLayout()
        self.progress = plain_label()
        self.progress.setWordWrap(True)  # two lines in a narrow column, not a wider one
        self.reset_button = QtWidgets.QPushButton(tr("Reset the scene"))
        self.reset_button.setToolTip(tr("Bring back the lesson's own scene"))
        self.reset_button.clicked.connect(self.reset)
        bottom.addWidget(self.progress, 1)
        bottom.addWidget(self.reset_button)
        lay.addLayout(bottom)
        self._fill_chooser()

    def _fill_chooser(self) -> None:
        done = self.done_tasks()
        lang = translation.language()
        self.chooser.blockSignals(True)
        current = self.chooser.currentIndex()
        self.chooser.clear()
        for les in self.lessons:
            mark = " ✓" if all(t.id in done for t in les.tasks) else ""
            self.chooser.addItem(f"{les.number}. {les.title[lang]}{mark}")
        if current >= 0:
            self.chooser.setCurrentIndex(current)
        self.chooser.blockSignals(False)

    # -- progress -------------------------------------------------------------------------
    def done_tasks(self) -> set[str]:
        """Ids of the tasks done at some time (kept in the settings)."""
        value = self.settings.value(DONE_KEY, [])
        if isinstance(value, str):
            value = [value]
        return {str(v) for v in (value or [])}

    def _remember(self, ids: set[str]) -> None:
        done = self.done_tasks()
        if ids - done:
            self.settings.setValue(DONE_KEY, sorted(done | ids))
            self.settings.sync()
            self._fill_chooser()

    def remembered_lesson(self) -> int:
        """The lesson open last time (1 when none)."""
        try:
            n = int(self.settings.value(CURRENT_KEY, 1))
        except (TypeError, ValueError):
            n = 1
        return n if 1 <= n <= len(self.lessons) else 1

    # -- lessons --------------------------------------------------------------------------
    def show_lesson(self, number: int | None = None, *, load_scene: bool = True) -> bool:
        """Open lesson ``number`` (1-based; the remembered one when None).

        The lesson's scene replaces the document's, as one undo step (after ``ask`` when
        the scene has unsaved edits). Returns False when the user kept their scene: the
        lesson shown stays (the first one opened is shown without its scene, *Load the
        lesson's scene* brings it).
        """
        number = self.remembered_lesson() if number is None else int(number)
        if not 1 <= number <= len(self.lessons):
            self.error.emit(f"no lesson {number}; there are lessons 1..{len(self.lessons)}")
            return False
        lesson = self.lessons[number - 1]
        if load_scene and not self._load(lesson, tr("Lesson {0}'s scene").format(number)):
            if self.lesson is None:  # the first one: its text, without its scene
                self._show(lesson)
            else:
                self.chooser.setCurrentIndex(self.lesson.number - 1)
            return False
        self._show(lesson)
        return True

    def _show(self, lesson: Lesson) -> None:
        self.lesson = lesson
        self.settings.setValue(CURRENT_KEY, lesson.number)
        self._show_text()
        self.evaluate()

    def _load(self, lesson: Lesson, action: str) -> bool:
        """Put the lesson's scene into the document (one undo step); False: not put in."""
        try:
            scene = lesson.scene()
        except VislightError as exc:
            self.error.emit(exc.one_line())
            return False
        tag = ("lesson", lesson.id)
        if self.doc.tag == tag and self.doc.scene == scene:
            return True  # the lesson's scene as it is: nothing to replace
        if self.doc.dirty and self.ask is not None and not self.ask(action):
            return False
        try:
            # untitled: Save asks where (a lesson file is not a plain scene file)
            self.doc.replace(scene, untitled=True, undoable=True, tag=tag)
        except VislightError as exc:
            self.error.emit(exc.one_line())
            return False
        return True

    @property
    def scene_loaded(self) -> bool:
        """Whether the document holds the shown lesson's scene (edited or not)."""
        return self.lesson is not None and self.doc.tag == ("lesson", self.lesson.id)

    @property
    def lesson_file(self):
        """The file of the lesson whose scene the document holds (edited or not), else None."""
        lesson = self._tagged_lesson()
        return lesson.path if lesson is not None else None

    def _tagged_lesson(self) -> Lesson | None:
        """The lesson whose scene the document holds (its ``tag``), else None."""
        tag = self.doc.tag
        if isinstance(tag, tuple) and len(tag) == 2 and tag[0] == "lesson":
            return next((les for les in self.lessons if les.id == tag[1]), None)
        return None

    def reset(self) -> bool:
        """Bring back the lesson's scene (one undo step, asked first when edited)."""
        if self.lesson is None:
            return False
        ok = self._load(self.lesson, tr("The lesson's own scene"))
        self.evaluate()
        return ok

    def next(self) -> None:
        """Open the next lesson."""
        if self.lesson is not None and self.lesson.number < len(self.lessons):
            self.show_lesson(self.lesson.number + 1)

    def previous(self) -> None:
        """Open the previous lesson."""
        if self.lesson is not None and self.lesson.number > 1:
            self.show_lesson(self.lesson.number - 1)

    # -- showing --------------------------------------------------------------------------
    def _show_text(self) -> None:
        les, lang = self.lesson, translation.language()
        self.chooser.setCurrentIndex(les.number - 1)
        self.prev_button.setEnabled(les.number > 1)
        self.next_button.setEnabled(les.number < len(self.lessons))
        self.text.setHtml(
            f"<h3>{les.number}. {les.title[lang]}</h3>{les.text[lang]}"
            f"<p align='center' style='font-size: large'>{les.formula}</p>")
        for w in (*self.task_boxes, *self.task_labels, *self.show_buttons):
            self.tasks_layout.removeWidget(w)
            w.hide()
            w.setParent(None)
            w.deleteLater()
        self.task_boxes, self.task_labels, self.show_buttons = [], [], []
        for i, task in enumerate(les.tasks):
            box = QtWidgets.QCheckBox()
            box.setAttribute(QtCore.Qt.WidgetAttribute.WA_TransparentForMouseEvents)
            box.setFocusPolicy(QtCore.Qt.FocusPolicy.NoFocus)
            box.setToolTip(tr("Ticked while the task is met"))
            label = QtWidgets.QLabel(task.text[lang])
            label.setWordWrap(True)
            label.setTextFormat(QtCore.Qt.TextFormat.RichText)
            show = QtWidgets.QToolButton()
            show.setText(tr("show me"))
            show.setToolTip(tr("Do this task for me: the edits that meet it, one undo step "
                               "(Edit > Undo takes them back)"))
            show.setAutoRaise(True)
            show.clicked.connect(lambda _c=False, n=i: self.show_me(n))
            self.tasks_layout.addWidget(box, i, 0, QtCore.Qt.AlignmentFlag.AlignTop)
            self.tasks_layout.addWidget(label, i, 1)
            self.tasks_layout.addWidget(show, i, 2, QtCore.Qt.AlignmentFlag.AlignTop)
            self.task_boxes.append(box)
            self.task_labels.append(label)
            self.show_buttons.append(show)

    def show_me(self, i: int) -> bool:
        """Do task ``i`` of the lesson: its solution's edits, as one undo step.

        In a scene that is not the lesson's (the user kept theirs), the lesson's scene is
        loaded first (asked about unsaved work, as Reset is). Returns whether it was done.
        """
        if self.lesson is None or not 0 <= i < len(self.lesson.tasks):
            return False
        if not self.scene_loaded and not self._load(self.lesson, tr("The lesson's own scene")):
            return False
        try:
            with self.doc.record():
                for key, value in self.lesson.tasks[i].solution:
                    self.doc.set(key, value)
        except VislightError as exc:
            self.error.emit(exc.one_line())
            return False
        self.evaluate()
        return True

    def evaluate(self) -> list[bool]:
        """Check every task on the document now; tick them and remember the ones met."""
        if self.lesson is None:
            return []
        scene = self.doc.scene
        cache: dict = {}  # each quantity measured once for all the tasks
        loaded = self.scene_loaded
        # another scene (the user kept theirs, or opened a file): no task is met in it
        self.met = [loaded and task.met(scene, cache) for task in self.lesson.tasks]
        self.reset_button.setText(tr("Reset the scene") if loaded
                                  else tr("Load the lesson's scene"))
        done = self.done_tasks()
        lang = translation.language()
        for task, box, label, met in zip(self.lesson.tasks, self.task_boxes, self.task_labels,
                                         self.met):
            box.setChecked(met)
            before = (not met and task.id in done)
            note = tr("done before")
            label.setText(task.text[lang] + (f" <i>({note})</i>" if before else ""))
        self._remember({t.id for t, m in zip(self.lesson.tasks, self.met) if m})
        done = self.done_tasks()
        n_done = sum(t.id in done for t in self.lesson.tasks)
        n_lessons = sum(all(t.id in done for t in les.tasks) for les in self.lessons)
        self.progress.setText(
            tr("Tasks done: {0} of {1}. Lessons done: {2} of {3}.")
            .format(n_done, len(self.lesson.tasks), n_lessons, len(self.lessons))
            + ("" if loaded else " " + tr("The view shows another scene than the lesson's.")))
        self.update_formula()
        return self.met

    def update_formula(self) -> None:
        """Fill the live formula from the probed point, or from the object's middle."""
        if self.lesson is None:
            return
        scene = self.doc.scene
        res = self.probed()
        self._probe_seen = res
        if res is not None and res.index < len(scene.objects):
            point = res
            where = tr("At the probed point of object {0}:").format(res.index)
        else:
            index = min(self.lesson.object, len(scene.objects) - 1)
            try:
                point = light_at_view_point(scene, index)
            except (VislightError, ValueError, ArithmeticError):
                point = None
            where = tr("At the middle of object {0} (probe a point: View > Probe):").format(index)
        values = None
        if point is not None:
            try:
                values = formula_values(scene, point)
            except (VislightError, ValueError, ArithmeticError, IndexError):
                values = None
        self.live_title.setText(where)
        self.live.setText(fill(self.lesson.live[translation.language()], values))

    # -- following the document -----------------------------------------------------------
    def _on_doc_change(self, key: str) -> None:
        if Change(key).whole_scene:  # undo may bring back another lesson's scene
            lesson = self._tagged_lesson()
            if lesson is not None and lesson is not self.lesson:
                self._show(lesson)
        self._timer.start()

    def probed(self):
        """The probe's result while probe mode is on (else None)."""
        if self.probe is None or not getattr(self.probe, "active", False):
            return None
        return self.probe.result

    def _on_frame(self, *_args) -> None:
        if self.probed() is not self._probe_seen:
            self.update_formula()

    def flush(self) -> None:
        """Evaluate now if a change is pending (before a screenshot)."""
        if self._timer.isActive():
            self._timer.stop()
            self.evaluate()

    def detach(self) -> None:
        """Stop following the document and the frames."""
        self._timer.stop()
        self.doc.changed.disconnect(self._on_doc_change)
        if self._rendered is not None:
            self._rendered.disconnect(self._on_frame)
            self._rendered = None


def _make_room(win, dock) -> None:
    """Room for the text: wider than the panels where the window allows it, tall.

    Most of the column's height; the 3D view keeps at least
    :data:`~vislight_ui.dock_layout.MIN_VIEW` (a 1024 px window: the lesson gets about
    300 px, as the Transform panel does).
    """
    from vislight_ui.dock_layout import LESSON_WIDTH, MIN_VIEW

    left = win.docks.get("Scene")
    left_w = left.width() if left is not None and left.isVisible() and not left.isFloating() else 0
    room = win.width() - left_w - MIN_VIEW[0] - 24  # the docks' separators and margins
    width = max(min(LESSON_WIDTH), min(max(LESSON_WIDTH), room))
    win.resizeDocks([dock], [width], QtCore.Qt.Orientation.Horizontal)
    # the dock column's height: the window's less its menu and status bars (the view's
    # own height is less where the strip under it is open)
    column = win.height() - win.menuBar().height() - win.statusBar().height()
    probe = win.docks.get("Probe")
    if probe is not None and probe.isVisible() and not probe.isFloating():
        win.resizeDocks([probe], [190], QtCore.Qt.Orientation.Vertical)
    win.resizeDocks([dock], [int(column * 0.75)], QtCore.Qt.Orientation.Vertical)


def attach(win) -> QtLessonsPanel:
    """The window's Lessons panel, built and docked on first use (right, over Transform)."""
    panel = getattr(win, "lessons", None)
    if panel is not None:
        win.lessons_dock.show()
        win.lessons_dock.raise_()
        return panel

    panel = QtLessonsPanel(win.doc, win.settings, probe=getattr(win, "probe", None),
                           rendered=win.viewport.rendered,
                           ask=lambda action: win.maybe_save(action, keep=True))
    panel.error.connect(win.show_error)
    dock = QtWidgets.QDockWidget(tr("Lessons"), win)
    dock.setObjectName("dock-lessons")
    scroll = QtWidgets.QScrollArea()
    scroll.setWidgetResizable(True)
    scroll.setHorizontalScrollBarPolicy(QtCore.Qt.ScrollBarPolicy.ScrollBarAlwaysOff)
    scroll.setWidget(panel)
    dock.setWidget(scroll)
    right = QtCore.Qt.DockWidgetArea.RightDockWidgetArea
    win.addDockWidget(right, dock)
    beside = win.docks.get("Transform")
    if beside is not None and not beside.isFloating():
        win.tabifyDockWidget(beside, dock)
    dock.show()
    dock.raise_()
    _make_room(win, dock)
    QtCore.QTimer.singleShot(0, lambda: _make_room(win, dock))  # again once laid out
    win.lessons, win.lessons_dock = panel, dock
    win.panels.append(panel)
    return panel

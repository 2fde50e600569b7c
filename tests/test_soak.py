"""A long GUI session under Xvfb: many random actions, no exception, bounded memory and shaders.

Actions go through the real widgets (spin boxes, combo boxes, check boxes, slider drags),
the normals arrows, the shader snippet editor, the Edit menu (undo, redo) and the File
functions (open good and bad scene files, save, save over a broken file), with a render of
the 3D view after each; Qt's events run every 5 actions and every view and panel catches
up every 25. pytest-qt fails the test on any
exception raised inside a Qt slot. Checked at the end:

- the resident memory grew by at most 25 KB per action after the warm-up (45 MB for the
  1,800 measured actions of the default run): a leak of 50 KB per action (90 MB) fails it,
  while the measured growth is +1.4 to +9 MB;
- exactly one shader program per distinct (view, shader source) pair: a program compiled
  twice for the same source (a rebuild) fails it (switching model, interpolation, terms...
  never compiles a new program: they are uniforms);
- a file that failed to open left the last good scene in place; a broken file was never
  overwritten by a save; every saved file loads back as the scene that was saved.

``VISLIGHT_SOAK_ACTIONS`` sets the number of actions (2000 by default).
Memory is read after ``malloc_trim(0)``: without it, glibc keeps the pages of a large
temporary allocation (measured here: a 263k-triangle shape with its normals arrows took
121 MB once), and the figure showed that one peak (+93 to +125 MB whether the session had
1,000 or 3,000 actions), not a leak; trimmed, the same sessions grew by 6 and 9 MB.
"""

from __future__ import annotations

import hashlib
import os
import random
from pathlib import Path

import pytest

pytestmark = [pytest.mark.gui, pytest.mark.slow]

HERE = Path(__file__).parent
GOOD_SCENES = sorted((HERE.parent / "data" / "scenes").glob("*.toml"))
BAD_SCENES = sorted((HERE / "bad_input" / "scenes").glob("*.toml"))


def _fails_to_load(path: Path) -> bool:
    from vislight.core.errors import SceneError
    from vislight.scene import load_scene

    try:
        load_scene(path)
    except SceneError:
        return True
    return False


#: bad files the GUI's File > Open must refuse: those the loader rejects, and bad meshes
#: (the scene-level checks of ``vislight.rendering.preflight`` are not called by the GUI yet)
BAD_FOR_GUI = [p for p in BAD_SCENES if p.name.startswith("mesh_") or _fails_to_load(p)]
ACTIONS = int(os.environ.get("VISLIGHT_SOAK_ACTIONS", "2000"))
WARMUP = min(200, ACTIONS // 4)
#: the memory growth allowed per measured action: half of the 50 KB/action leak it must catch
LEAK_LIMIT_KB = 25.0
SOAK_SCENE = {
    "window": {"size": [320, 240]},
    "camera": {"position": [0.0, 0.0, 2.6]},
    "objects": [{"shape": "sphere", "resolution": 24}],
}


def rss_mb() -> float:
    """Resident memory of this process in MB (Linux), after returning freed heap to the OS.

    ``malloc_trim`` makes glibc give back the free pages it keeps after a large temporary
    allocation (a 260k-triangle mesh with its arrows is about 120 MB once), so the figure
    measures memory still in use, which is what a leak grows.
    """
    import ctypes

    try:
        ctypes.CDLL("libc.so.6").malloc_trim(0)
    except (OSError, AttributeError):
        pass
    with open("/proc/self/statm") as f:
        pages = int(f.read().split()[1])
    return pages * os.sysconf("SC_PAGE_SIZE") / 2**20


@pytest.fixture
def program_log(monkeypatch):
    """Record every shader program VTK draws with, and its source, for all views."""
    import vtk

    import vislight.rendering.shader as shader
    from vislight.rendering.shader import ShaderBuildCounter

    log = {"programs": set(), "sources": set(), "views": [], "names": set()}
    original = ShaderBuildCounter.watch
    install = shader.install_replacements

    def install_and_log(actor, extra_fragment="", program=None):
        install(actor, extra_fragment, program)
        log["names"].add(shader.installed(actor)[0])

    import vislight.rendering.scene_view as scene_view
    import vislight.rendering.snippets as snippets

    for module in (shader, scene_view, snippets):
        monkeypatch.setattr(module, "install_replacements", install_and_log)

    def watch(self, mapper):
        # one counter per SceneView, so per render window (GL context): programs are
        # compiled per context, so both are counted per view
        original(self, mapper)
        if self not in log["views"]:
            log["views"].append(self)  # kept alive: its id stays unique
        view = id(self)

        @vtk.calldata_type(vtk.VTK_OBJECT)
        def on_update(_caller, _event, program):
            if program is None:
                return
            src = program.GetVertexShader().GetSource() + "\0"
            src += program.GetFragmentShader().GetSource()
            log["programs"].add((view, program.GetAddressAsString("vtkShaderProgram")))
            log["sources"].add((view, hashlib.sha1(src.encode()).hexdigest()))

        mapper.AddObserver(vtk.vtkCommand.UpdateShaderEvent, on_update)

    monkeypatch.setattr(ShaderBuildCounter, "watch", watch)
    return log


class Session:
    """The random actions, each a method taking the random generator."""

    def __init__(self, win, tmp: Path, rng: random.Random):
        from vislight.scene import save_scene

        self.win, self.doc, self.tmp, self.rng = win, win.doc, tmp, rng
        self.counts: dict[str, int] = {}
        self.broken = tmp / "broken.toml"
        self.broken.write_text('[[objects]]\nshape = "sphear"\n')
        self.base = tmp / "base.toml"
        save_scene(self.doc.scene, self.base)

    # -- panels ---------------------------------------------------------------------------
    def material_color(self):
        m = self.win.material_panel
        box = self.rng.choice(m.colors[self.rng.choice(list(m.colors))].channels.boxes)
        box.setValue(round(self.rng.uniform(0.0, 1.0), 3))

    def shininess_drag(self):
        s = self.win.material_panel.shininess
        s.drag_started.emit()
        for _ in range(self.rng.randint(1, 4)):
            s.box.setValue(round(10 ** self.rng.uniform(0, 3.5), 1))
        s.drag_finished.emit()

    def preset(self):
        p = self.win.material_panel.preset
        p.setCurrentIndex(self.rng.randrange(p.count()))

    def shading_combo(self):
        s = self.win.shading_panel
        c = self.rng.choice([s.model, s.interpolation, s.normal_matrix])
        c.setCurrentIndex(self.rng.randrange(c.count()))

    def term_toggle(self):
        box = self.rng.choice(list(self.win.shading_panel.terms.values()))
        box.setChecked(not box.isChecked())

    def light_position(self):
        box = self.rng.choice(self.win.light_panel.position.boxes)
        box.setValue(round(self.rng.uniform(-4.0, 4.0), 2))

    def light_type(self):
        c = self.win.light_panel.type
        c.setCurrentIndex(self.rng.randrange(c.count()))

    def scale(self):
        box = self.rng.choice(self.win.transform_panel.scale.boxes)
        box.setValue(self.rng.choice([0.0, -1.0, 0.5, 1.0, 1.5, 3.0]))  # 0: rank 2, allowed

    def rotate(self):
        s = self.rng.choice(self.win.transform_panel.rotate)
        s.drag_started.emit()
        s.box.setValue(round(self.rng.uniform(-180, 180), 1))
        s.drag_finished.emit()

    def resolution(self):
        self.win.scene_panel.resolution.setValue(self.rng.choice([3, 8, 16, 24, 48]))

    def shape(self):
        c = self.win.scene_panel.shape
        names = [c.itemText(i) for i in range(c.count()) if c.itemText(i) != "mesh"]
        c.setCurrentText(self.rng.choice(names))

    # -- menus and files ----------------------------------------------------------------
    def undo(self):
        self.win.undo_action.trigger()

    def redo(self):
        self.win.redo_action.trigger()

    def open_bad(self):
        before = self.doc.scene
        path = self.rng.choice(BAD_FOR_GUI)
        self.win.statusBar().clearMessage()
        assert self.win.open_file(path) is False, path
        assert self.doc.scene is before, f"{path.name} replaced the last good scene"
        message = self.win.statusBar().currentMessage()
        assert message.startswith("error: ") and "\n" not in message, message

    def open_good(self):
        path = self.rng.choice([*GOOD_SCENES, self.base])
        assert self.win.open_file(path, ask=False), path  # the session's edits are throwaway

    def save(self):
        from vislight.scene import load_scene

        path = self.tmp / f"saved{self.rng.randrange(3)}.toml"
        assert self.win.save_file(path)
        assert load_scene(path) == self.doc.scene

    def save_over_broken(self):
        text = self.broken.read_text()
        assert self.win.save_file(self.broken) is False
        assert self.broken.read_text() == text

    GOOD_SNIPPETS = ("", "fragOutput0.rgb = vec3(1.0) - fragOutput0.rgb;",
                     "fragOutput0.rgb *= 0.5;")
    BAD_SNIPPETS = ("fragOutput0.rgb = nope;", "}", "float x = ;")

    def snippet(self):
        inspector = self.win.inspector
        if self.rng.random() < 0.5:
            assert inspector.apply_snippet(self.rng.choice(self.GOOD_SNIPPETS))
        else:
            good = inspector.good_snippet
            assert not inspector.apply_snippet(self.rng.choice(self.BAD_SNIPPETS))
            assert inspector.good_snippet == good

    def arrows(self):
        box = self.win.normals_panel.show_arrows
        if box.isEnabled():
            box.setChecked(not box.isChecked())

    WEIGHTS = {
        "material_color": 12, "shininess_drag": 8, "preset": 6, "shading_combo": 12,
        "term_toggle": 8, "light_position": 10, "light_type": 3, "scale": 6, "rotate": 6,
        "resolution": 5, "shape": 3, "undo": 8, "redo": 4, "open_bad": 3, "open_good": 2,
        "save": 2, "save_over_broken": 1, "snippet": 2, "arrows": 2,
    }

    def step(self):
        from PySide6 import QtWidgets

        name = self.rng.choices(list(self.WEIGHTS), weights=list(self.WEIGHTS.values()))[0]
        getattr(self, name)()
        self.counts[name] = self.counts.get(name, 0) + 1
        n = sum(self.counts.values())
        self.win.viewport.render_now()
        if n % 25 == 0:
            self.win.render_all()  # every view and panel (charts, readouts) catches up
        elif n % 5 == 0:
            QtWidgets.QApplication.processEvents()  # Qt paints; the charts redraw when idle


def test_long_session(gui_window, program_log, tmp_path, capsys):
    import gc

    win = gui_window(SOAK_SCENE, size=(900, 400))
    session = Session(win, tmp_path, random.Random(20261213))
    for _ in range(WARMUP):
        session.step()
    gc.collect()
    start = rss_mb()
    for _ in range(ACTIONS - WARMUP):
        session.step()
    gc.collect()
    growth = rss_mb() - start
    programs, sources = len(program_log["programs"]), len(program_log["sources"])
    views = len(program_log["views"])
    with capsys.disabled():
        print(f"\nsoak: {ACTIONS} actions, RSS {start:.0f} MB -> +{growth:.1f} MB, "
              f"{programs} shader programs for {sources} distinct (view, source) pairs in {views} "
              f"views; {session.counts}")
    assert sum(session.counts.values()) == ACTIONS
    assert min(session.counts.values()) > 0 and len(session.counts) == len(Session.WEIGHTS)
    limit = LEAK_LIMIT_KB * (ACTIONS - WARMUP) / 1024.0
    assert growth <= limit, (f"resident memory grew by {growth:.1f} MB over "
                             f"{ACTIONS - WARMUP} actions (allowed {limit:.0f} MB)")
    assert programs == sources > 0, f"{programs} programs for {sources} distinct sources"
    # at most every program installed (the four for any lights, and those written for the
    # models and lights the session drew) with each snippet the session applies, per view
    names = program_log["names"]
    assert {"phong", "phong_spot", "gouraud_flat", "gouraud_flat_spot"} <= names
    bound = len(names) * len(Session.GOOD_SNIPPETS) * views
    assert sources <= bound, f"{sources} shader sources in {views} views: rebuilds?"

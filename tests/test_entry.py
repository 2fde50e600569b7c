"""The ``vislight`` entry point: when ``run`` opens the GUI, and the GUI without a display."""

from __future__ import annotations

import pytest
from vislight_ui import main as entry


@pytest.mark.parametrize(
    ("argv", "display", "gui"),
    [
        (["run"], True, True),
        (["run", "data/scenes/default.toml"], True, True),
        (["run"], False, False),
        (["run", "--headless"], True, False),
        (["run", "-o", "out/x"], True, False),  # asking for files means the headless renders
        (["run", "--out=out/x"], True, False),
        (["render", "s.toml"], True, False),
    ],
)
def test_run_opens_the_gui_only_with_a_display_and_no_files_asked(argv, display, gui, monkeypatch):
    monkeypatch.setattr(entry, "has_display", lambda: display)
    assert entry.wants_gui(argv) is gui


def test_gui_without_a_display_is_one_line(monkeypatch, capfd):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert entry.main(["gui"]) == 2
    err = capfd.readouterr().err
    assert err.startswith("error: gui: no display") and err.count("\n") == 1


def test_gui_without_the_gui_extra_is_one_line_naming_it():
    """PySide6 (or pyvistaqt) missing: blocked on import in a fresh interpreter."""
    import subprocess
    import sys

    for blocked in ("PySide6", "pyvistaqt"):
        code = (
            "import sys, importlib.abc\n"
            "class Block(importlib.abc.MetaPathFinder):\n"
            "    def find_spec(self, name, path=None, target=None):\n"
            f"        if name.split('.')[0] == {blocked!r}:\n"
            "            raise ModuleNotFoundError(f'No module named {name!r}')\n"
            "sys.meta_path.insert(0, Block())\n"
            "sys.argv[0] = '/usr/bin/vislight'  # the console script (a program's import raises)\n"
            "from vislight_ui.main import main\n"
            "sys.exit(main(['gui']))\n"
        )
        res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                             timeout=120)
        assert res.returncode == 2, res.stderr
        assert res.stderr == (f"error: gui: the GUI needs {blocked}, which is not installed: "
                              'pip install "vislight[gui]"\n')

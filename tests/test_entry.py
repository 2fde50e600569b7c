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

"""Diagnostics go through logging: -v / -vv / VISLIGHT_LOG / VISLIGHT_TRACEBACK choose the level.

What a command prints on stdout (its result) does not change with the level; stderr gets
one line per record (``warning: ...``, ``info: ...``), and a bug's traceback only at DEBUG.
"""

from __future__ import annotations

import logging

import pytest

from vislight.core import log
from vislight.core.resources import SCENES_DIR

SCENE = SCENES_DIR / "three_spheres.toml"  # a scene with two regime warnings


@pytest.fixture
def fake_render(monkeypatch):
    """`vislight render` that loads and checks the scene as the real one does, draws nothing."""
    from vislight.cli import render
    from vislight.cli.common import scene_from_args

    def run(args):
        scene, path = scene_from_args(args)
        print(f"{path.name}: {len(scene.objects)} objects")  # the command's result
        return 0

    monkeypatch.setattr(render, "run", run)
    monkeypatch.delenv("VISLIGHT_TRACEBACK", raising=False)
    monkeypatch.delenv(log.ENV_LEVEL, raising=False)
    yield
    log.reset()


def _run(argv, capfd):
    from vislight_ui.main import main

    rc = main(argv)
    out, err = capfd.readouterr()
    return rc, out, err.splitlines()


def test_default_shows_warnings_not_info(fake_render, capfd, tmp_path):
    scene = tmp_path / "point.toml"
    scene.write_text('[light]\ntype = "point"\nposition = [2, 2, 3]\nspot_cutoff = 20\n')
    rc, out, err = _run(["render", str(scene)], capfd)
    assert rc == 0 and out == "point.toml: 1 objects\n"
    assert len(err) == 1 and err[0].startswith(f"warning: {scene}: [light].spot_cutoff: ignored")


@pytest.mark.parametrize("argv", [["-v", "render", str(SCENE)], ["render", str(SCENE), "-v"],
                                  ["render", "--verbose", str(SCENE)]])
def test_verbose_adds_what_is_read(fake_render, capfd, argv):
    rc, out, err = _run(argv, capfd)
    assert rc == 0 and out == "three_spheres.toml: 3 objects\n"  # stdout: the same result
    assert f"info: read {SCENE}: 3 object(s), 1 light(s)" in err
    assert not any(line.startswith("debug: ") for line in err)


def test_vv_and_the_environment(fake_render, capfd, monkeypatch):
    _, _, err = _run(["render", str(SCENE), "-vv"], capfd)
    assert any(line.startswith("debug: checked ") and line.endswith(" ms") for line in err)
    monkeypatch.setenv(log.ENV_LEVEL, "error")  # the environment beats -v: not even warnings
    _, _, err = _run(["render", str(SCENE), "-v"], capfd)
    assert err == []
    monkeypatch.delenv(log.ENV_LEVEL)
    monkeypatch.setenv(log.ENV_TRACEBACK, "1")  # the old switch: DEBUG
    _, _, err = _run(["render", str(SCENE)], capfd)
    assert any(line.startswith("debug: ") for line in err)


def test_a_file_name_with_a_newline_stays_one_line(tmp_path, capfd):
    import io

    out = io.StringIO()
    log.configure(0, stream=out)
    try:
        logging.getLogger("vislight.mesh").warning("%s: 2 open edges", "a\nerror: forged.stl")
    finally:
        log.reset()
    assert out.getvalue() == "warning: a error: forged.stl: 2 open edges\n"


def test_a_library_user_gets_pythons_logging(caplog):
    """No handler of ours without the command line: records propagate to the user's logging."""
    from vislight.rendering.preflight import load_checked

    with caplog.at_level(logging.INFO, logger="vislight"):
        load_checked(SCENE)
    assert any(r.name == "vislight.rendering.preflight" and "3 object(s)" in r.getMessage()
               for r in caplog.records)

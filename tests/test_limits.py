"""Usage errors on one line, and every count and size bounded with a one-line refusal.

Each refusal comes before any work: no render, no sweep, no output file.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from vislight.cli import limits

VISLIGHT = Path(sys.executable).parent / "vislight"
SCENE = '[window]\nsize = [64, 48]\n[[objects]]\nresolution = 12\n'


@pytest.fixture
def run(tmp_path, monkeypatch, capfd):
    """``vislight ARGS`` in this process; returns (exit code, stderr)."""
    from vislight_ui.main import main

    (tmp_path / "s.toml").write_text(SCENE)
    monkeypatch.chdir(tmp_path)

    def go(*args):
        capfd.readouterr()
        try:
            rc = main([str(a) for a in args])
        except SystemExit as exc:  # argparse leaves through SystemExit
            rc = exc.code
        return rc, capfd.readouterr().err

    return go


USAGE = [
    (["render", "s.toml", "--frames", "abc"],
     "error: --frames: invalid int value: 'abc' (see vislight render --help)"),
    (["render"], "error: vislight render: the following arguments are required: scene"),
    (["render", "s.toml", "--size", "-5x10"],
     "error: --size: expected WIDTHxHEIGHT in pixels, got '-5x10': a size cannot be negative"),
    (["bench", "--size", "-5x10"], "error: --size: expected WIDTHxHEIGHT in pixels"),
    (["render", "s.toml", "--size", "99999999999x5"], "error: --size: expected WIDTHxHEIGHT"),
    (["compare", "s.toml", "--band", "1.5"], "error: --band: invalid int value: '1.5'"),
    (["render", "s.toml", "--bogus"], "error: vislight: unrecognized arguments: --bogus"),
    (["nosuch"], "error: COMMAND: invalid choice: 'nosuch'"),
    (["bench", "--metric", "median"], "error: --metric: invalid choice: 'median'"),
    (["render", "s.toml", "--frames", "9" * 4000], "error: --frames: expected at most 10,000"),
    (["render", "s.toml", "--frames", "9" * 5000], "error: --frames: invalid int value: "),
]


@pytest.mark.parametrize(("argv", "start"), USAGE, ids=[" ".join(a)[:40] for a, _ in USAGE])
def test_usage_errors_are_one_line(run, argv, start):
    rc, err = run(*argv)
    assert rc == 2 and err.count("\n") == 1 and err.startswith(start), err
    assert len(err) < 400


def test_usage_errors_are_one_line_in_a_real_process(tmp_path):
    (tmp_path / "s.toml").write_text(SCENE)
    for args in (["render", "s.toml", "--frames", "abc"], ["render"]):
        r = subprocess.run([str(VISLIGHT), *args], cwd=tmp_path, capture_output=True,
                           text=True, timeout=60)
        assert r.returncode == 2 and r.stderr.count("\n") == 1 and r.stdout == "", r.stderr


COUNTS = [
    (["render", "s.toml", "--frames", str(10**9), "-o", "o.png"],
     "error: --frames: expected at most 10,000 frames"),
    (["render", "s.toml", "--frames", "10001"], "error: --frames: expected at most 10,000"),
    (["bench", "--frames", str(10**9), "-o", "b"], "error: --frames: expected at most 1,000"),
    (["compare", "s.toml", "--band", str(10**9), "--heatmap", "h.png"],
     "error: --band: expected at most 4,096 pixels"),
    (["bench", "--tolerance", "1e9", "-o", "b"], "error: --tolerance: expected at most 255"),
    (["bench", "--tolerance", "inf", "-o", "b"], "error: --tolerance: expected at most 255"),
    (["bench", "--size", "9000x10", "-o", "b"], "error: --size: expected 16..8192"),
]


@pytest.mark.parametrize(("argv", "start"), COUNTS, ids=[" ".join(a)[:40] for a, _ in COUNTS])
def test_counts_past_their_limit_are_refused_before_any_work(run, tmp_path, argv, start):
    t0 = time.perf_counter()
    rc, err = run(*argv)
    assert rc == 2 and err.count("\n") == 1 and err.startswith(start), err
    assert time.perf_counter() - t0 < 20
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.toml"]


@pytest.mark.render
def test_the_limits_themselves_are_accepted(run, tmp_path):
    # the largest band is fine (and quick: erosion stops once nothing is left)
    t0 = time.perf_counter()
    rc, err = run("compare", "s.toml", "--no-terms", "--band", str(limits.BAND_PIXELS[1]))
    assert rc == 0 and "no pixel is covered" in err
    assert time.perf_counter() - t0 < 30


def test_memory_is_estimated_before_allocating(run, tmp_path, monkeypatch):
    monkeypatch.setenv(limits.MEMORY_ENV, str(200 * 2**20))
    rc, err = run("render", "s.toml", "--size", "800x600", "-o", "x.png")
    assert rc == 2 and err.count("\n") == 1
    assert err.startswith("error: --size: 800x600 needs about 372 MB of memory for the render, "
                          "but 200 MB is available"), err
    rc, err = run("bench", "--size", "8192x8192", "-o", "b")
    assert rc == 2 and "8192x8192 needs about 21.6 GB" in err and "reference" in err
    (tmp_path / "big.toml").write_text(SCENE.replace("[64, 48]", "[4000, 3000]"))
    rc, err = run("compare", "big.toml")
    assert rc == 2 and err.startswith("error: big.toml: [window].size: 4000x3000 needs"), err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["big.toml", "s.toml"]


def test_the_estimate_follows_the_measured_figures():
    # measured: vislight render 8192x8192 peaked at 3.06 GB; compare 1600x1200 at 0.86 GB
    assert 3.0 * 2**30 < limits.estimate_bytes((8192, 8192), reference=False) < 3.8 * 2**30
    assert 0.8 * 2**30 < limits.estimate_bytes((1600, 1200), reference=True) < 1.2 * 2**30
    more = limits.estimate_bytes((800, 600), reference=False, multisamples=8)
    assert more - limits.estimate_bytes((800, 600), reference=False) == 8 * 8 * 800 * 600


def test_available_memory_is_read_from_the_system(monkeypatch):
    monkeypatch.delenv(limits.MEMORY_ENV, raising=False)
    have = limits.available_memory()
    if not os.path.exists("/proc/meminfo"):
        pytest.skip("no /proc/meminfo")
    assert have is not None and 2**20 < have

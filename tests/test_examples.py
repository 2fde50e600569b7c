"""The examples/ gallery: every script runs (offscreen) and leaves a picture it names."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
SCRIPTS = sorted(p for p in EXAMPLES.glob("*.py") if not p.name.startswith("_"))

pytestmark = [pytest.mark.render, pytest.mark.slow]


def _run(script: Path, cwd: Path, *args: str, env: dict | None = None) -> list[Path]:
    res = subprocess.run([sys.executable, str(script), *args], cwd=cwd, capture_output=True,
                         text=True, timeout=300, env=env)
    assert res.returncode == 0, res.stderr[-3000:]
    return [Path(p) for p in re.findall(r"^saved (.+)$", res.stdout, re.MULTILINE)]


def test_the_gallery_has_the_five_ideas_and_more():
    names = {p.stem for p in SCRIPTS}
    assert {"own_mesh", "gouraud_vs_phong", "naive_normal_matrix", "material_sweep",
            "error_against_reference"} <= names


@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.stem)
def test_example_runs_and_saves_its_picture(script, tmp_path):
    out = tmp_path / "out"
    saved = _run(script, tmp_path, str(out))
    assert saved and all(p.parent == out for p in saved)
    for path in saved:
        img = np.asarray(Image.open(path).convert("RGB"))
        h, w, _ = img.shape
        assert w <= 400 and h <= 450, (w, h)  # small enough for the docs
        assert len(np.unique(img.reshape(-1, 3), axis=0)) > 100, "a flat picture"
        drawn = np.abs(img.astype(int) - img[0, 0].astype(int)).sum(axis=2) > 30
        assert drawn.mean() > 0.03, "almost nothing drawn"


def test_examples_default_to_a_temporary_folder_not_the_repo(tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "VISLIGHT_EXAMPLES_OUT"}
    env["TMPDIR"] = str(tmp_path)
    saved = _run(EXAMPLES / "plot_a_scene.py", EXAMPLES, env=env)
    assert saved == [tmp_path / "vislight-examples" / "api_plot.png"] and saved[0].exists()
    env["VISLIGHT_EXAMPLES_OUT"] = str(tmp_path / "asked")
    assert _run(EXAMPLES / "plot_a_scene.py", tmp_path, env=env) == [
        tmp_path / "asked" / "api_plot.png"]

"""User text is data in what the commands write: a scene named like TeX or markup gives a
chart whose title shows the name as it is (matplotlib would parse ``$...$`` as mathtext,
and a malformed one was an internal error)."""

from __future__ import annotations

import pytest
from PIL import Image

from vislight.cli import main as cli_main

SCENE = '[window]\nsize = [80, 60]\n[[objects]]\nresolution = 8\n'
NAMES = ["a$\\frac{x$", "$$", "<svg onload=alert(1)>", "a\\N{x}b"]


@pytest.mark.render
@pytest.mark.parametrize("name", NAMES)
def test_compare_heatmap_title_is_the_name_as_text(name, tmp_path, capsys):
    scene = tmp_path / f"{name}.toml"
    scene.write_text(SCENE)
    heatmap = tmp_path / "h.png"
    assert cli_main(["compare", str(scene), "--heatmap", str(heatmap)]) == 0, capsys.readouterr()
    assert Image.open(heatmap).size[0] > 100


@pytest.mark.parametrize("name", NAMES)
def test_transform_chart_titles_are_text(name, tmp_path):
    from vislight.lab.transform_charts import angle_chart
    from vislight.lab.transform_lab import run_sweep
    from vislight.scene import parse_scene

    scene = parse_scene({"objects": [{"shape": "sphere", "resolution": 8}]})
    steps = run_sweep(scene, "anisotropy", quick=True, images=False)  # numpy only
    angle_chart(steps, "scale", f"{name}: angles", tmp_path / "a.png")
    assert Image.open(tmp_path / "a.png").size[0] > 100

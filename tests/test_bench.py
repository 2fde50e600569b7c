"""The bench sweep: rows, files and charts on a tiny configuration."""

from __future__ import annotations

import csv
import json

import pytest

from vislight.cli import main
from vislight.lab.bench import COLUMNS, BenchConfig, coarsest_meeting, run_bench, write_results
from vislight.lab.bench_charts import pareto_front, write_charts


@pytest.fixture(scope="module")
def tiny():
    cfg = BenchConfig(shapes=("sphere", "ellipsoid"), interpolations=("flat", "fragment"),
                      models=("phong",), resolutions=(8, 64), shininess=(10.0, 200.0),
                      failure_shininess=(10.0, 200.0), failure_resolutions=(8, 32, 128),
                      size=(160, 120), frames=2)
    ticks = []
    result = run_bench(cfg, progress=lambda: ticks.append(1))
    return cfg, result, ticks


@pytest.mark.render
def test_rows_cover_the_sweep_and_errors_fall(tiny):
    cfg, result, ticks = tiny
    main_rows = [r for r in result.rows if r["sweep"] == "main"]
    assert len(main_rows) == 2 * 2 * 1 * 2 * 2
    assert len(ticks) == cfg.points()
    for r in result.rows:
        assert set(COLUMNS) <= set(r)
        assert r["triangles"] > 0 and r["median_frame_ms"] > 0 and r["pixels"] > 500
    by = {(r["shape"], r["interpolation"], r["resolution"], r["shininess"]): r
          for r in main_rows}
    for shape in ("sphere", "ellipsoid"):
        coarse = by[(shape, "fragment", 8, 10.0)]
        fine = by[(shape, "fragment", 64, 10.0)]
        assert fine["error_mean"] < coarse["error_mean"]
        assert fine["triangles"] > 10 * coarse["triangles"]
        assert by[(shape, "flat", 64, 200.0)]["error_max"] > fine["error_max"]
    assert result.versions["renderer"]  # the OpenGL renderer string
    assert result.versions["vtk"].count(".") >= 1


@pytest.mark.render
def test_failure_sweep_stops_at_the_first_resolution_that_meets(tiny):
    cfg, result, _ = tiny
    table = coarsest_meeting(result.rows, cfg.tolerance, cfg.metric)
    assert table["fragment"][10.0] is not None
    assert table["fragment"][10.0] <= 128
    frag = [r for r in result.rows if r["sweep"] == "failure"
            and r["interpolation"] == "fragment" and r["shininess"] == 10.0]
    assert frag[-1]["resolution"] == table["fragment"][10.0]
    assert all(r[f"error_{cfg.metric}"] > cfg.tolerance for r in frag[:-1])
    assert table["flat"][200.0] is None  # flat never meets max <= 8/255 on a highlight


@pytest.mark.render
def test_files_and_charts(tiny, tmp_path):
    _, result, _ = tiny
    files = write_results(result, tmp_path)
    files.update(write_charts(result, tmp_path))
    with open(files["csv"], newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(result.rows)
    assert rows[0]["renderer"] == result.versions["renderer"]
    for c in ("shape", "model", "interpolation", "resolution", "shininess", "triangles",
              "first_frame_ms", "median_frame_ms", "error_mean", "error_p99", "error_max"):
        assert c in rows[0]
    doc = json.loads(open(files["json"]).read())
    assert doc["versions"]["vtk"] and len(doc["rows"]) == len(result.rows)
    assert "failure_map" in doc
    from PIL import Image

    for key in ("error_vs_time", "error_vs_time_narrow", "error_vs_triangles",
                "failure_map"):
        im = Image.open(files[key])
        assert im.format == "PNG" and im.size[0] > 400


def test_pareto_front():
    pts = [(1.0, 9.0), (2.0, 3.0), (2.5, 5.0), (3.0, 3.0), (4.0, 1.0), (5.0, 2.0)]
    assert pareto_front(pts) == [(1.0, 9.0), (2.0, 3.0), (4.0, 1.0)]


@pytest.mark.parametrize("argv", [["--size", "12xq"], ["--frames", "1"],
                                  ["--tolerance", "0"]])
def test_cli_bad_arguments_exit_2(argv, tmp_path, capsys):
    assert main(["bench", "-o", str(tmp_path), *argv]) == 2
    assert capsys.readouterr().err.startswith("error: ")


@pytest.mark.render
def test_charts_plot_the_sweep_data(tiny, tmp_path, monkeypatch):
    """The charts' artists hold the sweep's numbers (not only a PNG file)."""
    import numpy as np

    from vislight.lab import bench_charts

    figs = {}

    def keep(fig, path):
        figs[path.stem] = fig
        fig.savefig(path, format="png", dpi=40)
        return str(path)

    monkeypatch.setattr(bench_charts, "_save", keep)
    monkeypatch.setattr(bench_charts._plt(), "close", lambda fig: None)
    _, result, _ = tiny
    write_charts(result, tmp_path)
    main_rows = [r for r in result.rows if r["sweep"] == "main"]
    # error against time: a panel per shape, a line per interpolation through the
    # resolutions (the rows' frame time and error), the tolerance, auto's choice marked
    for key, shin, metric, tol in (("error_vs_time", 10.0, "mean", 1.0),
                                   ("error_vs_time_narrow", 200.0, "max", 8.0)):
        fig = figs[key]
        panels = {ax.get_title(): ax for ax in fig.axes if ax.get_visible()}
        assert set(panels) == {"sphere", "ellipsoid"}
        legend = [t.get_text() for t in fig.legends[0].get_texts()]
        assert f"tolerance {tol:g}/255" in legend and any("Pareto" in t for t in legend)
        for shape, ax in panels.items():
            lines = {ln.get_label(): ln for ln in ax.get_lines()
                     if not ln.get_label().startswith("_")}
            assert set(lines) == {"flat", "fragment"}
            for interp, ln in lines.items():
                sel = sorted((r for r in main_rows if r["shape"] == shape
                              and r["interpolation"] == interp and r["shininess"] == shin),
                             key=lambda r: r["resolution"])
                want = [(r["median_frame_ms"], max(bench_charts.FLOOR, r[f"error_{metric}"]))
                        for r in sel]
                assert np.allclose(np.column_stack(ln.get_data()), want), (key, shape, interp)
            assert any(np.allclose(ln.get_ydata(), tol) for ln in ax.get_lines())
            texts = [t.get_text() for t in ax.texts]
            autos = [r for r in result.rows if r["sweep"] == "auto" and r["shape"] == shape
                     and r["shininess"] == shin]
            assert len(autos) == 2 and all(r["auto_met"] in (True, False) for r in autos)
            assert any(t == f"auto {autos[0]['resolution']}" for t in texts), texts
            # the Pareto points are labelled with their settings
            assert any(t.startswith(("flat ", "fragment ")) and "tris" in t for t in texts)
    # error against triangles: the triangle counts of the rows
    ax = figs["error_vs_triangles"].axes[0]
    xs = sorted(float(x) for c in ax.collections for x in np.asarray(c.get_offsets())[:, 0])
    assert xs == sorted(float(r["triangles"]) for r in main_rows)
    # failure map: flat never meets the tolerance at shininess 200 (drawn above the ladder)
    ax = figs["failure_map"].axes[0]
    lines = {ln.get_label(): ln for ln in ax.get_lines() if not ln.get_label().startswith("_")}
    flat = dict(zip(lines["flat"].get_xdata(), lines["flat"].get_ydata()))
    assert flat[200.0] > 128  # "never": above the top of the ladder (128 segments)
    frag = dict(zip(lines["fragment"].get_xdata(), lines["fragment"].get_ydata()))
    assert frag[10.0] in (8, 32, 128) and frag[10.0] <= frag[200.0]

"""Notebooks (issue 24, section 6): which ways of showing a plotter keep vislight's lighting.

A static picture and trame's server-side rendering are VTK's render of the scene, through
our shaders; vtk.js (``export_html``, ``export_vtksz``, the ``client`` and ``html`` notebook
backends) redraws the scene in the browser with its own lighting, so a plotter with lit
actors warns once. examples/notebook.ipynb is run end to end through a Jupyter kernel.
"""

from __future__ import annotations

import ast
import base64
import io
import warnings
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import vislight as vl

pytestmark = pytest.mark.render

REPO = Path(__file__).resolve().parent.parent
NOTEBOOK = REPO / "examples" / "notebook.ipynb"


def _plotter(**kwargs):
    import pyvista as pv

    return pv.Plotter(off_screen=True, window_size=[200, 160], **kwargs)


def _sphere():
    import pyvista as pv

    return pv.Sphere(theta_resolution=48, phi_resolution=48)


def _ours(caught) -> list[str]:
    return [str(w.message) for w in caught
            if w.category is UserWarning and "vtk.js" in str(w.message)]


# -- vtk.js drops our shaders: warned, once, for lit plotters only -----------------------------
def test_export_html_of_a_lit_plotter_warns_once_naming_the_lost_lighting(tmp_path):
    import pyvista as pv

    before = (pv.Plotter.export_html, pv.Plotter.export_vtksz, pv.Plotter.show)
    pl = _plotter()
    vl.add_lit_mesh(pl, _sphere(), preset="gold")
    vl.add_lit_mesh(pl, _sphere().translate((2, 0, 0)), model="lambert")
    for attempt in range(2):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            try:  # without trame-pyvista pyvista then refuses (ImportError); with it, exports
                pl.export_html(tmp_path / "scene.html")
            except ImportError:
                pass
        ours = _ours(caught)
        if attempt == 0:
            assert len(ours) == 1, [str(w.message) for w in caught]
            assert ours[0].startswith("plotter.export_html: vtk.js draws this scene")
            assert "vislight's lighting of 2 actor(s)" in ours[0]
            assert "jupyter_backend='static'" in ours[0] and "\n" not in ours[0]
            assert caught[0].filename == __file__  # the warning names the user's line
        else:
            assert ours == []  # once per plotter
    # pyvista's classes are untouched: the hooks are this plotter's own
    assert (pv.Plotter.export_html, pv.Plotter.export_vtksz, pv.Plotter.show) == before
    pl.close()


def test_plain_and_unlit_plotters_are_left_alone(tmp_path):
    plain = _plotter()
    plain.add_mesh(_sphere())
    assert not {"export_html", "export_vtksz", "show"} & set(plain.__dict__)
    pl = _plotter()
    lit = vl.add_lit_mesh(pl, _sphere())
    lit.remove()  # VTK's own lighting again: nothing is lost in a browser
    for p in (plain, pl):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            for export in (p.export_html, p.export_vtksz):
                try:
                    export(tmp_path / "x")
                except ImportError:
                    pass
        assert _ours(caught) == []
        p.close()


@pytest.mark.parametrize("backend", ["html", "client", "static"])
def test_a_vtkjs_notebook_backend_warns_and_static_does_not(backend):
    pl = _plotter(notebook=True)
    vl.add_lit_mesh(pl, _sphere(), preset="gold")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        # without trame pyvista falls back to a static picture (and says so)
        pl.show(jupyter_backend=backend, return_viewer=True)
    ours = _ours(caught)
    if backend == "static":
        assert ours == []
    else:
        assert len(ours) == 1 and ours[0].startswith(
            f"plotter.show(jupyter_backend={backend!r}): vtk.js"), ours


def test_trames_server_side_rendering_streams_our_lighting():
    """trame's server-side views (jupyter_backend='server') send the JPEG that trame-vtk's
    image delivery gets from vtkWebApplication.StillRenderToBuffer on the plotter's render
    window: the same call here, against our screenshot and against VTK's own lighting."""
    from vtkmodules.vtkWebCore import vtkWebApplication

    pl = _plotter()
    lit = vl.add_lit_mesh(pl, _sphere(), model="blinn-phong", preset="gold")
    pl.render()
    ours = np.asarray(pl.screenshot(return_img=True)).astype(int)
    app = vtkWebApplication()
    app.SetImageEncoding(0)  # JPEG bytes, as trame-vtk asks
    jpeg = app.StillRenderToBuffer(pl.render_window, 0, 100)
    streamed = np.asarray(Image.open(io.BytesIO(memoryview(jpeg).tobytes())).convert("RGB"))
    streamed = streamed.astype(int)
    lit.remove()
    pl.render()
    vtk_own = np.asarray(pl.screenshot(return_img=True)).astype(int)
    pl.close()
    assert streamed.shape == ours.shape
    off = np.abs(streamed - ours).max(axis=2)
    own = np.abs(streamed - vtk_own).max(axis=2)
    print(f"streamed vs ours: mean {off.mean():.2f}, median {np.median(off)}; "
          f"vs VTK's own: mean {own.mean():.2f}")
    assert off.mean() < 1.5 and np.median(off) <= 1  # JPEG's error (its edges)
    assert own.mean() > 8 * off.mean()  # gold Blinn-Phong is not VTK's lighting


# -- examples/notebook.ipynb, end to end --------------------------------------------------------
def _cells_in_process(nb) -> np.ndarray:
    """Run the notebook's code here: the picture its last ``pl.show(...)`` displays.

    Outside a kernel pyvista's ``show`` hands back what it would display when asked
    (``return_viewer=True``, added to that call): the static backend's PIL image.
    """
    namespace: dict = {}
    value = None
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        tree = ast.parse(cell.source)
        last = tree.body.pop() if tree.body and isinstance(tree.body[-1], ast.Expr) else None
        exec(compile(tree, "<cell>", "exec"), namespace)
        if last is not None:
            call = last.value
            if isinstance(call, ast.Call) and getattr(call.func, "attr", "") == "show":
                call.keywords.append(ast.keyword("return_viewer", ast.Constant(True)))
            expr = ast.fix_missing_locations(ast.Expression(call))
            value = eval(compile(expr, "<cell>", "eval"), namespace)
    return np.asarray(value.convert("RGB")).astype(int)


@pytest.mark.slow
def test_the_example_notebook_runs_and_shows_our_lighting(tmp_path):
    import nbformat
    import pyvista as pv
    from nbclient import NotebookClient
    from pyvista import examples

    nb = nbformat.read(NOTEBOOK, as_version=4)
    assert all(not c.get("outputs") for c in nb.cells if c.cell_type == "code"), \
        "the notebook is kept without outputs"
    ran = nbformat.read(NOTEBOOK, as_version=4)
    NotebookClient(ran, timeout=300, kernel_name="python3",
                   resources={"metadata": {"path": str(tmp_path)}}).execute()
    errors = [o for c in ran.cells for o in c.get("outputs", []) if o.output_type == "error"]
    assert not errors, errors
    pngs = [o["data"]["image/png"] for c in ran.cells for o in c.get("outputs", [])
            if "image/png" in o.get("data", {})]
    assert len(pngs) == 1, "the last cell shows one picture"
    image = np.asarray(Image.open(io.BytesIO(base64.b64decode(pngs[0]))).convert("RGB"))
    assert image.shape == (300, 400, 3)
    # lit, not flat: many colours, and highlights (ks): bluer than any colour of viridis
    # (at most 0.56 blue) lit by ka + kd = 1 can be
    mesh = np.abs(image.astype(int) - image[0, 0].astype(int)).sum(axis=2) > 30
    assert mesh.mean() > 0.2 and len(np.unique(image[mesh], axis=0)) > 1000
    assert (image[mesh][:, 2] > 180).sum() > 100
    # the kernel's picture is the one vislight draws here from the same cells ...
    here = _cells_in_process(nb)
    assert here.shape == image.shape
    assert np.abs(here - image).max(axis=2).mean() < 0.5
    # ... and not VTK's own lighting of the same data (what a vtk.js view would light)
    pl = pv.Plotter(off_screen=True, window_size=[400, 300])
    pl.add_mesh(examples.load_random_hills(), scalars="Elevation", cmap="viridis",
                smooth_shading=True)
    vtk_own = np.asarray(pl.screenshot(return_img=True)).astype(int)
    pl.close()
    same, other = np.abs(here - image).max(axis=2), np.abs(vtk_own - image).max(axis=2)[mesh]
    print(f"kernel vs here: mean {same.mean():.3f}, max {same.max()}; "
          f"vs VTK's own lighting on the mesh: mean {other.mean():.1f}")
    assert other.mean() > 5

"""The API as a type checker sees it: py.typed, the real signatures behind the lazy names,
Literal types for the lighting's choices, and mypy on examples/ (issue 24, section 5)."""

from __future__ import annotations

import ast
import os
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent


def _type_checking_names(path: Path) -> set[str]:
    """The names a module imports under ``if TYPE_CHECKING:`` (as type checkers see them)."""
    names = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.If) and isinstance(node.test, ast.Name) \
                and node.test.id == "TYPE_CHECKING":
            for stmt in node.body:
                if isinstance(stmt, ast.ImportFrom):
                    names |= {a.asname or a.name for a in stmt.names}
    return names


def test_py_typed_is_shipped_as_package_data():
    assert (REPO / "vislight" / "py.typed").is_file()
    data = tomllib.loads((REPO / "pyproject.toml").read_text())["tool"]["setuptools"]["package-data"]
    assert "py.typed" in data["vislight"]


def test_type_checkers_see_every_lazy_name():
    """vislight's names come from a PEP 562 __getattr__ at run time (Any to mypy): the
    TYPE_CHECKING imports must name each one, in vislight and in vislight.api."""
    import vislight
    import vislight.api

    assert _type_checking_names(REPO / "vislight" / "__init__.py") == {
        *vislight.API_NAMES, "__version__"}
    assert _type_checking_names(REPO / "vislight" / "api" / "__init__.py") == set(
        vislight.api.__all__)


def test_the_lighting_choices_are_the_schemas_literals():
    import typing

    from vislight.api.lighting import add_lit_mesh, apply_lighting
    from vislight.scene.schema import (
        INTERPOLATIONS,
        MODELS,
        NORMAL_MATRICES,
        InterpolationName,
        ModelName,
        NormalMatrixName,
        Shading,
    )

    assert typing.get_args(ModelName) == MODELS == ("lambert", "phong", "blinn-phong", "lecture")
    assert typing.get_args(InterpolationName) == INTERPOLATIONS
    assert typing.get_args(NormalMatrixName) == NORMAL_MATRICES
    import pyvista as pv  # the plotter's annotation (imported for type checkers only)

    hints = typing.get_type_hints(apply_lighting, localns={"pv": pv})
    assert hints["model"] == ModelName and hints["interpolation"] == InterpolationName
    assert hints["normal_matrix"] == NormalMatrixName and hints["plotter"] is pv.BasePlotter
    hints = typing.get_type_hints(add_lit_mesh, localns={"pv": pv})
    assert hints["interpolation"] == InterpolationName | None and hints["model"] == ModelName
    assert typing.get_type_hints(Shading)["model"] == ModelName  # one list, the schema's


def _mypy(*args: str, cache: Path) -> subprocess.CompletedProcess:
    """mypy from the checkout (pyproject's [tool.mypy]: vislight's own errors silenced)."""
    env = {k: v for k, v in os.environ.items() if k != "MYPYPATH"}
    return subprocess.run([sys.executable, "-m", "mypy", "--cache-dir", str(cache),
                           "--no-error-summary", "--hide-error-context", *args],
                          cwd=REPO, env=env, capture_output=True, text=True, timeout=600)


@pytest.fixture(scope="module")
def mypy_cache(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("mypy_cache")


@pytest.mark.slow
def test_mypy_passes_on_the_examples(mypy_cache):
    res = _mypy(cache=mypy_cache)  # files = ["examples"]
    assert res.returncode == 0, res.stdout + res.stderr
    assert "error" not in res.stdout, res.stdout


SNIPPET = '''\
import pyvista as pv

import vislight as vl

pl = pv.Plotter(off_screen=True)
reveal_type(vl.add_lit_mesh)
reveal_type(vl.apply_lighting)
reveal_type(vl.examples.materials)
reveal_type(vl.render)
reveal_type(vl.__version__)
vl.add_lit_mesh(pl, pv.Sphere(), model="phongg")
vl.add_lit_mesh(pl, pv.Sphere(), interpolation="gouraud")
vl.apply_lighting(pl.add_mesh(pv.Sphere()), pl, normal_matrix="naive")
vl.add_lit_mesg(pl, pv.Sphere())
vl.load_scene(42)
lit = vl.add_lit_mesh(pl, pv.Sphere(), model="blinn-phong", interpolation="vertex")
reveal_type(lit)
reveal_type(lit.model)
reveal_type(lit.kd)
lit.kd = [1.0, 0.0, 0.0]
lit.ka = "red"
lit.shininess = 40.0
for mode in ["flat", "vertex"]:
    lit.interpolation = mode
'''


@pytest.mark.slow
def test_mypy_sees_the_signatures_and_flags_a_bad_literal(tmp_path, mypy_cache):
    """With vl.add_lit_mesh as Any (a lazy __getattr__ only), every line below passes."""
    snippet = tmp_path / "user_code.py"
    snippet.write_text(SNIPPET)
    res = _mypy(str(snippet), cache=mypy_cache)
    out = res.stdout
    assert res.returncode == 1, out + res.stderr
    by_line: dict[int, list[str]] = {}
    for m in re.finditer(r"user_code\.py:(\d+): (?:error|note): (.*)", out):
        by_line.setdefault(int(m.group(1)), []).append(m.group(2))
    revealed = {n: " ".join(v) for n, v in by_line.items() if "Revealed type" in " ".join(v)}
    assert "Literal['blinn-phong']" in revealed[6] and "Literal['vertex']" in revealed[6]
    assert "normal_matrix: Literal['inverse-transpose'] | Literal['model']" in revealed[7]
    assert revealed[8].endswith('"def () -> list[str]"')
    assert "-> numpy.ndarray" in revealed[9] and revealed[10].endswith('"str"')
    assert "vislight.api.lighting.LitActor" in revealed[17]
    # the handle's attributes are typed too: the choices as the schema's literals
    assert "Literal['lambert']" in revealed[18] and "Literal['lecture']" in revealed[18]
    assert revealed[19].endswith('"tuple[float, float, float]"')
    assert not any(text.endswith('"Any"') for text in revealed.values()), revealed
    errors = {n: " ".join(v) for n, v in by_line.items() if n not in revealed}
    # 20-24 are fine: the attributes take what the user has (a str from a list too; a
    # wrong one is the run-time ValueError that names the choices)
    assert set(errors) == {11, 12, 13, 14, 15}, out
    assert 'Argument "model" to "add_lit_mesh" has incompatible type "Literal[\'phongg\']"' in errors[11]
    assert "Literal['gouraud']" in errors[12] and "Literal['naive']" in errors[13]
    assert 'has no attribute "add_lit_mesg"' in errors[14]
    assert '"load_scene" has incompatible type "int"' in errors[15]

"""The package as a user installs it: the wheel's files, its dependencies, and a wheel
installed away from the repository rendering every shipped scene."""

from __future__ import annotations

import ast
import os
import re
import shutil
import subprocess
import sys
import tomllib
import zipfile
from importlib.metadata import packages_distributions
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

REPO = Path(__file__).resolve().parent.parent
PYPROJECT = tomllib.loads((REPO / "pyproject.toml").read_text())


def _norm(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def _requirement_names(reqs: list[str]) -> set[str]:
    return {_norm(re.split(r"[<>=!~;\[ ]", r, maxsplit=1)[0]) for r in reqs}


def _imported_distributions(folder: Path) -> set[str]:
    """The distributions whose modules the .py files under ``folder`` import (absolute imports)."""
    dists = packages_distributions()
    out = set()
    for f in folder.rglob("*.py"):
        for node in ast.walk(ast.parse(f.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                names = [node.module]
            else:
                continue
            for name in names:
                top = name.split(".")[0]
                if top in sys.stdlib_module_names or top in ("vislight", "vislight_ui"):
                    continue
                assert top in dists, f"{f}: imports {top}, which no installed distribution provides"
                out.update(_norm(d) for d in dists[top])
    return out


def test_declared_dependencies_are_exactly_the_imported_ones():
    project = PYPROJECT["project"]
    core = _requirement_names(project["dependencies"])
    gui = _requirement_names(project["optional-dependencies"]["gui"])
    assert _imported_distributions(REPO / "vislight") == core
    assert _imported_distributions(REPO / "ui") - core == gui


# -- the wheel ----------------------------------------------------------------------------------
def _source_copy(dest: Path) -> Path:
    """The files git tracks (or would: untracked, not ignored), copied; links kept as links."""
    try:
        listed = subprocess.run(
            ["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
            cwd=REPO, capture_output=True, check=True).stdout.decode().split("\0")
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout: cannot tell the source files")
    for rel in filter(None, listed):
        src = REPO / rel
        if not os.path.lexists(src):
            continue  # deleted in the work tree
        target = dest / rel
        target.parent.mkdir(parents=True, exist_ok=True)
        if src.is_symlink():
            os.symlink(os.readlink(src), target)
        else:
            shutil.copy2(src, target)
    return dest


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> tuple[Path, str]:
    """Build the wheel from a clean copy of the source (no build/ leftovers); its build log."""
    src = _source_copy(tmp_path_factory.mktemp("src"))
    dist = tmp_path_factory.mktemp("dist")
    res = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "-v", "--no-deps", "--no-build-isolation",
         "--no-cache-dir", "-w", str(dist), str(src)],
        capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    wheels = list(dist.glob("vislight-*.whl"))
    assert len(wheels) == 1
    return wheels[0], res.stdout + res.stderr


@pytest.mark.slow
def test_the_wheel_builds_without_deprecation_warnings(wheel):
    _whl, log = wheel
    assert not re.search(r"deprecat", log, re.IGNORECASE), [
        line for line in log.splitlines() if re.search("deprecat", line, re.IGNORECASE)]


@pytest.mark.slow
def test_the_wheel_holds_only_vislight_names_and_all_the_package(wheel):
    whl, _log = wheel
    names = zipfile.ZipFile(whl).namelist()
    tops = {n.split("/")[0] for n in names}
    assert all(t.startswith("vislight") for t in tops), tops
    assert tops == {"vislight", "vislight_ui", "vislight-0.1.0.dist-info"}
    # every module of the checkout, the GUI's included, and every shipped data file
    want = {str(p.relative_to(REPO)) for p in (REPO / "vislight").rglob("*.py")
            if "__pycache__" not in p.parts and "data" not in p.relative_to(REPO / "vislight").parts}
    want |= {"vislight_ui/" + str(p.relative_to(REPO / "ui")) for p in (REPO / "ui").rglob("*.py")}
    want |= {"vislight/shaders/" + p.name for p in (REPO / "vislight" / "shaders").glob("*.glsl")}
    want |= {"vislight/data/" + str(p.relative_to(REPO / "data")) for p in (REPO / "data").rglob("*")
             if p.is_file() and p.suffix in (".toml",)}
    assert want - set(names) == set()
    assert any(n.startswith("vislight/data/scenes/") for n in names)
    assert "vislight/data/materials.toml" in names
    assert not any(n.startswith(("tests/", "data/", "ui/", "benchmarks/", "examples/")) for n in names)
    meta = zipfile.ZipFile(whl).read("vislight-0.1.0.dist-info/METADATA").decode()
    assert "Requires-Python: >=3.11" in meta and "License-Expression: MIT" in meta
    assert 'Provides-Extra: gui' in meta and "superqt" not in meta.lower()
    # the license the metadata declares, as a file; the type hints for users' checkers
    assert "License-File: LICENSE" in meta
    license_text = zipfile.ZipFile(whl).read("vislight-0.1.0.dist-info/licenses/LICENSE").decode()
    assert license_text == (REPO / "LICENSE").read_text() and license_text.startswith("MIT License")
    assert PYPROJECT["project"]["license"] == "MIT" and "vislight/py.typed" in names


@pytest.mark.slow
def test_the_sdist_leaves_the_tests_out_and_builds_the_same_wheel(wheel, tmp_path):
    """The tests need the repository (baselines, fixtures, git, Xvfb): left out, as pyvista
    leaves its own out (MANIFEST.in); what builds the wheel is all there."""
    import tarfile

    src = _source_copy(tmp_path / "src")
    dist = tmp_path / "dist"
    res = subprocess.run(
        [sys.executable, "-c", "import sys; from setuptools import build_meta; "
         "print(build_meta.build_sdist(sys.argv[1]))", str(dist)],
        cwd=src, capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr[-3000:]
    sdist = dist / res.stdout.split()[-1]
    names = {n.split("/", 1)[1] for n in tarfile.open(sdist).getnames() if "/" in n}
    assert {"LICENSE", "README.md", "pyproject.toml", "vislight/py.typed",
            "vislight/data/materials.toml", "vislight/data/scenes/three_spheres.toml",
            "ui/main.py"} <= names
    assert not any(n.startswith(("tests/", "benchmarks/", "docs/", ".ci/")) for n in names)
    res = subprocess.run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps",
                          "--no-build-isolation", "--no-cache-dir", "-w", str(tmp_path / "w"),
                          str(sdist)], capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr[-3000:]
    from_sdist = zipfile.ZipFile(next((tmp_path / "w").glob("*.whl"))).namelist()
    assert sorted(from_sdist) == sorted(zipfile.ZipFile(wheel[0]).namelist())


@pytest.mark.render
@pytest.mark.slow
def test_the_installed_wheel_renders_every_shipped_scene_outside_the_repo(wheel, tmp_path):
    whl, _log = wheel
    target = tmp_path / "site"
    subprocess.run([sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--no-compile",
                    "--target", str(target), str(whl)], check=True, timeout=300)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("VISLIGHT_DATA", "PYTHONPATH")}
    # the wheel first; numpy, VTK, pyvista ... from this interpreter's environment
    env["PYTHONPATH"] = str(target)
    where = subprocess.run(
        [sys.executable, "-c", "import vislight, vislight_ui; print(vislight.__file__); "
         "print(vislight_ui.__file__)"],
        cwd=elsewhere, env=env, capture_output=True, text=True, check=True)
    assert all(Path(p).is_relative_to(target) for p in where.stdout.split())
    script = subprocess.run([str(target / "bin" / "vislight"), "--version"], cwd=elsewhere, env=env,
                            capture_output=True, text=True, timeout=120)
    assert script.returncode == 0 and script.stdout.startswith("vislight "), script.stderr
    res = subprocess.run([sys.executable, "-m", "vislight", "run", "--headless", "-o", "OUT"],
                         cwd=elsewhere, env=env, capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stderr
    assert str(target) in subprocess.run(
        [sys.executable, "-c", "from vislight.core.resources import SCENES_DIR; print(SCENES_DIR)"],
        cwd=elsewhere, env=env, capture_output=True, text=True, check=True).stdout
    shipped = sorted(p.stem for p in (REPO / "data" / "scenes").glob("*.toml"))
    pngs = sorted(p.stem for p in (elsewhere / "OUT").glob("*.png"))
    assert pngs == shipped
    for name in pngs:
        img = np.asarray(Image.open(elsewhere / "OUT" / f"{name}.png").convert("RGB")).astype(int)
        background = img[0, 0]
        lit = np.abs(img - background).sum(axis=2) > 30
        assert lit.mean() > 0.02, f"{name}: almost nothing drawn"
        assert len(np.unique(img.reshape(-1, 3), axis=0)) > 50, f"{name}: flat picture"

"""The docstring examples of the numpy-only packages run (and pass)."""

from __future__ import annotations

import doctest
import importlib
import pkgutil

import pytest

import vislight

PACKAGES = ("core", "normals", "scene", "mesh")
MODULES = sorted(
    m.name for pkg in PACKAGES
    for m in pkgutil.walk_packages(
        importlib.import_module(f"vislight.{pkg}").__path__, f"vislight.{pkg}.")
)


def test_the_packages_have_examples():
    total = sum(doctest.testmod(importlib.import_module(m), verbose=False,
                                optionflags=doctest.ELLIPSIS).attempted for m in MODULES)
    assert total >= 5, f"only {total} docstring examples in {PACKAGES}"
    assert vislight.__name__ == "vislight"


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples_pass(name):
    result = doctest.testmod(importlib.import_module(name), verbose=False,
                             optionflags=doctest.ELLIPSIS)
    assert result.failed == 0, f"{name}: {result.failed} of {result.attempted} examples failed"

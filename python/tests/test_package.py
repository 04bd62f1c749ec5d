# Copyright (c) 2026 CGAL Non-local Smoothing contributors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
"""The package's files: type stubs that match the function, py.typed, docstrings."""

import ast
import pathlib

import numpy as np
import pytest

import cgal_nonlocal_smoothing
from cgal_nonlocal_smoothing import _core, smooth
from conftest import noisy_cube

PACKAGE = pathlib.Path(cgal_nonlocal_smoothing.__file__).parent


def stub_keywords(stub="_core.pyi", count=2):
    """The keywords every overload of smooth() in `stub` takes: its own and those of _SmoothOptions."""
    tree = ast.parse((PACKAGE / stub).read_text())
    overloads = [node for node in tree.body if isinstance(node, ast.FunctionDef) and node.name == "smooth"]
    assert len(overloads) == count
    for o in overloads:
        assert [a.arg for a in o.args.args] == ["points"]
        assert [a.arg for a in o.args.kwonlyargs] == ["return_statistics"]
        assert o.args.kwarg is not None and ast.unparse(o.args.kwarg.annotation) == "Unpack[_SmoothOptions]"
    core = ast.parse((PACKAGE / "_core.pyi").read_text())
    (options,) = [node for node in core.body if isinstance(node, ast.ClassDef) and node.name == "_SmoothOptions"]
    return [a.target.id for a in options.body if isinstance(a, ast.AnnAssign)] + ["return_statistics"]


def test_package_stub_has_the_array_and_open3d_overloads():
    assert stub_keywords("__init__.pyi", 4) == stub_keywords()
    text = (PACKAGE / "__init__.pyi").read_text()
    assert "points: PointCloud" in text and "-> Tuple[PointCloud, Statistics]" in text


def test_stub_and_marker_are_next_to_the_module():
    assert (PACKAGE / "py.typed").is_file() and (PACKAGE / "__main__.py").is_file()
    assert pathlib.Path(_core.__file__).parent == PACKAGE


def test_every_stub_keyword_is_accepted_and_documented():
    points = noisy_cube(200)
    keywords = stub_keywords()
    for name in keywords:
        assert name + " :" in smooth.__doc__
    improved = {k: v for k, v in dict(k=10, iterations=1, radius=0.0, peer_window=50, sheet_fits="always", wide_fit_size=30,
                                      move_fraction=1.0, threads=1, progress=None,
                                      return_statistics=False, variant="improved").items()}
    paper = dict(variant="paper", k=10, theta=0.05, scheme=2, max_similar=30, descriptor_frame="input_axes")
    assert set(improved) | set(paper) == set(keywords)
    assert smooth(points, **improved).shape == (200, 3)
    assert smooth(points, **paper).shape == (200, 3)


def test_version_and_docstrings():
    assert cgal_nonlocal_smoothing.__version__.count(".") == 2
    assert smooth.__doc__.startswith("smooth(points, *, variant=\"default\"")
    assert "ValueError" in smooth.__doc__ and "Cancelled" in smooth.__doc__
    assert "open3d.geometry.PointCloud" in smooth.__doc__ and "re-estimated" in smooth.__doc__

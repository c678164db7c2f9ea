"""Shared fixtures of the Python tests (run by ctest: PYTHONPATH is the build's python folder,
ANISO_BIN the command line built beside it)."""
import os
import subprocess

import numpy as np
import pytest

import aniso


def square_mesh(n):
    """The n x n grid of the unit square, two triangles per cell, boundary edges with refs 1-4
    (bottom, right, top, left), as `aniso generate square n` makes it but built here."""
    xs = np.linspace(0.0, 1.0, n + 1)
    points = np.array([(x, y) for y in xs for x in xs])
    idx = lambda i, j: j * (n + 1) + i
    cells = []
    for j in range(n):
        for i in range(n):
            a, b, c, d = idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)
            cells += [(a, b, c), (a, c, d)]
    facets, refs = [], []
    for i in range(n):
        facets += [(idx(i, 0), idx(i + 1, 0)), (idx(n, i), idx(n, i + 1)), (idx(i + 1, n), idx(i, n)), (idx(0, i + 1), idx(0, i))]
        refs += [1, 2, 3, 4]
    corners = [idx(0, 0), idx(n, 0), idx(n, n), idx(0, n)]
    return aniso.Mesh(points, np.array(cells), facets=np.array(facets), facet_refs=np.array(refs), corners=corners)


def linear_metric(points):
    """UGAWG's linear-2d: hx = 0.1, hy = 0.001 + 2 (0.1 - 0.001) |y - 0.5|, as (n, 3) tensors."""
    hy = 0.001 + 2 * (0.1 - 0.001) * np.abs(points[:, 1] - 0.5)
    m = np.zeros((len(points), 3))
    m[:, 0] = 1 / 0.1**2
    m[:, 2] = 1 / hy**2
    return m


@pytest.fixture
def square():
    return square_mesh


@pytest.fixture
def cli():
    """Runs the command line: cli("adapt", "in.mesh", ...) -> CompletedProcess (never raises)."""
    binary = os.environ.get("ANISO_BIN")
    if not binary:
        pytest.skip("ANISO_BIN is not set (ctest sets it)")

    def run(*args):
        return subprocess.run([binary, *map(str, args)], capture_output=True, text=True)

    return run

"""Bad meshes and metrics never abort the interpreter: random garbage either adapts or raises
ValueError (aniso.InputError). Each draw runs in a child process, so that a crash would show as a
failure here rather than take pytest down."""
import subprocess
import sys

import pytest

CHILD = r'''
import sys
import numpy as np
import aniso

rng = np.random.default_rng(int(sys.argv[1]))
outcomes = {"adapted": 0, "refused": 0}
def grid(d, m, jitter):
    """The m^d grid of the unit square or cube (2 triangles or 6 tetrahedra per cell, all positive
    before the jitter), its inner vertices moved by up to `jitter` cell sizes (which may invert)."""
    g = np.linspace(0, 1, m + 1)
    if d == 2:
        pts = np.array([(x, y) for y in g for x in g])
        k = lambda i, j: j * (m + 1) + i
        cells = [t for j in range(m) for i in range(m)
                 for t in ((k(i, j), k(i + 1, j), k(i + 1, j + 1)), (k(i, j), k(i + 1, j + 1), k(i, j + 1)))]
    else:
        pts = np.array([(x, y, z) for z in g for y in g for x in g])
        k = lambda i, j, l: (l * (m + 1) + j) * (m + 1) + i
        cells = []
        for l in range(m):
            for j in range(m):
                for i in range(m):
                    c = [k(i + a, j + b, l + e) for e in (0, 1) for b in (0, 1) for a in (0, 1)]
                    for p, q in ((1, 3), (3, 2), (2, 6), (6, 4), (4, 5), (5, 1)):
                        cells.append((c[0], c[p], c[q], c[7]))
        cells = np.array(cells)
        e1, e2, e3 = (pts[cells[:, i]] - pts[cells[:, 0]] for i in (1, 2, 3))
        neg = np.einsum("ij,ij->i", np.cross(e1, e2), e3) < 0
        cells[neg] = cells[neg][:, [0, 2, 1, 3]]
    inner = np.all((pts > 0) & (pts < 1), axis=1)
    pts[inner] += rng.uniform(-jitter, jitter, (inner.sum(), d)) / m
    return pts, np.array(cells)


def spd(n, d):
    """Random SPD tensors (sizes 0.05-0.5 along random axes), packed."""
    out = []
    for _ in range(n):
        q, _ = np.linalg.qr(rng.normal(size=(d, d)))
        m = q @ np.diag(1 / rng.uniform(0.05, 0.5, d) ** 2) @ q.T
        out.append([m[i, j] for i in range(d) for j in range(i + 1)])
    return np.array(out)


for draw in range(40):
    d = int(rng.choice([2, 3]))
    if rng.random() < 0.5:  # a grid, jittered (past 0.5 cell sizes some cells invert)
        points, cells = grid(d, int(rng.integers(2, 5)), float(rng.uniform(0, 0.9)))
        n = len(points)
    else:  # garbage: random points and cells
        n = int(rng.integers(3, 12))
        points = rng.random((n, d))
        k = d + 1 if rng.random() < 0.7 else 3
        cells = rng.integers(-1 if rng.random() < 0.1 else 0, n + (1 if rng.random() < 0.1 else 0),
                             (int(rng.integers(1, 8)), k))
    if rng.random() < 0.2:
        points[rng.integers(n), rng.integers(d)] = rng.choice([np.nan, np.inf, 1e300])
    kind = rng.integers(5)
    if kind == 0:
        metric = rng.normal(size=(n, 3 if d == 2 else 6)) * 100     # often not SPD
    elif kind == 1:
        metric = float(rng.choice([0.3, -1.0, 0.0, np.nan]))
    elif kind == 2:
        metric = rng.uniform(0.05, 0.5, n + int(rng.choice([-1, 0, 0, 1])))  # sizes, sometimes miscounted
    elif kind == 3:
        metric = np.tile(np.eye(d), (n, 1, 1)) * 25 + rng.normal(scale=0.1, size=(n, d, d))  # not symmetric
    else:
        metric = spd(n, d)
    try:
        mesh = aniso.Mesh(points, cells)
        out, _, _ = aniso.adapt(mesh, metric, max_elements=1e5)
        assert out.check() == [], out.check()
        outcomes["adapted"] += 1
    except ValueError as e:
        assert str(e), "an empty message"
        outcomes["refused"] += 1
print(outcomes["adapted"], outcomes["refused"])
'''


@pytest.mark.parametrize("seed", [1, 2, 3, 4])
def test_random_garbage_is_refused_not_fatal(seed):
    r = subprocess.run([sys.executable, "-c", CHILD, str(seed)], capture_output=True, text=True, timeout=280)
    assert r.returncode == 0, "seed %d: exit %d\n%s" % (seed, r.returncode, r.stderr[-2000:])
    adapted, refused = map(int, r.stdout.split())
    # both outcomes are drawn: the valid grids adapt, the garbage is refused
    assert adapted + refused == 40 and adapted > 0 and refused > 0

"""A solve -> adapt loop with a P1 finite-element solver written in numpy alone.

    PYTHONPATH=build/python python3 examples/python/solve_adapt_loop.py

-lap u = f on the unit square, u = g on its sides, with the exact solution
u = tanh(40 (y - 0.5 - 0.2 sin(2 pi x))), a steep curved layer. Each cycle assembles the
stiffness matrix from the mesh's arrays (the way scikit-fem and FEniCS users hold them), solves,
builds the L2-optimal Hessian metric of the solution for a target element count and adapts.
The max-norm error at the vertices falls with the layer resolved along its normal only.
"""
import numpy as np

import aniso


def exact(x, y):
    return np.tanh(40 * (y - 0.5 - 0.2 * np.sin(2 * np.pi * x)))


def source(x, y):
    # f = -lap u for u = tanh(40 s), s = y - 0.5 - 0.2 sin(2 pi x)
    s = y - 0.5 - 0.2 * np.sin(2 * np.pi * x)
    t = np.tanh(40 * s)
    ds_dx, d2s_dx2 = -0.4 * np.pi * np.cos(2 * np.pi * x), 0.8 * np.pi**2 * np.sin(2 * np.pi * x)
    d1, d2 = 40 * (1 - t**2), -2 * 40**2 * t * (1 - t**2)
    return -(d2 * (ds_dx**2 + 1) + d1 * d2s_dx2)


def solve_p1(mesh):
    """Dense P1 assembly and solve (a few thousand vertices; scipy.sparse would do more)."""
    p, t = mesh.points, mesh.cells
    n = len(p)
    a = np.zeros((n, n))
    b = np.zeros(n)
    e1, e2 = p[t[:, 1]] - p[t[:, 0]], p[t[:, 2]] - p[t[:, 0]]
    area = 0.5 * (e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
    # gradients of the barycentric coordinates
    g = np.stack([np.stack([p[t[:, (i + 1) % 3], 1] - p[t[:, (i + 2) % 3], 1],
                            p[t[:, (i + 2) % 3], 0] - p[t[:, (i + 1) % 3], 0]], axis=1) for i in range(3)], axis=1)
    g /= (2 * area)[:, None, None]
    centroid = p[t].mean(axis=1)
    fc = source(centroid[:, 0], centroid[:, 1]) * area / 3
    for i in range(3):
        np.add.at(b, t[:, i], fc)
        for j in range(3):
            np.add.at(a, (t[:, i], t[:, j]), area * np.einsum("ij,ij->i", g[:, i], g[:, j]))
    boundary = np.unique(mesh.facets)
    u = np.zeros(n)
    u[boundary] = exact(p[boundary, 0], p[boundary, 1])
    inner = np.setdiff1d(np.arange(n), boundary)
    rhs = b[inner] - a[np.ix_(inner, boundary)] @ u[boundary]
    u[inner] = np.linalg.solve(a[np.ix_(inner, inner)], rhs)
    return u


def grid(n):
    """The n x n grid of the unit square, its boundary edges (those of one triangle only) listed."""
    xs = np.linspace(0, 1, n + 1)
    points = np.array([(x, y) for y in xs for x in xs])
    k = n + 1
    cells = [(j * k + i, j * k + i + 1, (j + 1) * k + i + 1) for j in range(n) for i in range(n)]
    cells += [(j * k + i, (j + 1) * k + i + 1, (j + 1) * k + i) for j in range(n) for i in range(n)]
    cells = np.array(cells)
    edges = np.sort(np.concatenate([cells[:, [0, 1]], cells[:, [1, 2]], cells[:, [2, 0]]]), axis=1)
    unique, count = np.unique(edges, axis=0, return_counts=True)
    return aniso.Mesh(points, cells, facets=unique[count == 1], facet_refs=np.ones(np.sum(count == 1), int),
                      corners=[0, n, k * k - 1, k * n])


mesh = grid(20)
target = 3000
for cycle in range(6):
    u = solve_p1(mesh)
    err = np.abs(u - exact(mesh.points[:, 0], mesh.points[:, 1])).max()
    print("cycle %d: %5d triangles, max error at the vertices %.3e" % (cycle, mesh.n_cells, err))
    metric = aniso.metric.hessian(mesh, u, target=target, hgrad=1.5)
    mesh, _, report = aniso.adapt(mesh, metric)

# the same count of triangles on a uniform grid, for comparison
n = int(round(np.sqrt(mesh.n_cells / 2)))
uniform = grid(n)
u = solve_p1(uniform)
err = np.abs(u - exact(uniform.points[:, 0], uniform.points[:, 1])).max()
print("uniform %dx%d grid: %5d triangles, max error at the vertices %.3e" % (n, n, uniform.n_cells, err))

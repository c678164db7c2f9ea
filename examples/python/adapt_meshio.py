"""Adapt a meshio mesh to an anisotropic metric and hand it back to meshio.

    PYTHONPATH=build/python python3 examples/python/adapt_meshio.py [out.vtu]

The mesh could come from any file meshio reads (meshio.read("in.msh")); here it is a 20 x 20 grid
of the unit square made with numpy, its boundary edges with refs 1-4. The metric asks for sizes
0.1 along x and 0.001 to 0.1 across y = 0.5 (UGAWG's linear-2d case).
"""
import sys

import meshio
import numpy as np

import aniso

n = 20
xs = np.linspace(0, 1, n + 1)
points = np.array([(x, y) for y in xs for x in xs])
quads = [(j * (n + 1) + i, j * (n + 1) + i + 1, (j + 1) * (n + 1) + i + 1, (j + 1) * (n + 1) + i)
         for j in range(n) for i in range(n)]
triangles = np.array([t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))])
edges, refs = [], []
for i in range(n):
    edges += [(i, i + 1), (i * (n + 1) + n, (i + 1) * (n + 1) + n),
              (n * (n + 1) + i + 1, n * (n + 1) + i), ((i + 1) * (n + 1), i * (n + 1))]
    refs += [1, 2, 3, 4]
start = meshio.Mesh(points, [("triangle", triangles), ("line", np.array(edges))],
                    cell_data={"medit:ref": [np.zeros(len(triangles), int), np.array(refs)]})

mesh = aniso.from_meshio(start)
hy = 0.001 + 2 * (0.1 - 0.001) * np.abs(mesh.points[:, 1] - 0.5)
metric = np.zeros((mesh.n_vertices, 3))
metric[:, 0], metric[:, 2] = 1 / 0.1**2, 1 / hy**2
for cycle in range(3):  # adapt, then sample the metric again at the new vertices
    mesh, _, report = aniso.adapt(mesh, metric)
    hy = 0.001 + 2 * (0.1 - 0.001) * np.abs(mesh.points[:, 1] - 0.5)
    metric = np.zeros((mesh.n_vertices, 3))
    metric[:, 0], metric[:, 2] = 1 / 0.1**2, 1 / hy**2
    after = report["after"]
    print("cycle %d: %d triangles, %.1f%% of the edges in [1/sqrt2, sqrt2], worst quality %.3f"
          % (cycle + 1, after["elements"], 100 * after["length"]["in_band"], after["quality"]["min"]))

out = mesh.to_meshio()
path = sys.argv[1] if len(sys.argv) > 1 else "adapted.vtu"
meshio.write(path, out)
print("wrote", path, "with meshio:", out)

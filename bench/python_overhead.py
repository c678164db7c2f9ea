"""The Python binding's overhead at 10^5 elements (issue 18: at most 5% of the adaptation time).

    PYTHONPATH=build/python python3 bench/python_overhead.py [--runs 3]

The case is linear-2d-x10 (UGAWG's linear-2d with every size divided by 10) from a 60 x 60 grid,
gradation off, one pass: about 122k triangles (this grid's diagonals; bench/adapt_2d.sh starts from
gen.py's grid, 107k).
Each run times, from Python, the whole binding path: the Mesh built from numpy arrays, the metric
converted, aniso.adapt, and the result's arrays copied out to plain numpy (what a caller keeps);
the library's own time is the sum of the report's phases (adapt_to_metric, measured inside C++).
overhead = (wall - library) / library. Runs alternate with the command line on the same files
(read + adapt + write) for a side-by-side ratio, since this machine is noisy.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

import aniso


def grid(n):
    xs = np.linspace(0, 1, n + 1)
    points = np.array([(x, y) for y in xs for x in xs])
    k = lambda i, j: j * (n + 1) + i
    cells = np.array([t for j in range(n) for i in range(n)
                      for t in ((k(i, j), k(i + 1, j), k(i + 1, j + 1)), (k(i, j), k(i + 1, j + 1), k(i, j + 1)))])
    edges, refs = [], []
    for i in range(n):
        edges += [(k(i, 0), k(i + 1, 0)), (k(n, i), k(n, i + 1)), (k(i + 1, n), k(i, n)), (k(0, i + 1), k(0, i))]
        refs += [1, 2, 3, 4]
    return points, cells, np.array(edges), np.array(refs), [k(0, 0), k(n, 0), k(n, n), k(0, n)]


def x10_metric(points):
    hy = 0.001 + 2 * (0.1 - 0.001) * np.abs(points[:, 1] - 0.5)
    m = np.zeros((len(points), 3))
    m[:, 0] = 1 / 0.1**2 * 100
    m[:, 2] = 1 / hy**2 * 100
    return m


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--aniso", default=os.path.join(os.path.dirname(__file__), "..", "build", "bin", "aniso"))
    args = ap.parse_args()
    points, cells, edges, refs, corners = grid(60)
    metric = x10_metric(points)
    work = tempfile.mkdtemp()
    aniso.write(os.path.join(work, "in.meshb"), aniso.Mesh(points, cells, facets=edges, facet_refs=refs, corners=corners),
                metric=metric)
    rows = []
    for run in range(args.runs):
        t0 = time.perf_counter()
        mesh = aniso.Mesh(points, cells, facets=edges, facet_refs=refs, corners=corners)
        out, m, report = aniso.adapt(mesh, metric, hgrad=-1)
        kept = (np.array(out.points), np.array(out.cells), np.array(out.facets), np.array(m))
        wall = time.perf_counter() - t0
        library = sum(report["seconds"].values())
        t0 = time.perf_counter()
        r = subprocess.run([args.aniso, "adapt", os.path.join(work, "in.meshb"), "-o", os.path.join(work, "cli.meshb"),
                            "--hgrad", "-1", "-v", "0", "--json"], capture_output=True, text=True)
        cli_wall = time.perf_counter() - t0
        cli = json.loads(r.stdout)
        rows.append((out.n_cells, wall, library, cli_wall, cli["seconds_total"], sum(cli["seconds"].values())))
        cli_library = sum(v for k, v in cli["seconds"].items() if k not in ("read", "write"))
        print("run %d: %d triangles; python wall %.3f s, library %.3f s, overhead %.2f%%; CLI wall %.3f s "
              "(read + adapt + write; its adaptation %.3f s)" % (run + 1, out.n_cells, wall, library,
                                                                 100 * (wall - library) / library, cli_wall, cli_library),
              flush=True)
        del kept
    o = [100 * (w - l) / l for _, w, l, *_ in rows]
    print("overhead of the binding: median %.2f%% (runs: %s); python wall / CLI wall: median %.3f"
          % (float(np.median(o)), ", ".join("%.2f%%" % x for x in o), float(np.median([w / c for _, w, _, c, *_ in rows]))))


if __name__ == "__main__":
    sys.exit(main())

"""aniso.adapt on arrays: valid meshes with the boundary kept, the report of `aniso adapt --json`,
bad metrics and options refused by name, progress, Ctrl-C and the GIL released."""
import threading
import time

import numpy as np
import pytest

import aniso
from conftest import linear_metric, square_mesh

REPORT_KEYS = {"before", "after", "seconds", "seconds_total", "passes", "converged", "operations", "targets_met", "metric"}


def boundary_length(mesh, ref):
    e = mesh.facets[mesh.facet_refs == ref]
    return np.linalg.norm(mesh.points[e[:, 0]] - mesh.points[e[:, 1]], axis=1).sum()


def test_adapts_to_tensors_sizes_and_matrices():
    m = square_mesh(10)
    out, metric, report = aniso.adapt(m, linear_metric(m.points))
    assert out.check() == [] and out.kind == "planar"
    assert REPORT_KEYS <= set(report) and report["after"]["elements"] == out.n_cells
    assert report["after"]["length"]["in_band"] > 0.9
    assert metric.shape == (out.n_vertices, 3) and metric.flags.owndata is False  # moved, not copied
    for ref in (1, 2, 3, 4):  # the boundary is kept: each side still has length 1
        assert abs(boundary_length(out, ref) - 1.0) < 1e-12
    full = np.zeros((m.n_vertices, 2, 2))
    t = linear_metric(m.points)
    full[:, 0, 0], full[:, 1, 1] = t[:, 0], t[:, 2]
    out2, _, _ = aniso.adapt(m, full)
    assert np.array_equal(out2.points, out.points)  # the same field, packed or full
    iso, _, r3 = aniso.adapt(m, 0.1)
    assert iso.check() == [] and 150 < iso.n_cells < 400  # about 2/(sqrt(3)/4 0.1^2) = 231
    sizes, _, _ = aniso.adapt(m, np.full(m.n_vertices, 0.1))
    assert np.array_equal(sizes.points, iso.points)
    nothing, _, _ = aniso.adapt(m, hmax=0.1)
    assert np.array_equal(nothing.points, iso.points)


def test_volume():
    tets = []
    n = 4
    g = np.linspace(0, 1, n + 1)
    pts = np.array([(x, y, z) for z in g for y in g for x in g])
    idx = lambda i, j, k: (k * (n + 1) + j) * (n + 1) + i
    for k in range(n):
        for j in range(n):
            for i in range(n):
                c = [idx(i + a, j + b, k + d) for d in (0, 1) for b in (0, 1) for a in (0, 1)]
                # six tetrahedra around the diagonal c0-c7, positively oriented
                for p, q in ((1, 3), (3, 2), (2, 6), (6, 4), (4, 5), (5, 1)):
                    tets.append((c[0], c[p], c[q], c[7]))
    tets = np.array(tets)
    def vol(p, t):
        return np.einsum("ij,ij->i", np.cross(p[t[:, 1]] - p[t[:, 0]], p[t[:, 2]] - p[t[:, 0]]), p[t[:, 3]] - p[t[:, 0]])

    neg = vol(pts, tets) < 0
    tets[neg] = tets[neg][:, [0, 2, 1, 3]]
    m = aniso.Mesh(pts, tets)
    out, metric, report = aniso.adapt(m, 0.2)
    assert out.kind == "volume" and out.check() == [] and metric.shape == (out.n_vertices, 6)
    six = vol(out.points, out.cells)
    assert abs(six.sum() / 6 - 1.0) < 1e-12 and six.min() > 0
    assert report["after"]["elements"] == out.n_cells


@pytest.mark.parametrize("metric, message", [
    (lambda n: np.ones((n - 1, 3)), "has %d metrics for %d vertices"),
    (lambda n: np.tile([1.0, 2.0, 1.0], (n, 1)), "vertex 1: metric is not positive definite"),
    (lambda n: np.vstack([np.tile([1.0, 0, 1], (n - 1, 1)), [np.nan, 0, 1]]), "metric[%d, 0] is not finite"),
    (lambda n: -0.5, "the size -0.5 is not positive"),
    (lambda n: np.ones((n, 2, 3)), "expected a size, sizes (n,), tensors (n, 3)"),
    (lambda n: np.tile([[1.0, 0.5], [0.4, 1]], (n, 1, 1)), "is not symmetric"),
    (lambda n: np.where(np.arange(n) == 3, 0.0, 0.1), "metric[3] = 0 is not a size"),
])
def test_bad_metrics_are_value_errors(metric, message):
    m = square_mesh(3)
    n = m.n_vertices
    with pytest.raises(ValueError) as e:
        aniso.adapt(m, metric(n))
    expected = message % ((n - 1, n) if message.count("%d") == 2 else (n - 1,)) if "%d" in message else message
    assert expected in str(e.value)


def test_bad_options_are_value_errors():
    m = square_mesh(3)
    with pytest.raises(ValueError, match="unknown option 'hgradd'"):
        aniso.adapt(m, 0.2, hgradd=1.2)
    with pytest.raises(ValueError, match="hmax: must be positive"):
        aniso.adapt(m, 0.2, hmax=-1)
    with pytest.raises(ValueError, match="interp: 'cubic' is not one of 'log', 'size'"):
        aniso.adapt(m, 0.2, interp="cubic")
    with pytest.raises(ValueError, match="check: expected True or False"):
        aniso.adapt(m, 0.2, check=1)
    with pytest.raises(ValueError, match="asks for about .* elements"):
        aniso.adapt(m, 1e-5)  # the runaway guard of the CLI (--max-elements 5e7)
    with pytest.raises(ValueError, match="no metric"):
        aniso.adapt(m)


def test_progress_and_a_raising_callback():
    m = square_mesh(6)
    seen = []
    out, _, _ = aniso.adapt(m, linear_metric(m.points), progress=lambda phase, cells, vertices: seen.append((phase, cells)))
    assert len(seen) >= 3 and all(isinstance(p, str) and c > 0 for p, c in seen)
    assert seen[-1][1] == out.n_cells

    def stop(phase, cells, vertices):
        raise KeyError("stop here")

    with pytest.raises(KeyError, match="stop here"):
        aniso.adapt(m, linear_metric(m.points), progress=stop)


def test_the_gil_is_released():
    """Another Python thread runs while a mesh is adapted: it counts many times during the run
    (with the GIL held by adapt it could not count at all until the end)."""
    m = square_mesh(40)
    metric = linear_metric(m.points) * 100  # every size / 10: ~0.4 s of adaptation
    counts, done = [0], threading.Event()

    def count():
        while not done.is_set():
            counts[0] += 1
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    start_count = counts[0]
    out, _, report = aniso.adapt(m, metric, hgrad=-1)
    during = counts[0] - start_count
    done.set()
    t.join()
    assert report["seconds_total"] > 0.05
    assert during >= 10, (during, report["seconds_total"])


def test_planar_mesh_in_3d_is_adapted_as_planar():
    m = square_mesh(6)
    p3 = np.hstack([m.points, np.full((m.n_vertices, 1), 2.0)])
    flat = aniso.Mesh(p3, m.cells, facets=m.facets, facet_refs=m.facet_refs)
    out, metric, _ = aniso.adapt(flat, 0.15)
    assert out.kind == "surface" and out.check() == []
    assert np.all(out.points[:, 2] == 2.0) and out.n_cells > m.n_cells
    assert metric.shape == (out.n_vertices, 6)


def test_two_threads_adapt_at_once_as_one_does_alone():
    """The library keeps no global state: two runs in two threads (the GIL released) give the
    meshes the same runs give one after the other."""
    m = square_mesh(16)
    metrics = [linear_metric(m.points), linear_metric(m.points)[:, [2, 1, 0]]]
    alone = [aniso.adapt(m, x)[0] for x in metrics]
    results = [None, None]

    def run(i):
        results[i] = aniso.adapt(m, metrics[i])[0]

    threads = [threading.Thread(target=run, args=(i,)) for i in (0, 1)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for a, b in zip(alone, results):
        assert np.array_equal(a.points, b.points) and np.array_equal(a.cells, b.cells)

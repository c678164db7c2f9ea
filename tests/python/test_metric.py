"""aniso.metric: Hessian (target count, error, norms), natural, interface and intersection."""
import numpy as np
import pytest

import aniso
from conftest import linear_metric, square_mesh


def test_hessian_metric_reaches_its_target():
    m = square_mesh(30)
    u = np.tanh(10 * (m.points[:, 0] + m.points[:, 1] - 1))
    for target in (500, 4000):
        metric = aniso.metric.hessian(m, u, target=target)
        assert metric.shape == (m.n_vertices, 3)
        # the Lp metric is scaled to the count asked (measured: 500.3 and 4003.6)
        assert abs(aniso.metric.expected_elements(m, metric) / target - 1) < 0.01
        # and its unit mesh has about the count adapt expects of it once graded (the protocol's band)
        out, _, report = aniso.adapt(m, metric)
        assert 0.8 < out.n_cells / report["metric"]["expected_elements"] < 1.4, (target, out.n_cells)
    from_expression = aniso.metric.hessian(m, "tanh(10*(x + y - 1))", target=500)
    assert from_expression.shape == (m.n_vertices, 3)
    with pytest.raises(ValueError, match="give an element count"):
        aniso.metric.hessian(m, u)
    with pytest.raises(ValueError, match="u: expected one value per vertex"):
        aniso.metric.hessian(m, u[:-1], target=100)
    with pytest.raises(ValueError, match="u\\[5\\] is not finite"):
        aniso.metric.hessian(m, np.where(np.arange(m.n_vertices) == 5, np.inf, u), target=100)
    with pytest.raises(ValueError, match="u: unknown name|u: .*'q'"):
        aniso.metric.hessian(m, "q + x", target=100)


def test_natural_metric_of_a_uniform_grid():
    m = square_mesh(10)
    nat = aniso.metric.natural(m)
    # the grid's own sizes: a unit mesh of about its element count (measured: 201.3 for 200)
    assert abs(aniso.metric.expected_elements(m, nat) / m.n_cells - 1) < 0.05
    out, _, _ = aniso.adapt(m, nat)
    assert 0.6 * m.n_cells < out.n_cells < 1.6 * m.n_cells
    clipped = aniso.metric.natural(m, hmax=0.05)
    assert np.all(clipped[:, 0] >= 1 / 0.05**2 * (1 - 1e-12))


def test_interface_refines_across_the_level_set():
    m = square_mesh(20)
    phi = np.hypot(m.points[:, 0] - 0.5, m.points[:, 1] - 0.5) - 0.3
    metric = aniso.metric.interface(m, phi, width=0.02, layers=4)
    # across the level set the size is 4 eps / P = 0.02: the largest eigenvalue 1/0.02^2 on it
    largest = np.array([np.linalg.eigvalsh([[a, b], [b, c]]).max() for a, b, c in metric])
    on = np.abs(phi) < 0.005
    assert on.sum() > 0 and np.all(largest[on] > 0.5 / 0.02**2)
    # far from it the background (the grid's natural metric) is left as it was
    far = np.abs(phi) > 0.2
    assert np.allclose(metric[far], aniso.metric.natural(m)[far], rtol=1e-6)
    # an expression (exact gradient) on a uniform background: on the level set as refined
    expr = aniso.metric.interface(m, "(x - 0.5)^2 + (y - 0.5)^2 - 0.09", width=0.02, layers=4, background=0.05)
    # (this alpha is not a distance: alpha / eps = -4 at 0.2 inside, so "far" is farther here)
    corners = np.abs(phi) > 0.3
    assert corners.sum() > 0 and np.allclose(expr[corners], [400.0, 0.0, 400.0], rtol=1e-6, atol=1e-6)
    # hypot's gradient is not defined at the centre, a vertex of the grid: refused, the vertex named
    with pytest.raises(ValueError, match="not finite at vertex 221"):
        aniso.metric.interface(m, "hypot(x - 0.5, y - 0.5) - 0.3", width=0.02, layers=4)
    with pytest.raises(ValueError, match="width"):
        aniso.metric.interface(m, phi, layers=4)


def test_intersection_is_inside_both():
    m = square_mesh(4)
    a = linear_metric(m.points)
    b = np.tile([400.0, 0.0, 1.0], (m.n_vertices, 1))
    c = aniso.metric.intersect(a, b)
    for x, y, z in zip(a, b, c):
        mz = np.array([[z[0], z[1]], [z[1], z[2]]])
        for t in (x, y):
            mt = np.array([[t[0], t[1]], [t[1], t[2]]])
            assert np.linalg.eigvalsh(mz - mt).min() > -1e-9 * np.abs(mz).max()
    with pytest.raises(ValueError, match="b: expected shape"):
        aniso.metric.intersect(a, b[:-1])
    with pytest.raises(ValueError, match="vertex 1: metric is not positive definite"):
        aniso.metric.intersect(-a, b)

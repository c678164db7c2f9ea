"""aniso.solve on problem dictionaries (with a Mesh of the caller's) and aniso.hde."""
import numpy as np
import pytest

import aniso
from conftest import square_mesh

LAYERS = {
    "equation": {"mu": 0.01, "beta": [1, 1], "f": "1"},
    "boundary": [{"ref": r, "dirichlet": 0} for r in (1, 2, 3, 4)],
    "supg": "auto",
    "adapt": {"method": "metric", "target": 1500, "cycles": 3},
}


def test_steady_solve_adapt_loop():
    problem = dict(LAYERS, mesh={"square": 10})
    seen = []
    mesh, u, report = aniso.solve(problem, progress=lambda kind, record: seen.append((kind, record["elements"])))
    assert mesh.check() == [] and u.shape == (mesh.n_vertices,)
    assert 0.8 * 1500 < mesh.n_cells < 1.2 * 1500
    assert report["elements"] == mesh.n_cells and len(report["cycles"]) == 4
    assert len(seen) == 4 and seen[0][0] == "cycle"
    assert u.max() > 0.5 and abs(u[mesh.facets.ravel()]).max() == 0  # the Dirichlet sides


def test_solve_on_a_mesh_of_ours():
    mesh, u, report = aniso.solve(LAYERS, mesh=square_mesh(12), cycles=1, target=800)
    assert mesh.check() == [] and 0.7 * 800 < mesh.n_cells < 1.3 * 800
    with pytest.raises(ValueError, match="mesh: given twice"):
        aniso.solve(dict(LAYERS, mesh={"square": 4}), mesh=square_mesh(4))
    with pytest.raises(ValueError, match="problem: .*equation"):
        aniso.solve({"mesh": {"square": 4}, "equation": {"mu": "a lot"}})


def test_transport_of_a_disc():
    problem = {
        "mesh": {"square": 20},
        "transport": {"velocity": ["-(y - 0.5)", "x - 0.5"], "phi": "hypot(x - 0.75, y - 0.5) - 0.15",
                      "dt": 0.05, "t_end": 0.3, "mass_correction": True},
        "interface": {"every": 2, "width": 0.02, "layers": 4, "hmax": 0.1, "initial_cycles": 2},
    }
    try:
        mesh, phi, report = aniso.solve(problem)
    except ValueError as e:  # the problem's keys are docs/problems.md's; name what was refused
        pytest.fail(str(e))
    assert mesh.check() == [] and phi.shape == (mesh.n_vertices,)
    assert report["steps"] == 6 and report["remeshes"] >= 2 and abs(report["area_rel_error"]) < 0.01


def test_hde_from_an_expression_values_and_a_callable():
    m = square_mesh(16)
    out, report = aniso.hde(m, "tanh(20*(x - 0.5))", target=1500)
    assert out.check() == [] and 0.6 * 1500 < out.n_cells < 1.5 * 1500
    assert report["after"]["elements"] == out.n_cells
    values = np.tanh(20 * (m.points[:, 0] - 0.5))
    by_values, _ = aniso.hde(m, values, target=1500)
    by_callable, _ = aniso.hde(m, lambda x, y: np.tanh(20 * (x - 0.5)), target=1500)
    assert np.array_equal(by_values.points, by_callable.points)
    with pytest.raises(ValueError, match="f\\(points\\): expected one value per vertex"):
        aniso.hde(m, lambda x, y: 1.0, target=100)

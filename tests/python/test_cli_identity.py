"""The Python path gives the command line's meshes bit for bit, on the reference protocol's cases
(tests/support/cases.sh: the start grids of `aniso generate`, the analytic metrics sampled by
`aniso metric`), cycle after cycle: the same vertices, cells, refs and tags, the same metric,
and the same bytes once written."""
import filecmp

import numpy as np
import pytest

import aniso

LIN2 = "0.001 + 2*(0.1 - 0.001)*abs(y - 0.5)"
CASES = {
    # case: (shape, n, cycles, aniso metric options)
    "linear-2d": ("square", 20, 3, ["--sizes", "0.1", LIN2]),
    "rotated-2d": ("square", 20, 2, ["--sizes", "0.05", "0.005", "--angle", "pi/6"]),
    "linear-3d": ("cube", 5, 2, ["--sizes", "0.1", "0.1", "0.01 + 2*(0.1 - 0.01)*abs(z - 0.5)"]),
    "polar1-3d": ("cube", 5, 1, ["--sizes", "0.001 + 2*(0.1 - 0.001)*abs(hypot(x, y) - 0.5)", "0.1", "0.1",
                                 "--angle", "atan2(y, x)"]),
}


def same_mesh(a, b):
    for name in ("points", "vertex_refs", "edges", "edge_refs", "triangles", "triangle_refs", "tetrahedra",
                 "tetrahedron_refs", "corners", "required"):
        x, y = getattr(a, name), getattr(b, name)
        assert x.shape == y.shape and np.array_equal(x, y), name


def resample(cli, work, case, mesh):
    r = cli("metric", mesh, *CASES[case][3], "-o", work / "in.solb", "-v", "-1")
    assert r.returncode == 0, r.stderr


@pytest.mark.parametrize("case", sorted(CASES))
def test_protocol_case_bit_for_bit(tmp_path, cli, case):
    shape, n, cycles, _ = CASES[case]
    assert cli("generate", shape, n, "-o", tmp_path / "in.meshb").returncode == 0
    resample(cli, tmp_path, case, tmp_path / "in.meshb")
    for cycle in range(cycles):
        r = cli("adapt", tmp_path / "in.meshb", "--metric", tmp_path / "in.solb", "-o", tmp_path / "cli.meshb", "-v", "0")
        assert r.returncode in (0, 1), r.stderr
        out, metric, report = aniso.adapt(aniso.read(str(tmp_path / "in.meshb")), aniso.read(str(tmp_path / "in.solb")))
        same_mesh(out, aniso.read(str(tmp_path / "cli.meshb")))
        assert np.array_equal(metric, aniso.read(str(tmp_path / "cli.solb"))), "metric, cycle %d" % cycle
        aniso.write(str(tmp_path / "py.meshb"), out, metric=metric)
        assert filecmp.cmp(tmp_path / "py.meshb", tmp_path / "cli.meshb", shallow=False)
        assert filecmp.cmp(tmp_path / "py.solb", tmp_path / "cli.solb", shallow=False)
        assert report["targets_met"] == (r.returncode == 0)
        (tmp_path / "cli.meshb").replace(tmp_path / "in.meshb")
        resample(cli, tmp_path, case, tmp_path / "in.meshb")


def test_options_are_the_command_lines(tmp_path, cli):
    """A run with options spelled both ways: --hgrad -1 --interp size --lmax 1.3 --hausd 0.02
    --nomove against hgrad=-1, interp='size', lmax=1.3, hausd=0.02, move=False."""
    assert cli("generate", "square", 12, "-o", tmp_path / "in.meshb").returncode == 0
    resample(cli, tmp_path, "rotated-2d", tmp_path / "in.meshb")
    r = cli("adapt", tmp_path / "in.meshb", "--metric", tmp_path / "in.solb", "-o", tmp_path / "cli.meshb", "-v", "0",
            "--hgrad", "-1", "--interp", "size", "--lmax", "1.3", "--hausd", "0.02", "--nomove")
    assert r.returncode in (0, 1), r.stderr
    out, metric, _ = aniso.adapt(aniso.read(str(tmp_path / "in.meshb")), aniso.read(str(tmp_path / "in.solb")),
                                 hgrad=-1, interp="size", lmax=1.3, hausd=0.02, move=False)
    same_mesh(out, aniso.read(str(tmp_path / "cli.meshb")))
    assert np.array_equal(metric, aniso.read(str(tmp_path / "cli.solb")))


def test_hessian_metric_is_the_command_lines(tmp_path, cli):
    assert cli("generate", "square", 16, "-o", tmp_path / "in.meshb").returncode == 0
    mesh = aniso.read(str(tmp_path / "in.meshb"))
    u = np.tanh(20 * (mesh.points[:, 0] - 0.5 - 0.2 * np.sin(3 * mesh.points[:, 1])))
    aniso.write(str(tmp_path / "u.solb"), u, mesh=mesh)
    r = cli("metric", tmp_path / "in.meshb", "--field", tmp_path / "u.solb", "--target", 2000, "-o", tmp_path / "m.solb", "-v", "-1")
    assert r.returncode in (0, 1), r.stderr
    m = aniso.metric.hessian(mesh, u, target=2000)
    assert np.array_equal(m, aniso.read(str(tmp_path / "m.solb")))


def test_surface_bit_for_bit(tmp_path, cli):
    """A surface to its curvature metric on its exact geometry (the torus), both ways."""
    assert cli("generate", "torus", 6, "-o", tmp_path / "in.meshb").returncode == 0
    torus = "(sqrt(x^2 + y^2) - 1)^2 + z^2 - 0.0625"
    r = cli("adapt", tmp_path / "in.meshb", "--surface", torus, "--hausd", 0.005, "-o", tmp_path / "cli.meshb", "-v", "0")
    assert r.returncode in (0, 1), r.stderr
    out, metric, report = aniso.adapt(aniso.read(str(tmp_path / "in.meshb")), surface=torus, hausd=0.005)
    assert out.kind == "surface" and report["distance"]["to_surface_max"] < 0.01
    same_mesh(out, aniso.read(str(tmp_path / "cli.meshb")))
    assert np.array_equal(metric, aniso.read(str(tmp_path / "cli.solb")))
